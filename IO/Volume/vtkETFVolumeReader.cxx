#include "vtkETFVolumeReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDICOMImageReader.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredPointsReader.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cctype>

vtkStandardNewMacro(vtkETFVolumeReader);

namespace
{
std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const char* suffix)
{
  const std::string s(suffix);
  return text.size() >= s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0;
}

// Collects the first error (and counts all) of the inner reader and of its
// executive, so that the user sees one message from this reader instead.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (this->Count++ == 0 && callData)
    {
      this->First = static_cast<const char*>(callData);
      // VTK's messages end in a newline (and often start with a location).
      while (!this->First.empty() && std::isspace(static_cast<unsigned char>(this->First.back())))
      {
        this->First.pop_back();
      }
    }
  }
  int Count = 0;
  std::string First;
};
} // namespace

vtkETFVolumeReader::vtkETFVolumeReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkETFVolumeReader::~vtkETFVolumeReader()
{
  this->SetFileName(nullptr);
}

const char* vtkETFVolumeReader::FormatForFileName(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return nullptr;
  }
  if (vtksys::SystemTools::FileIsDirectory(fileName))
  {
    return "DICOM";
  }
  const std::string name = Lower(fileName);
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
    return "NRRD";
  if (EndsWith(name, ".vti"))
    return "VTI";
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
    return "MetaImage";
  if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz") || EndsWith(name, ".hdr") ||
    EndsWith(name, ".img"))
    return "NIfTI";
  if (EndsWith(name, ".dcm"))
    return "DICOM";
  if (EndsWith(name, ".vtk"))
    return "legacy VTK";
  return nullptr;
}

bool vtkETFVolumeReader::ReadVolume()
{
  if (this->ReadTime > this->GetMTime())
  {
    return this->Volume != nullptr; // this file name was tried already
  }
  this->ReadTime.Modified();
  this->Volume = nullptr;
  this->FormatName.clear();
  const char* format = FormatForFileName(this->FileName);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no file name set");
    return false;
  }
  if (!format)
  {
    vtkErrorMacro(<< "cannot read '" << this->FileName
                  << "': unknown volume format (known: .nrrd .nhdr .vti .mha .mhd .nii .nii.gz "
                     ".hdr .dcm .vtk or a DICOM folder)");
    return false;
  }
  const bool folder = vtksys::SystemTools::FileIsDirectory(this->FileName);
  if (!folder && !vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro(<< "cannot read '" << this->FileName << "': no such file");
    return false;
  }

  const std::string kind = format;
  vtkSmartPointer<vtkAlgorithm> reader;
  vtkXMLReader* observeParser = nullptr; // its XML parser reports on its own
  if (kind == "NRRD")
  {
    auto r = vtkSmartPointer<vtkNrrdReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (kind == "VTI")
  {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    r->SetFileName(this->FileName);
    observeParser = r;
    reader = r;
  }
  else if (kind == "MetaImage")
  {
    auto r = vtkSmartPointer<vtkMetaImageReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (kind == "NIfTI")
  {
    auto r = vtkSmartPointer<vtkNIFTIImageReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (kind == "DICOM")
  {
    auto r = vtkSmartPointer<vtkDICOMImageReader>::New();
    if (folder)
    {
      r->SetDirectoryName(this->FileName);
    }
    else
    {
      r->SetFileName(this->FileName);
    }
    reader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkStructuredPointsReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }

  vtkNew<ErrorCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  if (observeParser)
  {
    observeParser->SetParserErrorObserver(errors);
    observeParser->SetReaderErrorObserver(errors);
  }
  reader->Update();

  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  std::string problem;
  if (errors->Count > 0 || reader->GetErrorCode() != 0)
  {
    problem = errors->First.empty() ? std::string("the reader failed") : errors->First;
  }
  else if (!image || image->GetNumberOfPoints() < 1)
  {
    problem = "it holds no image data (an empty volume or another data set type)";
  }
  else if (!image->GetPointData()->GetScalars())
  {
    problem = "its image has no point scalars";
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< "cannot read '" << this->FileName << "' as " << kind << ": " << problem);
    return false;
  }
  this->Volume = vtkSmartPointer<vtkImageData>::New();
  this->Volume->ShallowCopy(image);
  this->FormatName = kind;
  return true;
}

int vtkETFVolumeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // A failed read is reported once (ReadVolume) and gives an empty extent,
  // not a failed request (which would add the executive's own error).
  if (!this->ReadVolume())
  {
    int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    return 1;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Volume->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Volume->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Volume->GetOrigin(), 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Volume->GetDirectionMatrix()->GetData(), 9);
  vtkDataArray* scalars = this->Volume->GetPointData()->GetScalars();
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, scalars->GetDataType(), scalars->GetNumberOfComponents());
  return 1;
}

int vtkETFVolumeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!this->ReadVolume())
  {
    output->Initialize();
    return 1;
  }
  output->ShallowCopy(this->Volume);
  return 1;
}

void vtkETFVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FormatName: " << this->FormatName << "\n";
}
