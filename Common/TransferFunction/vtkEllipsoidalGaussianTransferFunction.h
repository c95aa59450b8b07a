/**
 * @class   vtkEllipsoidalGaussianTransferFunction
 * @brief   an editable set of ellipsoidal Gaussian transfer functions (ETFs)
 *
 * Each ETF j is a Gaussian in a 2D feature space (by default scalar value and
 * gradient magnitude, see vtkGMMHistogramFilter) with a center mu_j, a 2x2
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
 * Every edit goes through the undo history and bumps the MTime; an edit that
 * changes nothing (e.g. Translate by (0, 0)) and a rejected edit do neither.
 * The history keeps the last GetMaximumHistory() (256) states; a new edit
 * clears the redo list. The Locked flag does not block edits here: it marks
 * the ETF for the mixture fitters (see ToMixture), which keep it fixed.
 *
 * Subdivide replaces ETF i by the two halves of etf::SubdivideAlongMajorAxis
 * (children at i and i+1): centers mu +- (sqrt(3)/2) r0 along the major axis,
 * major radius r0/2, minor radius kept, so that the equal-weight pair has the
 * parent's mean and covariance. Both children keep the parent's peak opacity,
 * colour, visibility and locked flag, and each takes half its weight; they can
 * be recoloured with SetColor or AssignAutomaticColors.
 *
 * Evaluation clamps a peak opacity to at most 1 - 1e-6 before taking
 * -ln(1 - alpha), so an opaque ETF has a finite extinction (about 13.8 per
 * unit distance).
 */
#ifndef vtkEllipsoidalGaussianTransferFunction_h
#define vtkEllipsoidalGaussianTransferFunction_h

