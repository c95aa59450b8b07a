#include "vtkETFFeatureHistogram.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "FeatureHistogram.h"
#include "GradientMagnitudeField.h"
#include "vtkETFFeatureHistogramSources.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <functional>
#include <new>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkETFFeatureHistogram);

static_assert((vtkDataSetAttributes::DUPLICATEPOINT | vtkDataSetAttributes::HIDDENPOINT) == 3,
  "the initial GhostPointMask in the header is DUPLICATEPOINT | HIDDENPOINT");

namespace
{
const char* ArrayName(vtkDataArray* array)
{
  return array->GetName() ? array->GetName() : "(unnamed)";
}
} // namespace

//------------------------------------------------------------------------------
// The steps of an execution; a nested struct, so it reaches the members.
struct vtkETFFeatureHistogram::Internals
{
  struct Result
  {
    etf::HistogramAxis Axes[2];
    etf::HistogramTable Table;
    // The feature space as executed: the array read named, labels set.
    vtkNew<vtkETFFeatureSpace> Space;
    // The points this piece bins (in the input's grid) and those it leaves out.
    etf::PointBox Owned;
    etf::PointFilter Filter;
    bool EmptyPiece = false;
    // An AllPiecesSucceeded call or a reduction hook returned false: every
    // piece knows the execution failed, no piece waits for another call.
    bool FailureShared = false;
  };

  static bool Execute(vtkETFFeatureHistogram* self, vtkImageData* input, vtkInformationVector** inputVector,
    const int binned[6], Result& result, vtkImageData* image, vtkTable* samples);

  // The one message for an execution with no point to bin anywhere.
  static const char* NothingToBinMessage()
  {
    return "The input has an empty extent (or only ghost points): no point to bin.";
  }

  // Before a reduction: whether every piece got there. This piece did; when
  // another did not, every piece stops here.
  static bool AllPiecesReady(vtkETFFeatureHistogram* self, Result& r)
  {
    if (self->AgreeAllPiecesSucceeded(true))
    {
      return true;
    }
    r.FailureShared = true;
    return false;
  }

  // vtkSMPTools::For for the Core kernel's steps (Core/FeatureHistogram.h).
  static void ParallelFor(int first, int last, const std::function<void(int, int)>& body)
  {
    vtkSMPTools::For(first, last, 1, [&](vtkIdType s0, vtkIdType s1) { body(static_cast<int>(s0), static_cast<int>(s1)); });
  }

  // Between the two steps: the bins of each axis from the (reduced) data
  // range or the user's.
  static bool LayOutAxes(vtkETFFeatureHistogram* self, etf::FeatureRange& range, bool rangeComputed, Result& r)
  {
    if (rangeComputed)
    {
      if (!AllPiecesReady(self, r))
      {
        return false;
      }
      if (!self->ReduceFeatureRange(range.Minimum, range.Maximum, range.Valid))
      {
        r.FailureShared = true;
        return false;
      }
    }
    for (int a = 0; a < 2; ++a)
    {
      double bounds[2] = { self->Range[a][0], self->Range[a][1] };
      // No valid voxel on any piece: bins over a placeholder range, so that
      // the counts step (and its reduction) still runs on every piece; the
      // execution then fails with the totals of all pieces (RequestData).
      if (self->AutomaticRange[a] && range.Empty())
      {
        bounds[0] = 0.0;
        bounds[1] = 1.0;
      }
      else if (self->AutomaticRange[a])
      {
        bounds[0] = range.Minimum[a];
        bounds[1] = range.Maximum[a];
        etf::WidenDegenerateRange(bounds);
      }
      const etf::HistogramProblem problem = etf::MakeHistogramAxis(bounds[0], bounds[1], self->NumberOfBins[a], r.Axes[a]);
      if (problem != etf::HistogramProblem::None)
      {
        vtkErrorWithObjectMacro(self, "Feature axis " << a << " (" << r.Space->GetAxisLabel(a) << "): the "
                                                      << (self->AutomaticRange[a] ? "data" : "user") << " range ["
                                                      << bounds[0] << ", " << bounds[1] << "] cannot be binned: "
                                                      << etf::DescribeHistogramProblem(problem) << ".");
        return false;
      }
    }
    return true;
  }

