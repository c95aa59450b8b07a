// Private drawing helpers of the histogram editor (not wrapped, not
// installed): the feature axes with ticks and labels, one ETF's ellipses and
// the selected ETF's handles, all in scene pixels through a ViewMapping.
#ifndef vtkETFEditorPainting_h
#define vtkETFEditorPainting_h

#include "vtkETFEditorGeometry.h"

#include <string>

class vtkContext2D;
class vtkEllipsoidalGaussianTransferFunction;

namespace etf_editor
{
/// The item's background (sceneSize: width, height) and the plot's (plotColor).
void DrawBackground(vtkContext2D* painter, const ViewMapping& view, const double sceneSize[2],
  const double plotColor[3]);

/// PushMatrix, then append the feature -> scene transform of view (the
/// caller pops it).
void PushFeatureTransform(vtkContext2D* painter, const ViewMapping& view);

/// Every ETF of set (DrawFunction), the selected one last with its handles.
void DrawFunctions(vtkContext2D* painter, vtkEllipsoidalGaussianTransferFunction* set,
  const ViewMapping& view, int selected);

/// Frame, ticks, tick labels and the two axis titles around view.Plot.
void DrawAxes(vtkContext2D* painter, const ViewMapping& view, const std::string& xLabel,
  const std::string& yLabel);

/// What an ETF looks like on the histogram.
struct FunctionStyle
{
  double Color[3] = { 1.0, 1.0, 1.0 };
  bool Visible = true;
  bool Locked = false;
  bool Selected = false;
  int Index = 0;
};

/// The 1- and 2-sigma ellipses (dashed and dimmed when hidden), the centre
/// mark (a square when locked) and the index label.
void DrawFunction(
  vtkContext2D* painter, const EllipseFrame& frame, const ViewMapping& view, const FunctionStyle& style);

/// Axes, axis handles (squares) and the rotation handle (a disc on a stem).
void DrawHandles(vtkContext2D* painter, const EllipseFrame& frame, const ViewMapping& view);
} // namespace etf_editor

#endif
