/**
 * @class   vtkGMMHistogramFilter
 * @brief   2D feature-space histogram of a volume and its greedy-EM Gaussian
 *          mixture, as a table and as an ETF set on the pipeline
 *
 * The one filter users apply: it computes the histogram with an internal
 * vtkETFFeatureHistogram (whose settings it exposes: feature space, bins,
 * ranges) and fits a Gaussian mixture to the histogram's weighted samples
 * (each non-empty bin's feature centroid weighted by its voxel count) by
 * greedy EM with covariance floor etf::BinCovarianceFloor(bin widths). The
 * histogram is recomputed only when the input or a histogram setting
 * changes; a change of a fit setting or of the input model refits only.
 *
 * Input port 0 (INPUT_DATA): vtkImageData with point data (see
 * vtkETFFeatureHistogram for the feature space, the limits on bins and
 * ranges, skipped and out-of-range voxels).
 * Input port 1 (INPUT_MODEL, optional): a vtkEllipsoidalGaussianTransferFunction,
 * the input model, as VTK's statistics filters take one. It is used in
 * MULTI_ROUND only (ONE_ROUND ignores it): the fit starts from its ETFs, its
 * locked ETFs are kept bit for bit (centre, covariance, weight, colour,
 * opacity, visibility) and greedy EM inserts new components around them.
 * Since the model is a pipeline input, Update() after any edit of it refits.
 * Its feature space must be compatible with the filter's
 * (vtkETFFeatureSpace::IsCompatible), or the execution fails with an error.
 *
 * Output port 0 (OUTPUT_HISTOGRAM): the histogram image (vtkETFFeatureHistogram
 * port 0: NumberOfBins[0] x NumberOfBins[1] x 1 in feature units, scalars
 * "Count").
 * Output port 1 (OUTPUT_COMPONENTS): vtkTable, one row per component, columns
 * Weight, Mean0, Mean1, Cov00, Cov01, Cov11 in feature units and
 * VoxelFraction (the fraction of the voxels whose bin the component wins by
 * posterior probability); its field data
 * say what produced it: "FeatureSpace" (vtkETFFeatureSpace::Describe),
 * "FeatureMode", "FeatureArrays" and "AxisLabels" (2 strings each),
 * "Weighting" ("VoxelCount" or "LogVoxelCount": the samples are bin
 * centroids weighted by their voxel counts or by log(1 + count)), "FittingMode", "BinWidths" (2), "UsedRange" (min0, max0,
 * min1, max1) and "MeanLogLikelihood".
 * Output port 2 (OUTPUT_MODEL): the fitted ETF set, a
 * vtkEllipsoidalGaussianTransferFunction (colours automatic, peak opacities
 * and hidden background from SuggestOpacities, except for locked ETFs of the
 * input model) carrying a copy of the
 * feature space with the arrays named and axis labels, e.g. "value
 * (density)" and "gradient magnitude (per world unit)". GetTransferFunction()
 * returns this output; connect it with GetOutputPort(2).
 *
 * The outputs are data, rewritten by every execution and only there. In
 * ONE_ROUND an execution (after any change of input or settings) therefore
 * regenerates the output set, and edits made to it are lost, as with any
 * VTK filter's output: edits meant to survive belong in the input model,
 * with the ETFs to keep locked, in MULTI_ROUND. (An edit of an output does not
 * make the filter re-execute.) Connecting port 2 back to this filter's own
 * port 1 is a pipeline loop: copy the set (DeepCopy) into a model instead.
 *
 * The number of components is at most GetComponentLimit() (64) per fit;
 * asking for more (or fewer than 1) is an error, not a clamp. More components
 * than non-empty bins are clamped to the number of non-empty bins with a
 * warning. Rendering: the GPU mapper (vtkEllipsoidalGaussianVolumeMapper)
 * renders at most its GetMaximumNumberOfFunctions() visible ETFs (16 at the
 * time of writing); its documentation says which are drawn beyond that. A fit
 * above that size is still a valid set (for the CPU reference, for editing,
 * or after hiding some ETFs).
 *
 * Bad input gives vtkErrorMacro (errors of the internal histogram are
 * reported by this filter) and empty outputs on every port.
 */
