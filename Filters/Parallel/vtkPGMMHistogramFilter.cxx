#include "vtkPGMMHistogramFilter.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPETFFeatureHistogram.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkPGMMHistogramFilter);

vtkPGMMHistogramFilter::vtkPGMMHistogramFilter()
{
  vtkNew<vtkPETFFeatureHistogram> histogram;
  this->ParallelHistogram = histogram; // owned by the superclass from here on
  this->SetHistogramFilter(histogram);
}

vtkPGMMHistogramFilter::~vtkPGMMHistogramFilter() = default;

void vtkPGMMHistogramFilter::SetController(vtkMultiProcessController* controller)
{
  if (controller != this->ParallelHistogram->GetController())
  {
    this->ParallelHistogram->SetController(controller);
    this->Modified();
  }
}

vtkMultiProcessController* vtkPGMMHistogramFilter::GetController()
{
  return this->ParallelHistogram->GetController();
}

int vtkPGMMHistogramFilter::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The internal histogram gets the piece as a data object: tell it which
  // extent is the whole volume's (it decides whose the shared planes are).
  // Pipeline meta-data, so here and not while executing.
  vtkInformation* inInfo = inputVector[INPUT_DATA]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    this->ParallelHistogram->SetGlobalExtent(inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
  }
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

int vtkPGMMHistogramFilter::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The superclass asks for the whole extent and one ghost level more.
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkMultiProcessController* controller = this->GetController();
  vtkInformation* inInfo = inputVector[INPUT_DATA]->GetInformationObject(0);
  if (controller && controller->GetNumberOfProcesses() > 1 && inInfo)
  {
    vtkPETFFeatureHistogram::RequestPiece(inInfo, controller->GetLocalProcessId(),
      controller->GetNumberOfProcesses(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()));
  }
  return 1;
}

int vtkPGMMHistogramFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int ok = this->Superclass::RequestData(request, inputVector, outputVector);
  if (!ok)
  {
    // A failed execution (an error on any rank is one on every rank) is not
    // up to date: the next Update executes on every rank, not only on those
    // whose input changed, which would wait for the others in a reduction.
    for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    {
      outputVector->GetInformationObject(port)->Set(vtkDemandDrivenPipeline::DATA_NOT_GENERATED(), 1);
    }
  }
  return ok;
}

void vtkPGMMHistogramFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->GetController() << "\n";
}
