// A recorded session replayed with vtkInteractorEventRecorder (the format
// the explorer's headless replay uses, StreamVersion 1.1): a click that
// selects an ETF, a 40-move drag of (-45, +18) pixels, Ctrl+Z, Ctrl+Shift+Z,
// "v", Shift + wheel. After the replay the set must hold exactly what the
// events mean: the drag moved the ETF by 45 and 18 pixels' worth of feature
// units in ONE undo step, undo restored it bit for bit, redo re-applied it,
// v hid it and Shift + wheel divided its peak opacity by 1.25.
#include "etfEditorTestScene.h"
#include "etfTestCheck.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkInteractorEventRecorder.h"

#include <cstdio>
#include <sstream>

int main(int argc, char* argv[])
{
  etf_test::EditorScene scene(etf_test::Argument(argc, argv, "-D", "Data"));
  vtkETFHistogramEditorItem* item = scene.Item;
  vtkEllipsoidalGaussianTransferFunction* set = scene.Set;

  // The body-material ETF: the one owning most voxels among the visible ones.
  int target = -1;
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    if (set->GetVisibility(j) &&
      (target < 0 || item->GetVoxelFraction(j) > item->GetVoxelFraction(target)))
    {
      target = j;
    }
  }
  double center[2];
  set->GetCenter(target, center);
  int at[2];
  scene.ToPixel(center, at);
  const double* range = item->GetViewRange();
  double plot[4];
  item->GetPlotRectangle(plot);
  const double perPixel[2] = { (range[1] - range[0]) / plot[2], (range[3] - range[2]) / plot[3] };

  // The log: x y modifiers (1 Shift, 2 Ctrl) keycode repeat keysym.
  std::ostringstream log;
  log << "# StreamVersion 1.1\n";
  log << "MouseMoveEvent " << at[0] << " " << at[1] << " 0 0 0 0\n";
  log << "LeftButtonPressEvent " << at[0] << " " << at[1] << " 0 0 0 0\n";
  log << "LeftButtonReleaseEvent " << at[0] << " " << at[1] << " 0 0 0 0\n";
  log << "LeftButtonPressEvent " << at[0] << " " << at[1] << " 0 0 0 0\n";
  for (int i = 1; i <= 40; ++i)
  {
    log << "MouseMoveEvent " << at[0] - (45 * i) / 40 << " " << at[1] + (18 * i) / 40 << " 0 0 0 0\n";
  }
  log << "LeftButtonReleaseEvent " << at[0] - 45 << " " << at[1] + 18 << " 0 0 0 0\n";
  std::ostringstream undo, redo, rest;
  undo << "KeyPressEvent 400 300 2 26 1 z\n";
  redo << "KeyPressEvent 400 300 3 26 1 Z\n";
  rest << "KeyPressEvent 400 300 0 118 1 v\n"
       << "MouseWheelBackwardEvent 400 300 1 0 0 0\n";

  const std::vector<double> before = Snapshot(set);
  const int steps = set->GetNumberOfUndoSteps();
  const double opacity = set->GetPeakOpacity(target);
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(scene.Interactor);
  recorder->ReadFromInputStringOn();
  const auto play = [&](const std::string& events) {
    recorder->SetInputString(events.c_str());
    recorder->Play();
  };
  play(log.str());
  double moved[2];
  set->GetCenter(target, moved);
  std::printf("replayed drag: ETF %d moved by (%.9g, %.9g); -45 and 18 pixels are (%.9g, %.9g); "
              "undo steps %d -> %d\n",
    target, moved[0] - center[0], moved[1] - center[1], -45 * perPixel[0], 18 * perPixel[1], steps,
    set->GetNumberOfUndoSteps());
  ETF_CHECK(item->GetSelectedFunction() == target);
  ETF_CHECK(std::fabs(moved[0] - center[0] + 45 * perPixel[0]) <= 1e-9 * (range[1] - range[0]));
  ETF_CHECK(std::fabs(moved[1] - center[1] - 18 * perPixel[1]) <= 1e-9 * (range[3] - range[2]));
  ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
  const std::vector<double> dragged = Snapshot(set);
  play("# StreamVersion 1.1\n" + undo.str());
  ETF_CHECK(BitwiseEqual(Snapshot(set), before));
  play("# StreamVersion 1.1\n" + redo.str());
  ETF_CHECK(BitwiseEqual(Snapshot(set), dragged));
  play("# StreamVersion 1.1\n" + rest.str());
  ETF_CHECK(!set->GetVisibility(target));
  ETF_CHECK_NEAR(set->GetPeakOpacity(target), opacity / 1.25, 1e-15);
  return ETF_TEST_RESULT();
}
