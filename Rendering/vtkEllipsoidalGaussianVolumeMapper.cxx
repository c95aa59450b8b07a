#include "vtkEllipsoidalGaussianVolumeMapper.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkEllipsoidalGaussianVolumeMapper);

vtkEllipsoidalGaussianVolumeMapper::vtkEllipsoidalGaussianVolumeMapper() = default;
vtkEllipsoidalGaussianVolumeMapper::~vtkEllipsoidalGaussianVolumeMapper() = default;

void vtkEllipsoidalGaussianVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
