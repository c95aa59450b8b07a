#include "vtkEllipsoidalGaussianVolumeMapper.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeBlocks.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeTexture.h"

#include "etfSegmentIntegral.h"
#include "etfShadingDec.h"
#include "etfShadingExit.h"
#include "etfShadingImpl.h"
#include "etfShadingInit.h"
#include "etfTerminationDec.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int MaximumFunctions = 16;
constexpr int ErfTableSize = 1024;
constexpr double ErfTableRange = 4.0;
// Total optical depth empty-space skipping may drop along a ray (1/256: at
// most one 8-bit grey level of opacity or colour).
constexpr double SkippingOpticalDepth = 1.0 / 256.0;

// The ETFs as the shader's uniform arrays, padded to MaximumFunctions.
struct PackedFunctions
{
  int Count = 0;
  float Center[MaximumFunctions][2] = {};
  float Whitening[MaximumFunctions][4] = {};
  float Tau[MaximumFunctions] = {};
  float LogTau[MaximumFunctions] = {};
  float Color[MaximumFunctions][3] = {};
  double UnitDistance = 1.0;

  bool operator==(const PackedFunctions& o) const
  {
    return this->Count == o.Count && this->UnitDistance == o.UnitDistance &&
      std::equal(&this->Center[0][0], &this->Center[0][0] + 2 * MaximumFunctions, &o.Center[0][0]) &&
      std::equal(&this->Whitening[0][0], &this->Whitening[0][0] + 4 * MaximumFunctions,
        &o.Whitening[0][0]) &&
      std::equal(this->Tau, this->Tau + MaximumFunctions, o.Tau);
  }
};

// Maps the raw texture fetch to data units: data = texel * scale + bias. The
// texture keeps GL's normalisation of the scalar type (unsigned: v / max,
// signed: v / max), or VTK's own [0,1] mapping of the range for large types.
void TextureToDataMap(vtkDataArray* scalars, int component, float& scale, float& bias)
{
  scale = 1.0f;
  bias = 0.0f;
  switch (scalars->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      scale = 255.0f;
      break;
    case VTK_SIGNED_CHAR:
      scale = 127.0f;
      break;
    case VTK_UNSIGNED_SHORT:
      scale = 65535.0f;
      break;
    case VTK_SHORT:
      scale = 32767.0f;
      break;
    case VTK_FLOAT:
      break;
    default:
    {
      double* range = scalars->GetFiniteRange(component);
      float lo = static_cast<float>(range[0]);
      float hi = static_cast<float>(range[1]);
      // VTK stores (v - lo) / (hi - lo), with a 1e-6 width for constant data.
      scale = (hi == lo) ? 1e-6f : hi - lo;
      bias = lo;
      break;
    }
  }
}

std::vector<float> MakeErfTable()
{
  std::vector<float> table(ErfTableSize);
  for (int i = 0; i < ErfTableSize; ++i)
  {
    double x = -ErfTableRange + 2.0 * ErfTableRange * i / (ErfTableSize - 1);
    table[i] = static_cast<float>(std::erf(x));
  }
  return table;
}
} // namespace

struct vtkEllipsoidalGaussianVolumeMapper::Internals
{
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> TransferFunction;
  vtkNew<vtkCallbackCommand> ShaderObserver;
  unsigned long ShaderObserverTag = 0;
  bool SawUpdateShaderEvent = false;
  vtkMTimeType LastUploadTime = 0;
  std::string LastShaderCode;
  std::vector<float> ErfTable = MakeErfTable();
  // Which optional uniform groups the custom uniforms hold now (see GPURender).
  bool HasErfTable = false;
  bool HasBlockUniforms = false;

  vtkEllipsoidalGaussianVolumeBlocks Blocks;
  PackedFunctions LastFlagged;
  bool FlagsValid = false;
  int RenderedFunctions = 0;

  bool WarnedNoTransferFunction = false;
  bool WarnedTooManyFunctions = false;
  bool WarnedBadInput = false;

  static void OnUpdateShader(vtkObject*, unsigned long, void* clientData, void*)
  {
    static_cast<Internals*>(clientData)->SawUpdateShaderEvent = true;
  }
};

