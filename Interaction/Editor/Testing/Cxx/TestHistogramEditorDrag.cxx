// The mouse operations of vtkETFHistogramEditorItem, driven by events sent
// through the render window interactor of a vtkContextView, checked on the
// ETF set numerically: a drag of N pixels translates by N pixels' worth of
// feature units; an axis-handle drag scales that axis by the factor the
// mouse sets and keeps the other (Shift: both); a rotation-handle drag
// rotates by the angle swept; Shift + drag on empty space adds an ETF of the
// dragged size; each drag is one undo step that undo restores bit for bit
// and redo re-applies; zoom and pan change the mapping, not the set; a drag
// fires one StartInteraction, one Interaction per move and one
// EndInteraction.
#include "etfEditorTestScene.h"
#include "etfTestCheck.h"
#include "etfTransferFunctionSnapshot.h"

#include <cstdio>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Relative closeness for values computed two ways.
bool Close(double a, double b, double relative = 1e-9)
{
  return std::fabs(a - b) <= relative * std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

// The signed angle difference a - b in degrees, folded to (-90, 90] (an
// ellipse's axis has no direction).
double AxisAngleDifference(double a, double b)
{
  double d = std::fmod(a - b, 180.0);
  if (d > 90.0)
  {
    d -= 180.0;
  }
  if (d <= -90.0)
  {
    d += 180.0;
  }
  return d;
}
} // namespace