  // After binning: the counts of all pieces (ReduceHistogram, which agrees
  // first that every piece got here, in one call with its own preparation).
  static bool ReduceCounts(vtkETFFeatureHistogram* self, Result& r)
  {
    if (!self->ReduceHistogram(r.Table.Counts.data(), r.Table.Sums.data(),
          static_cast<std::int64_t>(r.Table.Counts.size()), r.Table.Skipped, r.Table.OutOfRange))
    {
      r.FailureShared = true;
      return false;
    }
    return true;
  }

  template <typename Source>
  static bool Run(vtkETFFeatureHistogram* self, const Source& src, Result& r)
  {
    const etf::SlabPartition slabs =
      etf::MakeSlabPartition(src.Dims[2], static_cast<std::int64_t>(src.Dims[0]) * src.Dims[1]);
    const bool automatic = self->AutomaticRange[0] || self->AutomaticRange[1];
    etf::FeatureRange range;
    if (automatic)
    {
      range = etf::ComputeFeatureRange(src, slabs, ParallelFor);
    }
    self->UpdateProgress(0.3);
    if (!LayOutAxes(self, range, automatic, r))
    {
      return false;
    }
    // Slab tables in use at once: what the threads can fill, within memory.
    const std::size_t bins = static_cast<std::size_t>(r.Axes[0].Bins) * r.Axes[1].Bins;
    const int tables = etf::ConcurrentSlabTables(vtkSMPTools::GetEstimatedNumberOfThreads(), slabs.Slabs, bins);
    etf::ComputeHistogram(src, slabs, r.Axes, tables, r.Table, ParallelFor,
      [self](double done) { self->UpdateProgress(0.3 + 0.7 * done); });
    return ReduceCounts(self, r);
  }

  // VALUE_GRADIENT_MAGNITUDE. KeepFeatures on: the gradient once into the
  // kept field (or the field reused), with the range; the counts from it.
  // Off: the range with the gradient row by row (skipped when both ranges
  // are given), the counts with the gradient again row by row: nothing large
  // is allocated. Both give the same bits.
  template <typename T>
  static bool RunValueGradient(
    vtkETFFeatureHistogram* self, const etf::ValueGradientSource<T>& src, const FeatureCache::Key& key, Result& r)
  {
    const etf::SlabPartition slabs =
      etf::MakeSlabPartition(src.Dims[2], static_cast<std::int64_t>(src.Dims[0]) * src.Dims[1]);
    FeatureCache& cache = *self->Cache;
    const bool automatic = self->AutomaticRange[0] || self->AutomaticRange[1];
    etf::FeatureRange range;
    if (self->KeepFeatures)
    {
      self->ReusedFeatures = cache.Valid && cache.Computed == key;
      if (!self->ReusedFeatures)
      {
        cache.Valid = false;
        etf::ComputeGradientMagnitudes(src, slabs, cache.Field, ParallelFor);
        cache.Computed = key;
        cache.Valid = true;
      }
      range = cache.Field.Range; // the hook may change its copy
    }
    else
    {
      cache.Release();
      if (automatic)
      {
        range = etf::ComputeGradientMagnitudeRange(src, slabs, ParallelFor);
      }
    }
    self->UpdateProgress(0.4);
    if (!LayOutAxes(self, range, automatic, r))
    {
      return false;
    }
    const std::size_t bins = static_cast<std::size_t>(r.Axes[0].Bins) * r.Axes[1].Bins;
    const int tables = etf::ConcurrentSlabTables(vtkSMPTools::GetEstimatedNumberOfThreads(), slabs.Slabs, bins);
    etf::ComputeFieldHistogram(src, self->KeepFeatures ? &cache.Field : nullptr, slabs, r.Axes, tables, r.Table,
      ParallelFor, [self](double done) { self->UpdateProgress(0.4 + 0.6 * done); });
    return ReduceCounts(self, r);
  }

