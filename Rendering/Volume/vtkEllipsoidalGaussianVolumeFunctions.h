/**
 * @class   vtkEllipsoidalGaussianVolumeFunctions
 * @brief   the ETFs of a set packed as the shader's uniform array
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). ETF j
 * takes three vec4 of the uniform array etf_functions[3 * MaximumFunctions]:
 * (centre x, centre y, tau, log tau), the whitening W row-major, and (colour
 * rgb, 0); tau = -ln(1 - min(alpha, 1 - 1e-6)) / U is the extinction per unit
 * world distance. vec4 elements are stored tightly by every GL, so 64 ETFs
 * take 768 uniform components.
 *
 * Pack() takes the ETFs that can be seen: visible, with a peak opacity above
 * 0, and representable in single precision (centre, whitening and tau finite
 * once converted to float: a covariance of 1e-150, whose whitening is 1e75,
 * or a centre at 1e300 are not). Of those, the first MaximumFunctions by
 * index are packed; GetNumberOfEligible() says how many there were.
 *
 * SetUniforms() hands them, with the other ETF uniforms of the shader, to the
 * volume's fragment custom uniforms (VTK declares every custom uniform in the
 * shader, so the erf table and the block flags are held only by the variants
 * that read them; they come and go with a mode switch, which rebuilds anyway).
 */
#ifndef vtkEllipsoidalGaussianVolumeFunctions_h
#define vtkEllipsoidalGaussianVolumeFunctions_h

#include <string> // For FormatIndices
#include <vector> // For the arrays

class vtkEllipsoidalGaussianTransferFunction;
class vtkEllipsoidalGaussianVolumeBlocks;
class vtkUniforms;

class vtkEllipsoidalGaussianVolumeFunctions
{
public:
  /** The uniform array's size in ETFs (ETF_MAX_FUNCTIONS in the shader). */
  static constexpr int MaximumFunctions = 64;
  static constexpr int FloatsPerFunction = 12;
  /** NUMERICAL's erf table: ErfTableSize samples of erf over +-ErfTableRange. */
  static constexpr int ErfTableSize = 1024;
  static constexpr double ErfTableRange = 4.0;

  /** Packs the ETFs of functions for opacity unit distance unitDistance (> 0). */
  void Pack(vtkEllipsoidalGaussianTransferFunction* functions, double unitDistance);

  /** ETFs packed (at most MaximumFunctions). */
  int GetCount() const { return static_cast<int>(this->Indices.size()); }
  /** Removes those of names that uniforms holds (RemoveUniform of an absent one would still mark them modified). */
  static void RemoveUniforms(vtkUniforms* uniforms, const std::vector<const char*>& names);
  /** Visible, non-transparent, representable ETFs, before the truncation. */
  int GetNumberOfEligible() const { return this->Eligible; }
  /** The set index of each packed ETF, increasing. */
  const std::vector<int>& GetIndices() const { return this->Indices; }
  /** Set indices of the ETFs left out of the eligible ones by the truncation. */
  const std::vector<int>& GetTruncated() const { return this->Truncated; }
  /** Set indices of the visible, non-transparent ETFs that float cannot represent. */
  const std::vector<int>& GetUnrepresentable() const { return this->Unrepresentable; }

  /** 3 * MaximumFunctions vec4 (unused ones zero). */
  const float (*GetData() const)[4]
  {
    return reinterpret_cast<const float(*)[4]>(this->Data.data());
  }
  /** Centre, whitening and tau of packed ETF j, as the block test needs them. */
  void GetGaussian(int j, double center[2], double whitening[4], double& tau) const;

  /** Same geometry (centres, whitening, tau) and unit distance: the block flags stay valid. */
  bool operator==(const vtkEllipsoidalGaussianVolumeFunctions& other) const;
  bool operator!=(const vtkEllipsoidalGaussianVolumeFunctions& other) const
  {
    return !(*this == other);
  }

  /**
   * Sets etf_count, etf_functions and etf_texelCorrection on uniforms, the erf
   * table when erfTable, the block flags of blocks when not null, and removes
   * the optional ones not wanted (only those present: a removal bumps the
   * uniform list's MTime, which rebuilds the shader).
   */
  void SetUniforms(vtkUniforms* uniforms, float texelCorrection, bool erfTable,
    const vtkEllipsoidalGaussianVolumeBlocks* blocks) const;
  /** Fragment uniform components SetUniforms() sets, tightly packed. */
  static int GetNumberOfUniformComponents(bool erfTable, bool blocks);

  /**
   * What the last Pack() did not draw, as messages for the mapper to report
   * ("" when nothing): the visible ETFs that float cannot represent (a
   * warning), and the eligible ones beyond MaximumFunctions (an error).
   */
  std::string DescribeUnrepresentable() const;
  std::string DescribeTruncated() const;

  /** "0-3, 7, 9-12": a sorted list of indices in short form, for messages. */
  static std::string FormatIndices(const std::vector<int>& indices);

private:
  std::vector<float> Data = std::vector<float>(FloatsPerFunction * MaximumFunctions, 0.0f);
  std::vector<int> Indices;
  std::vector<int> Truncated;
  std::vector<int> Unrepresentable;
  int Eligible = 0;
  double UnitDistance = 1.0;
};

#endif
