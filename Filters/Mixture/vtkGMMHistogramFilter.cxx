#include "vtkGMMHistogramFilter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include "ExpectationMaximization.h"
#include "FeatureSpace.h"
#include "GaussianMixture.h"
#include "GreedyMixtureFitter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkGMMHistogramFilter);

struct vtkGMMHistogramFilter::Internals
{
  // The histogram of the last execution as EM samples, kept for
  // InsertComponents (multi-round editing without a pipeline update).
  bool HasHistogram = false;
  etf::WeightedSamples Samples;
  Eigen::VectorXd BinWidths = Eigen::VectorXd::Ones(2);
};

namespace
{
//------------------------------------------------------------------------------
// Feature sources: Features(i, j, k, f) writes the two features of voxel
// (i,j,k) and returns false when the voxel is invalid (non-finite).

// (value, gradient magnitude) read straight from a strided array.
template <typename T>
struct ValueGradientSource
{
  const T* Base;
  std::int64_t Strides[3];
  int Dims[3];
  double Factors[3];

  template <typename Visit>
  void VisitRow(int j, int k, Visit&& visit) const
  {
    etf::ForEachVoxelInRow(this->Base, this->Strides, this->Dims, this->Factors, j, k, visit);
  }
};

// Any two arrays / components (or tuple magnitudes); datasets in this mode are
// small, so the virtual GetComponent is good enough.
struct TwoFieldSource
{
  vtkDataArray* Arrays[2];
  int Components[2];
  int Dims[3];

  static double FeatureOf(vtkDataArray* array, int component, vtkIdType id)
  {
    if (component >= 0)
    {
      return array->GetComponent(id, component);
    }
    double sum = 0.0;
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      const double v = array->GetComponent(id, c);
      sum += v * v;
    }
    return std::sqrt(sum);
  }

  bool Features(int i, int j, int k, double f[2]) const
  {
    const vtkIdType id = i + static_cast<vtkIdType>(this->Dims[0]) * (j + static_cast<vtkIdType>(this->Dims[1]) * k);
    f[0] = FeatureOf(this->Arrays[0], this->Components[0], id);
    f[1] = FeatureOf(this->Arrays[1], this->Components[1], id);
    return std::isfinite(f[0]) && std::isfinite(f[1]);
  }

  template <typename Visit>
  void VisitRow(int j, int k, Visit&& visit) const
  {
    double f[2];
    for (int i = 0; i < this->Dims[0]; ++i)
    {
      const bool valid = this->Features(i, j, k, f);
      visit(f[0], f[1], valid);
    }
  }
};

//------------------------------------------------------------------------------
// Pass 1: the range of each feature over valid voxels, split over z-slabs.
struct LocalRange
{
  double Min[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  double Max[2] = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
};

template <typename Source>
struct RangeFunctor
{
  const Source& Src;
  vtkSMPThreadLocal<LocalRange> Local;
  LocalRange Result;

  explicit RangeFunctor(const Source& src)
    : Src(src)
  {
  }
  void Initialize() {}
  void operator()(vtkIdType kBegin, vtkIdType kEnd)
  {
    LocalRange& r = this->Local.Local();
    double lo0 = r.Min[0], hi0 = r.Max[0], lo1 = r.Min[1], hi1 = r.Max[1];
    for (int k = static_cast<int>(kBegin); k < static_cast<int>(kEnd); ++k)
    {
      for (int j = 0; j < this->Src.Dims[1]; ++j)
      {
        this->Src.VisitRow(j, k, [&](double f0, double f1, bool valid) {
          if (valid)
          {
            lo0 = std::min(lo0, f0);
            hi0 = std::max(hi0, f0);
            lo1 = std::min(lo1, f1);
            hi1 = std::max(hi1, f1);
          }
        });
      }
    }
    r.Min[0] = lo0;
    r.Max[0] = hi0;
    r.Min[1] = lo1;
    r.Max[1] = hi1;
  }
  void Reduce()
  {
    for (const LocalRange& r : this->Local)
    {
      for (int a = 0; a < 2; ++a)
      {
        this->Result.Min[a] = std::min(this->Result.Min[a], r.Min[a]);
        this->Result.Max[a] = std::max(this->Result.Max[a], r.Max[a]);
      }
    }
  }
};

//------------------------------------------------------------------------------
// Pass 2: one partial histogram per thread, merged in Reduce.
struct LocalHistogram
{
  std::vector<vtkIdType> Counts;
  // Per bin, the sums of the two features of the voxels that fell in it: the
  // mixture is fitted to bin centroids, not bin centres, so a point mass such
  // as the Engine's air at exactly (0, 0) is not moved half a bin away.
  std::vector<double> FeatureSums;
  vtkIdType Skipped = 0;
  vtkIdType OutOfRange = 0;
};

template <typename Source>
struct HistogramFunctor
{
  const Source& Src;
  int Bins[2];
  double Range[2][2];
  double BinsPerUnit[2];
  vtkSMPThreadLocal<LocalHistogram> Local;
  LocalHistogram Result;

