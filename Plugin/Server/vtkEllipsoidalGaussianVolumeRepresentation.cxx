#include "vtkEllipsoidalGaussianVolumeRepresentation.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkETFJSONReader.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkPVLODVolume.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkEllipsoidalGaussianVolumeRepresentation);

namespace
{
// The point extent of the cells without a ghost flag (the piece the reader
// gave, before the ghost layer was added); the whole extent when none is a ghost.
bool OwnedPointExtent(vtkImageData* image, int owned[6])
{
  int extent[6];
  image->GetExtent(extent);
  std::copy(extent, extent + 6, owned);
  auto* ghosts = vtkArrayDownCast<vtkUnsignedCharArray>(
    image->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (!ghosts || image->GetNumberOfCells() == 0)
  {
    return false;
  }
  int cells[3];
  for (int a = 0; a < 3; ++a)
  {
    cells[a] = std::max(extent[2 * a + 1] - extent[2 * a], 1);
  }
  int lo[3] = { cells[0], cells[1], cells[2] }, hi[3] = { -1, -1, -1 };
  const unsigned char* flags = ghosts->GetPointer(0);
  const vtkIdType n = ghosts->GetNumberOfTuples();
  bool anyGhost = false;
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (flags[c] & vtkDataSetAttributes::DUPLICATECELL)
    {
      anyGhost = true;
      continue;
    }
    const int ijk[3] = { static_cast<int>(c % cells[0]), static_cast<int>((c / cells[0]) % cells[1]),
      static_cast<int>(c / (static_cast<vtkIdType>(cells[0]) * cells[1])) };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], ijk[a]);
      hi[a] = std::max(hi[a], ijk[a]);
    }
  }
  if (!anyGhost || hi[0] < 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (extent[2 * a + 1] > extent[2 * a]) // a flat axis has no cells along it
    {
      owned[2 * a] = extent[2 * a] + lo[a];
      owned[2 * a + 1] = extent[2 * a] + hi[a] + 1;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeRepresentation::vtkEllipsoidalGaussianVolumeRepresentation()
{
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  mapper->SetTransferFunction(this->TransferFunction);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetLockSampleDistanceToInputSpacing(1);
  this->VolumeMapper = mapper;
  this->Property->SetInterpolationTypeToLinear();
}

vtkEllipsoidalGaussianVolumeRepresentation::~vtkEllipsoidalGaussianVolumeRepresentation() = default;

vtkEllipsoidalGaussianVolumeMapper* vtkEllipsoidalGaussianVolumeRepresentation::GetEllipsoidalGaussianMapper()
{
  return vtkEllipsoidalGaussianVolumeMapper::SafeDownCast(this->VolumeMapper);
}

vtkEllipsoidalGaussianTransferFunction* vtkEllipsoidalGaussianVolumeRepresentation::GetTransferFunction()
{
  return this->TransferFunction;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeRepresentation::SetTransferFunctionJSON(const char* text)
{
  const std::string json = text ? text : "";
  if (json == this->TransferFunctionJSON)
  {
    return;
  }
  if (json.empty())
  {
    this->TransferFunction->Initialize();
  }
  else
  {
    vtkNew<vtkETFJSONReader> reader;
    reader->SetInputString(json);
    reader->ReadFromInputStringOn();
    reader->Update();
    vtkEllipsoidalGaussianTransferFunction* read = reader->GetOutput();
    if (*reader->GetLastError() || !read)
    {
      vtkErrorMacro("The ETF Set property is not a valid ETF set: " << reader->GetLastError());
      return;
    }
    this->TransferFunction->DeepCopy(read);
  }
  this->TransferFunctionJSON = json;
  this->MarkModified();
}

void vtkEllipsoidalGaussianVolumeRepresentation::SetIntegrationMode(int mode)
{
  this->GetEllipsoidalGaussianMapper()->SetIntegrationMode(mode);
  this->MarkModified();
}

void vtkEllipsoidalGaussianVolumeRepresentation::SetGradientMagnitudeSource(int source)
{
  this->GetEllipsoidalGaussianMapper()->SetGradientMagnitudeSource(source);
  this->MarkModified();
}

void vtkEllipsoidalGaussianVolumeRepresentation::SetEmptySpaceSkipping(bool skipping)
{
  this->GetEllipsoidalGaussianMapper()->SetEmptySpaceSkipping(skipping);
  this->MarkModified();
}

void vtkEllipsoidalGaussianVolumeRepresentation::SetSampleDistance(double distance)
{
  vtkEllipsoidalGaussianVolumeMapper* mapper = this->GetEllipsoidalGaussianMapper();
  if (distance > 0.0)
  {
    mapper->SetLockSampleDistanceToInputSpacing(0);
    mapper->SetSampleDistance(static_cast<float>(distance));
  }
  else
  {
    mapper->SetLockSampleDistanceToInputSpacing(1);
  }
  this->MarkModified();
}

void vtkEllipsoidalGaussianVolumeRepresentation::SetCropping(int cropping)
{
  this->UserCropping = cropping != 0;
  this->MarkModified();
}

//------------------------------------------------------------------------------
int vtkEllipsoidalGaussianVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  // One ghost level for the gradient at the piece's border.
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(i);
    const int ghosts = inInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      ? inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      : 0;
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + 1);
  }
  return 1;
}

int vtkEllipsoidalGaussianVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (!input || !input->HasAnyGhostCells())
  {
    this->HasGhostLayer = false;
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  // The superclass would crop the ghost cells away (and with them the
  // neighbours the gradient needs); keep them and crop in the mapper instead.
  vtkMath::UninitializeBounds(this->DataBounds);
  vtkNew<vtkImageData> cache;
  cache->ShallowCopy(input);
  int owned[6];
  this->HasGhostLayer = OwnedPointExtent(cache, owned);
  double origin[3], spacing[3];
  cache->GetOrigin(origin);
  cache->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    // Axis-aligned images (ParaView's readers); the direction matrix is not applied here.
    this->OwnedBounds[2 * a] = origin[a] + owned[2 * a] * spacing[a];
    this->OwnedBounds[2 * a + 1] = origin[a] + owned[2 * a + 1] * spacing[a];
  }
  this->Actor->SetEnableLOD(0);
  this->VolumeMapper->SetInputData(cache);
  this->OutlineSource->SetBounds(this->OwnedBounds);
  this->OutlineSource->GetBounds(this->DataBounds);
  this->OutlineSource->Update();
  this->DataSize = cache->GetActualMemorySize();
  vtkStreamingDemandDrivenPipeline::GetWholeExtent(inputVector[0]->GetInformationObject(0), this->WholeExtent);
  this->Cache = cache.GetPointer();
  // Skip vtkImageVolumeRepresentation::RequestData (done above, ghosts kept).
  return this->vtkVolumeRepresentation::RequestData(request, inputVector, outputVector);
}

void vtkEllipsoidalGaussianVolumeRepresentation::UpdateMapperParameters()
{
  this->VolumeMapper->SetCropping(this->UserCropping);
  this->Superclass::UpdateMapperParameters(); // sets the user's planes when cropping
  if (!this->HasGhostLayer)
  {
    return;
  }
  double planes[6];
  std::copy(this->OwnedBounds, this->OwnedBounds + 6, planes);
  if (this->UserCropping)
  {
    const double* user = this->VolumeMapper->GetCroppingRegionPlanes();
    for (int a = 0; a < 3; ++a)
    {
      planes[2 * a] = std::max(planes[2 * a], std::min(user[2 * a], user[2 * a + 1]));
      planes[2 * a + 1] = std::min(planes[2 * a + 1], std::max(user[2 * a], user[2 * a + 1]));
    }
  }
  else
  {
    this->VolumeMapper->SetCroppingRegionFlagsToSubVolume();
  }
  this->VolumeMapper->SetCropping(1);
  this->VolumeMapper->SetCroppingRegionPlanes(planes);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ETFs: " << this->TransferFunction->GetNumberOfFunctions() << "\n";
  os << indent << "UserCropping: " << this->UserCropping << "\n";
  os << indent << "HasGhostLayer: " << this->HasGhostLayer << "\n";
}
