/**
 * @class   vtkGMMHistogramFilter
 * @brief   2D feature-space histogram of a volume and its greedy-EM Gaussian mixture
 *
 * Input: vtkImageData with point data. The feature space is, by default,
 * (scalar value, gradient magnitude): the value is the voxel value in data
 * units (array from SetInputArrayToProcess(0, ...), active scalars by default,
 * component ValueComponent) and the gradient is taken by central differences
 * in world units with indices clamped to the extent (the exact definition is
 * in Core/FeatureSpace.h and Documentation/feature-space.md; the renderer uses
 * the same). In TwoFields mode the two axes are any two point-data arrays or
 * array components (SetFeatureArray(axis, name, component), component -1 for
 * the magnitude).
 *
 * Output port 0: the histogram as vtkImageData NumberOfBins[0] x
 * NumberOfBins[1] x 1 in feature units (origin = range min + half a bin,
 * spacing = bin width), point scalars "Count" (vtkDoubleArray).
 * Output port 1: vtkTable, one row per mixture component, columns Weight,
 * Mean0, Mean1, Cov00, Cov01, Cov11 in feature units.
 * GetTransferFunction(): the fitted set of ETFs, owned by the filter.
 *
 * The mixture is fitted by greedy EM on the non-empty bins (the centroid of
 * each bin's voxel features, weighted by its count) with covariance floor etf::BinCovarianceFloor(bin widths).
 *
 * Invalid voxels (a non-finite value, or a non-finite neighbour read by the
 * gradient) are skipped and counted (GetNumberOfSkippedVoxels). Voxels outside
 * a user range are counted in GetNumberOfOutOfRangeVoxels.
 *
 * Bad input (no array, wrong name, empty extent, a single voxel, no valid
 * voxel) gives vtkErrorMacro, empty outputs on both ports and an untouched
 * transfer function. A constant feature axis is not an error: its range is
 * widened to [v - 0.5, v + 0.5]. More components than non-empty bins are
 * clamped to the number of non-empty bins with a warning.
 */
#ifndef vtkGMMHistogramFilter_h
#define vtkGMMHistogramFilter_h

#include "vtketfFiltersMixtureModule.h" // For export macro (named after LIBRARY_NAME)
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For the owned transfer function

#include <memory> // For std::unique_ptr
#include <string> // For the feature array names

class vtkEllipsoidalGaussianTransferFunction;
class vtkTable;
namespace etf
{
struct WeightedSamples;
}

