// Private helper of the histogram editor (not wrapped, not installed): one
// mouse drag on the selected ETF and the edit each move makes, in feature
// units, through the set's own operations. The item decides at the press
// what the drag is (it knows the selection and the handles); this class
// remembers the press and turns each mouse position into an edit.
#ifndef vtkETFEditorDrag_h
#define vtkETFEditorDrag_h

#include "vtkETFEditorGeometry.h"

class vtkEllipsoidalGaussianTransferFunction;

namespace etf_editor
{
enum class DragMode
{
  None,
  Translate, // drag inside: Translate by each move's offset
  Scale,     // an axis handle: SetCovariance from the radii at the press
  Rotate,    // the rotation handle: Rotate by the angle swept since the last move
  Add,       // Shift + drag on empty space: the new ETF's 1-sigma extents
  Pan        // middle / right drag: the view only
};

/// What a left-button press at scene grabs: a handle of ETF selected (Scale,
/// Rotate; grabbed says which), else without Shift the innermost ETF under
/// the mouse (Translate; picked is its index), else with Shift a point of the
/// plot (Add); None when it grabs nothing. start is the frame of the ETF
/// grabbed.
DragMode ChooseLeftDrag(vtkEllipsoidalGaussianTransferFunction* set, int selected,
  const ViewMapping& view, const double scene[2], bool shift, double tolerancePixels, int& picked,
  EllipseFrame& start, Handle& grabbed);

class DragEdit
{
public:
  /// Starts a drag at the feature point press. start is the ETF's frame at
  /// the press, grabbed the handle (Scale, Rotate), scaleBoth the Shift key.
  void Begin(DragMode mode, const double press[2], const EllipseFrame& start, const Handle& grabbed,
    bool scaleBoth);
  /// Applies the mouse at feature point to ETF index of set. minimumSigma is
  /// the smallest 1-sigma extent per axis an added ETF gets (a few pixels).
  void Move(vtkEllipsoidalGaussianTransferFunction* set, int index, const double feature[2],
    const double minimumSigma[2]);
  void End() { this->Mode = DragMode::None; }
  DragMode GetMode() const { return this->Mode; }

private:
  DragMode Mode = DragMode::None;
  double Press[2] = { 0.0, 0.0 };
  double Last[2] = { 0.0, 0.0 };
  EllipseFrame Start;
  Handle Grabbed;
  bool ScaleBoth = false;
  double LastAngle = 0.0; // degrees, the mouse about the centre at the last event
};
} // namespace etf_editor

#endif
