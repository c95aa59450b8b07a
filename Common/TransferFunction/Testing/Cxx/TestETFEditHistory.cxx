// vtkETFEditHistory and the set's edit events: one ModifiedEvent per edit and
// none for a no-op or a rejected edit; BeginEdit/EndEdit fold a 40-event drag
// into one undo step; labels, bounds, the feature space in the undo state; a
// replacement history (what a ParaView undo-stack adapter would be).
#include "vtkETFEditHistory.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFSetState.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace
{
using ETF = vtkEllipsoidalGaussianTransferFunction;
const double Red[3] = { 1.0, 0.0, 0.0 };

/// Counts the ModifiedEvents of one object.
class ModifiedCounter : public vtkCommand
{
public:
  static ModifiedCounter* New() { return new ModifiedCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

/// A stand-in history, as an application's undo-stack adapter would be: it
/// sees every Record and forwards to the stock behaviour.
class CountingHistory : public vtkETFEditHistory
{
public:
  static CountingHistory* New();
  vtkTypeMacro(CountingHistory, vtkETFEditHistory);
  void Record(const Snapshot& before, const char* label) override
  {
    ++this->Records;
    this->LastLabel = label ? label : "";
    this->Superclass::Record(before, label);
  }
  int Records = 0;
  std::string LastLabel;
};
vtkStandardNewMacro(CountingHistory);

void TestOneEventPerEdit()
{
  vtkNew<ETF> tf;
  vtkNew<ModifiedCounter> events;
  tf->AddObserver(vtkCommand::ModifiedEvent, events);
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  const double center[2] = { 0.0, 0.0 };
  const double cov[3] = { 2.0, 0.3, 1.0 };
  vtkNew<ETF> other;
  other->AddFunction(center, cov, 0.25, Red);
  vtkNew<vtkETFFeatureSpace> space;
  space->SetModeToTwoFields();
  space->SetArrayName(0, "density");

  struct Edit
  {
    const char* Name;
    std::function<void()> Run;
    int Events; // 1: an edit, 0: a no-op or a rejected edit
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Edit> edits = {
    { "AddFunction", [&] { tf->AddFunction(center, cov, 0.5, Red); }, 1 },
    { "AddFunctionFromRadii", [&] { tf->AddFunctionFromRadii(center, 2, 1, 10, 0.5, Red); }, 1 },
    { "AddFunctionFromComponent", [&] { tf->AddFunctionFromComponent(0.2, center, cov); }, 1 },
    { "SetCenter", [&] { tf->SetCenter(0, 1.0, 2.0); }, 1 },
    { "SetCenter same", [&] { tf->SetCenter(0, 1.0, 2.0); }, 0 },
    { "Translate", [&] { tf->Translate(0, 0.5, 0.0); }, 1 },
    { "Translate zero", [&] { tf->Translate(0, 0.0, 0.0); }, 0 },
    { "Translate NaN", [&] { tf->Translate(0, nan, 0.0); }, 0 },
    { "SetCovariance", [&] { tf->SetCovariance(0, cov); }, 0 }, // already cov
    { "Rotate", [&] { tf->Rotate(0, 15.0); }, 1 },
    { "Rotate zero", [&] { tf->Rotate(0, 0.0); }, 0 },
    { "Scale", [&] { tf->Scale(0, 1.5, 0.5); }, 1 },
    { "Scale unit", [&] { tf->Scale(0, 1.0, 1.0); }, 0 },
    { "Scale negative", [&] { tf->Scale(0, -1.0, 1.0); }, 0 },
    { "Subdivide", [&] { tf->Subdivide(1); }, 1 },
    { "SetColor", [&] { tf->SetColor(0, 0.0, 1.0, 0.0); }, 1 },
    { "SetColor bad", [&] { tf->SetColor(0, 2.0, 1.0, 0.0); }, 0 },
    { "SetPeakOpacity", [&] { tf->SetPeakOpacity(0, 0.9); }, 1 },
    { "SetVisibility", [&] { tf->SetVisibility(0, false); }, 1 },
    { "SetVisibility same", [&] { tf->SetVisibility(0, false); }, 0 },
    { "SetLocked", [&] { tf->SetLocked(0, true); }, 1 },
    { "AssignAutomaticColors", [&] { tf->AssignAutomaticColors(1); }, 1 },
    { "SetFeatureSpace", [&] { tf->SetFeatureSpace(space); }, 1 },
    { "SetFeatureSpace same", [&] { tf->SetFeatureSpace(space); }, 0 },
    { "feature space via pointer", [&] { tf->GetFeatureSpace()->SetAxisLabel(0, "rho"); }, 1 },
    { "RemoveFunction", [&] { tf->RemoveFunction(3); }, 1 },
    { "RemoveFunction out of range", [&] { tf->RemoveFunction(30); }, 0 },
    { "Undo", [&] { tf->Undo(); }, 1 },
    { "Redo", [&] { tf->Redo(); }, 1 },
    { "Redo nothing", [&] { tf->Redo(); }, 0 },
    { "CopyFunctions", [&] { tf->CopyFunctions(other); }, 1 },
    { "CopyFunctions same", [&] { tf->CopyFunctions(other); }, 0 },
    { "BeginEdit", [&] { tf->BeginEdit("Drag"); }, 0 },
    { "EndEdit", [&] { tf->EndEdit(); }, 0 },
    { "ClearHistory", [&] { tf->ClearHistory(); }, 0 },
    { "RemoveAllFunctions", [&] { tf->RemoveAllFunctions(); }, 1 },
    { "RemoveAllFunctions empty", [&] { tf->RemoveAllFunctions(); }, 0 },
  };
  int expectedErrors = 0;
  for (const Edit& e : edits)
  {
    const int failures = etf_test::FailureCount();
    const int before = events->Count;
    const vtkMTimeType mtime = tf->GetMTime();
    const int errorsBefore = errors->GetErrors();
    e.Run();
    ETF_CHECK(events->Count - before == e.Events);
    ETF_CHECK((tf->GetMTime() > mtime) == (e.Events == 1));
    expectedErrors += errors->GetErrors() - errorsBefore;
    if (etf_test::FailureCount() != failures)
    {
      std::cerr << "  in edit: " << e.Name << " (" << events->Count - before << " events)\n";
    }
  }
  // The rejected edits above, one error each.
  ETF_CHECK(expectedErrors == 4 && errors->GetErrors() == 4);
}

void TestCompoundDrag()
{
  vtkNew<ETF> tf;
  vtkNew<ModifiedCounter> events;
  tf->AddObserver(vtkCommand::ModifiedEvent, events);
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  const double center[2] = { 0.0, 0.0 };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 0.0, 0.5, Red);
  tf->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.5, Red);
  const std::vector<double> beforeDrag = Snapshot(tf);
  const int steps = tf->GetNumberOfUndoSteps();
  const int eventsBefore = events->Count;

  // A mouse drag: 40 motion events, each one Translate, one interaction.
  tf->BeginEdit("Drag");
  for (int i = 0; i < 40; ++i)
  {
    tf->Translate(0, 0.25, -0.125);
  }
  ETF_CHECK(!tf->Undo()); // refused while the drag is open
  ETF_CHECK(errors->GetErrors() == 1);
  tf->EndEdit();
  const std::vector<double> afterDrag = Snapshot(tf);
  ETF_CHECK(events->Count - eventsBefore == 40); // views follow the drag
  ETF_CHECK(tf->GetNumberOfUndoSteps() == steps + 1);
  ETF_CHECK(std::string(tf->GetEditHistory()->GetUndoLabel()) == "Drag");
  ETF_CHECK(tf->Undo() && BitwiseEqual(Snapshot(tf), beforeDrag));
  ETF_CHECK(tf->GetNumberOfUndoSteps() == steps);
  ETF_CHECK(std::string(tf->GetEditHistory()->GetRedoLabel()) == "Drag");
  ETF_CHECK(tf->Redo() && BitwiseEqual(Snapshot(tf), afterDrag));

  // Nested interactions are one step; the outermost label wins.
  tf->BeginEdit("Reshape");
  tf->Rotate(0, 10.0);
  tf->BeginEdit("Inner");
  tf->Scale(0, 2.0, 1.0);
  tf->SetColor(1, 0.0, 0.0, 1.0);
  tf->EndEdit();
  tf->Rotate(0, 5.0);
  tf->EndEdit();
  ETF_CHECK(tf->GetNumberOfUndoSteps() == steps + 2);
  ETF_CHECK(std::string(tf->GetEditHistory()->GetUndoLabel()) == "Reshape");
  ETF_CHECK(tf->Undo() && BitwiseEqual(Snapshot(tf), afterDrag));

  // A drag that ends where it began is no step, and keeps the redo list.
  ETF_CHECK(tf->CanRedo());
  tf->BeginEdit("Wiggle");
  tf->Translate(1, 1.0, 0.0);
  tf->Translate(1, -1.0, 0.0);
  tf->EndEdit();
  ETF_CHECK(BitwiseEqual(Snapshot(tf), afterDrag));
  ETF_CHECK(tf->GetNumberOfUndoSteps() == steps + 1 && tf->CanRedo());
  // An empty interaction is nothing.
  tf->BeginEdit();
  tf->EndEdit();
  ETF_CHECK(tf->GetNumberOfUndoSteps() == steps + 1 && tf->CanRedo());
  // A real edit after Undo clears the redo list (also inside a drag).
  tf->BeginEdit("Drag");
  tf->Translate(1, 1.0, 0.0);
  tf->EndEdit();
  ETF_CHECK(!tf->CanRedo() && tf->GetNumberOfUndoSteps() == steps + 2);

  // Unmatched EndEdit: an error, nothing else.
  const int errorsBefore = errors->GetErrors();
  tf->EndEdit();
  ETF_CHECK(errors->GetErrors() == errorsBefore + 1 && errors->LastContains("EndEdit"));
}

void TestLabelsBoundsAndFeatureSpace()
{
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  vtkETFEditHistory* history = tf->GetEditHistory();
  errors->Observe(history);
  const double center[2] = { 0.0, 0.0 };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 0.0, 0.5, Red);
  tf->Rotate(0, 30.0);
  ETF_CHECK(std::string(history->GetUndoLabel()) == "Rotate");
  ETF_CHECK(std::string(history->GetRedoLabel()).empty());

  // The feature space is part of an undo step.
  vtkNew<vtkETFFeatureSpace> space;
  space->SetModeToTwoFields();
  space->SetArrayName(0, "a");
  space->SetArrayName(1, "b");
  // An unknown mode is an error, not clamped into another feature space.
  errors->Observe(space);
  space->SetMode(7);
  ETF_CHECK(errors->GetErrors() == 1 && space->GetMode() == vtkETFFeatureSpace::TWO_FIELDS);
  errors->Reset();
  tf->SetFeatureSpace(space);
  ETF_CHECK(tf->GetFeatureSpace()->IsEqual(space));
  ETF_CHECK(tf->Undo() && tf->GetFeatureSpace()->GetMode() == vtkETFFeatureSpace::VALUE_GRADIENT_MAGNITUDE);
  ETF_CHECK(tf->Redo() && tf->GetFeatureSpace()->IsEqual(space));

  // Bounds: shrinking drops the oldest steps at once; below 1 is an error.
  for (int i = 0; i < 10; ++i)
  {
    tf->Translate(0, 1.0, 0.0);
  }
  ETF_CHECK(tf->GetNumberOfUndoSteps() == 13);
  history->SetMaximumNumberOfSteps(5);
  ETF_CHECK(tf->GetNumberOfUndoSteps() == 5);
  history->SetMaximumNumberOfSteps(0);
  ETF_CHECK(errors->GetErrors() == 1 && history->GetMaximumNumberOfSteps() == 5);
  int undone = 0;
  while (tf->Undo())
  {
    ++undone;
  }
  ETF_CHECK(undone == 5);
  // Redo after the bound was hit still re-applies everything it holds.
  int redone = 0;
  while (tf->Redo())
  {
    ++redone;
  }
  ETF_CHECK(redone == 5);

  // ClearHistory changes neither the ETFs nor the MTime.
  const vtkMTimeType mtime = tf->GetMTime();
  const std::vector<double> state = Snapshot(tf);
  tf->ClearHistory();
  ETF_CHECK(!tf->CanUndo() && !tf->CanRedo() && tf->GetMTime() == mtime);
  ETF_CHECK(BitwiseEqual(Snapshot(tf), state));
}

void TestReplacementHistory()
{
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  vtkNew<CountingHistory> history;
  tf->SetEditHistory(history);
  ETF_CHECK(tf->GetEditHistory() == history.GetPointer());
  tf->SetEditHistory(nullptr);
  ETF_CHECK(errors->GetErrors() == 1 && tf->GetEditHistory() == history.GetPointer());

  const double center[2] = { 0.0, 0.0 };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 0.0, 0.5, Red);
  tf->SetPeakOpacity(0, 0.25);
  tf->SetPeakOpacity(0, 0.25); // no-op: not recorded
  ETF_CHECK(history->Records == 2 && history->LastLabel == "Opacity");
  ETF_CHECK(tf->Undo() && tf->GetPeakOpacity(0) == 0.5);
  ETF_CHECK(tf->Undo() && tf->GetNumberOfFunctions() == 0);
  ETF_CHECK(!tf->Undo());
}
} // namespace

int main(int, char*[])
{
  TestOneEventPerEdit();
  TestCompoundDrag();
  TestLabelsBoundsAndFeatureSpace();
  TestReplacementHistory();
  return ETF_TEST_RESULT();
}
