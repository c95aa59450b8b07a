// Private helpers of the histogram editor (not wrapped, not installed): the
// two operations that need more than the ETF set, namely the voxel fractions
// the readout shows (they need the histogram) and insertion / refit by greedy
// EM (they need vtkGMMHistogramFilter).
#ifndef vtkETFEditorMixtureActions_h
#define vtkETFEditorMixtureActions_h

#include <string>
#include <vector>

class vtkEllipsoidalGaussianTransferFunction;
class vtkGMMHistogramFilter;
class vtkImageData;

namespace etf_editor
{
/// For each ETF j, the fraction of the histogram's voxels in the bins where
/// weight_j N(bin centre; mu_j, Sigma_j) is the largest over all ETFs (the
/// rule of vtkGMMHistogramFilter's VoxelFraction column, evaluated at bin
/// centres with voxel counts). Empty when the histogram has no scalars.
std::vector<double> VoxelFractions(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram);

/// Runs filter in MULTI_ROUND on a copy of set as input model, inserting
/// `insert` components (0: refit the unlocked ETFs, keeping the count), and
/// copies the result into set as ONE undo step named label. The filter's
/// settings (mode, count, input model) are restored. False, with error set,
/// when the fit fails or set is the filter's own output.
bool FitWithFilter(vtkGMMHistogramFilter* filter, vtkEllipsoidalGaussianTransferFunction* set,
  int insert, const char* label, std::string& error);
} // namespace etf_editor

#endif
