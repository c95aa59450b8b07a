// Private helpers of the histogram editor (plain C++, not wrapped, not
// installed): the mapping between feature units and scene pixels, the frame
// of one ETF's ellipse and the hit-testing of its handles.
//
// Every edit the editor makes is computed in FEATURE units (the set stores
// feature units, and the two axes usually have different units and scales);
// pixels only decide what the mouse is over. An ellipse in feature space maps
// to an ellipse on screen (the mapping is affine), its principal axes to a
// pair of conjugate diameters, so the handles at the feature-space axis ends
// lie on the drawn ellipse.
#ifndef vtkETFEditorGeometry_h
#define vtkETFEditorGeometry_h

#include <vector>

class vtkEllipsoidalGaussianTransferFunction;

namespace etf_editor
{
/// Axis-aligned map from a feature-space window [x0, x1] x [y0, y1] onto a
/// plot rectangle (x, y, width, height) in scene pixels, y up.
///
/// Zoom and pan live here rather than in a vtkContextTransform (VTK 9.1):
/// that item keeps a pixel-space vtkTransform2D for its children, whereas the
/// editor's state is the feature window itself (SetViewRange / GetViewRange,
/// the axis ticks, every edit in feature units) inside a fixed plot rectangle
/// with axes and margins drawn outside it; its wheel zoom is a fixed
/// 2^(delta/10) that ignores modifiers (Ctrl / Shift + wheel is the editor's
/// opacity), its pans fire InteractionEvent but no Start/EndInteractionEvent
/// (the linked 3D view renders coarsely between those), and in 9.1 a
/// non-interactive one forwards move and wheel events to its children as
/// button presses. ZoomAbout and PanByPixels are the only zoom/pan code.
struct ViewMapping
{
  double Plot[4] = { 0.0, 0.0, 1.0, 1.0 };
  double Range[4] = { 0.0, 1.0, 0.0, 1.0 }; // x0, x1, y0, y1

  /// Feature units per scene pixel along axis 0 or 1.
  double UnitsPerPixel(int axis) const;
  void ToScene(const double feature[2], double scene[2]) const;
  void ToFeature(const double scene[2], double feature[2]) const;
  bool InsidePlot(const double scene[2]) const;
  /// Zoom by factor (> 1 zooms in) keeping the feature point under scene fixed.
  void ZoomAbout(const double scene[2], double factor);
  /// Move the window so that the content follows the mouse by (dx, dy) pixels.
  void PanByPixels(double dx, double dy);
};

/// The handles of the selected ETF.
enum class HandleKind
{
  None,
  MajorAxis,
  MinorAxis,
  Rotation
};

struct Handle
{
  HandleKind Kind = HandleKind::None;
  int Sign = 1;             // which end of the axis (+1 or -1)
  double Feature[2] = { 0.0, 0.0 };
};

/// Centre, radii (major first), unit principal axes of ETF i, in feature units.
struct EllipseFrame
{
  double Center[2] = { 0.0, 0.0 };
  double Radii[2] = { 1.0, 1.0 };
  double AngleDegrees = 0.0;
  double Major[2] = { 1.0, 0.0 };
  double Minor[2] = { 0.0, 1.0 };

  static EllipseFrame FromSet(vtkEllipsoidalGaussianTransferFunction* set, int index);
  /// The point at parameter t (radians) on the sigma-contour, in feature units.
  void ContourPoint(double t, double sigma, double feature[2]) const;
  /// The sigma-contour as a closed scene polyline of n + 1 points (x, y, x, y ...).
  std::vector<float> ContourPolyline(const ViewMapping& view, double sigma, int n) const;
  /// Mahalanobis distance of a feature point from the centre (1 on the 1-sigma contour).
  double MahalanobisDistance(const double feature[2]) const;
  /// The four axis handles (ends of the 1-sigma axes) and the rotation handle
  /// (the positive end of the major axis on the 2-sigma contour).
  std::vector<Handle> Handles() const;
};

/// The handle of frame within tolerance pixels of scene (the nearest), or None.
Handle PickHandle(const EllipseFrame& frame, const ViewMapping& view, const double scene[2],
  double tolerancePixels);

/// The innermost ETF of set (smallest Mahalanobis distance) whose 1-sigma
/// ellipse holds the feature point, or -1.
int PickFunction(vtkEllipsoidalGaussianTransferFunction* set, const double feature[2]);

/// The box of every ETF's 2-sigma axis-aligned extent (x0, x1, y0, y1);
/// false (bounds untouched) for an empty set.
bool TwoSigmaBounds(vtkEllipsoidalGaussianTransferFunction* set, double bounds[4]);

/// "Nice" tick spacing for a range shown on about n ticks (1, 2 or 5 x 10^k:
/// range / n rounded to the nearest of them, 1.5, 3.5 and 7.5 the cuts).
/// Not vtkAxis::NiceNumber (VTK 9.1, Charts/Core): its cuts are 1.5, 3 and
/// 7, so the Engine's 0..255 on 8 ticks (31.9 per tick) would get 50 instead
/// of 20 (6 labels instead of 13) and every editor baseline would change; it
/// would also make VTK::ChartsCore a dependency for these few lines.
double NiceTickStep(double range, int n);
} // namespace etf_editor

#endif
