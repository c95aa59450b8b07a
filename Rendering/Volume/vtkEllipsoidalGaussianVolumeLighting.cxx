#include "vtkEllipsoidalGaussianVolumeLighting.h"

#include "vtkEllipsoidalGaussianVolumeFunctions.h" // For RemoveUniforms

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkRenderer.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>

//------------------------------------------------------------------------------
const std::vector<const char*>& vtkEllipsoidalGaussianVolumeLighting::GetUniformNames()
{
  static const std::vector<const char*> names = { "etf_normalRows", "etf_worldRows",
    "etf_lightDirection", "etf_lightDiffuse", "etf_lightSpecular",
    "etf_material", "etf_shadeBand", "etf_twoSidedLighting" };
  return names;
}

//------------------------------------------------------------------------------
int vtkEllipsoidalGaussianVolumeLighting::GetNumberOfUniformComponents()
{
  // Two mat3 as vec3[3], three vec3[6], a vec4, a vec2, an int.
  return 4 * 3 * 2 + 4 * GetMaximumNumberOfLights() * 3 + 4 + 4 + 1;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeLighting::SetUniforms(vtkRenderer* ren, vtkVolume* vol,
  vtkImageData* input, vtkDataArray* scalars, int component, vtkUniforms* uniforms,
  std::string& warnings)
{
  constexpr int maximum = GetMaximumNumberOfLights();

  // Normal matrix (W D)^-T and W (linear parts).
  double w[3][3], d[3][3], wd[3][3], normal[3][3];
  vtkMatrix4x4* volumeMatrix = vol->GetMatrix();
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      w[i][j] = volumeMatrix->GetElement(i, j);
      d[i][j] = direction->GetElement(i, j);
    }
  }
  vtkMath::Multiply3x3(w, d, wd);
  if (std::fabs(vtkMath::Determinant3x3(wd)) > 0.0)
  {
    double inverse[3][3];
    vtkMath::Invert3x3(wd, inverse);
    vtkMath::Transpose3x3(inverse, normal);
  }
  else
  {
    // A degenerate volume matrix draws nothing; keep the uniforms finite.
    vtkMath::Identity3x3(normal);
  }
  float normalRows[3][3], worldRows[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      normalRows[i][j] = static_cast<float>(normal[i][j]);
      worldRows[i][j] = static_cast<float>(w[i][j]);
    }
  }

  // The renderer's lights.
  float lightDirection[maximum][3] = {};
  float lightDiffuse[maximum][3] = {};
  float lightSpecular[maximum][3] = {};
  int count = 0, beyond = 0;
  std::vector<int> positional, undirected;
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  int index = 0;
  lights->InitTraversal(it);
  for (vtkLight* light = lights->GetNextLight(it); light; light = lights->GetNextLight(it), ++index)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    double position[3], focal[3], towards[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    vtkMath::Subtract(position, focal, towards);
    if (!(vtkMath::Normalize(towards) > 0.0))
    {
      undirected.push_back(index);
      continue;
    }
    if (count == maximum)
    {
      ++beyond;
      continue;
    }
    if (light->GetPositional())
    {
      positional.push_back(index);
    }
    const double intensity = light->GetIntensity();
    const double* diffuse = light->GetDiffuseColor();
    const double* specular = light->GetSpecularColor();
    for (int c = 0; c < 3; ++c)
    {
      lightDirection[count][c] = static_cast<float>(towards[c]);
      lightDiffuse[count][c] = static_cast<float>(diffuse[c] * intensity);
      lightSpecular[count][c] = static_cast<float>(specular[c] * intensity);
    }
    ++count;
  }
  this->NumberOfLights = count;

  std::ostringstream report;
  auto list = [&report](const std::vector<int>& indices) {
    for (size_t i = 0; i < indices.size(); ++i)
    {
      report << (i ? ", " : "") << indices[i];
    }
  };
  if (!positional.empty())
  {
    report << "positional light(s) ";
    list(positional);
    report << " of the renderer are shaded as directional lights along position -> focal "
              "point (no attenuation, no cone).\n";
  }
  if (!undirected.empty())
  {
    report << "light(s) ";
    list(undirected);
    report << " of the renderer have their position at their focal point (no direction) and "
              "are not shaded with.\n";
  }
  if (beyond > 0)
  {
    report << beyond << " switched-on light(s) beyond the first " << maximum
           << " are not shaded with.\n";
  }
  if (report.str() != this->Reported)
  {
    warnings += report.str();
    this->Reported = report.str();
  }

  // Material and the homogeneous-region band.
  vtkVolumeProperty* property = vol->GetProperty();
  const float material[4] = { static_cast<float>(property->GetAmbient(0)),
    static_cast<float>(property->GetDiffuse(0)), static_cast<float>(property->GetSpecular(0)),
    static_cast<float>(property->GetSpecularPower(0)) };
  double range[2] = { 0.0, 0.0 };
  scalars->GetFiniteRange(range, component);
  double spacing[3];
  input->GetSpacing(spacing);
  const double meanSpacing = (std::fabs(spacing[0]) + std::fabs(spacing[1]) + std::fabs(spacing[2])) / 3.0;
  double scale = meanSpacing > 0.0 && range[1] > range[0] ? (range[1] - range[0]) / meanSpacing : 0.0;
  float low = static_cast<float>(GetShadeBandLow() * scale);
  float high = static_cast<float>(GetShadeBandHigh() * scale);
  if (!(low >= FLT_MIN && high > low && high < FLT_MAX))
  {
    low = FLT_MIN; // a constant component: every gradient is 0, nothing is shaded
    high = 2.0f * FLT_MIN;
  }
  const float band[2] = { low, high };

  uniforms->SetUniform3fv("etf_normalRows", 3, normalRows);
  uniforms->SetUniform3fv("etf_worldRows", 3, worldRows);
  uniforms->SetUniform3fv("etf_lightDirection", maximum, lightDirection);
  uniforms->SetUniform3fv("etf_lightDiffuse", maximum, lightDiffuse);
  uniforms->SetUniform3fv("etf_lightSpecular", maximum, lightSpecular);
  uniforms->SetUniform4f("etf_material", material);
  uniforms->SetUniform2f("etf_shadeBand", band);
  uniforms->SetUniformi("etf_twoSidedLighting", ren->GetTwoSidedLighting() ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeLighting::Update(bool shade, vtkRenderer* ren, vtkVolume* vol,
  vtkImageData* input, vtkDataArray* scalars, int component, vtkUniforms* uniforms,
  std::string& warnings)
{
  if (shade)
  {
    this->SetUniforms(ren, vol, input, scalars, component, uniforms, warnings);
  }
  else
  {
    vtkEllipsoidalGaussianVolumeFunctions::RemoveUniforms(uniforms, GetUniformNames());
  }
}
