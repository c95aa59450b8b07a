/**
 * @class   vtkEllipsoidalGaussianVolumeRenderCounter
 * @brief   tells the ETF mapper whether a render built its shader or uploaded its volume
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped), for
 * its cost counters (GetNumberOfShaderBuilds, GetNumberOfVolumeUploads);
 * never used for rendering.
 *
 * Shader builds: VTK 9.1's vtkOpenGLGPUVolumeRayCastMapper invokes
 * UpdateShaderEvent when it reuses its program and not when it goes through
 * BuildShader, so a render without that event built the shader.
 *
 * Volume uploads: VTK 9.1 signals none publicly. The mapper passes the
 * texture of the superclass's first assembled input (AssembledInputs, its
 * protected record, which a subclass may read); vtkVolumeTexture (an
 * installed header) stamps UploadTime at each upload, and a new texture (the
 * superclass makes one when the volume changes) is an upload too.
 */
#ifndef vtkEllipsoidalGaussianVolumeRenderCounter_h
#define vtkEllipsoidalGaussianVolumeRenderCounter_h

#include "vtkNew.h"  // For the observer (a member)
#include "vtkType.h" // For vtkMTimeType

class vtkCallbackCommand;
class vtkObject;
class vtkVolumeTexture;

class vtkEllipsoidalGaussianVolumeRenderCounter
{
public:
  vtkEllipsoidalGaussianVolumeRenderCounter();
  ~vtkEllipsoidalGaussianVolumeRenderCounter();

  /** Watch the UpdateShaderEvent of mapper (once, from its constructor). */
  void Observe(vtkObject* mapper);
  /** Before the superclass renders. */
  void BeginRender() { this->SawUpdateShaderEvent = false; }
  /** After it: true when it built its shader (no UpdateShaderEvent came). */
  bool ShaderBuilt() const { return !this->SawUpdateShaderEvent; }
  /**
   * After it: true when texture (the superclass's volume texture; null when
   * it has none) was uploaded since the last call, or is a new one.
   */
  bool VolumeUploaded(vtkVolumeTexture* texture);

private:
  static void OnUpdateShader(vtkObject*, unsigned long, void* clientData, void*);

  vtkNew<vtkCallbackCommand> ShaderObserver;
  bool SawUpdateShaderEvent = false;
  vtkVolumeTexture* LastTexture = nullptr;
  vtkMTimeType LastUploadTime = 0;
};

#endif
