/**
 * @class   vtkETFSetStorage
 * @brief   the transaction core of vtkEllipsoidalGaussianTransferFunction
 *          (private to the module)
 *
 * Holds the current ETFs, the feature space and the edit history, and is the
 * one path by which an edit changes them: Commit() compares the candidate
 * with the current state (equal: nothing at all), hands the previous state to
 * the history as a snapshot, swaps, and calls the owner's Modified() once.
 * Restore() and Step() are the way back (Undo/Redo). The set itself keeps the
 * public API: validation, messages, the data-object interface.
 */
#ifndef vtkETFSetStorage_h
#define vtkETFSetStorage_h

#include "vtkETFEditHistory.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFSetState.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkTable;

class vtkETFSetStorage
{
public:
  using Functions = std::vector<vtkETFFunctionState>;

  /** owner: Modified() once per committed edit; the error messages' object. */
  explicit vtkETFSetStorage(vtkObject* owner);

  Functions Current;
  vtkNew<vtkETFFeatureSpace> FeatureSpace;
  vtkSmartPointer<vtkETFEditHistory> History;
  /// True while the storage itself changes the feature space, so that the
  /// one ModifiedEvent of the edit is the owner's own (see the owner's
  /// forwarding of the feature space's ModifiedEvent).
  bool ChangingFeatureSpace = false;
  // Storage behind the owner's pointer-returning getters (one per getter, so
  // that GetCenter and GetColor results do not overwrite each other).
  double CenterScratch[2] = { 0.0, 0.0 };
  double CovarianceScratch[3] = { 0.0, 0.0, 0.0 };
  double RadiiScratch[2] = { 0.0, 0.0 };
  double ColorScratch[3] = { 0.0, 0.0, 0.0 };
  double WhiteningScratch[4] = { 0.0, 0.0, 0.0, 0.0 };

  /** A snapshot of the ETFs and a copy of the feature space. */
  std::shared_ptr<const vtkETFSetState> Snapshot() const;
  /** Copy space into the feature space without a second ModifiedEvent. */
  void CopyFeatureSpace(vtkETFFeatureSpace* space);

  /**
   * Make candidate (and space, unless null) the current state as one undo
   * step named label, with one Modified of the owner; a no-op when nothing
   * would change.
   */
  void Commit(Functions candidate, vtkETFFeatureSpace* space, const char* label);
  /** Make state current (Undo/Redo), one Modified of the owner. */
  void Restore(const vtkETFSetState& state);
  /** Undo (or Redo) one step; refused (error) while an interaction is open. */
  bool Step(bool undo);
  /** Empty set, default feature space, empty history (Initialize). */
  void Reset();

  /**
   * The shape of every single-ETF edit: check the index, let edit change a
   * copy of ETF index (it returns "" or why the edit is refused, reported as
   * "method: why"), commit it as one undo step named label.
   */
  template <typename Edit>
  void Change(int index, const char* method, const char* label, Edit&& edit)
  {
    if (!this->CheckIndex(index, method))
    {
      return;
    }
    Functions candidate = this->Current;
    const std::string refused = edit(candidate[index]);
    if (!refused.empty())
    {
      this->Error(std::string(method) + ": " + refused);
      return;
    }
    this->Commit(std::move(candidate), nullptr, label);
  }
  /** True for a valid index; otherwise one error "method: ETF index ... out of range". */
  bool CheckIndex(int index, const char* method) const;
  /** Report an error on behalf of the owner. */
  void Error(const std::string& message) const;

  /** The ETFs as table columns (see vtkEllipsoidalGaussianTransferFunction::GetFunctionTable). */
  void FillTable(vtkTable* table) const;
  /** Every ETF, the feature space and the history, for PrintSelf. */
  void Print(ostream& os, vtkIndent indent) const;

private:
  vtkObject* Owner;
};

#endif
// VTK-HeaderTest-Exclude: vtkETFSetStorage.h
