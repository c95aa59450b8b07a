#ifndef vtkEllipsoidalGaussianVolumeMapper_h
#define vtkEllipsoidalGaussianVolumeMapper_h

#include "vtkETFRenderingModule.h" // For export macro
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

class VTKETFRENDERING_EXPORT vtkEllipsoidalGaussianVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkEllipsoidalGaussianVolumeMapper* New();
  vtkTypeMacro(vtkEllipsoidalGaussianVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkEllipsoidalGaussianVolumeMapper();
  ~vtkEllipsoidalGaussianVolumeMapper() override;

private:
  vtkEllipsoidalGaussianVolumeMapper(const vtkEllipsoidalGaussianVolumeMapper&) = delete;
  void operator=(const vtkEllipsoidalGaussianVolumeMapper&) = delete;
};

#endif
