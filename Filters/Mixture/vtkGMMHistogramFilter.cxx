#include "vtkGMMHistogramFilter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkETFFeatureHistogram.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include "etfHistogramStage.h"
#include "etfMixtureFit.h"

#include "ExpectationMaximization.h"
#include "GaussianMixture.h"
#include "GreedyMixtureFitter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGMMHistogramFilter);

namespace
{
constexpr int ComponentLimit = 64;
} // namespace

//------------------------------------------------------------------------------
struct vtkGMMHistogramFilter::Internals
{
  etf_filters::HistogramStage Stage;
  vtkETFFeatureHistogram* Histogram;
  // The input box's smallest side in world units (the suggestions' test ray).
  double SmallestExtent = 0.0;
  double VoxelSize = 1.0;

  explicit Internals(vtkAlgorithm* owner)
    : Stage(owner)
    , Histogram(Stage.GetHistogram())
  {
  }

  static etf::GreedySettings Settings(vtkGMMHistogramFilter* self);
  static bool Fit(vtkGMMHistogramFilter* self, vtkEllipsoidalGaussianTransferFunction* model, etf::GaussianMixture& mixture);
  static void WriteOutputs(vtkGMMHistogramFilter* self, const etf::GaussianMixture& mixture,
    vtkEllipsoidalGaussianTransferFunction* model, vtkTable* table, vtkEllipsoidalGaussianTransferFunction* set);
};

//------------------------------------------------------------------------------
vtkGMMHistogramFilter::vtkGMMHistogramFilter()
  : Impl(new Internals(this))
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkGMMHistogramFilter::~vtkGMMHistogramFilter() = default;

void vtkGMMHistogramFilter::SetHistogramFilter(vtkETFFeatureHistogram* histogram)
{
  if (!histogram || histogram == this->Impl->Histogram)
  {
    return;
  }
  this->Impl->Stage.SetHistogram(histogram);
  this->Impl->Histogram = histogram;
  this->Modified();
}

vtkETFFeatureHistogram* vtkGMMHistogramFilter::GetHistogramFilter()
{
  return this->Impl->Histogram;
}