  // The value array of VALUE_GRADIENT_MAGNITUDE, checked; nullptr after an error.
  static vtkDataArray* ValueArray(vtkETFFeatureHistogram* self, vtkImageData* input, vtkInformationVector** inputVector)
  {
    const std::string name = self->FeatureSpace->GetArrayName(0);
    vtkDataArray* values =
      name.empty() ? self->GetInputArrayToProcess(0, inputVector) : input->GetPointData()->GetArray(name.c_str());
    const int c = self->FeatureSpace->GetArrayComponent(0);
    if (!values)
    {
      vtkErrorWithObjectMacro(self, "No value array: " << (name.empty() ? "the input has no point scalars or the selected array does not exist." : "no point-data array named \"" + name + "\"."));
      return nullptr;
    }
    if (values->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      vtkErrorWithObjectMacro(self, "The value array " << ArrayName(values) << " has " << values->GetNumberOfTuples()
                                                       << " tuples, not one per voxel (" << input->GetNumberOfPoints() << ").");
      return nullptr;
    }
    if (c < 0 || c >= values->GetNumberOfComponents())
    {
      vtkErrorWithObjectMacro(self, "ValueComponent " << c << " out of range: the array has " << values->GetNumberOfComponents()
                                                      << " component(s) (the gradient is taken of one component, not of a magnitude).");
      return nullptr;
    }
    double spacing[3];
    input->GetSpacing(spacing);
    for (int a = 0; a < 3; ++a)
    {
      if (!(spacing[a] > 0.0) || !std::isfinite(0.5 / spacing[a]))
      {
        vtkErrorWithObjectMacro(self, "The image spacing must be positive and not so small that 1/(2h) overflows; axis "
                                  << a << " has " << spacing[a] << ".");
        return nullptr;
      }
    }
    return values;
  }

  static bool ValueGradient(vtkETFFeatureHistogram* self, vtkImageData* input, vtkDataArray* values, Result& r)
  {
    int dims[3];
    double spacing[3];
    input->GetDimensions(dims);
    input->GetSpacing(spacing);
    const int nc = values->GetNumberOfComponents();
    const int c = self->FeatureSpace->GetArrayComponent(0);
    FeatureCache::Key key;
    key.Data = values->GetVoidPointer(0);
    key.DataTime = values->GetMTime();
    key.DataType = values->GetDataType();
    key.Components = nc;
    key.Component = c;
    std::copy_n(dims, 3, key.GridDims);
    std::copy_n(spacing, 3, key.Spacing);
    std::copy_n(r.Owned.Begin, 3, key.OwnedBegin);
    std::copy_n(r.Owned.End, 3, key.OwnedEnd);
    if (r.Filter.Active())
    {
      vtkDataArray* ghosts = input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
      key.Flags = r.Filter.Flags;
      key.FlagsTime = ghosts ? ghosts->GetMTime() : 0;
      key.Mask = r.Filter.Mask;
    }
    switch (values->GetDataType())
    {
      vtkTemplateMacro(return RunValueGradient(self,
        etf::ValueGradientSource<VTK_TT>(
          static_cast<const VTK_TT*>(values->GetVoidPointer(0)), nc, c, dims, spacing, r.Owned, r.Filter),
        key, r));
    }
    vtkErrorWithObjectMacro(self, "Unsupported value array type " << values->GetDataTypeAsString() << ".");
    return false;
  }

  static bool TwoFields(vtkETFFeatureHistogram* self, vtkImageData* input, Result& r)
  {
    vtketf_histogram::TwoFieldSource src;
    input->GetDimensions(src.GridDims);
    src.Owned = r.Owned;
    src.Filter = r.Filter;
    r.Owned.Size(src.Dims);
    for (int a = 0; a < 2; ++a)
    {
      const std::string name = self->FeatureSpace->GetArrayName(a);
      vtkDataArray* array = input->GetPointData()->GetArray(name.c_str());
      const int c = self->FeatureSpace->GetArrayComponent(a);
      if (!array)
      {
        vtkErrorWithObjectMacro(self, "Feature axis " << a << ": no point-data array named \"" << name << "\".");
        return false;
      }
      if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
      {
        vtkErrorWithObjectMacro(self, "Feature axis " << a << ": array \"" << name << "\" does not have one tuple per voxel.");
        return false;
      }
      if (c < -1 || c >= array->GetNumberOfComponents())
      {
        vtkErrorWithObjectMacro(self, "Feature axis " << a << ": component " << c << " out of range (-1 for the magnitude, or 0.."
                                                      << array->GetNumberOfComponents() - 1 << ").");
        return false;
      }
      src.Arrays[a] = array;
      src.Components[a] = c;
    }
    return Run(self, src, r);
  }

