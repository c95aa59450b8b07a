// Private helpers of the histogram editor (not wrapped, not installed): the
// two operations that need more than the ETF set, namely the voxel fractions
// the readout shows (they need the histogram) and insertion / refit by greedy
// EM (they need vtkGMMHistogramFilter).
#ifndef vtkETFEditorMixtureActions_h
#define vtkETFEditorMixtureActions_h

#include "vtkType.h" // For vtkMTimeType

#include "GaussianMixture.h" // For etf::WeightedSamples

#include <string>
#include <vector>

class vtkEllipsoidalGaussianTransferFunction;
class vtkGMMHistogramFilter;
class vtkImageData;

namespace etf_editor
{
/// For each ETF j, the fraction of the histogram's voxels in the bins where
/// weight_j N(bin centre; mu_j, Sigma_j) is the largest over all ETFs:
/// etf::VoxelFractions (Core, the rule of vtkGMMHistogramFilter's
/// VoxelFraction column) on the set's mixture and the histogram's non-empty
/// bin centres weighted by their counts. Computing them is O(bins x ETFs),
/// too much for every mouse move of a drag, so the editor keeps them here and
/// computes them only when they are asked for after a change.
class VoxelFractionCache
{
public:
  /// The fractions of set over histogram, computed now when the set or the
  /// histogram changed (MTime) since the last computation. Empty without a
  /// set or without histogram scalars.
  const std::vector<double>& Get(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram);
  /// Whether Get would return the kept fractions without computing.
  bool IsCurrent(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram) const;
  /// Forget the kept fractions and samples (another set or histogram).
  void Invalidate();
  /// How many times Get computed the fractions.
  int GetNumberOfComputations() const { return this->Computations; }

private:
  static vtkMTimeType TimeOf(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram);

  etf::WeightedSamples Samples; // the histogram's non-empty bins
  vtkMTimeType SamplesTime = 0;
  std::vector<double> Fractions;
  vtkMTimeType FractionsTime = 0;
  int Computations = 0;
};

/// Runs filter in MULTI_ROUND on a copy of set as input model, inserting
/// `insert` components (0: refit the unlocked ETFs, keeping the count), and
/// copies the result into set as ONE undo step named label. The filter's
/// settings (mode, count, input model) are restored. False, with error set,
/// when the fit fails or set is the filter's own output.
bool FitWithFilter(vtkGMMHistogramFilter* filter, vtkEllipsoidalGaussianTransferFunction* set,
  int insert, const char* label, std::string& error);
} // namespace etf_editor

#endif
