// libFuzzer harness of vtkETFJSONReader (issue 8). For every input:
// - a rejected document leaves the target set, its undo history and its MTime
//   exactly as they were, with exactly one error;
// - an accepted one is one undo step (none if it equals the set), round-trips
//   (written by vtkETFJSONWriter and read again: bit-identical ETFs, an equal
//   feature space, the same text) and its Undo restores the set;
// - the reader as a pipeline source accepts and rejects the same documents.
// A broken invariant aborts, which libFuzzer reports as a crash with the input.
// Build and run: Scripts/run-fuzzer.sh SECONDS.
#include "vtkCommand.h"
#include "vtkETFEditHistory.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFJSONReader.h"
#include "vtkETFJSONWriter.h"
#include "vtkETFSetState.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace
{
using ETF = vtkEllipsoidalGaussianTransferFunction;

class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

[[noreturn]] void Broken(const char* invariant)
{
  std::fprintf(stderr, "FuzzETFJSONReader: invariant broken: %s\n", invariant);
  std::abort();
}

/// Bitwise, so that -0.0 against 0.0 counts as a difference.
bool SameBits(const vtkETFSetState& a, const vtkETFSetState& b)
{
  if (a.Functions.size() != b.Functions.size() || !a.FeatureSpace || !b.FeatureSpace ||
    !a.FeatureSpace->IsEqual(b.FeatureSpace))
  {
    return false;
  }
  for (std::size_t j = 0; j < a.Functions.size(); ++j)
  {
    const vtkETFFunctionState& f = a.Functions[j];
    const vtkETFFunctionState& g = b.Functions[j];
    const double fv[] = { f.Center[0], f.Center[1], f.Covariance[0], f.Covariance[1],
      f.Covariance[2], f.PeakOpacity, f.Color[0], f.Color[1], f.Color[2], f.Weight };
    const double gv[] = { g.Center[0], g.Center[1], g.Covariance[0], g.Covariance[1],
      g.Covariance[2], g.PeakOpacity, g.Color[0], g.Color[1], g.Color[2], g.Weight };
    if (std::memcmp(fv, gv, sizeof(fv)) != 0 || f.Visible != g.Visible || f.Locked != g.Locked)
    {
      return false;
    }
  }
  return true;
}

/// A set with two ETFs, a labelled feature space and some history (one redo).
vtkSmartPointer<ETF> MakeTarget()
{
  auto target = vtkSmartPointer<ETF>::New();
  const double center[2] = { 1.0, 2.0 };
  const double rgb[3] = { 0.2, 0.4, 0.6 };
  target->AddFunctionFromRadii(center, 3.0, 1.0, 30.0, 0.5, rgb);
  target->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.25, rgb);
  target->Rotate(0, 10.0);
  target->Undo();
  target->GetFeatureSpace()->SetAxisLabel(0, "value");
  return target;
}

bool Read(vtkETFJSONReader* reader, const std::string& text, ETF* target)
{
  reader->SetInputString(text);
  reader->ReadFromInputStringOn();
  return reader->ReadInto(target);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  vtkSmartPointer<ETF> target = MakeTarget();
  const auto before = target->GetState();
  const vtkMTimeType mtime = target->GetMTime();
  vtkETFEditHistory* history = target->GetEditHistory();
  const int undoSteps = history->GetNumberOfUndoSteps();
  const int redoSteps = history->GetNumberOfRedoSteps();

  vtkNew<vtkETFJSONReader> reader;
  vtkNew<ErrorCounter> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  const bool accepted = Read(reader, text, target);
  std::shared_ptr<const vtkETFSetState> read; // what an accepted document holds
  if (!accepted)
  {
    if (errors->Count != 1 || !*reader->GetLastError())
    {
      Broken("a rejected document gives exactly one error and a reason");
    }
    if (!SameBits(*target->GetState(), *before) || target->GetMTime() != mtime ||
      history->GetNumberOfUndoSteps() != undoSteps || history->GetNumberOfRedoSteps() != redoSteps)
    {
      Broken("a rejected document leaves the set, its history and its MTime unchanged");
    }
  }
  else
  {
    const auto after = target->GetState();
    read = after;
    const bool unchanged = SameBits(*after, *before);
    if (errors->Count != 0 || *reader->GetLastError())
    {
      Broken("an accepted document gives no error");
    }
    if (history->GetNumberOfUndoSteps() != undoSteps + (unchanged ? 0 : 1) ||
      (!unchanged && target->GetMTime() <= mtime))
    {
      Broken("an accepted document is one undo step and bumps the MTime");
    }
    const std::string written = vtkETFJSONWriter::ToString(target);
    vtkNew<ETF> copy;
    vtkNew<vtkETFJSONReader> again;
    if (!Read(again, written, copy) || !SameBits(*copy->GetState(), *after) ||
      vtkETFJSONWriter::ToString(copy) != written)
    {
      Broken("an accepted document round-trips bit for bit");
    }
    if (!unchanged && (!target->Undo() || !SameBits(*target->GetState(), *before)))
    {
      Broken("Undo of a read restores the set");
    }
  }

  // The pipeline path: the same verdict, the same ETFs, an error code.
  errors->Count = 0;
  reader->Update();
  ETF* output = reader->GetOutput();
  if (!output || (accepted ? errors->Count != 0 : errors->Count != 1) ||
    (reader->GetErrorCode() == 0) != accepted ||
    (accepted ? !SameBits(*output->GetState(), *read) : output->GetNumberOfFunctions() != 0) ||
    output->CanUndo())
  {
    Broken("the reader's pipeline output agrees with ReadInto");
  }
  return 0;
}
