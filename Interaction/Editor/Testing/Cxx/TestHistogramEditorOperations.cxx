// The keyboard and wheel operations of vtkETFHistogramEditorItem, sent as key
// and wheel events through the render window interactor of a vtkContextView,
// each checked on the set against the same operation applied to a copy by
// the set's own API (bit for bit) and counted as exactly one undo step:
// subdivide, delete, add at the cursor, hide/show, lock/unlock, palette
// colour, automatic colours, peak opacity (keys and modifier + wheel),
// undo / redo, insert one component by EM (locked ETFs bit-identical), refit
// the unlocked ETFs, save / load JSON, selection keys, the readout and the
// voxel fractions; misuse gives one clear error.
#include "etfEditorTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestCheck.h"
#include "etfTransferFunctionSnapshot.h"

#include <cstdio>

namespace
{
// Every stored value of ETF j (for bitwise comparisons of single ETFs).
std::vector<double> One(vtkEllipsoidalGaussianTransferFunction* set, int j)
{
  double c[2], s[3], rgb[3];
  set->GetCenter(j, c);
  set->GetCovariance(j, s);
  set->GetColor(j, rgb);
  return { c[0], c[1], s[0], s[1], s[2], set->GetPeakOpacity(j), rgb[0], rgb[1], rgb[2],
    set->GetVisibility(j) ? 1.0 : 0.0, set->GetLocked(j) ? 1.0 : 0.0, set->GetWeight(j) };
}

// A copy of the set to replay an operation on with the set's own API.
vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Copy(vtkEllipsoidalGaussianTransferFunction* set)
{
  auto copy = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  copy->DeepCopy(set);
  return copy;
}
} // namespace