  // The points to bin: OwnedExtent (when used) as a box of the input's grid,
  // and the points vtkGhostType leaves out. False after an error.
  static bool SetUpPiece(vtkETFFeatureHistogram* self, vtkImageData* input, const int binned[6], Result& r)
  {
    int dims[3], extent[6];
    input->GetDimensions(dims);
    input->GetExtent(extent);
    const int* o = binned;
    for (int a = 0; a < 3; ++a)
    {
      r.Owned.Begin[a] = o[2 * a] - extent[2 * a];
      r.Owned.End[a] = o[2 * a + 1] + 1 - extent[2 * a];
    }
    if (!r.Owned.Inside(dims))
    {
      vtkErrorWithObjectMacro(self, << (self->UseOwnedExtent ? "OwnedExtent (" : "The piece's owned extent (")
          << o[0] << ", " << o[1] << ", " << o[2] << ", " << o[3] << ", " << o[4] << ", " << o[5]
          << ") is not inside the input extent (" << extent[0] << ", " << extent[1] << ", " << extent[2] << ", "
          << extent[3] << ", " << extent[4] << ", " << extent[5] << ").");
      return false;
    }
    r.EmptyPiece = r.Owned.Empty() || input->GetNumberOfPoints() < 1;
    vtkDataArray* ghosts = input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    if (ghosts && self->GhostPointMask != 0 && !r.EmptyPiece)
    {
      vtkUnsignedCharArray* flags = vtkUnsignedCharArray::SafeDownCast(ghosts);
      if (!flags || flags->GetNumberOfComponents() != 1 || flags->GetNumberOfTuples() != input->GetNumberOfPoints())
      {
        vtkErrorWithObjectMacro(self, "The point array " << vtkDataSetAttributes::GhostArrayName()
                                                         << " must be unsigned char, one component, one tuple per point.");
        return false;
      }
      r.Filter.Flags = flags->GetPointer(0);
      r.Filter.Mask = static_cast<unsigned char>(self->GhostPointMask);
    }
    return true;
  }

  // The feature source of the mode, then the two steps.
  static bool Compute(vtkETFFeatureHistogram* self, vtkImageData* input, vtkInformationVector** inputVector, Result& r)
  {
    if (r.EmptyPiece)
    {
      ResolveFeatureSpace(self, nullptr, r.Space);
      return Run(self, vtketf_histogram::EmptySource(), r);
    }
    if (self->FeatureSpace->GetMode() == vtkETFFeatureSpace::TWO_FIELDS)
    {
      ResolveFeatureSpace(self, nullptr, r.Space);
      return TwoFields(self, input, r);
    }
    vtkDataArray* values = ValueArray(self, input, inputVector);
    ResolveFeatureSpace(self, values, r.Space);
    return values && ValueGradient(self, input, values, r);
  }

