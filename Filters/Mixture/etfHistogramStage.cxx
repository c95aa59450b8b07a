#include "etfHistogramStage.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkETFFeatureHistogram.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkTable.h"
#include "vtkTimeStamp.h"

namespace etf_filters
{
// Collects what the histogram filter and its executive report, so that the
// owner reports it (its observers see it, and nothing is printed by an object
// the user never created). The executive's "returned failure" message is
// dropped: the owner's own executive says the same.
class MessageRelay : public vtkCommand
{
public:
  static MessageRelay* New() { return new MessageRelay; }
  void Execute(vtkObject* caller, unsigned long event, void* callData) override
  {
    if (event == vtkCommand::ProgressEvent)
    {
      this->Owner->UpdateProgress(0.3 * *static_cast<double*>(callData));
      return;
    }
    if (vtkExecutive::SafeDownCast(caller) || !callData)
    {
      return;
    }
    // "ERROR: In file, line n\nvtkClass (0x...): text\n\n": keep the text.
    std::string text = static_cast<const char*>(callData);
    const std::size_t line = text.find('\n');
    text = line == std::string::npos ? text : text.substr(line + 1);
    const std::size_t header = text.find("): ");
    text = header == std::string::npos ? text : text.substr(header + 3);
    text.erase(text.find_last_not_of("\n ") + 1);
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)->push_back(text);
  }
  std::vector<std::string>* Errors = nullptr;
  std::vector<std::string>* Warnings = nullptr;
  vtkAlgorithm* Owner = nullptr;
};

HistogramStage::HistogramStage(vtkAlgorithm* owner)
  : Histogram(vtkSmartPointer<vtkETFFeatureHistogram>::New())
  , Relay(vtkSmartPointer<MessageRelay>::New())
  , InputCopy(vtkSmartPointer<vtkImageData>::New())
{
  this->Relay->Owner = owner;
  this->Relay->Errors = &this->Errors;
  this->Relay->Warnings = &this->Warnings;
  this->Attach();
}

void HistogramStage::Attach()
{
  this->Histogram->SetInputData(this->InputCopy);
  for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent, vtkCommand::ProgressEvent })
  {
    this->Histogram->AddObserver(event, this->Relay);
  }
  this->Histogram->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Relay);
}

void HistogramStage::SetHistogram(vtkETFFeatureHistogram* histogram)
{
  vtkETFFeatureHistogram* old = this->Histogram;
  histogram->SetFeatureSpace(old->GetFeatureSpace());
  histogram->SetNumberOfBins(old->GetNumberOfBins());
  for (int a = 0; a < 2; ++a)
  {
    if (old->GetAutomaticRange(a))
    {
      histogram->SetAutomaticRange(a, true);
    }
    else
    {
      histogram->SetRange(a, old->GetRange(a)[0], old->GetRange(a)[1]);
    }
  }
  old->RemoveObserver(this->Relay);
  old->GetExecutive()->RemoveObserver(this->Relay);
  this->Histogram = histogram;
  this->Attach();
  this->ArrayInformationTime = 0; // forward the array choice again
  this->SamplesTime = 0;
}

HistogramStage::~HistogramStage() = default;

void HistogramStage::TakePartWithoutInput()
{
  this->Errors.clear();
  this->Warnings.clear();
  this->CopiedInput = nullptr;
  this->Histogram->TakePartWithoutInput();
}

bool HistogramStage::Update(vtkImageData* input, vtkInformation* arrayInformation)
{
  this->Errors.clear();
  this->Warnings.clear();
  if (input != this->CopiedInput || input->GetMTime() > this->CopyTime)
  {
    this->InputCopy->ShallowCopy(input);
    this->CopiedInput = input;
    this->CopyTime = this->InputCopy->GetMTime();
  }
  if (arrayInformation->GetMTime() != this->ArrayInformationTime)
  {
    this->Histogram->SetInputArrayToProcess(0, arrayInformation);
    this->ArrayInformationTime = arrayInformation->GetMTime();
  }
  // A failed histogram marks its outputs DATA_NOT_GENERATED: this Update
  // executes it again (its error reported again), on every piece alike.
  this->Histogram->Update();
  if (!this->Errors.empty() || this->Histogram->GetOutput()->GetNumberOfPoints() == 0)
  {
    return false;
  }
  vtkTable* samples = this->Histogram->GetSamplesOutput();
  if (samples->GetMTime() != this->SamplesTime)
  {
    this->Samples = etf::WeightedSamples();
    this->Samples.Dimension = 2;
    vtkDataArray* centroids[2] = { vtkArrayDownCast<vtkDataArray>(samples->GetColumnByName("Centroid0")),
      vtkArrayDownCast<vtkDataArray>(samples->GetColumnByName("Centroid1")) };
    vtkDataArray* counts = vtkArrayDownCast<vtkDataArray>(samples->GetColumnByName("Count"));
    for (vtkIdType r = 0; r < samples->GetNumberOfRows(); ++r)
    {
      const double point[2] = { centroids[0]->GetComponent(r, 0), centroids[1]->GetComponent(r, 0) };
      this->Samples.Add(point, counts->GetComponent(r, 0));
    }
    this->SamplesTime = samples->GetMTime();
  }
  return true;
}
} // namespace etf_filters
