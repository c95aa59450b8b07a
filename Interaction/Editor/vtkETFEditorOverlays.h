// Private helper of the histogram editor (not wrapped, not installed): the
// text drawn over the plot. The readout of the selected ETF (with the
// fraction of the histogram's voxels it owns, kept in a VoxelFractionCache),
// the help overlay and the "h: help" hint.
#ifndef vtkETFEditorOverlays_h
#define vtkETFEditorOverlays_h

#include "vtkETFEditorDrag.h"           // For DragMode
#include "vtkETFEditorMixtureActions.h" // For VoxelFractionCache
#include "vtkETFEditorTextOverlay.h"
#include "vtkNew.h"

#include <string>

class vtkContext2D;

namespace etf_editor
{
class Overlays
{
public:
  Overlays();
  /// The fraction of the histogram's voxels ETF index owns (0 when none).
  double VoxelFraction(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram, int index);
  /// The readout of ETF index: centre, radii, angle, opacity, weight and
  /// voxels. The voxels are a pass over the histogram: while a drag edits
  /// the set (mode) they say "(on release)" instead of being computed per move.
  std::string ReadoutText(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram,
    int index, DragMode mode);
  /// Forget the voxel fractions (another set or histogram).
  void InvalidateFractions() { this->Fractions.Invalidate(); }
  int GetNumberOfVoxelFractionComputations() const { return this->Fractions.GetNumberOfComputations(); }
  /// Draws readout (top right, unless empty) and the help (centre) or the
  /// hint (top left) inside plot (x, y, width, height).
  void Paint(vtkContext2D* painter, const double plot[4], const std::string& readout, bool help);

private:
  vtkNew<vtkETFEditorTextOverlay> Readout;
  vtkNew<vtkETFEditorTextOverlay> Help;
  vtkNew<vtkETFEditorTextOverlay> Hint;
  VoxelFractionCache Fractions;
};
} // namespace etf_editor

#endif
