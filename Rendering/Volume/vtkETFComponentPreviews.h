/**
 * @class   vtkETFComponentPreviews
 * @brief   renders each ETF of a set alone with one camera: the paper's
 *          per-component previews (Fig. 1a), one thumbnail per ETF
 *
 * Every ETF is rendered on its own (hidden ones too, made visible for their
 * thumbnail, so a user sees what showing it would add) with the volume, camera,
 * volume property and sample distance given, into a render window the caller
 * owns (on screen, off screen or vtkEGLHeadlessRenderWindow). Update()
 * re-renders only the thumbnails whose ETF, or whose shared settings (input,
 * camera, size, property, sample distance), changed since the last Update:
 * after one edit, one thumbnail is rendered.
 */
#ifndef vtkETFComponentPreviews_h
#define vtkETFComponentPreviews_h

#include "vtkObject.h"
#include "vtketfRenderingVolumeModule.h" // For export macro

#include <memory> // For std::unique_ptr

class vtkCamera;
class vtkEllipsoidalGaussianTransferFunction;
class vtkImageData;
class vtkRenderWindow;
class vtkVolumeProperty;

class VTKETFRENDERINGVOLUME_EXPORT vtkETFComponentPreviews : public vtkObject
{
public:
  static vtkETFComponentPreviews* New();
  vtkTypeMacro(vtkETFComponentPreviews, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The volume rendered (point scalars, as for vtkEllipsoidalGaussianVolumeMapper). */
  void SetInputData(vtkImageData* volume);
  /** The ETF set whose ETFs get one thumbnail each. */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions);
  /** The camera every thumbnail uses (its parameters are copied at each Update). */
  void SetCamera(vtkCamera* camera);
  /** Volume property (opacity unit distance, interpolation); a default one if unset. */
  void SetVolumeProperty(vtkVolumeProperty* property);
  /** The window the thumbnails are rendered in (resized to the thumbnail size). */
  void SetRenderWindow(vtkRenderWindow* window);

  /** Thumbnail size in pixels. Initial value 128 x 128. */
  vtkSetVector2Macro(Size, int);
  /** Thumbnail size in pixels. */
  vtkGetVector2Macro(Size, int);
  /** Ray sample distance in world units. Initial value 1. */
  vtkSetMacro(SampleDistance, double);
  /** Ray sample distance in world units. */
  vtkGetMacro(SampleDistance, double);

  /**
   * Render the thumbnails that are out of date; returns how many were
   * rendered (-1 and vtkErrorMacro when the input, set or window is missing).
   */
  int Update();
  /** Thumbnail of ETF index as RGB vtkImageData (nullptr before Update or out of range). */
  vtkImageData* GetPreview(int index);
  /** Number of thumbnails (the number of ETFs at the last Update). */
  int GetNumberOfPreviews();
  /** Thumbnails rendered since construction (for tests and benchmarks). */
  vtkGetMacro(NumberOfPreviewRenders, int);

protected:
  vtkETFComponentPreviews();
  ~vtkETFComponentPreviews() override;

  int Size[2] = { 128, 128 };
  double SampleDistance = 1.0;
  int NumberOfPreviewRenders = 0;

private:
  vtkETFComponentPreviews(const vtkETFComponentPreviews&) = delete;
  void operator=(const vtkETFComponentPreviews&) = delete;

  struct Internals;
  struct SharedKey;
  SharedKey CurrentSharedKey(vtkVolumeProperty* property);
  std::unique_ptr<Internals> Impl;
};

#endif