#ifndef vtkGMMHistogramFilter_h
#define vtkGMMHistogramFilter_h

#include "vtkETFFeatureSpace.h" // For the feature-mode values
#include "vtkImageAlgorithm.h"
#include "vtketfFiltersMixtureModule.h" // For export macro (named after LIBRARY_NAME)

#include <memory> // For std::unique_ptr

class vtkAlgorithmOutput;
class vtkETFFeatureHistogram;
class vtkEllipsoidalGaussianTransferFunction;
class vtkTable;
namespace etf
{
struct WeightedSamples;
}

class VTKETFFILTERSMIXTURE_EXPORT vtkGMMHistogramFilter : public vtkImageAlgorithm
{
public:
  /** Create a filter: 256 x 256 bins, up to 6 components, ONE_ROUND. */
  static vtkGMMHistogramFilter* New();
  vtkTypeMacro(vtkGMMHistogramFilter, vtkImageAlgorithm);
  /** Print the settings, the counts of the last execution and the histogram's settings. */
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The feature modes are those of vtkETFFeatureSpace (same values, same meaning). */
  enum FeatureModes
  {
    VALUE_GRADIENT_MAGNITUDE = vtkETFFeatureSpace::VALUE_GRADIENT_MAGNITUDE,
    TWO_FIELDS = vtkETFFeatureSpace::TWO_FIELDS
  };
  enum FittingModes
  {
    ONE_ROUND = 0,
    MULTI_ROUND = 1
  };
  enum ComponentCountCriteria
  {
    FIXED = 0,
    BIC = 1,
    LIKELIHOOD_GAIN = 2
  };
  enum BinWeightings
  {
    COUNTS = 0,
    LOG_COUNTS = 1
  };
  enum InputPorts
  {
    INPUT_DATA = 0,
    INPUT_MODEL = 1
  };
  enum OutputPorts
  {
    OUTPUT_HISTOGRAM = 0,
    OUTPUT_COMPONENTS = 1,
    OUTPUT_MODEL = 2
  };

  /**
   * The feature space to histogram and fit in (never null; edits of it count
   * as edits of the filter). The convenience setters below write into it.
   */
  vtkETFFeatureSpace* GetFeatureSpace();
  /** Copy a feature-space description into GetFeatureSpace(). */
  void SetFeatureSpace(vtkETFFeatureSpace* space);
  /** GetFeatureSpace()->SetMode: VALUE_GRADIENT_MAGNITUDE or TWO_FIELDS. */
  void SetFeatureMode(int mode) VTK_EXPECTS(0 <= mode && mode <= 1);
  /** GetFeatureSpace()->GetMode(). Initial value VALUE_GRADIENT_MAGNITUDE. */
  int GetFeatureMode();
  /** Set the feature mode to VALUE_GRADIENT_MAGNITUDE. */
  void SetFeatureModeToValueGradientMagnitude() { this->SetFeatureMode(VALUE_GRADIENT_MAGNITUDE); }
  /** Set the feature mode to TWO_FIELDS. */
  void SetFeatureModeToTwoFields() { this->SetFeatureMode(TWO_FIELDS); }
  /**
   * VALUE_GRADIENT_MAGNITUDE: the component of the value array (the feature
   * space's component of axis 0). Initial value 0.
   */
  void SetValueComponent(int component);
  /** The component of the value array. */
  int GetValueComponent();
  /**
   * The point-data array and component of feature axis 0 or 1 (the feature
   * space's). Component -1 is the magnitude of the tuple (TWO_FIELDS only).
   * In VALUE_GRADIENT_MAGNITUDE a name for axis 0 replaces the array of
   * SetInputArrayToProcess(0, ...); initially none is set.
   */
  void SetFeatureArray(int axis, const char* name, int component) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The array name of a feature axis ("" when unset). */
  const char* GetFeatureArrayName(int axis) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The component of a feature axis. */
  int GetFeatureArrayComponent(int axis) VTK_EXPECTS(0 <= axis && axis < 2);

