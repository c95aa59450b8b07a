#include "vtkEllipsoidalGaussianVolumeShader.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProperty.h"

#include "etfLighting.h"
#include "etfSegmentIntegral.h"
#include "etfShadingDec.h"
#include "etfShadingExit.h"
#include "etfShadingImpl.h"
#include "etfShadingInit.h"
#include "etfTerminationDec.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace
{
// GL_MAX_FRAGMENT_UNIFORM_COMPONENTS.
constexpr unsigned int MaxFragmentUniformComponents = 0x8B49;

enum OwnedTag
{
  SHADING_DEC = 0,
  SHADING_INIT,
  SHADING_IMPL,
  SHADING_EXIT,
  TERMINATION_DEC,
  CUSTOM_UNIFORMS_DEC,
  NUMBER_OF_TAGS
};
} // namespace

//------------------------------------------------------------------------------
const std::vector<std::string>& vtkEllipsoidalGaussianVolumeShader::GetOwnedTags()
{
  static const std::vector<std::string> tags = { "//VTK::Shading::Dec", "//VTK::Shading::Init",
    "//VTK::Shading::Impl", "//VTK::Shading::Exit", "//VTK::Termination::Dec",
    "//VTK::CustomUniforms::Dec" };
  return tags;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeShader::SetConfiguration(const Configuration& c)
{
  if (!this->Code.empty() && c == this->Current)
  {
    return;
  }
  this->Current = c;
  std::ostringstream declarations;
  declarations << "//VTK::Shading::Dec\n"
               << "#define ETF_F(x) x\n"
               << "#define ETF_MODE " << c.IntegrationMode << "\n"
               << "#define ETF_MAX_FUNCTIONS " << c.MaximumFunctions << "\n"
               << "#define ETF_ERF_TABLE_SIZE " << c.ErfTableSize << "\n"
               << "#define ETF_ERF_TABLE_RANGE " << c.ErfTableRange << "\n"
               << "#define ETF_COMPONENT_0 " << c.Components[0] << "\n"
               << "#define ETF_COMPONENT_1 " << c.Components[1] << "\n"
               << "#define ETF_ADAPTIVE_LENGTH " << std::setprecision(9) << std::showpoint
               << c.AdaptiveLength << "\n";
  if (c.TwoFields)
  {
    declarations << "#define ETF_TWO_FIELDS\n";
  }
  else if (c.UploadedGradient)
  {
    declarations << "#define ETF_UPLOADED_GRADIENT\n";
  }
  const bool lists = c.Skipping && c.BlockLists;
  if (c.Skipping)
  {
    declarations << "#define ETF_SKIPPING\n";
  }
  if (lists)
  {
    declarations << "#define ETF_BLOCK_LISTS\n";
  }
  declarations << etfSegmentIntegral << "\n";
  if (c.Shade)
  {
    declarations << "#define ETF_SHADE\n"
                 << "#define ETF_MAX_LIGHTS " << c.MaximumLights << "\n"
                 << "#define ETF_LIGHT_COUNT " << c.Lights << "\n"
                 << etfLighting << "\n";
  }
  declarations << etfShadingDec << "\n";

  this->Code.assign(NUMBER_OF_TAGS, std::string());
  this->Code[SHADING_DEC] = declarations.str();
  this->Code[SHADING_INIT] = std::string(etfShadingInit) + "\n//VTK::Shading::Init\n";
  // The tag is dropped: VTK's own classification and compositing never run.
  this->Code[SHADING_IMPL] = etfShadingImpl;
  // After the loop: the partial segment from the last sample to the exit.
  this->Code[SHADING_EXIT] = etfShadingExit;
  this->Code[TERMINATION_DEC] = etfTerminationDec;
  // VTK 9.1/9.2 declare every custom uniform as a scalar (the block lists'
  // sampler would be "uniform int"): the sampler is declared here and VTK's
  // int declaration of the same name is renamed by the preprocessor, so the
  // int custom uniform etf_blockMasks (the texture unit, set by VTK on every
  // frame, build frames included) reaches the sampler through
  // glGetUniformLocation("etf_blockMasks").
  // The blocks' extinction bounds (with skipping) reach their sampler the same way.
  std::string samplers, renames, undefs;
  for (const char* name : { "etf_blockMasks", "etf_blockExtinction" })
  {
    const bool used = std::string(name) == "etf_blockMasks" ? lists : c.Skipping;
    if (used)
    {
      samplers += std::string("uniform sampler3D ") + name + ";\n";
      renames += std::string("#define ") + name + " " + name + "UnitAsDeclaredByVTK\n";
      undefs += std::string("#undef ") + name + "\n";
    }
  }
  this->Code[CUSTOM_UNIFORMS_DEC] = samplers + renames + "//VTK::CustomUniforms::Dec\n" + undefs;
}

//------------------------------------------------------------------------------
const std::string& vtkEllipsoidalGaussianVolumeShader::GetCode(const std::string& tag) const
{
  static const std::string none;
  const auto& tags = GetOwnedTags();
  const auto it = std::find(tags.begin(), tags.end(), tag);
  return (it == tags.end() || this->Code.empty()) ? none : this->Code[it - tags.begin()];
}

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeShader::PropertyState& vtkEllipsoidalGaussianVolumeShader::StateOf(
  vtkShaderProperty* property)
{
  // Forget properties that were deleted.
  this->States.erase(std::remove_if(this->States.begin(), this->States.end(),
                       [](const PropertyState& s) { return s.Property == nullptr; }),
    this->States.end());
  for (PropertyState& state : this->States)
  {
    if (state.Property == property)
    {
      return state;
    }
  }
  this->States.emplace_back();
  this->States.back().Property = property;
  this->States.back().Installed.assign(NUMBER_OF_TAGS, std::string());
  return this->States.back();
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeShader::Apply(
  vtkShaderProperty* property, std::string& warnings, std::string& error)
{
  PropertyState& state = this->StateOf(property);
  if (state.CheckedTime != property->GetShaderMTime() || state.Installed != this->Code)
  {
    state.Error.clear();
    if (this->Check(property, state, warnings))
    {
      state.Installed = this->Code;
    }
    state.CheckedTime = property->GetShaderMTime();
  }
  error = state.Error;
  return state.Error.empty();
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeShader::Check(
  vtkShaderProperty* property, PropertyState& state, std::string& warnings)
{
  const auto& tags = GetOwnedTags();
  if (property->HasFragmentShaderCode())
  {
    const std::string code = property->GetFragmentShaderCode();
    for (const std::string& tag : tags)
    {
      if (code.find(tag) == std::string::npos)
      {
        state.Error = "the volume's custom fragment shader code (SetFragmentShaderCode) has no " +
          tag + ": the ETF ray loop cannot be inserted, nothing is drawn";
        return false;
      }
    }
  }

  // What the property holds now for the owned tags.
  std::vector<bool> present(NUMBER_OF_TAGS, false);
  std::vector<std::string> current(NUMBER_OF_TAGS);
  for (int i = 0; i < property->GetNumberOfShaderReplacements(); ++i)
  {
    if (property->GetNthShaderReplacementTypeAsString(i) != "Fragment")
    {
      continue;
    }
    std::string name, value;
    bool first = false, all = false;
    property->GetNthShaderReplacement(i, name, first, value, all);
    const auto it = std::find(tags.begin(), tags.end(), name);
    if (it == tags.end())
    {
      continue; // another tag: VTK applies it as usual
    }
    if (!first)
    {
      warnings += "the fragment replacement of " + name +
        " with replaceFirst = false never takes effect: the ETF mapper replaces this tag "
        "first and VTK's own replacements then remove it.\n";
      continue;
    }
    present[it - tags.begin()] = true;
    current[it - tags.begin()] = value;
  }

  for (int t = 0; t < NUMBER_OF_TAGS; ++t)
  {
    if (present[t] && current[t] == this->Code[t])
    {
      continue;
    }
    if (present[t] && current[t] != state.Installed[t])
    {
      warnings += "the fragment replacement of " + tags[t] +
        " (replaceFirst = true) is replaced by the ETF shader: the ETF mapper needs this tag.\n";
    }
    property->AddFragmentShaderReplacement(tags[t], true, this->Code[t], false);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeShader::CheckUniformBudget(
  vtkOpenGLRenderWindow* window, int uniformComponents, std::string& error)
{
  // The GL's uniform budget (queried once per window).
  if (window && this->LimitWindow != window)
  {
    window->MakeCurrent();
    int limit = 0;
    window->GetState()->vtkglGetIntegerv(MaxFragmentUniformComponents, &limit);
    this->UniformLimit = limit;
    this->LimitWindow = window;
  }
  this->UniformComponents = uniformComponents;
  if (this->UniformLimit > 0 && this->UniformComponents + GetUniformReserve() > this->UniformLimit)
  {
    error = "this configuration needs " + std::to_string(this->UniformComponents) +
      " fragment uniform components plus VTK's own (about " + std::to_string(GetUniformReserve()) +
      "), the GL offers " + std::to_string(this->UniformLimit) +
      " (GL_MAX_FRAGMENT_UNIFORM_COMPONENTS); use ANALYTIC or ADAPTIVE instead of NUMERICAL "
      "(its erf table takes 1024) or turn shading off";
    return false;
  }
  return true;
}
