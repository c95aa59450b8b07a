/**
 * @class   vtkETFEditHistory
 * @brief   the undo/redo history of an ETF set: bounded, snapshot based, one
 *          step per edit, compound steps for interactions
 *
 * vtkEllipsoidalGaussianTransferFunction hands every edit's previous state to
 * Record() (an immutable vtkETFSetState snapshot, shared, never copied here)
 * and asks Undo()/Redo() for the state to restore. The history keeps at most
 * GetMaximumNumberOfSteps() undo steps (256 initially; the oldest go first); a
 * new step clears the redo list.
 *
 * BeginStep()/EndStep() fold every edit in between into ONE step (a 40-event
 * mouse drag becomes one undo), labelled with the outermost BeginStep's label.
 * They nest; a compound step whose edits end where they started adds nothing
 * and keeps the redo list. The set refuses Undo/Redo while a step is open.
 *
 * Replacing it: Record, Undo, Redo, BeginStep, EndStep and Clear are virtual,
 * so an adapter (e.g. one that pushes a vtkUndoElement holding the two
 * snapshots onto ParaView's vtkSMUndoStack) can stand in for this class via
 * vtkEllipsoidalGaussianTransferFunction::SetEditHistory. One history belongs
 * to one set: snapshots are restored into whichever set asks.
 */
#ifndef vtkETFEditHistory_h
#define vtkETFEditHistory_h

#include "vtkObject.h"
#include "vtketfCommonTransferFunctionModule.h" // For export macro

#include <memory> // For std::shared_ptr

struct vtkETFSetState;

class VTKETFCOMMONTRANSFERFUNCTION_EXPORT vtkETFEditHistory : public vtkObject
{
public:
  static vtkETFEditHistory* New();
  vtkTypeMacro(vtkETFEditHistory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The most undo steps kept; the oldest are dropped first (at once when the
   * bound shrinks). At least 1: a smaller value is an error and is ignored.
   * Initial value 256.
   */
  virtual void SetMaximumNumberOfSteps(int steps);
  /** The most undo steps kept (initial value 256). */
  vtkGetMacro(MaximumNumberOfSteps, int);

  /** How many steps Undo can go back. */
  virtual int GetNumberOfUndoSteps();
  /** How many steps Redo can go forward. */
  virtual int GetNumberOfRedoSteps();
  /** True when there is a step to undo. */
  bool CanUndo() { return this->GetNumberOfUndoSteps() > 0; }
  /** True when there is a step to redo. */
  bool CanRedo() { return this->GetNumberOfRedoSteps() > 0; }
  /** The label of the step Undo would revert (e.g. "Rotate"); "" when none. */
  virtual const char* GetUndoLabel();
  /** The label of the step Redo would re-apply; "" when none. */
  virtual const char* GetRedoLabel();
  /** Forget every undo and redo step (and an open step's start state). */
  virtual void Clear();

  /**
   * Open a compound step: the edits until the matching EndStep are one undo
   * step named label (the outermost label wins). Nests.
   */
  virtual void BeginStep(const char* label);
  /** How many BeginStep calls are still open (0: none). */
  vtkGetMacro(StepDepth, int);

#ifndef __VTK_WRAP__
  using Snapshot = std::shared_ptr<const vtkETFSetState>;

  /**
   * One edit is about to replace before (the set's state) by another state.
   * Outside a compound step this is one new undo step (redo cleared); inside
   * one, only the first before of the step is kept.
   */
  virtual void Record(const Snapshot& before, const char* label);
  /**
   * Close the innermost BeginStep; current is the set's state now. Returns
   * false when no step was open. Closing the outermost one adds the step
   * unless current equals the state the step started from.
   */
  virtual bool EndStep(const Snapshot& current);
  /** The state to go back to (current goes on the redo list); null if none. */
  virtual Snapshot Undo(const Snapshot& current);
  /** The state to go forward to (current goes on the undo list); null if none. */
  virtual Snapshot Redo(const Snapshot& current);
#endif

protected:
  vtkETFEditHistory();
  ~vtkETFEditHistory() override;

  int MaximumNumberOfSteps = 256;
  int StepDepth = 0;

private:
  vtkETFEditHistory(const vtkETFEditHistory&) = delete;
  void operator=(const vtkETFEditHistory&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
