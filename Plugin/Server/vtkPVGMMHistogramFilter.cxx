#include "vtkPVGMMHistogramFilter.h"

#include "vtkETFJSONWriter.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkPVGMMHistogramFilter);

vtkPVGMMHistogramFilter::vtkPVGMMHistogramFilter() = default;
vtkPVGMMHistogramFilter::~vtkPVGMMHistogramFilter() = default;

void vtkPVGMMHistogramFilter::SetCustomRange0(double minimum, double maximum)
{
  const double range[2] = { minimum, maximum };
  this->SetCustomRange(0, this->UseCustomRanges[0], range);
}

void vtkPVGMMHistogramFilter::SetCustomRange1(double minimum, double maximum)
{
  const double range[2] = { minimum, maximum };
  this->SetCustomRange(1, this->UseCustomRanges[1], range);
}

void vtkPVGMMHistogramFilter::SetCustomRange(int axis, bool custom, const double range[2])
{
  this->UseCustomRanges[axis] = custom;
  this->CustomRanges[axis][0] = range[0];
  this->CustomRanges[axis][1] = range[1];
  if (custom)
  {
    this->SetRange(axis, range[0], range[1]); // reports a bad range
  }
  else
  {
    this->SetAutomaticRange(axis, true);
  }
}

const char* vtkPVGMMHistogramFilter::GetTransferFunctionJSON()
{
  return this->TransferFunctionJSON.c_str();
}

int vtkPVGMMHistogramFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->TransferFunctionJSON.clear();
  const int ok = this->Superclass::RequestData(request, inputVector, outputVector);
  vtkEllipsoidalGaussianTransferFunction* set =
    vtkEllipsoidalGaussianTransferFunction::GetData(outputVector, OUTPUT_MODEL);
  if (ok && set && set->GetNumberOfFunctions() > 0)
  {
    this->TransferFunctionJSON = vtkETFJSONWriter::ToString(set);
  }
  vtkTable* table = vtkTable::GetData(outputVector, OUTPUT_COMPONENTS);
  vtkMultiProcessController* controller = this->GetController();
  if (controller && controller->GetLocalProcessId() > 0)
  {
    vtkImageData::GetData(outputVector, OUTPUT_HISTOGRAM)->Initialize();
    table->Initialize();
  }
  // Every rank's table carries the set it fitted (the same on every rank;
  // Python reaches it without wrapping this plugin's classes).
  if (!this->TransferFunctionJSON.empty())
  {
    vtkNew<vtkStringArray> json;
    json->SetName("ETFSetJSON");
    json->InsertNextValue(this->TransferFunctionJSON);
    table->GetFieldData()->AddArray(json);
  }
  return ok;
}

void vtkPVGMMHistogramFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int a = 0; a < 2; ++a)
  {
    os << indent << "UseCustomRange" << a << ": " << this->UseCustomRanges[a] << " ("
       << this->CustomRanges[a][0] << ", " << this->CustomRanges[a][1] << ")\n";
  }
}