int main(int argc, char* argv[])
{
  etf_test::EditorScene scene(etf_test::Argument(argc, argv, "-D", "Data"));
  vtkETFHistogramEditorItem* item = scene.Item;
  vtkEllipsoidalGaussianTransferFunction* set = scene.Set;
  vtkNew<etf_test::EventCounter> events;
  events->Observe(item);

  // The mapping: plot = scene minus margins, view = the histogram's bins.
  double plot[4];
  item->GetPlotRectangle(plot);
  const int* margins = item->GetMargins();
  ETF_CHECK(plot[2] == 800 - margins[0] - margins[2] && plot[3] == 600 - margins[1] - margins[3]);
  const double* range = item->GetViewRange();
  const double unitsPerPixel[2] = { (range[1] - range[0]) / plot[2], (range[3] - range[2]) / plot[3] };
  std::printf("view [%g, %g] x [%g, %g] on %g x %g pixels: %g and %g feature units per pixel\n",
    range[0], range[1], range[2], range[3], plot[2], plot[3], unitsPerPixel[0], unitsPerPixel[1]);

  // A hand-made ETF in the middle of the view, 30 degrees, well clear of the
  // handles' pick tolerance (radii about 90 and 40 pixels).
  const double center[2] = { range[0] + 0.45 * (range[1] - range[0]),
    range[2] + 0.5 * (range[3] - range[2]) };
  const double color[3] = { 1.0, 0.5, 0.0 };
  const double r0 = 90.0 * unitsPerPixel[0], r1 = 40.0 * unitsPerPixel[0];
  const int h = set->AddFunctionFromRadii(center, r0, r1, 30.0, 0.3, color);
  ETF_CHECK(h == set->GetNumberOfFunctions() - 1);
  item->SetSelectedFunction(-1);
  scene.View->Render();

  // --- Translate: a 40-move drag of (+60, -30) pixels from the centre.
  {
    int from[2];
    scene.ToPixel(center, from);
    // The press must land inside h and deeper in h than in any other ETF.
    const int to[2] = { from[0] + 60, from[1] - 30 };
    double pressFeature[2];
    const double pressScene[2] = { double(from[0]), double(from[1]) };
    item->SceneToFeature(pressScene, pressFeature);
    const std::vector<double> before = Snapshot(set);
    double c0[2], cov0[3];
    set->GetCenter(h, c0);
    set->GetCovariance(h, cov0);
    const int steps = set->GetNumberOfUndoSteps();
    events->Reset();
    scene.Drag(from, to, 40);
    ETF_CHECK(item->GetSelectedFunction() == h);
    ETF_CHECK(events->Selections == 1 && events->LastSelection == h);
    ETF_CHECK(events->Starts == 1 && events->Interactions == 40 && events->Ends == 1);
    double c1[2], cov1[3];
    set->GetCenter(h, c1);
    set->GetCovariance(h, cov1);
    std::printf("translate: moved by (%.9g, %.9g), 60 and -30 pixels are (%.9g, %.9g)\n",
      c1[0] - c0[0], c1[1] - c0[1], 60.0 * unitsPerPixel[0], -30.0 * unitsPerPixel[1]);
    ETF_CHECK(Close(c1[0] - c0[0], 60.0 * unitsPerPixel[0], 1e-7));
    ETF_CHECK(Close(c1[1] - c0[1], -30.0 * unitsPerPixel[1], 1e-7));
    ETF_CHECK(cov1[0] == cov0[0] && cov1[1] == cov0[1] && cov1[2] == cov0[2]);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
    const std::vector<double> after = Snapshot(set);
    ETF_CHECK(set->Undo());
    ETF_CHECK(BitwiseEqual(Snapshot(set), before));
    ETF_CHECK(set->Redo());
    ETF_CHECK(BitwiseEqual(Snapshot(set), after));
  }

  // --- Scale the major axis: drag its + handle out to 1.5 radii.
  const auto frameOf = [&](double c[2], double radii[2], double& angle) {
    set->GetCenter(h, c);
    set->GetRadii(h, radii);
    angle = set->GetAngle(h);
  };
  {
    double c[2], radii[2], angle;
    frameOf(c, radii, angle);
    const double u[2] = { std::cos(angle * Pi / 180.0), std::sin(angle * Pi / 180.0) };
    double handle[2];
    ETF_CHECK(item->GetHandlePosition(0, 1, handle));
    const int from[2] = { int(std::lround(handle[0])), int(std::lround(handle[1])) };
    const double target[2] = { c[0] + 1.5 * radii[0] * u[0], c[1] + 1.5 * radii[0] * u[1] };
    int to[2];
    scene.ToPixel(target, to);
    const int steps = set->GetNumberOfUndoSteps();
    events->Reset();
    scene.Drag(from, to, 20);
    ETF_CHECK(events->Starts == 1 && events->Interactions == 20 && events->Ends == 1);
    double releaseFeature[2];
    const double releaseScene[2] = { double(to[0]), double(to[1]) };
    item->SceneToFeature(releaseScene, releaseFeature);
    const double expected = (releaseFeature[0] - c[0]) * u[0] + (releaseFeature[1] - c[1]) * u[1];
    double c1[2], radii1[2], angle1;
    frameOf(c1, radii1, angle1);
    std::printf("scale major: radii (%.6g, %.6g) -> (%.6g, %.6g), factor %.5f (mouse at 1.5)\n",
      radii[0], radii[1], radii1[0], radii1[1], radii1[0] / radii[0]);
    ETF_CHECK(Close(radii1[0], expected, 1e-9));
    ETF_CHECK(std::fabs(radii1[0] / radii[0] - 1.5) < 0.02);
    ETF_CHECK(Close(radii1[1], radii[1], 1e-12));
    ETF_CHECK(std::fabs(AxisAngleDifference(angle1, angle)) < 1e-9);
    ETF_CHECK(c1[0] == c[0] && c1[1] == c[1]);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
  }

  // --- Scale the minor axis alone, then both (Shift) from the minor handle.
  for (int both = 0; both < 2; ++both)
  {
    double c[2], radii[2], angle;
    frameOf(c, radii, angle);
    const double v[2] = { -std::sin(angle * Pi / 180.0), std::cos(angle * Pi / 180.0) };
    double handle[2];
    ETF_CHECK(item->GetHandlePosition(1, -1, handle));
    const int from[2] = { int(std::lround(handle[0])), int(std::lround(handle[1])) };
    const double factor = both ? 0.7 : 1.6;
    const double target[2] = { c[0] - factor * radii[1] * v[0], c[1] - factor * radii[1] * v[1] };
    int to[2];
    scene.ToPixel(target, to);
    scene.Drag(from, to, 15, both == 1);
    double releaseFeature[2];
    const double releaseScene[2] = { double(to[0]), double(to[1]) };
    item->SceneToFeature(releaseScene, releaseFeature);
    const double got = -((releaseFeature[0] - c[0]) * v[0] + (releaseFeature[1] - c[1]) * v[1]) / radii[1];
    double c1[2], radii1[2], angle1;
    frameOf(c1, radii1, angle1);
    std::printf("scale minor%s: radii (%.6g, %.6g) -> (%.6g, %.6g), mouse factor %.5f (aimed %.2f)\n",
      both ? " and major (Shift)" : "", radii[0], radii[1], radii1[0], radii1[1], got, factor);
    ETF_CHECK(std::fabs(got - factor) < 0.03);
    ETF_CHECK(Close(radii1[1], got * radii[1], 1e-9));
    ETF_CHECK(Close(radii1[0], both ? got * radii[0] : radii[0], 1e-9));
    ETF_CHECK(std::fabs(AxisAngleDifference(angle1, angle)) < 1e-7);
  }

  // --- Rotate: sweep the rotation handle 35 degrees (feature-space angle)
  // counter-clockwise along its circle in 20 moves.
  {
    double c[2], radii[2], angle;
    frameOf(c, radii, angle);
    double handle[2];
    ETF_CHECK(item->GetHandlePosition(2, 1, handle));
    const int from[2] = { int(std::lround(handle[0])), int(std::lround(handle[1])) };
    scene.Mouse(vtkCommand::LeftButtonPressEvent, from[0], from[1]);
    int to[2] = { from[0], from[1] };
    for (int i = 1; i <= 20; ++i)
    {
      const double t = (angle + 35.0 * i / 20.0) * Pi / 180.0;
      const double p[2] = { c[0] + 2.0 * radii[0] * std::cos(t), c[1] + 2.0 * radii[0] * std::sin(t) };
      scene.ToPixel(p, to);
      scene.Mouse(vtkCommand::MouseMoveEvent, to[0], to[1]);
    }
    scene.Mouse(vtkCommand::LeftButtonReleaseEvent, to[0], to[1]);
    double pressFeature[2], releaseFeature[2];
    const double pressScene[2] = { double(from[0]), double(from[1]) };
    const double releaseScene[2] = { double(to[0]), double(to[1]) };
    item->SceneToFeature(pressScene, pressFeature);
    item->SceneToFeature(releaseScene, releaseFeature);
    const double swept = (std::atan2(releaseFeature[1] - c[1], releaseFeature[0] - c[0]) -
                           std::atan2(pressFeature[1] - c[1], pressFeature[0] - c[0])) * 180.0 / Pi;
    double c1[2], radii1[2], angle1;
    frameOf(c1, radii1, angle1);
    std::printf("rotate: angle %.6f -> %.6f degrees (mouse swept %.6f, aimed 35)\n", angle, angle1, swept);
    ETF_CHECK(std::fabs(AxisAngleDifference(angle1, angle) - swept) < 1e-6);
    ETF_CHECK(std::fabs(swept - 35.0) < 1.0);
    ETF_CHECK(Close(radii1[0], radii[0], 1e-9) && Close(radii1[1], radii[1], 1e-9));
    ETF_CHECK(c1[0] == c[0] && c1[1] == c[1]);
  }

  // --- Add: Shift + drag of (40, 25) pixels on a spot no ETF covers.
  {
    int from[2] = { -1, -1 };
    const double* view = item->GetViewRange();
    for (int gx = 1; gx < 20 && from[0] < 0; ++gx)
    {
      for (int gy = 1; gy < 10 && from[0] < 0; ++gy)
      {
        const double p[2] = { view[0] + (view[1] - view[0]) * gx / 20.0,
          view[2] + (view[3] - view[2]) * gy / 10.0 };
        bool covered = false;
        for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
        {
          double w[4], cj[2];
          set->GetWhitening(j, w);
          set->GetCenter(j, cj);
          const double a = w[0] * (p[0] - cj[0]) + w[1] * (p[1] - cj[1]);
          const double b = w[2] * (p[0] - cj[0]) + w[3] * (p[1] - cj[1]);
          covered = covered || a * a + b * b <= 4.0;
        }
        int pixel[2];
        scene.ToPixel(p, pixel);
        if (!covered && pixel[0] + 40 < plot[0] + plot[2] && pixel[1] + 25 < plot[1] + plot[3])
        {
          from[0] = pixel[0];
          from[1] = pixel[1];
        }
      }
    }
    ETF_CHECK(from[0] >= 0);
    const int to[2] = { from[0] + 40, from[1] + 25 };
    const int k = set->GetNumberOfFunctions();
    const int steps = set->GetNumberOfUndoSteps();
    scene.Drag(from, to, 10, true);
    ETF_CHECK(set->GetNumberOfFunctions() == k + 1);
    ETF_CHECK(item->GetSelectedFunction() == k);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
    double pressFeature[2];
    const double pressScene[2] = { double(from[0]), double(from[1]) };
    item->SceneToFeature(pressScene, pressFeature);
    double c[2], cov[3];
    set->GetCenter(k, c);
    set->GetCovariance(k, cov);
    std::printf("add: centre (%g, %g), sigma (%g, %g); 40 and 25 pixels are (%g, %g)\n", c[0], c[1],
      std::sqrt(cov[0]), std::sqrt(cov[2]), 40 * unitsPerPixel[0], 25 * unitsPerPixel[1]);
    ETF_CHECK(Close(c[0], pressFeature[0]) && Close(c[1], pressFeature[1]));
    ETF_CHECK(Close(std::sqrt(cov[0]), 40.0 * unitsPerPixel[0], 1e-7));
    ETF_CHECK(Close(std::sqrt(cov[2]), 25.0 * unitsPerPixel[1], 1e-7));
    ETF_CHECK(cov[1] == 0.0);
    ETF_CHECK(set->Undo() && set->GetNumberOfFunctions() == k);
    ETF_CHECK(item->GetSelectedFunction() == -1 || item->GetSelectedFunction() < k);
    ETF_CHECK(set->Redo() && set->GetNumberOfFunctions() == k + 1);
  }

  // --- Zoom and pan: the mapping changes, the set does not.
  {
    const vtkMTimeType setTime = set->GetMTime();
    const std::vector<double> before = Snapshot(set);
    const int steps = set->GetNumberOfUndoSteps();
    const double* view = item->GetViewRange();
    const double old[4] = { view[0], view[1], view[2], view[3] };
    const int at[2] = { 300, 250 };
    double fixedBefore[2], fixedAfter[2];
    const double atScene[2] = { double(at[0]), double(at[1]) };
    item->SceneToFeature(atScene, fixedBefore);
    scene.Mouse(vtkCommand::MouseWheelForwardEvent, at[0], at[1]);
    view = item->GetViewRange();
    item->SceneToFeature(atScene, fixedAfter);
    std::printf("zoom: width %g -> %g (1/1.2 expected), feature under the mouse (%g, %g) -> (%g, %g)\n",
      old[1] - old[0], view[1] - view[0], fixedBefore[0], fixedBefore[1], fixedAfter[0], fixedAfter[1]);
    ETF_CHECK(Close((old[1] - old[0]) / (view[1] - view[0]), 1.2));
    ETF_CHECK(Close((old[3] - old[2]) / (view[3] - view[2]), 1.2));
    ETF_CHECK(Close(fixedBefore[0], fixedAfter[0]) && Close(fixedBefore[1], fixedAfter[1]));
    const double zoomed[4] = { view[0], view[1], view[2], view[3] };
    const double upp[2] = { (zoomed[1] - zoomed[0]) / plot[2], (zoomed[3] - zoomed[2]) / plot[3] };
    const int panFrom[2] = { 400, 300 }, panTo[2] = { 450, 320 };
    events->Reset();
    scene.Drag(panFrom, panTo, 5, false, vtkCommand::RightButtonPressEvent,
      vtkCommand::RightButtonReleaseEvent);
    view = item->GetViewRange();
    ETF_CHECK(Close(view[0], zoomed[0] - 50.0 * upp[0]) && Close(view[1], zoomed[1] - 50.0 * upp[0]));
    ETF_CHECK(Close(view[2], zoomed[2] - 20.0 * upp[1]) && Close(view[3], zoomed[3] - 20.0 * upp[1]));
    ETF_CHECK(events->Starts == 1 && events->Ends == 1);
    ETF_CHECK(set->GetMTime() == setTime);
    ETF_CHECK(BitwiseEqual(Snapshot(set), before));
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps);
    item->ResetView();
    view = item->GetViewRange();
    ETF_CHECK(view[0] == range[0] && view[1] == range[1] && view[2] == range[2] && view[3] == range[3]);
  }

  // --- A press on empty space clears the selection and starts no drag.
  {
    events->Reset();
    const int corner[2] = { int(plot[0] + plot[2]) - 3, int(plot[1] + plot[3]) - 3 };
    scene.Mouse(vtkCommand::LeftButtonPressEvent, corner[0], corner[1]);
    scene.Mouse(vtkCommand::LeftButtonReleaseEvent, corner[0], corner[1]);
    ETF_CHECK(item->GetSelectedFunction() == -1);
    ETF_CHECK(events->Starts == 0 && events->Ends == 0);
  }
  // A click on an ETF (press and release, no move) selects it and is no undo step.
  {
    double c[2];
    set->GetCenter(h, c);
    int at[2];
    scene.ToPixel(c, at);
    const int steps = set->GetNumberOfUndoSteps();
    const vtkMTimeType time = set->GetMTime();
    scene.Mouse(vtkCommand::LeftButtonPressEvent, at[0], at[1]);
    scene.Mouse(vtkCommand::LeftButtonReleaseEvent, at[0], at[1]);
    ETF_CHECK(item->GetSelectedFunction() == h);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps && set->GetMTime() == time);

    // IsInteracting between press and release; undo is refused meanwhile.
    scene.Mouse(vtkCommand::LeftButtonPressEvent, at[0], at[1]);
    scene.Mouse(vtkCommand::MouseMoveEvent, at[0] + 5, at[1]);
    ETF_CHECK(item->IsInteracting() && !item->Undo());
    scene.Mouse(vtkCommand::LeftButtonReleaseEvent, at[0] + 5, at[1]);
    ETF_CHECK(!item->IsInteracting() && set->GetNumberOfUndoSteps() == steps + 1);

    // Another set: the selection goes (and says so).
    events->Reset();
    vtkNew<vtkEllipsoidalGaussianTransferFunction> other;
    item->SetTransferFunction(other);
    ETF_CHECK(item->GetSelectedFunction() == -1 && events->Selections == 1 && events->LastSelection == -1);
    item->SetTransferFunction(set);
  }

  // --- The readout's voxel fractions are computed once per drag, not per
  // move: a 30-move translation rendered after every move (as a linked view
  // would) computes them once, after the release; meanwhile the readout says
  // "on release". A pan never recomputes them (the set does not change).
  {
    item->SetSelectedFunction(h);
    item->SetReadoutVisible(true);
    scene.View->Render();
    const int before = item->GetNumberOfVoxelFractionComputations();
    const double fractionBefore = item->GetVoxelFraction(h);
    ETF_CHECK(item->GetNumberOfVoxelFractionComputations() == before); // the render computed them
    ETF_CHECK(item->GetReadoutText().find("on release") == std::string::npos);
    double c[2];
    set->GetCenter(h, c);
    int from[2];
    scene.ToPixel(c, from);
    scene.Mouse(vtkCommand::LeftButtonPressEvent, from[0], from[1]);
    for (int i = 1; i <= 30; ++i)
    {
      scene.Mouse(vtkCommand::MouseMoveEvent, from[0] + 2 * i, from[1]);
      scene.View->Render();
    }
    ETF_CHECK(item->GetReadoutText().find("voxels   (on release)") != std::string::npos);
    ETF_CHECK(item->GetNumberOfVoxelFractionComputations() == before);
    scene.Mouse(vtkCommand::LeftButtonReleaseEvent, from[0] + 60, from[1]);
    scene.View->Render();
    std::printf("voxel fractions computed %d time(s) for a 30-move drag; ETF %d owns %.4f -> %.4f\n",
      item->GetNumberOfVoxelFractionComputations() - before, h, fractionBefore, item->GetVoxelFraction(h));
    ETF_CHECK(item->GetNumberOfVoxelFractionComputations() == before + 1);
    ETF_CHECK(item->GetReadoutText().find("%") != std::string::npos);
    // Asking again without a change computes nothing; an edit by a program
    // (no drag) is computed when next asked for.
    item->GetVoxelFraction(h);
    ETF_CHECK(item->GetNumberOfVoxelFractionComputations() == before + 1);
    set->Translate(h, -60.0 * unitsPerPixel[0], 0.0);
    ETF_CHECK(std::fabs(item->GetVoxelFraction(h) - fractionBefore) < 1e-3); // back where it was
    ETF_CHECK(item->GetNumberOfVoxelFractionComputations() == before + 2);
    const int panFrom[2] = { 400, 300 }, panTo[2] = { 440, 320 };
    scene.Drag(panFrom, panTo, 10, false, vtkCommand::MiddleButtonPressEvent,
      vtkCommand::MiddleButtonReleaseEvent);
    scene.View->Render();
    ETF_CHECK(item->GetNumberOfVoxelFractionComputations() == before + 2);
  }
  return ETF_TEST_RESULT();
}
