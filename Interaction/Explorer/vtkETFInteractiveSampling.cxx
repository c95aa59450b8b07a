#include "vtkETFInteractiveSampling.h"

#include "vtkCommand.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkETFInteractiveSampling);

vtkETFInteractiveSampling::vtkETFInteractiveSampling() = default;

vtkETFInteractiveSampling::~vtkETFInteractiveSampling()
{
  this->RemoveAllInteractionSources();
}

void vtkETFInteractiveSampling::SetMapper(vtkGPUVolumeRayCastMapper* mapper)
{
  if (this->Mapper == mapper)
  {
    return;
  }
  if (this->Depth > 0 && this->Mapper)
  {
    // Give the old mapper its still sampling back before letting go of it.
    this->Mapper->SetSampleDistance(static_cast<float>(this->StillSampleDistance));
    this->Mapper->SetImageSampleDistance(this->StillImageSampleDistance);
    this->Mapper->SetAutoAdjustSampleDistances(this->StillAutoAdjust);
    this->Depth = 0;
  }
  this->Mapper = mapper;
  this->Modified();
}

vtkGPUVolumeRayCastMapper* vtkETFInteractiveSampling::GetMapper()
{
  return this->Mapper;
}

void vtkETFInteractiveSampling::AddInteractionSource(vtkObject* source)
{
  if (!source)
  {
    return;
  }
  Source s;
  s.Object = source;
  s.Start = source->AddObserver(
    vtkCommand::StartInteractionEvent, this, &vtkETFInteractiveSampling::StartInteraction);
  s.End = source->AddObserver(
    vtkCommand::EndInteractionEvent, this, &vtkETFInteractiveSampling::EndInteraction);
  this->Sources.push_back(s);
}

void vtkETFInteractiveSampling::RemoveAllInteractionSources()
{
  for (const Source& s : this->Sources)
  {
    s.Object->RemoveObserver(s.Start);
    s.Object->RemoveObserver(s.End);
  }
  this->Sources.clear();
}

double vtkETFInteractiveSampling::GetStillSampleDistance()
{
  if (this->Depth > 0 || !this->Mapper)
  {
    return this->StillSampleDistance;
  }
  return this->Mapper->GetSampleDistance();
}

void vtkETFInteractiveSampling::StartInteraction()
{
  if (this->Depth++ > 0)
  {
    return;
  }
  ++this->NumberOfInteractions;
  if (this->Mapper)
  {
    this->StillSampleDistance = this->Mapper->GetSampleDistance();
    this->StillImageSampleDistance = this->Mapper->GetImageSampleDistance();
    this->StillAutoAdjust = this->Mapper->GetAutoAdjustSampleDistances();
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(
      static_cast<float>(this->StillSampleDistance * this->InteractiveSampleDistanceFactor));
    this->Mapper->SetImageSampleDistance(this->InteractiveImageSampleDistance);
  }
  this->InvokeEvent(vtkCommand::StartInteractionEvent);
}

void vtkETFInteractiveSampling::EndInteraction()
{
  if (this->Depth == 0 || --this->Depth > 0)
  {
    return; // unmatched end, or an inner interaction
  }
  if (this->Mapper)
  {
    this->Mapper->SetSampleDistance(static_cast<float>(this->StillSampleDistance));
    this->Mapper->SetImageSampleDistance(this->StillImageSampleDistance);
    this->Mapper->SetAutoAdjustSampleDistances(this->StillAutoAdjust);
  }
  this->InvokeEvent(vtkCommand::EndInteractionEvent);
}

void vtkETFInteractiveSampling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InteractiveSampleDistanceFactor: " << this->InteractiveSampleDistanceFactor
     << "\n";
  os << indent << "InteractiveImageSampleDistance: " << this->InteractiveImageSampleDistance
     << "\n";
  os << indent << "Interacting: " << (this->Depth > 0) << "\n";
  os << indent << "NumberOfInteractions: " << this->NumberOfInteractions << "\n";
  os << indent << "Sources: " << this->Sources.size() << "\n";
}
