#include "vtkEllipsoidalGaussianVolumeFunctions.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeBlocks.h"
#include "vtkUniforms.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <sstream>

namespace
{
// x as a float, and whether that float is finite.
bool ToFloat(double x, float& f)
{
  f = static_cast<float>(x);
  return std::isfinite(f);
}

std::vector<float> MakeErfTable()
{
  const int n = vtkEllipsoidalGaussianVolumeFunctions::ErfTableSize;
  const double range = vtkEllipsoidalGaussianVolumeFunctions::ErfTableRange;
  std::vector<float> table(n);
  for (int i = 0; i < n; ++i)
  {
    table[i] = static_cast<float>(std::erf(-range + 2.0 * range * i / (n - 1)));
  }
  return table;
}

} // namespace

// RemoveUniform bumps the uniform list's MTime even for a uniform that is not
// there: remove only what is.
void vtkEllipsoidalGaussianVolumeFunctions::RemoveUniforms(
  vtkUniforms* uniforms, const std::vector<const char*>& names)
{
  for (const char* name : names)
  {
    for (int i = 0; i < uniforms->GetNumberOfUniforms(); ++i)
    {
      if (!std::strcmp(uniforms->GetNthUniformName(i), name))
      {
        uniforms->RemoveUniform(name);
        break;
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeFunctions::Pack(
  vtkEllipsoidalGaussianTransferFunction* functions, double unitDistance)
{
  std::fill(this->Data.begin(), this->Data.end(), 0.0f);
  this->Indices.clear();
  this->Truncated.clear();
  this->Unrepresentable.clear();
  this->Eligible = 0;
  this->UnitDistance = unitDistance;
  for (int i = 0; i < functions->GetNumberOfFunctions(); ++i)
  {
    const double opacity = functions->GetPeakOpacity(i);
    if (!functions->GetVisibility(i) || !(opacity > 0.0))
    {
      continue; // hidden or transparent ETFs cost nothing
    }
    double center[2], whitening[4], color[3];
    functions->GetCenter(i, center);
    functions->GetWhitening(i, whitening);
    functions->GetColor(i, color);
    const double tau = -std::log(1.0 - std::min(opacity, 1.0 - 1e-6)) / unitDistance;
    float packed[FloatsPerFunction] = {};
    bool finite = ToFloat(center[0], packed[0]) && ToFloat(center[1], packed[1]) &&
      ToFloat(tau, packed[2]) && ToFloat(std::log(std::max(tau, 1e-30)), packed[3]);
    for (int k = 0; k < 4; ++k)
    {
      finite = ToFloat(whitening[k], packed[4 + k]) && finite;
    }
    if (!finite)
    {
      this->Unrepresentable.push_back(i);
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      packed[8 + k] = static_cast<float>(std::min(std::max(color[k], 0.0), 1.0));
    }
    ++this->Eligible;
    if (this->GetCount() >= MaximumFunctions)
    {
      this->Truncated.push_back(i);
      continue;
    }
    std::copy(packed, packed + FloatsPerFunction,
      this->Data.begin() + FloatsPerFunction * this->GetCount());
    this->Indices.push_back(i);
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeFunctions::GetGaussian(
  int j, double center[2], double whitening[4], double& tau) const
{
  const float* f = &this->Data[FloatsPerFunction * j];
  center[0] = f[0];
  center[1] = f[1];
  tau = f[2];
  std::copy(f + 4, f + 8, whitening);
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeFunctions::operator==(
  const vtkEllipsoidalGaussianVolumeFunctions& other) const
{
  if (this->UnitDistance != other.UnitDistance || this->GetCount() != other.GetCount())
  {
    return false;
  }
  // The first eight floats of each ETF (centre, tau, log tau, whitening): the
  // colour takes no part in the block test.
  for (int j = 0; j < this->GetCount(); ++j)
  {
    const auto first = this->Data.begin() + FloatsPerFunction * j;
    if (!std::equal(first, first + 8, other.Data.begin() + FloatsPerFunction * j))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeFunctions::SetUniforms(vtkUniforms* uniforms,
  float texelCorrection, bool erfTable, const vtkEllipsoidalGaussianVolumeBlocks* blocks) const
{
  uniforms->SetUniformi("etf_count", this->GetCount());
  uniforms->SetUniform4fv("etf_functions", 3 * MaximumFunctions, this->GetData());
  uniforms->SetUniformf("etf_texelCorrection", texelCorrection);
  if (erfTable)
  {
    static const std::vector<float> table = MakeErfTable();
    uniforms->SetUniform4fv(
      "etf_erfTable", ErfTableSize / 4, reinterpret_cast<const float(*)[4]>(table.data()));
  }
  else
  {
    RemoveUniforms(uniforms, { "etf_erfTable" });
  }
  if (blocks)
  {
    int counts[3];
    blocks->GetBlockCounts(counts);
    const float blockCount[3] = { static_cast<float>(counts[0]), static_cast<float>(counts[1]),
      static_cast<float>(counts[2]) };
    uniforms->SetUniform3f("etf_blockCount", blockCount);
    uniforms->SetUniformf("etf_blockSize", static_cast<float>(blocks->GetBlockSize()));
  }
  else
  {
    RemoveUniforms(uniforms, { "etf_blockCount", "etf_blockSize" });
  }
}

//------------------------------------------------------------------------------
int vtkEllipsoidalGaussianVolumeFunctions::GetNumberOfUniformComponents(bool erfTable, bool blocks)
{
  // etf_functions, etf_count, etf_texelCorrection; the table; block counts, size
  // (the blocks' bounds and lists are textures).
  return 4 * 3 * MaximumFunctions + 2 + (erfTable ? ErfTableSize : 0) +
    (blocks ? 4 : 0);
}

//------------------------------------------------------------------------------
std::string vtkEllipsoidalGaussianVolumeFunctions::FormatIndices(const std::vector<int>& indices)
{
  std::ostringstream text;
  for (std::size_t i = 0; i < indices.size();)
  {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1)
    {
      ++j;
    }
    text << (i ? ", " : "") << indices[i];
    if (j > i)
    {
      text << "-" << indices[j];
    }
    i = j + 1;
  }
  return text.str();
}

//------------------------------------------------------------------------------
std::string vtkEllipsoidalGaussianVolumeFunctions::DescribeUnrepresentable() const
{
  if (this->Unrepresentable.empty())
  {
    return std::string();
  }
  return "ETF(s) " + FormatIndices(this->Unrepresentable) +
    " cannot be represented in single precision (a centre or whitening beyond float range, "
    "e.g. a covariance near 1e-150 or a centre near 1e300) and are not drawn.";
}

//------------------------------------------------------------------------------
std::string vtkEllipsoidalGaussianVolumeFunctions::DescribeTruncated() const
{
  if (this->Truncated.empty())
  {
    return std::string();
  }
  return std::to_string(this->Eligible) + " visible ETFs exceed the limit of " +
    std::to_string(MaximumFunctions) + ": drawing the first " + std::to_string(MaximumFunctions) +
    " by index (ETFs " + FormatIndices(this->Indices) + "); not drawn: ETFs " +
    FormatIndices(this->Truncated) + ".";
}