namespace
{
// Forwards a histogram setter and bumps this filter's MTime only on a change.
template <typename Set>
void Forward(vtkGMMHistogramFilter* self, vtkETFFeatureHistogram* histogram, Set&& set)
{
  const vtkMTimeType before = histogram->GetMTime();
  set(histogram);
  if (histogram->GetMTime() != before)
  {
    self->Modified();
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkETFFeatureSpace* vtkGMMHistogramFilter::GetFeatureSpace()
{
  return this->Impl->Histogram->GetFeatureSpace();
}

void vtkGMMHistogramFilter::SetFeatureSpace(vtkETFFeatureSpace* space)
{
  this->Impl->Histogram->SetFeatureSpace(space);
}

void vtkGMMHistogramFilter::SetFeatureMode(int mode)
{
  if (mode != VALUE_GRADIENT_MAGNITUDE && mode != TWO_FIELDS)
  {
    vtkErrorMacro("SetFeatureMode: " << mode << " is neither VALUE_GRADIENT_MAGNITUDE nor TWO_FIELDS.");
    return;
  }
  this->GetFeatureSpace()->SetMode(mode);
}

int vtkGMMHistogramFilter::GetFeatureMode()
{
  return this->GetFeatureSpace()->GetMode();
}

void vtkGMMHistogramFilter::SetValueComponent(int component)
{
  this->GetFeatureSpace()->SetArrayComponent(0, component);
}

int vtkGMMHistogramFilter::GetValueComponent()
{
  return this->GetFeatureSpace()->GetArrayComponent(0);
}

void vtkGMMHistogramFilter::SetFeatureArray(int axis, const char* name, int component)
{
  if (axis != 0 && axis != 1)
  {
    vtkErrorMacro("SetFeatureArray: axis must be 0 or 1, not " << axis << ".");
    return;
  }
  this->GetFeatureSpace()->SetArrayName(axis, name);
  this->GetFeatureSpace()->SetArrayComponent(axis, component);
}

const char* vtkGMMHistogramFilter::GetFeatureArrayName(int axis)
{
  return this->GetFeatureSpace()->GetArrayName(axis);
}

int vtkGMMHistogramFilter::GetFeatureArrayComponent(int axis)
{
  return this->GetFeatureSpace()->GetArrayComponent(axis);
}

//------------------------------------------------------------------------------
void vtkGMMHistogramFilter::SetNumberOfBins(int n0, int n1)
{
  Forward(this, this->Impl->Histogram, [=](vtkETFFeatureHistogram* h) { h->SetNumberOfBins(n0, n1); });
}

void vtkGMMHistogramFilter::SetNumberOfBins(const int bins[2])
{
  this->SetNumberOfBins(bins[0], bins[1]);
}

int* vtkGMMHistogramFilter::GetNumberOfBins()
{
  return this->Impl->Histogram->GetNumberOfBins();
}

void vtkGMMHistogramFilter::GetNumberOfBins(int bins[2])
{
  this->Impl->Histogram->GetNumberOfBins(bins);
}

void vtkGMMHistogramFilter::SetAutomaticRange(int axis, bool automatic)
{
  if (axis != 0 && axis != 1)
  {
    vtkErrorMacro("SetAutomaticRange: axis must be 0 or 1, not " << axis << ".");
    return;
  }
  Forward(this, this->Impl->Histogram, [=](vtkETFFeatureHistogram* h) { h->SetAutomaticRange(axis, automatic); });
}

bool vtkGMMHistogramFilter::GetAutomaticRange(int axis)
{
  return this->Impl->Histogram->GetAutomaticRange(axis);
}

void vtkGMMHistogramFilter::SetRange(int axis, double minimum, double maximum)
{
  // Checked here, so that the error is this filter's.
  const std::string why = vtkETFFeatureHistogram::CheckRange(axis, minimum, maximum);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return;
  }
  Forward(this, this->Impl->Histogram, [=](vtkETFFeatureHistogram* h) { h->SetRange(axis, minimum, maximum); });
}

double* vtkGMMHistogramFilter::GetRange(int axis)
{
  return this->Impl->Histogram->GetRange(axis);
}

void vtkGMMHistogramFilter::GetRange(int axis, double range[2])
{
  this->Impl->Histogram->GetRange(axis, range);
}

double* vtkGMMHistogramFilter::GetUsedRange(int axis)
{
  return this->Impl->Histogram->GetUsedRange(axis);
}

void vtkGMMHistogramFilter::GetUsedRange(int axis, double range[2])
{
  this->Impl->Histogram->GetUsedRange(axis, range);
}

double* vtkGMMHistogramFilter::GetBinWidths()
{
  return this->Impl->Histogram->GetBinWidths();
}

void vtkGMMHistogramFilter::GetBinWidths(double widths[2])
{
  this->Impl->Histogram->GetBinWidths(widths);
}

vtkIdType vtkGMMHistogramFilter::GetNumberOfSkippedVoxels()
{
  return this->Impl->Histogram->GetNumberOfSkippedVoxels();
}

vtkIdType vtkGMMHistogramFilter::GetNumberOfOutOfRangeVoxels()
{
  return this->Impl->Histogram->GetNumberOfOutOfRangeVoxels();
}

vtkIdType vtkGMMHistogramFilter::GetNumberOfNonEmptyBins()
{
  return this->Impl->Histogram->GetNumberOfNonEmptyBins();
}

//------------------------------------------------------------------------------
int vtkGMMHistogramFilter::GetComponentLimit()
{
  return ComponentLimit;
}

void vtkGMMHistogramFilter::SetMaximumNumberOfComponents(int k)
{
  if (k < 1 || k > ComponentLimit)
  {
    vtkErrorMacro("SetMaximumNumberOfComponents(" << k << "): the number of components must be 1.." << ComponentLimit
                                                  << "; it stays " << this->MaximumNumberOfComponents << ".");
    return;
  }
  if (this->MaximumNumberOfComponents != k)
  {
    this->MaximumNumberOfComponents = k;
    this->Modified();
  }
}

void vtkGMMHistogramFilter::SetComponentCountCriterion(int criterion)
{
  if (criterion < FIXED || criterion > LIKELIHOOD_GAIN)
  {
    vtkErrorMacro("SetComponentCountCriterion(" << criterion << "): not FIXED, BIC or LIKELIHOOD_GAIN; it stays "
                                                << this->ComponentCountCriterion << ".");
    return;
  }
  if (this->ComponentCountCriterion != criterion)
  {
    this->ComponentCountCriterion = criterion;
    this->Modified();
  }
}

void vtkGMMHistogramFilter::SetBinWeighting(int weighting)
{
  if (weighting != COUNTS && weighting != LOG_COUNTS)
  {
    vtkErrorMacro("SetBinWeighting(" << weighting << "): not COUNTS or LOG_COUNTS; it stays "
                                     << this->BinWeighting << ".");
    return;
  }
  if (this->BinWeighting != weighting)
  {
    this->BinWeighting = weighting;
    this->Modified();
  }
}

const char* vtkGMMHistogramFilter::GetBinWeightingAsString()
{
  return this->BinWeighting == COUNTS ? "VoxelCount" : "LogVoxelCount";
}

void vtkGMMHistogramFilter::SetOpacityUnitDistance(double distance)
{
  if (!(distance > 0.0) || !std::isfinite(distance))
  {
    vtkErrorMacro("SetOpacityUnitDistance(" << distance << "): must be finite and > 0; it stays "
                                            << this->OpacityUnitDistance << ".");
    return;
  }
  if (this->OpacityUnitDistance != distance)
  {
    this->OpacityUnitDistance = distance;
    this->Modified();
  }
}

void vtkGMMHistogramFilter::SetFittingMode(int mode)
{
  if (mode != ONE_ROUND && mode != MULTI_ROUND)
  {
    vtkErrorMacro("SetFittingMode(" << mode << "): not ONE_ROUND or MULTI_ROUND; it stays " << this->FittingMode << ".");
    return;
  }
  if (this->FittingMode != mode)
  {
    this->FittingMode = mode;
    this->Modified();
  }
}

void vtkGMMHistogramFilter::SetNumberOfComponentsToInsert(int n)
{
  if (n < 0 || n > ComponentLimit)
  {
    vtkErrorMacro("SetNumberOfComponentsToInsert(" << n << "): must be 0.." << ComponentLimit << "; it stays "
                                                   << this->NumberOfComponentsToInsert << ".");
    return;
  }
  if (this->NumberOfComponentsToInsert != n)
  {
    this->NumberOfComponentsToInsert = n;
    this->Modified();
  }
}

int vtkGMMHistogramFilter::InsertComponents(int n)
{
  if (n < 1 || n > ComponentLimit)
  {
    vtkErrorMacro("InsertComponents(" << n << "): insert 1.." << ComponentLimit << " components.");
    return 0;
  }
  vtkEllipsoidalGaussianTransferFunction* model = this->GetInputModel();
  const int before = this->GetNumberOfInputConnections(INPUT_MODEL) > 0 && model ? model->GetNumberOfFunctions() : 0;
  this->SetFittingModeToMultiRound();
  this->SetNumberOfComponentsToInsert(n);
  this->Update();
  vtkEllipsoidalGaussianTransferFunction* fitted = this->GetTransferFunction();
  const int after = fitted ? fitted->GetNumberOfFunctions() : 0;
  return after > before ? after - before : 0;
}

//------------------------------------------------------------------------------
void vtkGMMHistogramFilter::SetInputModel(vtkEllipsoidalGaussianTransferFunction* model)
{
  this->SetInputData(INPUT_MODEL, model);
}

void vtkGMMHistogramFilter::SetInputModelConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(INPUT_MODEL, output);
}

vtkEllipsoidalGaussianTransferFunction* vtkGMMHistogramFilter::GetInputModel()
{
  if (this->GetNumberOfInputConnections(INPUT_MODEL) < 1)
  {
    return nullptr;
  }
  return vtkEllipsoidalGaussianTransferFunction::SafeDownCast(this->GetInputDataObject(INPUT_MODEL, 0));
}

vtkEllipsoidalGaussianTransferFunction* vtkGMMHistogramFilter::GetTransferFunction()
{
  return vtkEllipsoidalGaussianTransferFunction::SafeDownCast(this->GetOutputDataObject(OUTPUT_MODEL));
}

vtkTable* vtkGMMHistogramFilter::GetTableOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(OUTPUT_COMPONENTS));
}