  // Port 0 (the image) and port 1 (one row per non-empty bin, in bin order).
  static void FillOutputs(vtkETFFeatureHistogram* self, const Result& r, vtkImageData* image, vtkTable* samples)
  {
    const int n0 = r.Axes[0].Bins, n1 = r.Axes[1].Bins;
    image->SetExtent(0, n0 - 1, 0, n1 - 1, 0, 0);
    image->SetOrigin(r.Axes[0].Minimum + 0.5 * r.Axes[0].Width, r.Axes[1].Minimum + 0.5 * r.Axes[1].Width, 0.0);
    image->SetSpacing(r.Axes[0].Width, r.Axes[1].Width, 1.0);
    vtkNew<vtkDoubleArray> counts;
    counts->SetName("Count");
    counts->SetNumberOfTuples(static_cast<vtkIdType>(n0) * n1);
    if (counts->GetNumberOfTuples() != static_cast<vtkIdType>(n0) * n1)
    {
      throw std::bad_alloc(); // VTK arrays report a failed allocation by staying empty
    }
    vtkNew<vtkDoubleArray> centroids[2];
    vtkNew<vtkDoubleArray> weights;
    vtkNew<vtkIdTypeArray> indices;
    const char* names[2] = { "Centroid0", "Centroid1" };
    for (int a = 0; a < 2; ++a)
    {
      centroids[a]->SetName(names[a]);
    }
    weights->SetName("Count");
    indices->SetName("Bin");
    for (vtkIdType b = 0; b < counts->GetNumberOfTuples(); ++b)
    {
      const std::int64_t c = r.Table.Counts[b];
      counts->SetValue(b, static_cast<double>(c));
      if (c > 0)
      {
        centroids[0]->InsertNextValue(r.Table.Sums[2 * b] / static_cast<double>(c));
        centroids[1]->InsertNextValue(r.Table.Sums[2 * b + 1] / static_cast<double>(c));
        weights->InsertNextValue(static_cast<double>(c));
        indices->InsertNextValue(b);
      }
    }
    image->GetPointData()->SetScalars(counts);
    samples->AddColumn(centroids[0]);
    samples->AddColumn(centroids[1]);
    samples->AddColumn(weights);
    samples->AddColumn(indices);
    self->NumberOfNonEmptyBins = weights->GetNumberOfTuples();
    for (int a = 0; a < 2; ++a)
    {
      self->UsedRange[a][0] = r.Axes[a].Minimum;
      self->UsedRange[a][1] = r.Axes[a].Maximum;
      self->BinWidths[a] = r.Axes[a].Width;
    }
  }

  // The feature space as executed: the array read named, labels set.
  static void ResolveFeatureSpace(vtkETFFeatureHistogram* self, vtkDataArray* values, vtkETFFeatureSpace* used)
  {
    used->DeepCopy(self->FeatureSpace);
    if (values && values->GetName() && !*used->GetArrayName(0))
    {
      used->SetArrayName(0, values->GetName());
    }
    for (int a = 0; a < 2; ++a)
    {
      used->SetAxisLabel(a, used->GetAxisLabel(a).c_str());
    }
  }
};

//------------------------------------------------------------------------------
vtkETFFeatureHistogram::vtkETFFeatureHistogram()
  : FeatureSpace(vtkSmartPointer<vtkETFFeatureSpace>::New())
  , UsedFeatureSpace(vtkSmartPointer<vtkETFFeatureSpace>::New())
  , Cache(new FeatureCache)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkETFFeatureHistogram::~vtkETFFeatureHistogram() = default;

//------------------------------------------------------------------------------
vtkETFFeatureSpace* vtkETFFeatureHistogram::GetFeatureSpace()
{
  return this->FeatureSpace;
}

void vtkETFFeatureHistogram::SetFeatureSpace(vtkETFFeatureSpace* space)
{
  if (!space)
  {
    vtkErrorMacro("SetFeatureSpace: null feature space.");
    return;
  }
  this->FeatureSpace->DeepCopy(space);
}

vtkETFFeatureSpace* vtkETFFeatureHistogram::GetUsedFeatureSpace()
{
  return this->UsedFeatureSpace;
}

vtkMTimeType vtkETFFeatureHistogram::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->FeatureSpace->GetMTime());
}

int vtkETFFeatureHistogram::GetMaximumNumberOfBinsPerAxis()
{
  return etf::MaximumHistogramBinsPerAxis;
}

vtkIdType vtkETFFeatureHistogram::GetMaximumNumberOfBins()
{
  return static_cast<vtkIdType>(etf::MaximumHistogramBins);
}

