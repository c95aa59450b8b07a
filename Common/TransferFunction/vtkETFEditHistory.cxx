#include "vtkETFEditHistory.h"

#include "vtkETFSetState.h"
#include "vtkObjectFactory.h"

#include <deque>
#include <string>

vtkStandardNewMacro(vtkETFEditHistory);

namespace
{
struct Step
{
  vtkETFEditHistory::Snapshot State;
  std::string Label;
};
}

struct vtkETFEditHistory::Internals
{
  std::deque<Step> UndoSteps;
  std::deque<Step> RedoSteps;
  // The open compound step: the state it started from (null until its first
  // edit) and its label.
  Snapshot StepStart;
  std::string StepLabel;

  void Push(Step step, std::size_t maximum)
  {
    this->UndoSteps.push_back(std::move(step));
    while (this->UndoSteps.size() > maximum)
    {
      this->UndoSteps.pop_front();
    }
    this->RedoSteps.clear();
  }
};

vtkETFEditHistory::vtkETFEditHistory()
  : Impl(new Internals)
{
}

vtkETFEditHistory::~vtkETFEditHistory() = default;

//------------------------------------------------------------------------------
void vtkETFEditHistory::SetMaximumNumberOfSteps(int steps)
{
  if (steps < 1)
  {
    // Not clamped silently (issue 8 item 11): a history of 0 steps is no history.
    vtkErrorMacro(<< "SetMaximumNumberOfSteps: " << steps << " must be at least 1");
    return;
  }
  if (steps == this->MaximumNumberOfSteps)
  {
    return;
  }
  this->MaximumNumberOfSteps = steps;
  while (this->Impl->UndoSteps.size() > static_cast<std::size_t>(steps))
  {
    this->Impl->UndoSteps.pop_front();
  }
  this->Modified();
}

int vtkETFEditHistory::GetNumberOfUndoSteps()
{
  return static_cast<int>(this->Impl->UndoSteps.size());
}

int vtkETFEditHistory::GetNumberOfRedoSteps()
{
  return static_cast<int>(this->Impl->RedoSteps.size());
}

const char* vtkETFEditHistory::GetUndoLabel()
{
  return this->Impl->UndoSteps.empty() ? "" : this->Impl->UndoSteps.back().Label.c_str();
}

const char* vtkETFEditHistory::GetRedoLabel()
{
  return this->Impl->RedoSteps.empty() ? "" : this->Impl->RedoSteps.back().Label.c_str();
}

void vtkETFEditHistory::Clear()
{
  Internals& impl = *this->Impl;
  if (impl.UndoSteps.empty() && impl.RedoSteps.empty() && !impl.StepStart)
  {
    return;
  }
  impl.UndoSteps.clear();
  impl.RedoSteps.clear();
  impl.StepStart.reset();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkETFEditHistory::BeginStep(const char* label)
{
  if (this->StepDepth++ == 0)
  {
    this->Impl->StepStart.reset();
    this->Impl->StepLabel = label ? label : "";
  }
}

bool vtkETFEditHistory::EndStep(const Snapshot& current)
{
  if (this->StepDepth == 0)
  {
    return false;
  }
  if (--this->StepDepth > 0)
  {
    return true;
  }
  Internals& impl = *this->Impl;
  Snapshot start = std::move(impl.StepStart);
  impl.StepStart.reset();
  // A drag that ends where it began is no step (and keeps what Redo had).
  if (start && !(current && *current == *start))
  {
    impl.Push({ std::move(start), impl.StepLabel }, this->MaximumNumberOfSteps);
    this->Modified();
  }
  return true;
}

void vtkETFEditHistory::Record(const Snapshot& before, const char* label)
{
  if (!before)
  {
    return;
  }
  if (this->StepDepth > 0)
  {
    if (!this->Impl->StepStart)
    {
      this->Impl->StepStart = before;
    }
    return;
  }
  this->Impl->Push({ before, label ? label : "" }, this->MaximumNumberOfSteps);
  this->Modified();
}

vtkETFEditHistory::Snapshot vtkETFEditHistory::Undo(const Snapshot& current)
{
  Internals& impl = *this->Impl;
  if (impl.UndoSteps.empty())
  {
    return nullptr;
  }
  Step step = std::move(impl.UndoSteps.back());
  impl.UndoSteps.pop_back();
  impl.RedoSteps.push_back({ current, step.Label });
  this->Modified();
  return step.State;
}

vtkETFEditHistory::Snapshot vtkETFEditHistory::Redo(const Snapshot& current)
{
  Internals& impl = *this->Impl;
  if (impl.RedoSteps.empty())
  {
    return nullptr;
  }
  Step step = std::move(impl.RedoSteps.back());
  impl.RedoSteps.pop_back();
  // Not Push: that would clear the rest of the redo list.
  impl.UndoSteps.push_back({ current, step.Label });
  while (impl.UndoSteps.size() > static_cast<std::size_t>(this->MaximumNumberOfSteps))
  {
    impl.UndoSteps.pop_front();
  }
  this->Modified();
  return step.State;
}

//------------------------------------------------------------------------------
void vtkETFEditHistory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "UndoSteps: " << this->Impl->UndoSteps.size() << " (next: \""
     << this->GetUndoLabel() << "\")\n";
  os << indent << "RedoSteps: " << this->Impl->RedoSteps.size() << " (next: \""
     << this->GetRedoLabel() << "\")\n";
  os << indent << "StepDepth: " << this->StepDepth << "\n";
}