vtkMTimeType vtkGMMHistogramFilter::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->GetFeatureSpace()->GetMTime());
}

const etf::WeightedSamples& vtkGMMHistogramFilter::GetHistogramSamples() const
{
  return this->Impl->Stage.GetSamples();
}

//------------------------------------------------------------------------------
vtkTypeBool vtkGMMHistogramFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkGMMHistogramFilter::RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // VTK cannot make the ETF set from its type name (it is not a VTK type).
  vtkInformation* info = outputVector->GetInformationObject(OUTPUT_MODEL);
  if (!vtkEllipsoidalGaussianTransferFunction::GetData(info))
  {
    vtkNew<vtkEllipsoidalGaussianTransferFunction> set;
    info->Set(vtkDataObject::DATA_OBJECT(), set);
  }
  return 1;
}

int vtkGMMHistogramFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == INPUT_DATA)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkEllipsoidalGaussianTransferFunction");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkGMMHistogramFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  const char* types[3] = { "vtkImageData", "vtkTable", "vtkEllipsoidalGaussianTransferFunction" };
  info->Set(vtkDataObject::DATA_TYPE_NAME(), types[port]);
  return 1;
}

int vtkGMMHistogramFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Port 0 is the histogram's port 0: the same extent and geometry guess.
  vtkETFFeatureHistogram* h = this->Impl->Histogram;
  h->UpdateInformation();
  vtkInformation* from = h->GetOutputInformation(0);
  vtkInformation* to = outputVector->GetInformationObject(OUTPUT_HISTOGRAM);
  to->CopyEntry(from, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  to->CopyEntry(from, vtkDataObject::ORIGIN());
  to->CopyEntry(from, vtkDataObject::SPACING());
  vtkDataObject::SetPointDataActiveScalarInfo(to, VTK_DOUBLE, 1);
  return 1;
}

int vtkGMMHistogramFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The histogram needs the whole volume, whatever piece of it is asked for.
  // Where the pipeline distributes pieces anyway (ParaView under MPI gives
  // each rank its piece whatever extent is asked for), the gradient needs
  // one ghost level beyond the piece (vtkPGMMHistogramFilter counts each
  // point once and reduces the histogram over the pieces).
  vtkInformation* inInfo = inputVector[INPUT_DATA]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  if (inInfo)
  {
    const int ghosts = inInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      ? inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      : 0;
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkGMMHistogramFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[INPUT_DATA]);
  vtkImageData* image = vtkImageData::GetData(outputVector, OUTPUT_HISTOGRAM);
  vtkTable* table = vtkTable::GetData(outputVector, OUTPUT_COMPONENTS);
  auto* set = vtkEllipsoidalGaussianTransferFunction::GetData(outputVector, OUTPUT_MODEL);
  image->Initialize();
  table->Initialize();
  set->Initialize();
  this->MeanLogLikelihood = 0.0;
  // The histogram's messages are this filter's. Without an input the
  // histogram still takes part in the agreement of a distributed histogram
  // (vtkPGMMHistogramFilter), as a failed piece: the other pieces fail with
  // this one instead of waiting for it.
  bool histogram = false;
  if (input)
  {
    histogram = this->Impl->Stage.Update(input, this->GetInputArrayInformation(0));
  }
  else
  {
    this->Impl->Stage.TakePartWithoutInput();
  }
  for (const std::string& warning : this->Impl->Stage.GetWarnings())
  {
    vtkWarningMacro(<< warning);
  }
  for (const std::string& error : this->Impl->Stage.GetErrors())
  {
    vtkErrorMacro(<< error);
  }
  if (!input)
  {
    vtkErrorMacro("No input image.");
  }
  if (!histogram)
  {
    return 0;
  }
  // The test ray of the opacity suggestions crosses the whole volume, not
  // this piece of it (under MPI each rank has a piece; all must fit alike).
  vtkInformation* inInfo = inputVector[INPUT_DATA]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    double spacing[3];
    input->GetSpacing(spacing);
    this->Impl->SmallestExtent = etf_filters::SmallestExtent(
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), spacing);
  }
  else
  {
    this->Impl->SmallestExtent = etf_filters::SmallestExtent(input);
  }
  this->Impl->VoxelSize = etf_filters::MeanVoxelSize(input);
  if (this->FitMixture)
  {
    // ONE_ROUND ignores the input model; MULTI_ROUND grows it.
    vtkEllipsoidalGaussianTransferFunction* model = this->FittingMode == MULTI_ROUND
      ? vtkEllipsoidalGaussianTransferFunction::GetData(inputVector[INPUT_MODEL])
      : nullptr;
    vtkETFFeatureSpace* space = this->Impl->Histogram->GetUsedFeatureSpace();
    if (model && !model->GetFeatureSpace()->IsCompatible(space))
    {
      vtkErrorMacro("The input model's feature space (" << model->GetFeatureSpace()->Describe()
                                                        << ") is not the one fitted (" << space->Describe()
                                                        << "): its ETFs would mean something else here.");
      return 0;
    }
    etf::GaussianMixture mixture(2);
    if (!Internals::Fit(this, model, mixture))
    {
      return 0;
    }
    this->MeanLogLikelihood = mixture.MeanLogLikelihood(this->Impl->Stage.GetSamples());
    Internals::WriteOutputs(this, mixture, model, table, set);
  }
  image->ShallowCopy(this->Impl->Histogram->GetOutput());
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
etf::GreedySettings vtkGMMHistogramFilter::Internals::Settings(vtkGMMHistogramFilter* self)
{
  etf::GreedySettings settings;
  settings.MaximumComponents = self->MaximumNumberOfComponents;
  const etf::ComponentCountCriterion criteria[3] = { etf::ComponentCountCriterion::Fixed,
    etf::ComponentCountCriterion::BIC, etf::ComponentCountCriterion::LikelihoodGain };
  settings.Criterion = criteria[self->ComponentCountCriterion];
  settings.MinimumGain = self->MinimumLikelihoodGain;
  settings.Seed = self->Seed;
  const double* widths = self->Impl->Histogram->GetBinWidths();
  settings.EM.CovarianceFloor = etf::BinCovarianceFloor(Eigen::Vector2d(widths[0], widths[1]));
  settings.Progress = [self](int k, int maximum) { self->UpdateProgress(0.3 + 0.7 * k / std::max(maximum, 1)); };
  return settings;
}