//------------------------------------------------------------------------------
void vtkETFFeatureHistogram::SetAutomaticRange(int axis, bool automatic)
{
  if (axis != 0 && axis != 1)
  {
    vtkErrorMacro("SetAutomaticRange: axis must be 0 or 1, not " << axis << ".");
    return;
  }
  if (this->AutomaticRange[axis] != automatic)
  {
    this->AutomaticRange[axis] = automatic;
    this->Modified();
  }
}

bool vtkETFFeatureHistogram::GetAutomaticRange(int axis) const
{
  return (axis == 0 || axis == 1) ? this->AutomaticRange[axis] : false;
}

std::string vtkETFFeatureHistogram::CheckRange(int axis, double minimum, double maximum)
{
  std::ostringstream why;
  if (axis != 0 && axis != 1)
  {
    why << "SetRange: axis must be 0 or 1, not " << axis << ".";
  }
  else if (!(std::isfinite(minimum) && std::isfinite(maximum) && maximum > minimum &&
             std::isfinite(maximum - minimum)))
  {
    why << "SetRange: need finite minimum < maximum with a finite width, got " << minimum << ", "
        << maximum << ".";
  }
  return why.str();
}

void vtkETFFeatureHistogram::SetRange(int axis, double minimum, double maximum)
{
  const std::string why = CheckRange(axis, minimum, maximum);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return;
  }
  if (this->Range[axis][0] != minimum || this->Range[axis][1] != maximum || this->AutomaticRange[axis])
  {
    this->Range[axis][0] = minimum;
    this->Range[axis][1] = maximum;
    this->AutomaticRange[axis] = false;
    this->Modified();
  }
}

double* vtkETFFeatureHistogram::GetRange(int axis)
{
  return this->Range[axis == 1 ? 1 : 0];
}

void vtkETFFeatureHistogram::GetRange(int axis, double range[2])
{
  std::copy_n(this->GetRange(axis), 2, range);
}

double* vtkETFFeatureHistogram::GetUsedRange(int axis)
{
  return this->UsedRange[axis == 1 ? 1 : 0];
}

void vtkETFFeatureHistogram::GetUsedRange(int axis, double range[2])
{
  std::copy_n(this->GetUsedRange(axis), 2, range);
}

void vtkETFFeatureHistogram::SetGhostPointMask(int mask)
{
  mask = std::min(std::max(mask, 0), 255); // the flags are bytes
  if (this->GhostPointMask != mask)
  {
    this->GhostPointMask = mask;
    this->Modified();
  }
}

void vtkETFFeatureHistogram::SetKeepFeatures(bool keep)
{
  if (this->KeepFeatures != keep)
  {
    this->KeepFeatures = keep;
    if (!keep)
    {
      this->Cache->Release();
    }
    this->Modified();
  }
}

void vtkETFFeatureHistogram::ReleaseFeatures()
{
  this->Cache->Release();
}

vtkIdType vtkETFFeatureHistogram::GetKeptFeatureBytes()
{
  return static_cast<vtkIdType>(this->Cache->Field.Bytes());
}

vtkTable* vtkETFFeatureHistogram::GetSamplesOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

void vtkETFFeatureHistogram::TakePartWithoutInput()
{
  // As RequestData with no input: the binned extent (the first collective),
  // then the failure ("No input image" in Execute) shared.
  int binned[6];
  if (this->ComputeBinnedExtent(nullptr, nullptr, binned))
  {
    this->AllPiecesSucceeded(false);
  }
}

bool vtkETFFeatureHistogram::ReduceFeatureRange(double*, double*, std::int64_t&)
{
  return true;
}

bool vtkETFFeatureHistogram::ReduceHistogram(std::int64_t*, double*, std::int64_t, std::int64_t&, std::int64_t&)
{
  return true;
}

//------------------------------------------------------------------------------
int vtkETFFeatureHistogram::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  return 1;
}

int vtkETFFeatureHistogram::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkTable");
  return 1;
}

