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

#include <cctype>

vtkStandardNewMacro(vtkETFVolumeReader);

namespace
{
// vtkNrrdReader, never replaced through the object factory. VTK's
// IOMPIImage module registers vtkPNrrdReader as the factory's vtkNrrdReader
// as soon as it is loaded (Python's `import vtkmodules.all` loads it), and in
// VTK 9.1 that reader fails on every file unless an MPI controller exists
// ("No MPI Controller available"). The factory looks overrides up by class
// name, and this name has none.
class etfSerialNrrdReader : public vtkNrrdReader
{
public:
  static etfSerialNrrdReader* New();
  vtkTypeMacro(etfSerialNrrdReader, vtkNrrdReader);

protected:
  etfSerialNrrdReader() = default;
  ~etfSerialNrrdReader() override = default;

private:
  etfSerialNrrdReader(const etfSerialNrrdReader&) = delete;
  void operator=(const etfSerialNrrdReader&) = delete;
};
vtkStandardNewMacro(etfSerialNrrdReader);

// The one list of the extensions this reader knows (lower case) and the
// format each selects; the usage texts and error messages are made from it.
struct Extension
{
  const char* Suffix;
  const char* Format;
};
constexpr Extension Extensions[] = { { ".nrrd", "NRRD" }, { ".nhdr", "NRRD" }, { ".vti", "VTI" },
  { ".mha", "MetaImage" }, { ".mhd", "MetaImage" }, { ".nii", "NIfTI" }, { ".nii.gz", "NIfTI" },
  { ".hdr", "NIfTI" }, { ".img", "NIfTI" }, { ".dcm", "DICOM" }, { ".vtk", "legacy VTK" } };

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
  const std::string name = vtksys::SystemTools::LowerCase(fileName);
  for (const Extension& extension : Extensions)
  {
    if (vtksys::SystemTools::StringEndsWith(name, extension.Suffix))
    {
      return extension.Format;
    }
  }
  return nullptr;
}

const char* vtkETFVolumeReader::GetSupportedExtensions()
{
  static const std::string list = [] {
    std::string text;
    for (const Extension& extension : Extensions)
    {
      text += (text.empty() ? "" : " ") + std::string(extension.Suffix);
    }
    return text + " or a DICOM folder";
  }();
  return list.c_str();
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
                  << "': unknown volume format (known: " << GetSupportedExtensions() << ")");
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
    auto r = vtkSmartPointer<etfSerialNrrdReader>::New();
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