  /**
   * Bins per feature axis, within vtkETFFeatureHistogram's limits (65536 per
   * axis, 4,194,304 in all; checked at execution). Initial value 256 x 256.
   */
  void SetNumberOfBins(int n0, int n1);
  /** Bins per feature axis, as a pair. */
  void SetNumberOfBins(const int bins[2]);
  /** Bins per feature axis, as (n0, n1). */
  int* GetNumberOfBins() VTK_SIZEHINT(2);
  /** Bins per feature axis, copied into bins. */
  void GetNumberOfBins(int bins[2]);
  /** Whether axis takes its range from the data (initially on for both). */
  void SetAutomaticRange(int axis, bool automatic) VTK_EXPECTS(0 <= axis && axis < 2);
  /** Whether axis takes its range from the data. */
  bool GetAutomaticRange(int axis) VTK_EXPECTS(0 <= axis && axis < 2);
  /** A fixed range for axis (finite, min < max); turns its AutomaticRange off. */
  void SetRange(int axis, double minimum, double maximum) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The fixed range of axis, as (min, max). */
  double* GetRange(int axis) VTK_SIZEHINT(2) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The fixed range of axis, copied into range. */
  void GetRange(int axis, double range[2]) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The range axis had at the last execution, as (min, max). */
  double* GetUsedRange(int axis) VTK_SIZEHINT(2) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The range axis had at the last execution, copied into range. */
  void GetUsedRange(int axis, double range[2]) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The bin widths of the last execution, as (w0, w1). */
  double* GetBinWidths() VTK_SIZEHINT(2);
  /** The bin widths of the last execution, copied into widths. */
  void GetBinWidths(double widths[2]);

  /** The most components one fit may have: 64. */
  static int GetComponentLimit();
  /**
   * The number of components of a one-round fit (with FIXED), or its upper
   * bound (BIC, LIKELIHOOD_GAIN), and the size a multi-round fit grows to.
   * 1..GetComponentLimit(); anything else is an error and leaves the value
   * unchanged. Initial value 6.
   */
  void SetMaximumNumberOfComponents(int k) VTK_EXPECTS(1 <= k && k <= 64);
  /** The maximum number of components. */
  vtkGetMacro(MaximumNumberOfComponents, int);
  /** When greedy EM stops inserting: FIXED, BIC or LIKELIHOOD_GAIN (initial value); else an error. */
  void SetComponentCountCriterion(int criterion) VTK_EXPECTS(0 <= criterion && criterion <= 2);
  /** When greedy EM stops inserting: FIXED, BIC or LIKELIHOOD_GAIN. */
  vtkGetMacro(ComponentCountCriterion, int);
  /** Insert exactly MaximumNumberOfComponents components (or the number to insert). */
  void SetComponentCountCriterionToFixed() { this->SetComponentCountCriterion(FIXED); }
  /** Stop when the BIC of the samples stops falling. */
  void SetComponentCountCriterionToBIC() { this->SetComponentCountCriterion(BIC); }
  /** Stop when the mean log-likelihood gains less than MinimumLikelihoodGain. */
  void SetComponentCountCriterionToLikelihoodGain() { this->SetComponentCountCriterion(LIKELIHOOD_GAIN); }
  /** Nats per unit weight below which LIKELIHOOD_GAIN stops inserting. Initial value 0.02. */
  vtkSetMacro(MinimumLikelihoodGain, double);
  /** Nats per unit weight below which LIKELIHOOD_GAIN stops inserting. */
  vtkGetMacro(MinimumLikelihoodGain, double);
  /** ONE_ROUND (initial value) fits from scratch; MULTI_ROUND grows the input model; else an error. */
  void SetFittingMode(int mode) VTK_EXPECTS(0 <= mode && mode <= 1);
  /** ONE_ROUND or MULTI_ROUND. */
  vtkGetMacro(FittingMode, int);
  /** Fit from scratch at every execution (the input model is ignored). */
  void SetFittingModeToOneRound() { this->SetFittingMode(ONE_ROUND); }
  /** Grow the input model (locked ETFs kept) at every execution. */
  void SetFittingModeToMultiRound() { this->SetFittingMode(MULTI_ROUND); }
  /** Seed of greedy EM's candidate sampling (fits are reproducible). Initial value 1. */
  vtkSetMacro(Seed, unsigned int);
  /** Seed of greedy EM's candidate sampling. */
  vtkGetMacro(Seed, unsigned int);
  /**
   * MULTI_ROUND: 0 (initial value) grows the input model to
   * MaximumNumberOfComponents under ComponentCountCriterion (or only refits
   * its unlocked ETFs when it has that many already); n > 0 inserts exactly
   * n components into it whatever the criterion (fewer, with a warning, when
   * the bins or GetComponentLimit() leave no room). 0..GetComponentLimit().
   */
  void SetNumberOfComponentsToInsert(int n) VTK_EXPECTS(0 <= n && n <= 64);
  /** The number of components a multi-round execution inserts (0: grow by criterion). */
  vtkGetMacro(NumberOfComponentsToInsert, int);
  /**
   * Convenience for editing: SetFittingModeToMultiRound(),
   * SetNumberOfComponentsToInsert(n), Update(); the input model (none: an
   * empty one) stays as it is and the output set holds it plus the new
   * components. Returns how many were inserted (0 when the update failed).
   */
  int InsertComponents(int n) VTK_EXPECTS(1 <= n && n <= 64);