int vtkETFFeatureHistogram::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Within the limits, or the smallest image: RequestData reports the error.
  const bool valid = etf::CheckHistogramBins(this->NumberOfBins[0], this->NumberOfBins[1]) == etf::HistogramProblem::None;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, valid ? this->NumberOfBins[0] - 1 : 0, 0, valid ? this->NumberOfBins[1] - 1 : 0, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  double origin[3] = { 0.0, 0.0, 0.0 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  for (int a = 0; a < 2 && valid; ++a)
  {
    // The automatic range is known only in RequestData; this is a guess.
    const double* r = this->AutomaticRange[a] ? this->UsedRange[a] : this->Range[a];
    spacing[a] = (r[1] - r[0]) / this->NumberOfBins[a];
    origin[a] = r[0] + 0.5 * spacing[a];
  }
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 1);
  return 1;
}

int vtkETFFeatureHistogram::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The histogram needs the whole volume, whatever piece of it is asked for
  // (a distributed version asks for its piece plus one ghost level instead).
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkETFFeatureHistogram::AllPiecesSucceeded(bool thisPieceSucceeded)
{
  return thisPieceSucceeded;
}

bool vtkETFFeatureHistogram::AgreeAllPiecesSucceeded(bool thisPieceSucceeded)
{
  if (this->AllPiecesSucceeded(thisPieceSucceeded))
  {
    return true;
  }
  if (thisPieceSucceeded)
  {
    vtkErrorMacro("The histogram failed on another piece of the distributed volume (its error is "
                  "reported there): no histogram on any piece.");
  }
  return false;
}

bool vtkETFFeatureHistogram::ComputeBinnedExtent(vtkImageData* input, vtkInformation*, int extent[6])
{
  const int none[6] = { 0, -1, 0, -1, 0, -1 };
  if (this->UseOwnedExtent)
  {
    std::copy_n(this->OwnedExtent, 6, extent);
  }
  else if (input)
  {
    input->GetExtent(extent);
  }
  else
  {
    std::copy_n(none, 6, extent);
  }
  return true;
}

//------------------------------------------------------------------------------
// Everything of an execution up to the filled outputs; false after an error
// (reported). Under MPI the reductions happen inside (Run, RunValueGradient).
bool vtkETFFeatureHistogram::Internals::Execute(vtkETFFeatureHistogram* self, vtkImageData* input,
  vtkInformationVector** inputVector, const int binned[6], Result& result, vtkImageData* image, vtkTable* samples)
{
  if (!input)
  {
    vtkErrorWithObjectMacro(self, "No input image.");
    return false;
  }
  const etf::HistogramProblem bins = etf::CheckHistogramBins(self->NumberOfBins[0], self->NumberOfBins[1]);
  if (bins != etf::HistogramProblem::None)
  {
    vtkErrorWithObjectMacro(self, "NumberOfBins " << self->NumberOfBins[0] << " x " << self->NumberOfBins[1] << ": "
                                                  << etf::DescribeHistogramProblem(bins) << "; nothing was allocated.");
    return false;
  }
  if (!SetUpPiece(self, input, binned, result))
  {
    return false;
  }
  // An empty piece goes on: it takes part in the reductions (ReduceFeatureRange,
  // ReduceHistogram); RequestData reports an empty result after them.
  if (input->GetNumberOfPoints() == 1 && !result.EmptyPiece)
  {
    vtkErrorWithObjectMacro(self, "The input image has a single voxel: no distribution to histogram.");
    return false;
  }
  if (!Compute(self, input, inputVector, result))
  {
    return false;
  }
  self->NumberOfSkippedVoxels = result.Table.Skipped;
  self->NumberOfOutOfRangeVoxels = result.Table.OutOfRange;
  FillOutputs(self, result, image, samples);
  return true;
}