  HistogramFunctor(const Source& src, const int bins[2], const double range[2][2])
    : Src(src)
  {
    for (int a = 0; a < 2; ++a)
    {
      this->Bins[a] = bins[a];
      this->Range[a][0] = range[a][0];
      this->Range[a][1] = range[a][1];
      this->BinsPerUnit[a] = bins[a] / (range[a][1] - range[a][0]);
    }
  }
  void Initialize()
  {
    const std::size_t bins = static_cast<std::size_t>(this->Bins[0]) * this->Bins[1];
    this->Local.Local().Counts.assign(bins, 0);
    this->Local.Local().FeatureSums.assign(2 * bins, 0.0);
  }
  void operator()(vtkIdType kBegin, vtkIdType kEnd)
  {
    LocalHistogram& h = this->Local.Local();
    vtkIdType* counts = h.Counts.data();
    double* sums = h.FeatureSums.data();
    vtkIdType skipped = 0, outOfRange = 0;
    const double min0 = this->Range[0][0], max0 = this->Range[0][1], scale0 = this->BinsPerUnit[0];
    const double min1 = this->Range[1][0], max1 = this->Range[1][1], scale1 = this->BinsPerUnit[1];
    const int n0 = this->Bins[0], n1 = this->Bins[1];
    for (int k = static_cast<int>(kBegin); k < static_cast<int>(kEnd); ++k)
    {
      for (int j = 0; j < this->Src.Dims[1]; ++j)
      {
        this->Src.VisitRow(j, k, [&](double f0, double f1, bool valid) {
          if (!valid)
          {
            ++skipped;
            return;
          }
          const int b0 = etf::BinIndex(f0, min0, max0, scale0, n0);
          const int b1 = etf::BinIndex(f1, min1, max1, scale1, n1);
          if (b0 < 0 || b1 < 0)
          {
            ++outOfRange;
            return;
          }
          const std::size_t b = b0 + static_cast<std::size_t>(n0) * b1;
          ++counts[b];
          sums[2 * b] += f0;
          sums[2 * b + 1] += f1;
        });
      }
    }
    h.Skipped += skipped;
    h.OutOfRange += outOfRange;
  }
  void Reduce()
  {
    const std::size_t bins = static_cast<std::size_t>(this->Bins[0]) * this->Bins[1];
    this->Result.Counts.assign(bins, 0);
    this->Result.FeatureSums.assign(2 * bins, 0.0);
    for (const LocalHistogram& h : this->Local)
    {
      for (std::size_t b = 0; b < h.Counts.size(); ++b)
      {
        this->Result.Counts[b] += h.Counts[b];
      }
      for (std::size_t b = 0; b < h.FeatureSums.size(); ++b)
      {
        this->Result.FeatureSums[b] += h.FeatureSums[b];
      }
      this->Result.Skipped += h.Skipped;
      this->Result.OutOfRange += h.OutOfRange;
    }
  }
};

// Everything a histogram execution produces.
struct HistogramResult
{
  bool AnyValid = false;
  double Range[2][2];
  LocalHistogram Histogram;
};

// Widen a degenerate axis (a constant feature) so the bins have a width.
void WidenDegenerateRange(double range[2])
{
  if (!(range[1] > range[0]))
  {
    const double v = range[0];
    range[0] = v - 0.5;
    range[1] = v + 0.5;
  }
}

template <typename Source>
HistogramResult ComputeHistogram(const Source& src, const int bins[2], const double userRange[2][2],
  const bool automatic[2])
{
  HistogramResult result;
  for (int a = 0; a < 2; ++a)
  {
    result.Range[a][0] = userRange[a][0];
    result.Range[a][1] = userRange[a][1];
  }
  // Grain: a few slabs per thread keeps the load balanced.
  const vtkIdType nz = src.Dims[2];
  const vtkIdType grain = std::max<vtkIdType>(1, nz / 32);
  if (automatic[0] || automatic[1])
  {
    RangeFunctor<Source> rangeFunctor(src);
    vtkSMPTools::For(0, nz, grain, rangeFunctor);
    if (!(rangeFunctor.Result.Min[0] <= rangeFunctor.Result.Max[0]))
    {
      // No valid voxel at all: every voxel was skipped.
      result.Histogram.Skipped = nz * src.Dims[0] * src.Dims[1];
      return result;
    }
    for (int a = 0; a < 2; ++a)
    {
      if (automatic[a])
      {
        result.Range[a][0] = rangeFunctor.Result.Min[a];
        result.Range[a][1] = rangeFunctor.Result.Max[a];
      }
    }
  }
  WidenDegenerateRange(result.Range[0]);
  WidenDegenerateRange(result.Range[1]);
  HistogramFunctor<Source> histogramFunctor(src, bins, result.Range);
  vtkSMPTools::For(0, nz, grain, histogramFunctor);
  result.Histogram = std::move(histogramFunctor.Result);
  for (vtkIdType c : result.Histogram.Counts)
  {
    if (c > 0)
    {
      result.AnyValid = true;
      break;
    }
  }
  return result;
}

template <typename T>
HistogramResult ComputeValueGradientHistogram(const T* data, int numberOfComponents, int component,
  const int dims[3], const double spacing[3], const int bins[2], const double userRange[2][2],
  const bool automatic[2])
{
  ValueGradientSource<T> src;
  src.Base = data + component;
  src.Strides[0] = numberOfComponents;
  src.Strides[1] = static_cast<std::int64_t>(numberOfComponents) * dims[0];
  src.Strides[2] = src.Strides[1] * dims[1];
  std::copy(dims, dims + 3, src.Dims);
  etf::CentralDifferenceFactors(spacing, src.Factors);
  return ComputeHistogram(src, bins, userRange, automatic);
}

//------------------------------------------------------------------------------
etf::ComponentCountCriterion ToCoreCriterion(int criterion)
{
  switch (criterion)
  {
    case vtkGMMHistogramFilter::FIXED:
      return etf::ComponentCountCriterion::Fixed;
    case vtkGMMHistogramFilter::BIC:
      return etf::ComponentCountCriterion::BIC;
    default:
      return etf::ComponentCountCriterion::LikelihoodGain;
  }
}

double BayesianInformationCriterion(const etf::GaussianMixture& mixture, const etf::WeightedSamples& samples)
{
  const double n = samples.TotalWeight();
  return -2.0 * n * mixture.MeanLogLikelihood(samples) + mixture.FreeParameterCount() * std::log(n);
}

// Multi-round acceptance of one inserted component under the criterion.
bool AcceptInsertion(int criterion, double minimumGain, const etf::GaussianMixture& before,
  const etf::GaussianMixture& after, const etf::WeightedSamples& samples)
{
  switch (criterion)
  {
    case vtkGMMHistogramFilter::FIXED:
      return true;
    case vtkGMMHistogramFilter::BIC:
      return BayesianInformationCriterion(after, samples) < BayesianInformationCriterion(before, samples);
    default:
      return after.MeanLogLikelihood(samples) - before.MeanLogLikelihood(samples) >= minimumGain;
  }
}

void FillMixtureTable(vtkTable* table, const etf::GaussianMixture& mixture)
{
  table->Initialize();
  const char* names[6] = { "Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11" };
  vtkNew<vtkDoubleArray> columns[6];
  for (int c = 0; c < 6; ++c)
  {
    columns[c]->SetName(names[c]);
    columns[c]->SetNumberOfTuples(static_cast<vtkIdType>(mixture.Size()));
  }
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    const etf::GaussianComponent& g = mixture[j];
    const double row[6] = { g.Weight, g.Mean(0), g.Mean(1), g.Covariance(0, 0), g.Covariance(0, 1),
      g.Covariance(1, 1) };
    for (int c = 0; c < 6; ++c)
    {
      columns[c]->SetValue(static_cast<vtkIdType>(j), row[c]);
    }
  }
  for (int c = 0; c < 6; ++c)
  {
    table->AddColumn(columns[c]);
  }
}