  /**
   * How a non-empty bin weighs in the fit: LOG_COUNTS (initial value),
   * log(1 + its voxel count), so the mixture models the log histogram the
   * plot shows and a material's influence follows its extent in feature space
   * rather than its voxel count (air around the object barely matters); or
   * COUNTS, its voxel count: the paper's per-voxel likelihood (Eq. 4), which
   * spends most components on air and its noise. Documentation/suggestions.md
   * gives the measurements behind the default. Anything else is an error.
   */
  void SetBinWeighting(int weighting) VTK_EXPECTS(0 <= weighting && weighting <= 1);
  /** How a non-empty bin weighs in the fit (COUNTS or LOG_COUNTS). */
  vtkGetMacro(BinWeighting, int);
  /** Weigh each bin by its voxel count (the paper). */
  void SetBinWeightingToCounts() { this->SetBinWeighting(COUNTS); }
  /** Weigh each bin by log(1 + voxel count) (the initial setting). */
  void SetBinWeightingToLogCounts() { this->SetBinWeighting(LOG_COUNTS); }
  /** "VoxelCount" or "LogVoxelCount": what the table's "Weighting" field says. */
  const char* GetBinWeightingAsString();

  /**
   * On (initial value): the output set's peak opacities and hidden flags come
   * from the automatic rule of Core/OpacitySuggestion.h (Documentation/
   * suggestions.md): ETFs that would fog a ray through the background start
   * hidden, the visible ones together leave at most 5% opacity on it, and the
   * mixture weights play no part. Off: peak opacity = weight and every ETF
   * visible (the paper). Locked ETFs of an input model keep their own.
   */
  vtkSetMacro(SuggestOpacities, bool);
  /** Whether the automatic opacity and background rule is applied. */
  vtkGetMacro(SuggestOpacities, bool);
  /** Apply the automatic opacity and background rule (the initial setting). */
  void SuggestOpacitiesOn() { this->SetSuggestOpacities(true); }
  /** Peak opacity = weight, every ETF visible. */
  void SuggestOpacitiesOff() { this->SetSuggestOpacities(false); }
  /**
   * The vtkVolumeProperty ScalarOpacityUnitDistance the suggested peak
   * opacities are meant for (> 0). Initial value 1.
   */
  void SetOpacityUnitDistance(double distance);
  /** The opacity unit distance the suggested peak opacities are meant for. */
  vtkGetMacro(OpacityUnitDistance, double);
  /**
   * Opacity the visible ETFs leave on the test ray through the background at
   * the last execution (<= 0.05 with SuggestOpacities on; 0 before any fit).
   */
  vtkGetMacro(BackgroundRayOpacity, double);