// The mixture: from scratch (ONE_ROUND, or no model), or grown from the model.
bool vtkGMMHistogramFilter::Internals::Fit(
  vtkGMMHistogramFilter* self, vtkEllipsoidalGaussianTransferFunction* model, etf::GaussianMixture& mixture)
{
  etf_filters::FitRequest request;
  request.Settings = Settings(self);
  request.Insert = self->FittingMode == MULTI_ROUND ? self->NumberOfComponentsToInsert : 0;
  request.NonEmptyBins = static_cast<std::size_t>(self->GetNumberOfNonEmptyBins());
  request.ComponentLimit = ComponentLimit;
  mixture = model ? model->ToMixture() : etf::GaussianMixture(2);
  const etf::WeightedSamples& counts = self->Impl->Stage.GetSamples();
  const etf_filters::FitOutcome outcome = self->BinWeighting == LOG_COUNTS
    ? etf_filters::FitMixture(etf_filters::LogWeighted(counts), mixture, request)
    : etf_filters::FitMixture(counts, mixture, request);
  if (!outcome.Warning.empty())
  {
    vtkWarningWithObjectMacro(self, << outcome.Warning);
  }
  if (!outcome.Ok)
  {
    vtkErrorWithObjectMacro(self, "The fit failed: " << outcome.Error << ".");
  }
  return outcome.Ok;
}