// The user's edits of a locked ETF, restored after the set is rebuilt.
struct LockedEdits
{
  double Center[2];
  double Covariance[3];
  double Color[3];
  double PeakOpacity;
  bool Visible;
};

std::vector<LockedEdits> SaveLockedEdits(vtkEllipsoidalGaussianTransferFunction* tf)
{
  std::vector<LockedEdits> saved;
  for (int j = 0; j < tf->GetNumberOfFunctions(); ++j)
  {
    if (!tf->GetLocked(j))
    {
      continue;
    }
    LockedEdits e;
    tf->GetCenter(j, e.Center);
    tf->GetCovariance(j, e.Covariance);
    tf->GetColor(j, e.Color);
    e.PeakOpacity = tf->GetPeakOpacity(j);
    e.Visible = tf->GetVisibility(j);
    saved.push_back(e);
  }
  return saved;
}

bool SameGaussian(const LockedEdits& e, const etf::GaussianComponent& g)
{
  return e.Center[0] == g.Mean(0) && e.Center[1] == g.Mean(1) && e.Covariance[0] == g.Covariance(0, 0) &&
    e.Covariance[1] == g.Covariance(0, 1) && e.Covariance[2] == g.Covariance(1, 1);
}

// Replace the ETFs by the mixture, then give each locked ETF back the colour,
// opacity and visibility the user chose for it.
void ApplyMixtureKeepingLockedEdits(vtkEllipsoidalGaussianTransferFunction* tf, const etf::GaussianMixture& mixture)
{
  const std::vector<LockedEdits> saved = SaveLockedEdits(tf);
  tf->SetFromMixture(mixture);
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    if (!mixture[j].Locked)
    {
      continue;
    }
    const int index = static_cast<int>(j);
    if (!tf->GetLocked(index))
    {
      tf->SetLocked(index, true);
    }
    for (const LockedEdits& e : saved)
    {
      if (SameGaussian(e, mixture[j]))
      {
        tf->SetColor(index, e.Color[0], e.Color[1], e.Color[2]);
        tf->SetPeakOpacity(index, e.PeakOpacity);
        tf->SetVisibility(index, e.Visible);
        break;
      }
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkGMMHistogramFilter::vtkGMMHistogramFilter()
  : TransferFunction(vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New())
  , Impl(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkGMMHistogramFilter::~vtkGMMHistogramFilter() = default;

//------------------------------------------------------------------------------
void vtkGMMHistogramFilter::SetFeatureArray(int axis, const char* name, int component)
{
  if (axis < 0 || axis > 1)
  {
    vtkErrorMacro("SetFeatureArray: axis must be 0 or 1, not " << axis);
    return;
  }
  const std::string newName = name ? name : "";
  if (this->FeatureArrayNames[axis] != newName || this->FeatureArrayComponents[axis] != component)
  {
    this->FeatureArrayNames[axis] = newName;
    this->FeatureArrayComponents[axis] = component;
    this->Modified();
  }
}

const char* vtkGMMHistogramFilter::GetFeatureArrayName(int axis) const
{
  return (axis == 0 || axis == 1) ? this->FeatureArrayNames[axis].c_str() : "";
}

int vtkGMMHistogramFilter::GetFeatureArrayComponent(int axis) const
{
  return (axis == 0 || axis == 1) ? this->FeatureArrayComponents[axis] : 0;
}

void vtkGMMHistogramFilter::SetAutomaticRange(int axis, bool automatic)
{
  if ((axis == 0 || axis == 1) && this->AutomaticRange[axis] != automatic)
  {
    this->AutomaticRange[axis] = automatic;
    this->Modified();
  }
}

bool vtkGMMHistogramFilter::GetAutomaticRange(int axis) const
{
  return (axis == 0 || axis == 1) ? this->AutomaticRange[axis] : false;
}

void vtkGMMHistogramFilter::SetRange(int axis, double minimum, double maximum)
{
  if (axis < 0 || axis > 1)
  {
    vtkErrorMacro("SetRange: axis must be 0 or 1, not " << axis);
    return;
  }
  if (!(std::isfinite(minimum) && std::isfinite(maximum) && maximum > minimum))
  {
    vtkErrorMacro("SetRange: need finite minimum < maximum, got " << minimum << ", " << maximum);
    return;
  }
  this->Range[axis][0] = minimum;
  this->Range[axis][1] = maximum;
  this->AutomaticRange[axis] = false;
  this->Modified();
}

void vtkGMMHistogramFilter::GetRange(int axis, double range[2]) const
{
  const int a = axis == 1 ? 1 : 0;
  range[0] = this->Range[a][0];
  range[1] = this->Range[a][1];
}

void vtkGMMHistogramFilter::GetUsedRange(int axis, double range[2]) const
{
  const int a = axis == 1 ? 1 : 0;
  range[0] = this->UsedRange[a][0];
  range[1] = this->UsedRange[a][1];
}

vtkEllipsoidalGaussianTransferFunction* vtkGMMHistogramFilter::GetTransferFunction()
{
  return this->TransferFunction;
}

vtkTable* vtkGMMHistogramFilter::GetTableOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkGMMHistogramFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  return 1;
}

int vtkGMMHistogramFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkTable");
  return 1;
}

int vtkGMMHistogramFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(this->NumberOfBins[0], 1) - 1, 0,
    std::max(this->NumberOfBins[1], 1) - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  double origin[3] = { 0.0, 0.0, 0.0 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  for (int a = 0; a < 2; ++a)
  {
    // The automatic range is known only in RequestData; this is a guess.
    const double* r = this->AutomaticRange[a] ? this->UsedRange[a] : this->Range[a];
    spacing[a] = (r[1] - r[0]) / std::max(this->NumberOfBins[a], 1);
    origin[a] = r[0] + 0.5 * spacing[a];
  }
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 1);
  return 1;
}

int vtkGMMHistogramFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The histogram needs the whole volume, whatever piece of it is asked for.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkGMMHistogramFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* histogramImage = vtkImageData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  histogramImage->Initialize();
  table->Initialize();
  this->Impl->HasHistogram = false;
  this->NumberOfSkippedVoxels = 0;
  this->NumberOfOutOfRangeVoxels = 0;
  this->NumberOfNonEmptyBins = 0;
  this->MeanLogLikelihood = 0.0;

  if (!input)
  {
    vtkErrorMacro("No input image.");
    return 0;
  }
  if (this->NumberOfBins[0] < 1 || this->NumberOfBins[1] < 1)
  {
    vtkErrorMacro("NumberOfBins must be positive, got " << this->NumberOfBins[0] << " x "
                                                        << this->NumberOfBins[1] << ".");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || input->GetNumberOfPoints() < 1)
  {
    vtkErrorMacro("The input image has an empty extent.");
    return 0;
  }
  if (voxels < 2)
  {
    vtkErrorMacro("The input image has a single voxel: no distribution to fit.");
    return 0;
  }

  HistogramResult result;
  if (this->FeatureMode == VALUE_GRADIENT_MAGNITUDE)
  {
    vtkDataArray* values = this->GetInputArrayToProcess(0, inputVector);
    if (!values)
    {
      vtkErrorMacro("No value array: the input has no point scalars or the selected array does not exist.");
      return 0;
    }
    if (values->GetNumberOfTuples() != voxels)
    {
      vtkErrorMacro("The value array " << (values->GetName() ? values->GetName() : "(unnamed)") << " has "
                                       << values->GetNumberOfTuples() << " tuples, not one per voxel (" << voxels << ").");
      return 0;
    }
    if (this->ValueComponent < 0 || this->ValueComponent >= values->GetNumberOfComponents())
    {
      vtkErrorMacro("ValueComponent " << this->ValueComponent << " out of range: the array has "
                                      << values->GetNumberOfComponents() << " components.");
      return 0;
    }
    double spacing[3];
    input->GetSpacing(spacing);
    if (!(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
    {
      vtkErrorMacro("The image spacing must be positive.");
      return 0;
    }
    const void* data = values->GetVoidPointer(0);
    switch (values->GetDataType())
    {
      vtkTemplateMacro(result = ComputeValueGradientHistogram(static_cast<const VTK_TT*>(data),
                         values->GetNumberOfComponents(), this->ValueComponent, dims, spacing,
                         this->NumberOfBins, this->Range, this->AutomaticRange));
      default:
        vtkErrorMacro("Unsupported value array type " << values->GetDataTypeAsString() << ".");
        return 0;
    }
  }
  else
  {
    TwoFieldSource src;
    std::copy(dims, dims + 3, src.Dims);
    for (int a = 0; a < 2; ++a)
    {
      vtkDataArray* array = input->GetPointData()->GetArray(this->FeatureArrayNames[a].c_str());
      if (!array)
      {
        vtkErrorMacro("Feature axis " << a << ": no point-data array named \"" << this->FeatureArrayNames[a] << "\".");
        return 0;
      }
      if (array->GetNumberOfTuples() != voxels)
      {
        vtkErrorMacro("Feature axis " << a << ": array \"" << this->FeatureArrayNames[a]
                                      << "\" does not have one tuple per voxel.");
        return 0;
      }
      const int c = this->FeatureArrayComponents[a];
      if (c < -1 || c >= array->GetNumberOfComponents())
      {
        vtkErrorMacro("Feature axis " << a << ": component " << c << " out of range (-1 for the magnitude, or 0.."
                                      << array->GetNumberOfComponents() - 1 << ").");
        return 0;
      }
      src.Arrays[a] = array;
      src.Components[a] = c;
    }
    result = ComputeHistogram(src, this->NumberOfBins, this->Range, this->AutomaticRange);
  }
  this->UpdateProgress(0.3);

  this->NumberOfSkippedVoxels = result.Histogram.Skipped;
  this->NumberOfOutOfRangeVoxels = result.Histogram.OutOfRange;
  if (!result.AnyValid)
  {
    vtkErrorMacro("No valid voxel in range: " << this->NumberOfSkippedVoxels << " of " << voxels
                                              << " skipped as non-finite, " << this->NumberOfOutOfRangeVoxels
                                              << " out of range.");
    return 0;
  }
  for (int a = 0; a < 2; ++a)
  {
    this->UsedRange[a][0] = result.Range[a][0];
    this->UsedRange[a][1] = result.Range[a][1];
  }

  // Port 0: the histogram image in feature units.
  const int n0 = this->NumberOfBins[0];
  const int n1 = this->NumberOfBins[1];
  const double width[2] = { (result.Range[0][1] - result.Range[0][0]) / n0,
    (result.Range[1][1] - result.Range[1][0]) / n1 };
  histogramImage->SetExtent(0, n0 - 1, 0, n1 - 1, 0, 0);
  histogramImage->SetOrigin(result.Range[0][0] + 0.5 * width[0], result.Range[1][0] + 0.5 * width[1], 0.0);
  histogramImage->SetSpacing(width[0], width[1], 1.0);
  vtkNew<vtkDoubleArray> counts;
  counts->SetName("Count");
  counts->SetNumberOfTuples(static_cast<vtkIdType>(n0) * n1);
  etf::WeightedSamples& samples = this->Impl->Samples;
  samples = etf::WeightedSamples();
  samples.Dimension = 2;
  for (int b1 = 0; b1 < n1; ++b1)
  {
    for (int b0 = 0; b0 < n0; ++b0)
    {
      const std::size_t b = b0 + static_cast<std::size_t>(n0) * b1;
      const vtkIdType c = result.Histogram.Counts[b];
      counts->SetValue(static_cast<vtkIdType>(b), static_cast<double>(c));
      if (c > 0)
      {
        const double* sums = result.Histogram.FeatureSums.data() + 2 * b;
        const double centroid[2] = { sums[0] / static_cast<double>(c),
          sums[1] / static_cast<double>(c) };
        samples.Add(centroid, static_cast<double>(c));
      }
    }
  }
  histogramImage->GetPointData()->SetScalars(counts);
  this->NumberOfNonEmptyBins = static_cast<vtkIdType>(samples.Size());
  this->Impl->BinWidths = Eigen::Vector2d(width[0], width[1]);
  this->Impl->HasHistogram = true;
  if (!this->FitMixture)
  {
    this->UpdateProgress(1.0);
    return 1;
  }

  // The mixture: from scratch, or grown from the current (edited) ETFs.
  etf::GreedySettings settings;
  settings.MaximumComponents = this->MaximumNumberOfComponents;
  if (static_cast<vtkIdType>(settings.MaximumComponents) > this->NumberOfNonEmptyBins)
  {
    vtkWarningMacro("MaximumNumberOfComponents " << this->MaximumNumberOfComponents << " exceeds the "
                                                 << this->NumberOfNonEmptyBins
                                                 << " non-empty bins: clamped to the number of non-empty bins.");
    settings.MaximumComponents = static_cast<int>(this->NumberOfNonEmptyBins);
  }
  settings.Criterion = ToCoreCriterion(this->ComponentCountCriterion);
  settings.MinimumGain = this->MinimumLikelihoodGain;
  settings.Seed = this->Seed;
  settings.EM.CovarianceFloor = etf::BinCovarianceFloor(this->Impl->BinWidths);
  settings.Progress = [this](int k, int maximum) {
    this->UpdateProgress(0.3 + 0.7 * k / std::max(maximum, 1));
  };

  etf::GaussianMixture mixture(2);
  if (this->FittingMode == MULTI_ROUND && this->TransferFunction->GetNumberOfFunctions() > 0)
  {
    mixture = this->TransferFunction->ToMixture();
    if (static_cast<int>(mixture.Size()) >= settings.MaximumComponents)
    {
      etf::FitExpectationMaximization(samples, mixture, settings.EM);
    }
    else
    {
      while (static_cast<int>(mixture.Size()) < settings.MaximumComponents)
      {
        etf::GaussianMixture candidate = mixture;
        if (!etf::InsertComponent(samples, candidate, settings) ||
          !AcceptInsertion(this->ComponentCountCriterion, this->MinimumLikelihoodGain, mixture, candidate, samples))
        {
          break;
        }
        mixture = candidate;
        settings.Progress(static_cast<int>(mixture.Size()), settings.MaximumComponents);
      }
    }
  }
  else
  {
    mixture = etf::FitGreedyMixture(samples, settings);
  }
  this->MeanLogLikelihood = mixture.MeanLogLikelihood(samples);
  ApplyMixtureKeepingLockedEdits(this->TransferFunction, mixture);
  FillMixtureTable(table, mixture);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkGMMHistogramFilter::InsertComponents(int n)
{
  if (!this->Impl->HasHistogram)
  {
    vtkErrorMacro("InsertComponents: no histogram yet; update the filter first.");
    return 0;
  }
  const etf::WeightedSamples& samples = this->Impl->Samples;
  etf::GaussianMixture mixture = this->TransferFunction->ToMixture();
  const int cap = static_cast<int>(std::min<vtkIdType>(mixture.Size() + std::max(n, 0), this->NumberOfNonEmptyBins));
  etf::GreedySettings settings;
  settings.MaximumComponents = cap;
  settings.Criterion = etf::ComponentCountCriterion::Fixed;
  settings.Seed = this->Seed;
  settings.EM.CovarianceFloor = etf::BinCovarianceFloor(this->Impl->BinWidths);
  int inserted = 0;
  if (mixture.Empty() && cap > 0)
  {
    // Nothing to grow from: start with the one-component fit.
    settings.MaximumComponents = 1;
    mixture = etf::FitGreedyMixture(samples, settings);
    settings.MaximumComponents = cap;
    ++inserted;
  }
  while (static_cast<int>(mixture.Size()) < cap && etf::InsertComponent(samples, mixture, settings))
  {
    ++inserted;
  }
  if (inserted < n)
  {
    vtkWarningMacro("InsertComponents: inserted " << inserted << " of " << n << " components.");
  }
  if (inserted > 0)
  {
    this->MeanLogLikelihood = mixture.MeanLogLikelihood(samples);
    ApplyMixtureKeepingLockedEdits(this->TransferFunction, mixture);
    if (vtkTable* table = this->GetTableOutput())
    {
      FillMixtureTable(table, mixture);
    }
  }
  return inserted;
}

//------------------------------------------------------------------------------
void vtkGMMHistogramFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureMode: " << (this->FeatureMode == TWO_FIELDS ? "TwoFields" : "ValueGradientMagnitude")
     << "\n";
  os << indent << "ValueComponent: " << this->ValueComponent << "\n";
  for (int a = 0; a < 2; ++a)
  {
    os << indent << "FeatureArray[" << a << "]: \"" << this->FeatureArrayNames[a] << "\" component "
       << this->FeatureArrayComponents[a] << "\n";
  }
  os << indent << "NumberOfBins: " << this->NumberOfBins[0] << " x " << this->NumberOfBins[1] << "\n";
  for (int a = 0; a < 2; ++a)
  {
    os << indent << "AutomaticRange[" << a << "]: " << (this->AutomaticRange[a] ? "On" : "Off") << "\n";
    os << indent << "Range[" << a << "]: " << this->Range[a][0] << " " << this->Range[a][1] << "\n";
    os << indent << "UsedRange[" << a << "]: " << this->UsedRange[a][0] << " " << this->UsedRange[a][1] << "\n";
  }
  os << indent << "MaximumNumberOfComponents: " << this->MaximumNumberOfComponents << "\n";
  const char* criteria[3] = { "Fixed", "BIC", "LikelihoodGain" };
  os << indent << "ComponentCountCriterion: " << criteria[this->ComponentCountCriterion] << "\n";
  os << indent << "MinimumLikelihoodGain: " << this->MinimumLikelihoodGain << "\n";
  os << indent << "FittingMode: " << (this->FittingMode == MULTI_ROUND ? "MultiRound" : "OneRound") << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "FitMixture: " << (this->FitMixture ? "On" : "Off") << "\n";
  os << indent << "NumberOfSkippedVoxels: " << this->NumberOfSkippedVoxels << "\n";
  os << indent << "NumberOfOutOfRangeVoxels: " << this->NumberOfOutOfRangeVoxels << "\n";
  os << indent << "NumberOfNonEmptyBins: " << this->NumberOfNonEmptyBins << "\n";
  os << indent << "MeanLogLikelihood: " << this->MeanLogLikelihood << "\n";
  os << indent << "CachedHistogram: " << (this->Impl->HasHistogram ? "Yes" : "No") << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction.GetPointer() << "\n";
  if (this->TransferFunction)
  {
    this->TransferFunction->PrintSelf(os, indent.GetNextIndent());
  }
}

//------------------------------------------------------------------------------
const etf::WeightedSamples& vtkGMMHistogramFilter::GetHistogramSamples() const
{
  return this->Impl->Samples;
}

//------------------------------------------------------------------------------
void vtkGMMHistogramFilter::GetBinWidths(double widths[2]) const
{
  widths[0] = this->Impl->BinWidths[0];
  widths[1] = this->Impl->BinWidths[1];
}