#include "vtketfCommonTransferFunctionModule.h" // For export macro (named after LIBRARY_NAME)
#include "vtkDataObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkETFFeatureSpace;
class vtkInformation;
class vtkInformationVector;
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

  ///@{
  /**
   * A data object, as vtkPiecewiseFunction is: the set travels on the
   * pipeline (the fit's output, an input model of the fit, the mapper's
   * transfer function). Initialize() removes every ETF and clears the history
   * (it is what the pipeline does to an output before re-executing).
   * ShallowCopy and DeepCopy copy the ETFs and the feature space, not the history.
   */
  void Initialize() override;
  void ShallowCopy(vtkDataObject* source) override;
  void DeepCopy(vtkDataObject* source) override;
  /** Retrieve a set from an information object (pipeline use). */
  static vtkEllipsoidalGaussianTransferFunction* GetData(vtkInformation* info);
  /** Retrieve a set from an information vector (pipeline use). */
  static vtkEllipsoidalGaussianTransferFunction* GetData(vtkInformationVector* v, int i = 0);
  ///@}

  /**
   * The feature space the ETFs live in (never null). Edits of it count as
   * edits of the set (GetMTime includes it); it is saved in the JSON.
   */
  vtkETFFeatureSpace* GetFeatureSpace();
  /** Copy a feature-space description into this set's (not undoable). */
  void SetFeatureSpace(vtkETFFeatureSpace* space);
  /** The set's MTime, including its feature space's. */
  vtkMTimeType GetMTime() override;

  int GetNumberOfFunctions() const;

  ///@{
  /**
   * Add an ETF; each returns the new index. Covariances are given as
   * (Sigma00, Sigma01, Sigma11). Angles are in degrees from the first feature
   * axis to the major axis. Invalid input (non-finite, not positive definite)
   * is reported with vtkErrorMacro and returns -1.
   */
  int AddFunction(const double center[2], const double covariance[3], double peakOpacity,
    const double color[3]);
  int AddFunctionFromRadii(const double center[2], double majorRadius, double minorRadius,
    double angleDegrees, double peakOpacity, const double color[3]);
  int AddFunctionFromComponent(double weight, const double mean[2], const double covariance[3]);
  ///@}

  void RemoveFunction(int index);
  void RemoveAllFunctions();

  ///@{
  /**
   * Read access; an index out of range gives vtkErrorMacro and zeros. GetRadii
   * gives the standard deviations along the principal axes (major first),
   * GetAngle the major axis direction in degrees, in (-90, 90].
   */
  void GetCenter(int index, double center[2]) const;
  void GetCovariance(int index, double covariance[3]) const;
  void GetRadii(int index, double radii[2]) const;
  double GetAngle(int index) const;
  double GetPeakOpacity(int index) const;
  void GetColor(int index, double color[3]) const;
  bool GetVisibility(int index) const;
  bool GetLocked(int index) const;
  double GetWeight(int index) const;
  /** Optional names of the two feature axes (saved in the JSON); nullptr if unset. */
  const char* GetFeatureName(int axis) const;
  /** W with W^T W = Sigma^-1, row-major (W00, W01, W10, W11). */
  void GetWhitening(int index, double whitening[4]) const;
  ///@}

  ///@{
  /**
   * Edits. Each is one undoable step. Rotate turns the covariance about the
   * center (degrees, counter-clockwise); Scale multiplies the major and minor
   * radii (factors > 0); SetPeakOpacity clamps to [0, 1] (NaN is an error);
   * SetColor needs components in [0, 1]. Subdivide returns the index of the
   * second child (or -1).
   */
  void SetCenter(int index, double x, double y);
  void Translate(int index, double dx, double dy);
  void SetCovariance(int index, const double covariance[3]);
  void Rotate(int index, double angleDegrees);
  void Scale(int index, double majorFactor, double minorFactor);
  int Subdivide(int index);
  void SetColor(int index, double r, double g, double b);
  void SetPeakOpacity(int index, double opacity);
  void SetVisibility(int index, bool visible);
  void SetLocked(int index, bool locked);
  /** The paper's Eq. 9 colours for all ETFs; m keeps lightness off black. */
  void AssignAutomaticColors(int m = 1);
  /** Names of the two feature axes; both nullptr clears them. */
  void SetFeatureNames(const char* first, const char* second);
  ///@}

  ///@{
  /** Undo and redo of every edit above (and of Add/Remove/Load). */
  bool Undo();
  bool Redo();
  bool CanUndo() const;
  bool CanRedo() const;
  void ClearHistory();
  int GetNumberOfUndoSteps() const;
  static int GetMaximumHistory();
  ///@}

  ///@{
  /**
   * Evaluation at a feature point x: the extinction coefficient per unit
   * distance (sum over visible ETFs), the opacity of a unit-length segment at
   * constant x, and the extinction-weighted mean colour.
   */
  double EvaluateExtinction(const double x[2]) const;
  double EvaluateOpacity(const double x[2]) const;
  void EvaluateColor(const double x[2], double color[3]) const;
  ///@}

  ///@{
  /**
   * JSON with a versioned schema (see Documentation/etf-json-schema.md). On a
   * malformed document the set is left untouched and false is returned with
   * vtkErrorMacro.
   */
  std::string ToJSON() const;
  bool FromJSON(const std::string& text);
  bool Save(const char* fileName) const;
  bool Load(const char* fileName);
  ///@}

  /** Copy all ETFs (not the history) from another set as one undoable edit. */
  void CopyFunctions(vtkEllipsoidalGaussianTransferFunction* other);

#ifndef __VTK_WRAP__
  /** Replace all ETFs by a fitted mixture: colours automatic, opacity = weight. */
  void SetFromMixture(const etf::GaussianMixture& mixture);
  /** The ETFs as a mixture (all of them, hidden too; stored weights and locked
   * flags kept), for multi-round insertion. */
  etf::GaussianMixture ToMixture() const;
#endif

protected:
  vtkEllipsoidalGaussianTransferFunction();
  ~vtkEllipsoidalGaussianTransferFunction() override;

private:
  vtkEllipsoidalGaussianTransferFunction(const vtkEllipsoidalGaussianTransferFunction&) = delete;
  void operator=(const vtkEllipsoidalGaussianTransferFunction&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