void vtkGMMHistogramFilter::Internals::WriteOutputs(vtkGMMHistogramFilter* self, const etf::GaussianMixture& mixture,
  vtkEllipsoidalGaussianTransferFunction* model, vtkTable* table, vtkEllipsoidalGaussianTransferFunction* set)
{
  vtkETFFeatureHistogram* h = self->Impl->Histogram;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> result;
  if (model)
  {
    result->DeepCopy(model);
  }
  etf_filters::ApplyMixtureKeepingLockedEdits(result, mixture);
  self->BackgroundRayOpacity = 0.0;
  if (self->SuggestOpacities)
  {
    self->BackgroundRayOpacity = etf_filters::ApplySuggestedOpacities(result, mixture,
      self->Impl->Stage.GetSamples(), self->Impl->SmallestExtent, self->Impl->VoxelSize,
      self->OpacityUnitDistance);
  }
  result->SetFeatureSpace(h->GetUsedFeatureSpace());
  // A fresh output: the set, with no undo history of how it was made.
  set->DeepCopy(result);
  etf_filters::FitProvenance provenance;
  provenance.FeatureSpace = h->GetUsedFeatureSpace();
  provenance.FittingMode = self->FittingMode == MULTI_ROUND ? "MultiRound" : "OneRound";
  provenance.Weighting = self->GetBinWeightingAsString();
  provenance.VoxelFractions = etf::VoxelFractions(mixture, self->Impl->Stage.GetSamples());
  h->GetBinWidths(provenance.BinWidths);
  h->GetUsedRange(0, provenance.UsedRange);
  h->GetUsedRange(1, provenance.UsedRange + 2);
  provenance.MeanLogLikelihood = self->MeanLogLikelihood;
  etf_filters::FillMixtureTable(table, mixture, provenance);
}

//------------------------------------------------------------------------------
void vtkGMMHistogramFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumNumberOfComponents: " << this->MaximumNumberOfComponents << "\n";
  const char* criteria[3] = { "Fixed", "BIC", "LikelihoodGain" };
  os << indent << "ComponentCountCriterion: " << criteria[this->ComponentCountCriterion] << "\n";
  os << indent << "MinimumLikelihoodGain: " << this->MinimumLikelihoodGain << "\n";
  os << indent << "FittingMode: " << (this->FittingMode == MULTI_ROUND ? "MultiRound" : "OneRound") << "\n";
  os << indent << "NumberOfComponentsToInsert: " << this->NumberOfComponentsToInsert << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "FitMixture: " << (this->FitMixture ? "On" : "Off") << "\n";
  os << indent << "BinWeighting: " << this->GetBinWeightingAsString() << "\n";
  os << indent << "SuggestOpacities: " << (this->SuggestOpacities ? "On" : "Off") << "\n";
  os << indent << "OpacityUnitDistance: " << this->OpacityUnitDistance << "\n";
  os << indent << "BackgroundRayOpacity: " << this->BackgroundRayOpacity << "\n";
  os << indent << "MeanLogLikelihood: " << this->MeanLogLikelihood << "\n";
  os << indent << "InputModel: " << this->GetInputModel() << "\n";
  os << indent << "Histogram:\n";
  this->Impl->Histogram->PrintSelf(os, indent.GetNextIndent());
}
