/**
 * @class   vtkEllipsoidalGaussianTransferFunction
 * @brief   an editable set of ellipsoidal Gaussian transfer functions (ETFs)
 *
 * Each ETF j is a Gaussian in a 2D feature space (GetFeatureSpace(): by
 * default scalar value and gradient magnitude) with a center mu_j, a 2x2
 * covariance Sigma_j, a peak opacity, an RGB colour, a visible flag, a locked
 * flag and the mixture weight it came from.
 *
 * Opacity follows VTK's convention (vtkVolumeProperty::ScalarOpacityUnitDistance):
 * PeakOpacity is the opacity of a segment one unit distance long whose features
 * stay at mu_j. The extinction coefficient per unit distance is therefore
 *   tau_j(x) = -ln(1 - PeakOpacity_j) exp(-(x-mu_j)^T Sigma_j^-1 (x-mu_j) / 2)
 * and a segment of length L at constant features x has opacity
 * 1 - exp(-L sum_j tau_j(x)).
 *
 * Every edit is one undo step in GetEditHistory() (a vtkETFEditHistory, which
 * an application may replace), fires ModifiedEvent once and bumps the MTime;
 * an edit that changes nothing (e.g. Translate by (0, 0)) and a rejected edit
 * (vtkErrorMacro) do neither. BeginEdit()/EndEdit() fold the edits of an
 * interaction (a mouse drag) into one undo step; each of them still fires its
 * ModifiedEvent, so views follow the drag. The Locked flag does not block
 * edits here: it marks the ETF for the mixture fitters (see ToMixture), which
 * keep it fixed.
 *
 * Covariances must be positive definite with lambda_max / lambda_min <=
 * vtkETFFunctionState::GetMaximumConditionNumber() (1e12, radius ratio 1e6),
 * tested on the matrix's eigenvalues so that acceptance does not depend on the
 * orientation. Edits given as radii (AddFunctionFromRadii, Rotate, Scale)
 * decide on the radii themselves.
 *
 * Subdivide replaces ETF i by the two halves of etf::SubdivideAlongMajorAxis
 * (children at i and i+1): centers mu +- (sqrt(3)/2) r0 along the major axis,
 * major radius r0/2, minor radius kept, so that the equal-weight pair has the
 * parent's mean and covariance. Both children keep the parent's peak opacity,
 * colour, visibility and locked flag, and each takes half its weight.
 *
 * Evaluation clamps a peak opacity to at most 1 - 1e-6 before taking
 * -ln(1 - alpha), so an opaque ETF has a finite extinction (about 13.8 per
 * unit distance). A feature point with a NaN or infinite coordinate lies in no
 * ETF: extinction and opacity 0, colour black (never NaN, and no message: it
 * is evaluated per sample; the mapper reports non-finite voxels).
 *
 * JSON files: vtkETFJSONReader and vtkETFJSONWriter (module vtketf::ETFIOJSON).
 */
#ifndef vtkEllipsoidalGaussianTransferFunction_h
#define vtkEllipsoidalGaussianTransferFunction_h

#include "vtkDataObject.h"
#include "vtkWrappingHints.h"                   // For VTK_EXPECTS, VTK_SIZEHINT
#include "vtketfCommonTransferFunctionModule.h" // For export macro (named after LIBRARY_NAME)

#include <memory> // For std::unique_ptr, std::shared_ptr
#include <string> // For SetState's error

class vtkETFEditHistory;
class vtkETFFeatureSpace;
class vtkInformation;
class vtkInformationVector;
class vtkTable;
struct vtkETFSetState;
namespace etf
{
class GaussianMixture;
}

