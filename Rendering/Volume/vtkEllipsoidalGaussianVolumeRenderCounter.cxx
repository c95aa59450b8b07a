#include "vtkEllipsoidalGaussianVolumeRenderCounter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkVolumeTexture.h"

vtkEllipsoidalGaussianVolumeRenderCounter::vtkEllipsoidalGaussianVolumeRenderCounter()
{
  this->ShaderObserver->SetClientData(this);
  this->ShaderObserver->SetCallback(&vtkEllipsoidalGaussianVolumeRenderCounter::OnUpdateShader);
}

vtkEllipsoidalGaussianVolumeRenderCounter::~vtkEllipsoidalGaussianVolumeRenderCounter() = default;

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeRenderCounter::Observe(vtkObject* mapper)
{
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, this->ShaderObserver);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeRenderCounter::OnUpdateShader(
  vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<vtkEllipsoidalGaussianVolumeRenderCounter*>(clientData)->SawUpdateShaderEvent = true;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeRenderCounter::VolumeUploaded(vtkVolumeTexture* texture)
{
  if (!texture ||
    (texture == this->LastTexture && texture->UploadTime.GetMTime() == this->LastUploadTime))
  {
    return false;
  }
  this->LastTexture = texture;
  this->LastUploadTime = texture->UploadTime.GetMTime();
  return true;
}