class VTKETFFILTERSMIXTURE_EXPORT vtkGMMHistogramFilter : public vtkImageAlgorithm
{
public:
  static vtkGMMHistogramFilter* New();
  vtkTypeMacro(vtkGMMHistogramFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FeatureModes
  {
    VALUE_GRADIENT_MAGNITUDE = 0,
    TWO_FIELDS = 1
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

  ///@{
  /** Feature space. Initial value VALUE_GRADIENT_MAGNITUDE. */
  vtkSetClampMacro(FeatureMode, int, VALUE_GRADIENT_MAGNITUDE, TWO_FIELDS);
  vtkGetMacro(FeatureMode, int);
  void SetFeatureModeToValueGradientMagnitude() { this->SetFeatureMode(VALUE_GRADIENT_MAGNITUDE); }
  void SetFeatureModeToTwoFields() { this->SetFeatureMode(TWO_FIELDS); }
  ///@}

  ///@{
  /** Component of the value array used in VALUE_GRADIENT_MAGNITUDE mode. Initial value 0. */
  vtkSetMacro(ValueComponent, int);
  vtkGetMacro(ValueComponent, int);
  ///@}

  ///@{
  /**
   * TWO_FIELDS mode: the point-data array and component of feature axis 0 or
   * 1. A component of -1 uses the magnitude of the tuple. Initially unset.
   */
  void SetFeatureArray(int axis, const char* name, int component);
  const char* GetFeatureArrayName(int axis) const;
  int GetFeatureArrayComponent(int axis) const;
  ///@}

  ///@{
  /** Number of bins per feature axis. Initial value 256 x 256. */
  vtkSetVector2Macro(NumberOfBins, int);
  vtkGetVector2Macro(NumberOfBins, int);
  ///@}

  ///@{
  /**
   * Range per axis. AutomaticRange (initially on for both axes) uses the data
   * range of the valid voxels; SetRange(axis, min, max) turns it off for that
   * axis. GetUsedRange gives the range of the last execution.
   */
  void SetAutomaticRange(int axis, bool automatic);
  bool GetAutomaticRange(int axis) const;
  void SetRange(int axis, double minimum, double maximum);
  void GetRange(int axis, double range[2]) const;
  void GetUsedRange(int axis, double range[2]) const;
  ///@}

  ///@{
  /** Greedy EM settings. Initial values 6, LIKELIHOOD_GAIN, 0.02, ONE_ROUND, 1. */
  vtkSetClampMacro(MaximumNumberOfComponents, int, 1, 64);
  vtkGetMacro(MaximumNumberOfComponents, int);
  vtkSetClampMacro(ComponentCountCriterion, int, FIXED, LIKELIHOOD_GAIN);
  vtkGetMacro(ComponentCountCriterion, int);
  void SetComponentCountCriterionToFixed() { this->SetComponentCountCriterion(FIXED); }
  void SetComponentCountCriterionToBIC() { this->SetComponentCountCriterion(BIC); }
  void SetComponentCountCriterionToLikelihoodGain()
  {
    this->SetComponentCountCriterion(LIKELIHOOD_GAIN);
  }
  /** Nats per unit weight below which LIKELIHOOD_GAIN stops inserting. */
  vtkSetMacro(MinimumLikelihoodGain, double);
  vtkGetMacro(MinimumLikelihoodGain, double);
  vtkSetClampMacro(FittingMode, int, ONE_ROUND, MULTI_ROUND);
  vtkGetMacro(FittingMode, int);
  void SetFittingModeToOneRound() { this->SetFittingMode(ONE_ROUND); }
  void SetFittingModeToMultiRound() { this->SetFittingMode(MULTI_ROUND); }
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Off: compute the histogram only (port 1 empty, transfer function
   * untouched, InsertComponents still works on the histogram). Initial value on.
   */
  vtkSetMacro(FitMixture, bool);
  vtkGetMacro(FitMixture, bool);
  vtkBooleanMacro(FitMixture, bool);
  ///@}

  /** The fitted ETFs; owned by the filter, replaced or extended by RequestData. */
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();

  /**
   * Insert n components into the current (possibly user-edited) transfer
   * function with greedy EM on the cached histogram, without re-executing the
   * pipeline. Locked ETFs are kept exactly. Returns the number inserted (0 and
   * vtkErrorMacro when there is no histogram yet).
   */
  int InsertComponents(int n);

  /** The mixture table of port 1. */
  vtkTable* GetTableOutput();

  ///@{
  /** Counts from the last execution. */
  vtkGetMacro(NumberOfSkippedVoxels, vtkIdType);
  vtkGetMacro(NumberOfOutOfRangeVoxels, vtkIdType);
  vtkGetMacro(NumberOfNonEmptyBins, vtkIdType);
  /** Mean log-likelihood per unit weight of the fitted mixture on the bins. */
  vtkGetMacro(MeanLogLikelihood, double);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The samples the mixture is fitted to (one per non-empty bin: its voxels'
   * feature centroid, weighted by its count) and their bin widths, from the
   * last execution; for benchmarks and for fitting outside the pipeline.
   */
  const etf::WeightedSamples& GetHistogramSamples() const;
  void GetBinWidths(double widths[2]) const;
#endif

protected:
  vtkGMMHistogramFilter();
  ~vtkGMMHistogramFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int FeatureMode = VALUE_GRADIENT_MAGNITUDE;
  int ValueComponent = 0;
  std::string FeatureArrayNames[2];
  int FeatureArrayComponents[2] = { 0, 0 };
  int NumberOfBins[2] = { 256, 256 };
  bool AutomaticRange[2] = { true, true };
  double Range[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  double UsedRange[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  int MaximumNumberOfComponents = 6;
  int ComponentCountCriterion = LIKELIHOOD_GAIN;
  double MinimumLikelihoodGain = 0.02;
  int FittingMode = ONE_ROUND;
  unsigned int Seed = 1;
  bool FitMixture = true;
  vtkIdType NumberOfSkippedVoxels = 0;
  vtkIdType NumberOfOutOfRangeVoxels = 0;
  vtkIdType NumberOfNonEmptyBins = 0;
  double MeanLogLikelihood = 0.0;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> TransferFunction;

private:
  vtkGMMHistogramFilter(const vtkGMMHistogramFilter&) = delete;
  void operator=(const vtkGMMHistogramFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