class VTKETFCOMMONTRANSFERFUNCTION_EXPORT vtkEllipsoidalGaussianTransferFunction
  : public vtkDataObject
{
public:
  static vtkEllipsoidalGaussianTransferFunction* New();
  vtkTypeMacro(vtkEllipsoidalGaussianTransferFunction, vtkDataObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Remove every ETF, reset the feature space and clear the history (what the
   * pipeline does to an output before re-executing).
   */
  void Initialize() override;
  /** Same as DeepCopy: the state is plain values. */
  void ShallowCopy(vtkDataObject* source) override;
  /**
   * Copy the ETFs and the feature space of another set (not its history);
   * this set's history is cleared. Not an undoable edit: see CopyFunctions.
   */
  void DeepCopy(vtkDataObject* source) override;
  /** Retrieve a set from an information object (pipeline use). */
  static vtkEllipsoidalGaussianTransferFunction* GetData(vtkInformation* info);
  /** Retrieve a set from an information vector (pipeline use). */
  static vtkEllipsoidalGaussianTransferFunction* GetData(vtkInformationVector* v, int i = 0);

  /**
   * The feature space the ETFs live in (never null). Changes made through this
   * pointer count as edits of the set (ModifiedEvent, MTime) but are not
   * undoable; SetFeatureSpace is.
   */
  vtkETFFeatureSpace* GetFeatureSpace();
  /** Copy a feature-space description into this set's, as one undoable edit. */
  void SetFeatureSpace(vtkETFFeatureSpace* space);
  /** The set's MTime, including its feature space's. */
  vtkMTimeType GetMTime() override;

  /** The number of ETFs. */
  int GetNumberOfFunctions() const;

  /**
   * Add an ETF with covariance (Sigma00, Sigma01, Sigma11); returns its index.
   * The peak opacity is clamped to [0, 1]. Invalid input (non-finite, a
   * covariance that is not positive definite within the condition-number
   * limit, a NaN opacity, a colour outside [0, 1]) gives vtkErrorMacro and -1.
   */
  int AddFunction(const double center[2], const double covariance[3], double peakOpacity,
    const double color[3]);
  /**
   * Add an ETF from its standard deviations along the principal axes and the
   * angle of the first axis, in degrees from the first feature axis; returns
   * its index, or -1 (vtkErrorMacro) when a radius is not positive and finite
   * or (major / minor)^2 exceeds the condition-number limit.
   */
  int AddFunctionFromRadii(const double center[2], double majorRadius, double minorRadius,
    double angleDegrees, double peakOpacity, const double color[3]);
  /**
   * Add a fitted mixture component: peak opacity min(weight, 1), the weight
   * kept, an automatic colour for the new k. Returns the index or -1.
   */
  int AddFunctionFromComponent(double weight, const double mean[2], const double covariance[3]);

  /** Remove ETF index (one undoable edit). */
  void RemoveFunction(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Remove every ETF (one undoable edit; a no-op on an empty set). */
  void RemoveAllFunctions();

  /** The center of ETF index. Out of range: vtkErrorMacro and zeros. */
  void GetCenter(int index, double center[2]) const
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /**
   * The center of ETF index, in storage owned by this set that the next call
   * of this method overwrites (Python: a tuple).
   */
  double* GetCenter(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions())
    VTK_SIZEHINT(2);
  /** The covariance (Sigma00, Sigma01, Sigma11) of ETF index. */
  void GetCovariance(int index, double covariance[3]) const
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The covariance of ETF index (set-owned storage; Python: a tuple). */
  double* GetCovariance(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions())
    VTK_SIZEHINT(3);
  /** The standard deviations along the principal axes of ETF index, major first. */
  void GetRadii(int index, double radii[2]) const
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The radii of ETF index, major first (set-owned storage; Python: a tuple). */
  double* GetRadii(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions())
    VTK_SIZEHINT(2);
  /** The direction of the major axis of ETF index, in degrees in (-90, 90]. */
  double GetAngle(int index) const VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The peak opacity of ETF index, in [0, 1]. */
  double GetPeakOpacity(int index) const
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The RGB colour of ETF index, each component in [0, 1]. */
  void GetColor(int index, double color[3]) const
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The colour of ETF index (set-owned storage; Python: a tuple). */
  double* GetColor(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions())
    VTK_SIZEHINT(3);
  /** Whether ETF index contributes to opacity and colour. */
  bool GetVisibility(int index) const VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Whether the mixture fitters keep ETF index fixed. */
  bool GetLocked(int index) const VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The mixture weight ETF index came from (1 for hand-made ETFs). */
  double GetWeight(int index) const VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** W with W^T W = Sigma^-1 for ETF index, row-major (W00, W01, W10, W11). */
  void GetWhitening(int index, double whitening[4]) const
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The whitening of ETF index (set-owned storage; Python: a tuple). */
  double* GetWhitening(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions())
    VTK_SIZEHINT(4);

  /**
   * Every ETF as one row of table (replacing its columns): "Center" (2
   * components), "Covariance" (3), "Color" (3), "PeakOpacity", "Weight",
   * "Visible" and "Locked" (0/1). vtketf.etf_arrays turns it into numpy arrays.
   */
  void GetFunctionTable(vtkTable* table) const;

  /** Move ETF index to (x, y) (finite). */
  void SetCenter(int index, double x, double y)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Move ETF index by (dx, dy); the new center must be finite. */
  void Translate(int index, double dx, double dy)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Replace the covariance (Sigma00, Sigma01, Sigma11) of ETF index. */
  void SetCovariance(int index, const double covariance[3])
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /**
   * Turn ETF index about its center (degrees, counter-clockwise). Rotating
   * never changes the radii, so a rotation of a stored ETF always succeeds.
   */
  void Rotate(int index, double angleDegrees)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Multiply the major and minor radii of ETF index by factors > 0. */
  void Scale(int index, double majorFactor, double minorFactor)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Split ETF index along its major axis; returns the second child's index or -1. */
  int Subdivide(int index) VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Recolour ETF index; components must lie in [0, 1]. */
  void SetColor(int index, double r, double g, double b)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Set the peak opacity of ETF index, clamped to [0, 1] (NaN is an error). */
  void SetPeakOpacity(int index, double opacity)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Show or hide ETF index. */
  void SetVisibility(int index, bool visible)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** Mark ETF index as fixed for the mixture fitters (or not). */
  void SetLocked(int index, bool locked)
    VTK_EXPECTS(0 <= index && index < GetNumberOfFunctions());
  /** The paper's Eq. 9 colours for all ETFs; m in [0, k] keeps lightness off black. */
  void AssignAutomaticColors(int m = 1);
  /**
   * Replace every ETF by other's (not the feature space, not the history) as
   * one undoable edit.
   */
  void CopyFunctions(vtkEllipsoidalGaussianTransferFunction* other);

  /**
   * The undo history (never null). Initially a vtkETFEditHistory of its own;
   * SetEditHistory installs another one (e.g. an adapter to an application's
   * undo stack). A null history is an error and is ignored.
   */
  vtkETFEditHistory* GetEditHistory();
  /** Install the undo history this set records into (see GetEditHistory). */
  void SetEditHistory(vtkETFEditHistory* history);
  /**
   * Start an interaction: every edit until the matching EndEdit becomes ONE
   * undo step named label. Nests. Undo and Redo are refused until EndEdit.
   */
  void BeginEdit(const char* label = nullptr);
  /** End the interaction opened by BeginEdit; unmatched calls are an error. */
  void EndEdit();
  /** Go back one undo step; false when there is none (or an edit is open). */
  bool Undo();
  /** Re-apply one undone step; false when there is none (or an edit is open). */
  bool Redo();
  /** True when Undo would do something. */
  bool CanUndo();
  /** True when Redo would do something. */
  bool CanRedo();
  /** Forget the undo history (the ETFs and the MTime do not change). */
  void ClearHistory();
  /** How many steps Undo can go back. */
  int GetNumberOfUndoSteps();

  /** The extinction per unit distance at feature point x (sum over visible ETFs). */
  double EvaluateExtinction(const double x[2]) const;
  /** The opacity of a unit-length segment at constant features x. */
  double EvaluateOpacity(const double x[2]) const;
  /** The extinction-weighted mean colour at x (black where nothing contributes). */
  void EvaluateColor(const double x[2], double color[3]) const;

#ifndef __VTK_WRAP__
  /** Replace all ETFs by a fitted mixture: colours automatic, opacity = weight. */
  void SetFromMixture(const etf::GaussianMixture& mixture);
  /** The ETFs as a mixture (all of them, hidden too; stored weights and locked
   * flags kept), for multi-round insertion. */
  etf::GaussianMixture ToMixture() const;
  /** A snapshot of the ETFs and (a copy of) the feature space. */
  std::shared_ptr<const vtkETFSetState> GetState();
  /**
   * Replace the ETFs and, when state.FeatureSpace is not null, the feature
   * space by state as ONE undoable edit named label (readers use this). Every
   * ETF is validated first; on failure nothing changes, error says which ETF
   * and why, and false is returned (no vtkErrorMacro: the caller reports).
   */
  bool SetState(const vtkETFSetState& state, const char* label, std::string* error = nullptr);
#endif

protected:
  vtkEllipsoidalGaussianTransferFunction();
  ~vtkEllipsoidalGaussianTransferFunction() override;

private:
  vtkEllipsoidalGaussianTransferFunction(const vtkEllipsoidalGaussianTransferFunction&) = delete;
  void operator=(const vtkEllipsoidalGaussianTransferFunction&) = delete;

  void FeatureSpaceModified(vtkObject*, unsigned long, void*);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