int vtkETFFeatureHistogram::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  vtkTable* samples = vtkTable::GetData(outputVector, 1);
  image->Initialize();
  samples->Initialize();
  this->NumberOfSkippedVoxels = this->NumberOfOutOfRangeVoxels = this->NumberOfNonEmptyBins = 0;
  this->ReusedFeatures = false;
  // First, on every piece whatever follows (a distributed subclass may reduce here).
  int binned[6];
  Internals::Result result;
  bool ok = false;
  if (!this->ComputeBinnedExtent(input, inputVector[0]->GetInformationObject(0), binned))
  {
    result.FailureShared = true; // every piece knows (and reported) it
  }
  else
  {
    try
    {
      ok = Internals::Execute(this, input, inputVector, binned, result, image, samples);
    }
    catch (const std::bad_alloc&)
    {
      vtkErrorMacro("Out of memory for a histogram of " << this->NumberOfBins[0] << " x " << this->NumberOfBins[1]
                                                        << " bins; use fewer bins.");
    }
  }
  if (!ok && !result.FailureShared)
  {
    // The other pieces wait at their next agreement: this piece's error
    // becomes theirs (they report it), and no piece waits for a reduction.
    this->AllPiecesSucceeded(false);
  }
  else if (ok && !Internals::AllPiecesReady(this, result))
  {
    ok = false; // another piece failed after the reductions (e.g. out of memory filling its outputs)
  }
  // From here on every number is the same on every piece.
  if (ok && this->NumberOfNonEmptyBins == 0)
  {
    if (this->NumberOfSkippedVoxels == 0 && this->NumberOfOutOfRangeVoxels == 0)
    {
      vtkErrorMacro(<< Internals::NothingToBinMessage());
    }
    else
    {
      vtkErrorMacro("No valid voxel to bin: " << this->NumberOfSkippedVoxels << " skipped as non-finite, "
                                              << this->NumberOfOutOfRangeVoxels << " outside the user range.");
    }
    ok = false;
  }
  if (!ok)
  {
    image->Initialize();
    samples->Initialize();
    this->NumberOfNonEmptyBins = 0;
    // Not up to date: the next Update executes again, on every piece alike
    // (each failed), instead of only where an input changed; a piece that
    // executes alone would wait in a reduction for the others.
    for (int port = 0; port < 2; ++port)
    {
      outputVector->GetInformationObject(port)->Set(vtkDemandDrivenPipeline::DATA_NOT_GENERATED(), 1);
    }
    return 0;
  }
  this->UsedFeatureSpace->DeepCopy(result.Space);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkETFFeatureHistogram::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureSpace: " << this->FeatureSpace->Describe() << "\n";
  os << indent << "UsedFeatureSpace: " << this->UsedFeatureSpace->Describe() << "\n";
  os << indent << "NumberOfBins: " << this->NumberOfBins[0] << " x " << this->NumberOfBins[1] << "\n";
  for (int a = 0; a < 2; ++a)
  {
    os << indent << "AutomaticRange[" << a << "]: " << (this->AutomaticRange[a] ? "On" : "Off") << "\n";
    os << indent << "Range[" << a << "]: " << this->Range[a][0] << " " << this->Range[a][1] << "\n";
    os << indent << "UsedRange[" << a << "]: " << this->UsedRange[a][0] << " " << this->UsedRange[a][1] << "\n";
  }
  os << indent << "UseOwnedExtent: " << (this->UseOwnedExtent ? "On" : "Off") << "\n";
  os << indent << "OwnedExtent: " << this->OwnedExtent[0] << " " << this->OwnedExtent[1] << " " << this->OwnedExtent[2]
     << " " << this->OwnedExtent[3] << " " << this->OwnedExtent[4] << " " << this->OwnedExtent[5] << "\n";
  os << indent << "GhostPointMask: " << this->GhostPointMask << "\n";
  os << indent << "KeepFeatures: " << (this->KeepFeatures ? "On" : "Off") << " (" << this->Cache->Field.Bytes()
     << " bytes kept)\n";
  os << indent << "ReusedFeatures: " << (this->ReusedFeatures ? "yes" : "no") << "\n";
  os << indent << "BinWidths: " << this->BinWidths[0] << " " << this->BinWidths[1] << "\n";
  os << indent << "NumberOfSkippedVoxels: " << this->NumberOfSkippedVoxels << "\n";
  os << indent << "NumberOfOutOfRangeVoxels: " << this->NumberOfOutOfRangeVoxels << "\n";
  os << indent << "NumberOfNonEmptyBins: " << this->NumberOfNonEmptyBins << "\n";
}