vtkStandardNewMacro(vtkEllipsoidalGaussianVolumeMapper);

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeMapper::vtkEllipsoidalGaussianVolumeMapper()
  : Impl(new Internals)
{
  this->Impl->ShaderObserver->SetClientData(this->Impl.get());
  this->Impl->ShaderObserver->SetCallback(&Internals::OnUpdateShader);
  this->Impl->ShaderObserverTag =
    this->AddObserver(vtkCommand::UpdateShaderEvent, this->Impl->ShaderObserver);
}

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeMapper::~vtkEllipsoidalGaussianVolumeMapper()
{
  this->RemoveObserver(this->Impl->ShaderObserverTag);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::SetTransferFunction(
  vtkEllipsoidalGaussianTransferFunction* transferFunction)
{
  if (this->Impl->TransferFunction != transferFunction)
  {
    this->Impl->TransferFunction = transferFunction;
    this->Impl->FlagsValid = false;
    // No Modified(): the mapper's MTime forces a shader rebuild in the
    // superclass, and a new set of ETFs only changes uniforms.
  }
}

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianTransferFunction* vtkEllipsoidalGaussianVolumeMapper::GetTransferFunction()
{
  return this->Impl->TransferFunction;
}

//------------------------------------------------------------------------------
const char* vtkEllipsoidalGaussianVolumeMapper::GetIntegrationModeAsString()
{
  switch (this->IntegrationMode)
  {
    case ANALYTIC:
      return "Analytic";
    case NUMERICAL:
      return "Numerical";
    default:
      return "PointSampled";
  }
}

int vtkEllipsoidalGaussianVolumeMapper::GetMaximumNumberOfFunctions()
{
  return MaximumFunctions;
}

double vtkEllipsoidalGaussianVolumeMapper::GetSkippingOpticalDepthBound()
{
  return SkippingOpticalDepth;
}

int vtkEllipsoidalGaussianVolumeMapper::GetBlockSize()
{
  return this->Impl->Blocks.GetBlockSize();
}

void vtkEllipsoidalGaussianVolumeMapper::GetBlockCounts(int counts[3])
{
  this->Impl->Blocks.GetBlockCounts(counts);
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfActiveBlocks()
{
  return this->Impl->Blocks.GetNumberOfActiveBlocks();
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfRenderedFunctions()
{
  return this->Impl->RenderedFunctions;
}

//------------------------------------------------------------------------------
namespace
{
// The replacement code for one configuration; the same string means the
// shader property is left untouched (no rebuild).
std::string ShadingDeclarations(int mode, bool twoFields, bool skipping)
{
  std::ostringstream code;
  code << "//VTK::Shading::Dec\n"
       << "#define ETF_F(x) x\n"
       << "#define ETF_MODE " << mode << "\n"
       << "#define ETF_MAX_FUNCTIONS " << MaximumFunctions << "\n"
       << "#define ETF_ERF_TABLE_SIZE " << ErfTableSize << "\n"
       << "#define ETF_ERF_TABLE_RANGE " << ErfTableRange << "\n";
  if (twoFields)
  {
    code << "#define ETF_TWO_FIELDS\n";
  }
  if (skipping)
  {
    code << "#define ETF_SKIPPING\n";
  }
  code << etfSegmentIntegral << "\n" << etfShadingDec << "\n";
  return code.str();
}

// Fills the ETF arrays from the visible ETFs with non-zero opacity. Returns
// the number of such ETFs before truncation to MaximumFunctions.
int PackFunctions(vtkEllipsoidalGaussianTransferFunction* tf, double unitDistance,
  PackedFunctions& packed)
{
  packed = PackedFunctions();
  packed.UnitDistance = unitDistance;
  int eligible = 0;
  for (int i = 0; i < tf->GetNumberOfFunctions(); ++i)
  {
    double opacity = tf->GetPeakOpacity(i);
    if (!tf->GetVisibility(i) || !(opacity > 0.0))
    {
      continue; // hidden or transparent ETFs cost nothing
    }
    ++eligible;
    if (packed.Count >= MaximumFunctions)
    {
      continue;
    }
    double center[2], whitening[4], color[3];
    tf->GetCenter(i, center);
    tf->GetWhitening(i, whitening);
    tf->GetColor(i, color);
    double tau = -std::log(1.0 - std::min(opacity, 1.0 - 1e-6)) / unitDistance;
    const int j = packed.Count++;
    for (int k = 0; k < 2; ++k)
    {
      packed.Center[j][k] = static_cast<float>(center[k]);
    }
    for (int k = 0; k < 4; ++k)
    {
      packed.Whitening[j][k] = static_cast<float>(whitening[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      packed.Color[j][k] = static_cast<float>(std::min(std::max(color[k], 0.0), 1.0));
    }
    packed.Tau[j] = static_cast<float>(tau);
    packed.LogTau[j] = static_cast<float>(std::log(std::max(tau, 1e-30)));
  }
  return eligible;
}
} // namespace

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  vtkEllipsoidalGaussianTransferFunction* tf = impl.TransferFunction;
  if (!tf)
  {
    if (!impl.WarnedNoTransferFunction)
    {
      vtkWarningMacro("No ETF transfer function set: nothing is drawn.");
      impl.WarnedNoTransferFunction = true;
    }
    return;
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  int cellFlag = 0;
  vtkDataArray* scalars = input
    ? vtkAbstractMapper::GetScalars(input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId,
        this->ArrayName, cellFlag)
    : nullptr;
  const int neededComponents = this->FeatureMode == TWO_FIELDS ? 2 : 1;
  if (!scalars || cellFlag != 0 || scalars->GetNumberOfComponents() < neededComponents ||
    scalars->GetNumberOfTuples() == 0)
  {
    if (!impl.WarnedBadInput)
    {
      vtkWarningMacro("The input needs point scalars with at least "
        << neededComponents << " component(s): nothing is drawn.");
      impl.WarnedBadInput = true;
    }
    return;
  }

  // Shader code: replaced only when the configuration changes.
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  const bool skipping = this->EmptySpaceSkipping;
  std::string declarations =
    ShadingDeclarations(this->IntegrationMode, this->FeatureMode == TWO_FIELDS, skipping);
  if (declarations != impl.LastShaderCode)
  {
    shaderProperty->ClearFragmentShaderReplacement("//VTK::Shading::Dec", true);
    shaderProperty->ClearFragmentShaderReplacement("//VTK::Shading::Init", true);
    shaderProperty->ClearFragmentShaderReplacement("//VTK::Shading::Impl", true);
    shaderProperty->ClearFragmentShaderReplacement("//VTK::Shading::Exit", true);
    shaderProperty->ClearFragmentShaderReplacement("//VTK::Termination::Dec", true);
    shaderProperty->AddFragmentShaderReplacement("//VTK::Shading::Dec", true, declarations, false);
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Shading::Init", true, std::string(etfShadingInit) + "\n//VTK::Shading::Init\n", false);
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Shading::Impl", true, std::string(etfShadingImpl), false);
    // After the loop: the partial segment from the last sample to the exit.
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Shading::Exit", true, std::string(etfShadingExit), false);
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Termination::Dec", true, std::string(etfTerminationDec), false);
    impl.LastShaderCode = declarations;
  }

  // ETF uniforms: values only, so edits never rebuild the shader.
  double unitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0.0))
  {
    unitDistance = 1.0;
  }
  PackedFunctions packed;
  int eligible = PackFunctions(tf, unitDistance, packed);
  if (eligible > MaximumFunctions && !impl.WarnedTooManyFunctions)
  {
    vtkWarningMacro(<< eligible << " visible ETFs: only the first " << MaximumFunctions
                    << " are rendered.");
    impl.WarnedTooManyFunctions = true;
  }
  impl.RenderedFunctions = packed.Count;

  float valueMap[4];
  TextureToDataMap(scalars, 0, valueMap[0], valueMap[1]);
  TextureToDataMap(scalars, std::min(1, scalars->GetNumberOfComponents() - 1), valueMap[2],
    valueMap[3]);

  // Block grid (once per volume) and block flags (when the ETFs change).
  if (impl.Blocks.Update(input, scalars, this->FeatureMode == TWO_FIELDS))
  {
    impl.FlagsValid = false;
  }
  if (!impl.FlagsValid || !(packed == impl.LastFlagged))
  {
    std::vector<vtkEllipsoidalGaussianVolumeBlocks::Gaussian> gaussians(packed.Count);
    for (int j = 0; j < packed.Count; ++j)
    {
      auto& g = gaussians[j];
      g.Center[0] = packed.Center[j][0];
      g.Center[1] = packed.Center[j][1];
      std::copy(packed.Whitening[j], packed.Whitening[j] + 4, g.Whitening);
      g.Tau = packed.Tau[j];
    }
    int counts[3];
    impl.Blocks.GetBlockCounts(counts);
    impl.Blocks.ComputeActiveFlags(
      gaussians, SkippingOpticalDepth / std::max(1, counts[0] + counts[1] + counts[2]));
    impl.LastFlagged = packed;
    impl.FlagsValid = true;
    ++this->NumberOfBlockUpdates;
  }

  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  uniforms->SetUniformi("etf_count", packed.Count);
  uniforms->SetUniform2fv("etf_center", MaximumFunctions, packed.Center);
  uniforms->SetUniform4fv("etf_whitening", MaximumFunctions, packed.Whitening);
  uniforms->SetUniform1fv("etf_tau", MaximumFunctions, packed.Tau);
  uniforms->SetUniform1fv("etf_logTau", MaximumFunctions, packed.LogTau);
  uniforms->SetUniform3fv("etf_color", MaximumFunctions, packed.Color);
  uniforms->SetUniform4f("etf_valueMap", valueMap);
  // Every custom uniform is declared in the shader, so the erf table (1024
  // floats; GL guarantees only 1024 fragment uniform components) and the
  // block flags are held only by the variants that read them. They come and
  // go with a mode switch, which rebuilds the shader anyway.
  const bool needsErfTable = this->IntegrationMode == NUMERICAL;
  if (needsErfTable)
  {
    uniforms->SetUniform1fv("etf_erfTable", ErfTableSize, impl.ErfTable.data());
  }
  else if (impl.HasErfTable)
  {
    uniforms->RemoveUniform("etf_erfTable");
  }
  impl.HasErfTable = needsErfTable;
  if (skipping)
  {
    const std::vector<int>& words = impl.Blocks.GetActiveWords();
    uniforms->SetUniform1iv("etf_blockWords", static_cast<int>(words.size()), words.data());
    int counts[3];
    impl.Blocks.GetBlockCounts(counts);
    float blockCount[3] = { static_cast<float>(counts[0]), static_cast<float>(counts[1]),
      static_cast<float>(counts[2]) };
    uniforms->SetUniform3f("etf_blockCount", blockCount);
    uniforms->SetUniformf("etf_blockSize", static_cast<float>(impl.Blocks.GetBlockSize()));
  }
  else if (impl.HasBlockUniforms)
  {
    for (const char* name : { "etf_blockWords", "etf_blockCount", "etf_blockSize" })
    {
      uniforms->RemoveUniform(name);
    }
  }
  impl.HasBlockUniforms = skipping;

  impl.SawUpdateShaderEvent = false;
  this->Superclass::GPURender(ren, vol);
  ++this->NumberOfRenders;

  // Without UpdateShaderEvent the superclass went through BuildShader.
  if (!impl.SawUpdateShaderEvent)
  {
    ++this->NumberOfShaderBuilds;
  }
  if (!this->AssembledInputs.empty())
  {
    vtkVolumeTexture* texture = this->AssembledInputs.begin()->second.Texture;
    if (texture && texture->UploadTime.GetMTime() != impl.LastUploadTime)
    {
      impl.LastUploadTime = texture->UploadTime.GetMTime();
      ++this->NumberOfVolumeUploads;
    }
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TransferFunction: " << this->Impl->TransferFunction.GetPointer() << "\n";
  os << indent << "IntegrationMode: " << this->GetIntegrationModeAsString() << "\n";
  os << indent << "FeatureMode: "
     << (this->FeatureMode == TWO_FIELDS ? "TwoFields" : "ValueGradientMagnitude") << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "On" : "Off") << "\n";
  os << indent << "MaximumNumberOfFunctions: " << MaximumFunctions << "\n";
  os << indent << "RenderedFunctions: " << this->Impl->RenderedFunctions << "\n";
  int counts[3];
  this->Impl->Blocks.GetBlockCounts(counts);
  os << indent << "BlockSize: " << this->Impl->Blocks.GetBlockSize() << "\n";
  os << indent << "BlockCounts: " << counts[0] << " " << counts[1] << " " << counts[2] << "\n";
  os << indent << "ActiveBlocks: " << this->Impl->Blocks.GetNumberOfActiveBlocks() << "\n";
  os << indent << "NumberOfShaderBuilds: " << this->NumberOfShaderBuilds << "\n";
  os << indent << "NumberOfVolumeUploads: " << this->NumberOfVolumeUploads << "\n";
  os << indent << "NumberOfBlockUpdates: " << this->NumberOfBlockUpdates << "\n";
  os << indent << "NumberOfRenders: " << this->NumberOfRenders << "\n";
  os << indent << "WarnedNoTransferFunction: " << this->Impl->WarnedNoTransferFunction << "\n";
  os << indent << "WarnedTooManyFunctions: " << this->Impl->WarnedTooManyFunctions << "\n";
  os << indent << "WarnedBadInput: " << this->Impl->WarnedBadInput << "\n";
}