int main(int argc, char* argv[])
{
  etf_test::EditorScene scene(etf_test::Argument(argc, argv, "-D", "Data"));
  const std::string temporary = etf_test::Argument(argc, argv, "-T", ".");
  vtkETFHistogramEditorItem* item = scene.Item;
  vtkEllipsoidalGaussianTransferFunction* set = scene.Set;
  vtkNew<etf_test::EventCounter> events;
  events->Observe(item);
  const int k0 = set->GetNumberOfFunctions();
  std::printf("Engine: %d ETFs fitted\n", k0);

  // Selection keys: Tab selects 0, n selects 1, Escape none.
  scene.Key("Tab", '\t');
  ETF_CHECK(item->GetSelectedFunction() == 0 && events->LastSelection == 0);
  scene.Key("n", 'n');
  ETF_CHECK(item->GetSelectedFunction() == 1);
  scene.Key("Escape", 27);
  ETF_CHECK(item->GetSelectedFunction() == -1 && events->Selections == 3);
  ETF_CHECK(item->GetReadoutText().empty());

  // Without a selection the per-ETF keys change nothing.
  {
    const vtkMTimeType time = set->GetMTime();
    for (const char* key : { "d", "x", "v", "l", "c", "plus", "minus" })
    {
      scene.Key(key, key[1] ? 0 : key[0]);
    }
    ETF_CHECK(set->GetMTime() == time && set->GetNumberOfFunctions() == k0);
  }

  // The ETF with the largest major radius, selected by key.
  int s = 0;
  for (int j = 1; j < k0; ++j)
  {
    s = set->GetRadii(j)[0] > set->GetRadii(s)[0] ? j : s;
  }
  item->SetSelectedFunction(s);

  // A key does the same as the set's operation on a copy, in one undo step.
  const auto expectOneStep = [&](const char* what, const char* keysym, char code, bool ctrl,
                               bool shift, vtkEllipsoidalGaussianTransferFunction* expected) {
    const int steps = set->GetNumberOfUndoSteps();
    scene.Key(keysym, code, ctrl, shift);
    const bool same = BitwiseEqual(Snapshot(set), Snapshot(expected));
    std::printf("%-22s %s, undo steps %d -> %d\n", what, same ? "as the set's own operation" : "DIFFERS",
      steps, set->GetNumberOfUndoSteps());
    ETF_CHECK(same);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
  };

  {
    auto expected = Copy(set);
    expected->Subdivide(s);
    expectOneStep("d (subdivide)", "d", 'd', false, false, expected);
    ETF_CHECK(set->GetNumberOfFunctions() == k0 + 1 && item->GetSelectedFunction() == s);
  }
  {
    auto expected = Copy(set);
    expected->SetVisibility(s, !set->GetVisibility(s));
    expectOneStep("v (hide)", "v", 'v', false, false, expected);
    expected->SetVisibility(s, !expected->GetVisibility(s));
    expectOneStep("v (show)", "v", 'v', false, false, expected);
  }
  {
    auto expected = Copy(set);
    expected->SetLocked(s, !set->GetLocked(s));
    expectOneStep("l (lock)", "l", 'l', false, false, expected);
    expected->SetLocked(s, !expected->GetLocked(s));
    expectOneStep("l (unlock)", "l", 'l', false, false, expected);
  }
  {
    auto expected = Copy(set);
    double rgb[3];
    vtkETFHistogramEditorItem::GetPaletteColor(0, rgb);
    expected->SetColor(s, rgb[0], rgb[1], rgb[2]);
    expectOneStep("c (palette 0)", "c", 'c', false, false, expected);
    vtkETFHistogramEditorItem::GetPaletteColor(1, rgb);
    expected->SetColor(s, rgb[0], rgb[1], rgb[2]);
    expectOneStep("c (palette 1)", "c", 'c', false, false, expected);
    expected->AssignAutomaticColors();
    expectOneStep("C (automatic colours)", "C", 'C', false, true, expected);
  }
  {
    auto expected = Copy(set);
    const double o = set->GetPeakOpacity(s);
    expected->SetPeakOpacity(s, std::min(1.0, o * 1.25));
    expectOneStep("+ (opacity x 1.25)", "plus", '+', false, false, expected);
    expected->SetPeakOpacity(s, expected->GetPeakOpacity(s) * std::pow(1.25, -1));
    expectOneStep("- (opacity / 1.25)", "minus", '-', false, false, expected);
    ETF_CHECK_NEAR(set->GetPeakOpacity(s), o, 1e-15);
    // Ctrl + wheel forward and Shift + wheel backward: the same steps.
    const double before = set->GetPeakOpacity(s);
    const double* view = item->GetViewRange();
    const double range[4] = { view[0], view[1], view[2], view[3] };
    scene.Mouse(vtkCommand::MouseWheelForwardEvent, 400, 300, true, false);
    ETF_CHECK_NEAR(set->GetPeakOpacity(s), before * 1.25, 1e-15);
    scene.Mouse(vtkCommand::MouseWheelBackwardEvent, 400, 300, false, true);
    ETF_CHECK_NEAR(set->GetPeakOpacity(s), before, 1e-15);
    view = item->GetViewRange();
    ETF_CHECK(view[0] == range[0] && view[1] == range[1]); // no zoom with a modifier
  }

  // Undo / redo keys.
  {
    const std::vector<double> now = Snapshot(set);
    scene.Key("z", 26, true, false);
    const std::vector<double> undone = Snapshot(set);
    ETF_CHECK(!BitwiseEqual(undone, now));
    scene.Key("Z", 26, true, true);
    ETF_CHECK(BitwiseEqual(Snapshot(set), now));
    scene.Key("z", 26, true, false);
    scene.Key("y", 25, true, false);
    ETF_CHECK(BitwiseEqual(Snapshot(set), now));
  }

  // Delete: the selection goes, the ETF too.
  {
    auto expected = Copy(set);
    expected->RemoveFunction(s);
    expectOneStep("x (delete)", "x", 'x', false, false, expected);
    ETF_CHECK(item->GetSelectedFunction() == -1);
    item->SetSelectedFunction(0);
    expected->RemoveFunction(0);
    expectOneStep("Delete (delete)", "Delete", 127, false, false, expected);
  }

  // Add at the cursor: centre under the mouse, radii 1/20 of the view.
  {
    const int k = set->GetNumberOfFunctions();
    const int steps = set->GetNumberOfUndoSteps();
    scene.Interactor->SetEventInformation(300, 200, 0, 0);
    scene.Interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
    scene.Key("a", 'a', false, false, 300, 200);
    ETF_CHECK(set->GetNumberOfFunctions() == k + 1 && item->GetSelectedFunction() == k);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
    double expected[2], center[2], radii[2];
    const double at[2] = { 300.0, 200.0 };
    item->SceneToFeature(at, expected);
    set->GetCenter(k, center);
    set->GetRadii(k, radii);
    const double* view = item->GetViewRange();
    std::printf("a (add): centre (%g, %g) under the mouse (%g, %g), radii (%g, %g)\n", center[0],
      center[1], expected[0], expected[1], radii[0], radii[1]);
    ETF_CHECK(center[0] == expected[0] && center[1] == expected[1]);
    ETF_CHECK_NEAR(radii[0], std::max(view[1] - view[0], view[3] - view[2]) / 20.0, 1e-12);
    ETF_CHECK_NEAR(radii[1], std::min(view[1] - view[0], view[3] - view[2]) / 20.0, 1e-12);
    ETF_CHECK(item->GetReadoutText().find("ETF " + std::to_string(k)) == 0);
  }

  // Voxel fractions: they sum to 1; an ETF moved off the histogram owns ~none.
  {
    double sum = 0.0;
    for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
    {
      const double f = item->GetVoxelFraction(j);
      ETF_CHECK(f >= 0.0 && f <= 1.0);
      sum += f;
    }
    ETF_CHECK_NEAR(sum, 1.0, 1e-12);
    const int k = set->GetNumberOfFunctions() - 1;
    const double before = item->GetVoxelFraction(k);
    set->Translate(k, 1000.0, 1000.0);
    std::printf("voxel fractions sum to %.15f; the added ETF owns %.4f, moved away %.6f\n", sum,
      before, item->GetVoxelFraction(k));
    ETF_CHECK(item->GetVoxelFraction(k) < before && item->GetVoxelFraction(k) < 1e-3);
    set->Undo();
  }

  // Insert one component by EM around two locked ETFs (key i), then refit
  // the unlocked ones (key g) after moving one of them.
  {
    item->SetSelectedFunction(-1);
    set->SetLocked(0, true);
    set->SetLocked(1, true);
    const std::vector<double> locked0 = One(set, 0), locked1 = One(set, 1);
    const std::vector<double> before = Snapshot(set);
    const int k = set->GetNumberOfFunctions();
    const int steps = set->GetNumberOfUndoSteps();
    const int mode = scene.Fit->GetFittingMode();
    scene.Key("i", 'i');
    std::printf("i (insert by EM): %d -> %d ETFs, undo steps %d -> %d\n", k,
      set->GetNumberOfFunctions(), steps, set->GetNumberOfUndoSteps());
    ETF_CHECK(set->GetNumberOfFunctions() == k + 1);
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
    ETF_CHECK(item->GetSelectedFunction() == k);
    ETF_CHECK(BitwiseEqual(One(set, 0), locked0) && BitwiseEqual(One(set, 1), locked1));
    ETF_CHECK(scene.Fit->GetFittingMode() == mode && scene.Fit->GetInputModel() == nullptr);
    const std::vector<double> inserted = Snapshot(set);
    ETF_CHECK(set->Undo() && BitwiseEqual(Snapshot(set), before));
    ETF_CHECK(set->Redo() && BitwiseEqual(Snapshot(set), inserted));

    const int moved = set->GetNumberOfFunctions() - 1;
    ETF_CHECK(!set->GetLocked(moved));
    set->Translate(moved, 25.0, 15.0);
    double away[2];
    set->GetCenter(moved, away);
    const int refitSteps = set->GetNumberOfUndoSteps();
    scene.Key("g", 'g');
    double refit[2];
    set->GetCenter(moved, refit);
    std::printf("g (refit unlocked): moved ETF %d at (%g, %g) refitted to (%g, %g)\n", moved,
      away[0], away[1], refit[0], refit[1]);
    ETF_CHECK(set->GetNumberOfFunctions() == k + 1);
    ETF_CHECK(set->GetNumberOfUndoSteps() == refitSteps + 1);
    ETF_CHECK(refit[0] != away[0] || refit[1] != away[1]);
    ETF_CHECK(BitwiseEqual(One(set, 0), locked0) && BitwiseEqual(One(set, 1), locked1));
  }

  // Save (Ctrl+S) and load (Ctrl+O): the loaded set is the saved one, bit for bit.
  {
    const std::string file = temporary + "/TestHistogramEditorOperations.json";
    item->SetFileName(file.c_str());
    const std::vector<double> saved = Snapshot(set);
    scene.Key("s", 19, true, false);
    set->Translate(2, 10.0, 5.0);
    set->RemoveFunction(0);
    const int steps = set->GetNumberOfUndoSteps();
    scene.Key("o", 15, true, false);
    ETF_CHECK(BitwiseEqual(Snapshot(set), saved));
    ETF_CHECK(set->GetNumberOfUndoSteps() == steps + 1);
  }

  // Misuse: one clear error each, nothing changed.
  {
    vtkNew<etf_test::MessageObserver> messages;
    messages->Observe(item);
    const std::vector<double> before = Snapshot(set);
    item->SetFileName(nullptr);
    ETF_CHECK(!item->Save() && !item->Load());
    item->SetMixtureFilter(nullptr);
    ETF_CHECK(!item->InsertComponentByEM());
    item->SetMixtureFilter(scene.Fit);
    item->SetTransferFunction(scene.Fit->GetTransferFunction());
    ETF_CHECK(!item->RefitUnlockedFunctions());
    item->SetTransferFunction(set);
    vtkNew<vtkImageData> slab; // two slices, no scalars: not a histogram
    slab->SetDimensions(4, 4, 2);
    vtkImageData* histogram = item->GetHistogram();
    item->SetHistogram(slab);
    ETF_CHECK(item->GetHistogram() == histogram);
    scene.View->Render();
    item->SetViewRange(1.0, 0.0, 0.0, 1.0);
    const bool named = messages->GetLast().find("SetViewRange needs finite x0 < x1") != std::string::npos;
    std::printf("misuse: %d errors caught (6 expected), the last one names SetViewRange: %s\n",
      messages->GetErrors(), named ? "yes" : "no");
    ETF_CHECK(messages->GetErrors() == 6 && named);
    ETF_CHECK(BitwiseEqual(Snapshot(set), before));
  }
  return ETF_TEST_RESULT();
}