  /** Off: the histogram only, ports 1 and 2 empty. Initial value on. */
  vtkSetMacro(FitMixture, bool);
  /** Whether the mixture is fitted. */
  vtkGetMacro(FitMixture, bool);
  /** Fit the mixture (the initial setting). */
  void FitMixtureOn() { this->SetFitMixture(true); }
  /** Compute the histogram only. */
  void FitMixtureOff() { this->SetFitMixture(false); }

  /** Set the input model (port 1) to a data object; nullptr removes it. */
  void SetInputModel(vtkEllipsoidalGaussianTransferFunction* model);
  /** Connect the input model (port 1) to an algorithm's output; nullptr removes it. */
  void SetInputModelConnection(vtkAlgorithmOutput* output);
  /** The input model (nullptr when none is connected). */
  vtkEllipsoidalGaussianTransferFunction* GetInputModel();

  /** The fitted ETF set: the data object of output port 2 (owned by the pipeline). */
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();
  /** The component table: the data object of output port 1. */
  vtkTable* GetTableOutput();

  /** Voxels skipped at the last execution (a feature not finite). */
  vtkIdType GetNumberOfSkippedVoxels();
  /** Valid voxels outside a user range at the last execution. */
  vtkIdType GetNumberOfOutOfRangeVoxels();
  /** Non-empty bins (the fitted samples) at the last execution. */
  vtkIdType GetNumberOfNonEmptyBins();
  /**
   * Mean log-likelihood per voxel of the fitted mixture (on the bin
   * centroids weighted by their voxel counts, whatever the BinWeighting, so
   * that fits with either weighting compare).
   */
  vtkGetMacro(MeanLogLikelihood, double);

  /** Includes the feature space's MTime. */
  vtkMTimeType GetMTime() override;

#ifndef __VTK_WRAP__
  /**
   * The samples the mixture is fitted to (one per non-empty bin: its voxels'
   * feature centroid, weighted by its count) from the last execution; for
   * benchmarks and for fitting outside the pipeline.
   */
  const etf::WeightedSamples& GetHistogramSamples() const;
#endif

protected:
  vtkGMMHistogramFilter();
  ~vtkGMMHistogramFilter() override;

  /**
   * For a distributed subclass (vtkPGMMHistogramFilter): replaces the
   * internal histogram filter with a subclass of vtkETFFeatureHistogram
   * (e.g. one that reduces over MPI ranks); the current histogram settings
   * (feature space, bins, ranges) are copied into it. Null is ignored.
   */
  void SetHistogramFilter(vtkETFFeatureHistogram* histogram);
  /** The internal histogram filter (never null). */
  vtkETFFeatureHistogram* GetHistogramFilter();

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  virtual int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MaximumNumberOfComponents = 6;
  int ComponentCountCriterion = LIKELIHOOD_GAIN;
  double MinimumLikelihoodGain = 0.02;
  int FittingMode = ONE_ROUND;
  unsigned int Seed = 1;
  int NumberOfComponentsToInsert = 0;
  bool FitMixture = true;
  int BinWeighting = LOG_COUNTS;
  bool SuggestOpacities = true;
  double OpacityUnitDistance = 1.0;
  double BackgroundRayOpacity = 0.0;
  double MeanLogLikelihood = 0.0;

private:
  vtkGMMHistogramFilter(const vtkGMMHistogramFilter&) = delete;
  void operator=(const vtkGMMHistogramFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
