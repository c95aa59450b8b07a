/**
 * @class   vtkEllipsoidalGaussianReferenceRenderer
 * @brief   exact CPU rendering of a volume with ellipsoidal Gaussian transfer functions
 *
 * The truth that the GPU mapper (vtkEllipsoidalGaussianVolumeMapper) is
 * measured against. For every pixel centre of an image of ImageSize, a ray
 * from the vtkCamera (the camera's composite projection for the image's
 * aspect, inverted, from the near to the far clipping plane) is clipped to the
 * volume's voxel-centre box (vtkImageData::GetBounds, the box VTK's GPU ray
 * caster marches through), and the emission-absorption equation is integrated
 * along it in double precision by etf::ReferenceIntegrator: trilinear
 * features, adaptive sub-steps of at most MaximumStep voxels with the exact
 * segment integral on each (Documentation/reference-renderer.md).
 *
 * Features (render model) are those of the transfer function's
 * vtkETFFeatureSpace: VALUE_GRADIENT_MAGNITUDE = (trilinear value of the
 * axis-0 array's component, magnitude of the trilinear central-difference
 * gradient in world units, with positions clamped to the box); TWO_FIELDS =
 * (the trilinear values of the two axes' components). The CPU reads any point
 * array and component the feature space names, the tuple magnitude (-1)
 * and two different arrays included; an array or component the input does
 * not have is an error.
 *
 * The output is a W x H x 1 vtkImageData with a 4-component double array
 * "RGBA": premultiplied colour over a black background and opacity; pixel
 * (i, j) has j = 0 at the bottom, as vtkRenderWindow::GetRGBAPixelData.
 * Rows run in parallel with vtkSMPTools.
 */
#ifndef vtkEllipsoidalGaussianReferenceRenderer_h
#define vtkEllipsoidalGaussianReferenceRenderer_h

#include "vtketfRenderingReferenceModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For members

class vtkCamera;
class vtkEllipsoidalGaussianTransferFunction;
class vtkImageData;
class vtkVolume;
class vtkVolumeProperty;

class VTKETFRENDERINGREFERENCE_EXPORT vtkEllipsoidalGaussianReferenceRenderer : public vtkObject
{
public:
  static vtkEllipsoidalGaussianReferenceRenderer* New();
  vtkTypeMacro(vtkEllipsoidalGaussianReferenceRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The volume (point scalars). Required. */
  void SetInputData(vtkImageData* input);
  vtkImageData* GetInput();
  ///@}

  ///@{
  /** The ETF set and its feature space; only visible ETFs contribute. Required. */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions);
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();
  ///@}

  ///@{
  /** The camera (with its clipping range, as the renderer set it). Required. */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  ///@}

  ///@{
  /** Optional: ScalarOpacityUnitDistance is read from it (1 without it). */
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkVolumeProperty* GetVolumeProperty();
  ///@}

  ///@{
  /** Optional: the volume's matrix (data to world) is applied. */
  void SetVolume(vtkVolume* volume);
  vtkVolume* GetVolume();
  ///@}

  ///@{
  /** Image size in pixels. Default 256 x 256. */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * Largest and smallest sub-step in voxels (the smallest spacing) and the
   * refinement tolerance on a sub-step's optical depth. Defaults 1/4, 1/128
   * and 1e-6 (see Documentation/reference-renderer.md for the convergence).
   */
  vtkSetClampMacro(MaximumStep, double, 1e-6, 16.0);
  vtkGetMacro(MaximumStep, double);
  vtkSetClampMacro(MinimumStep, double, 1e-9, 16.0);
  vtkGetMacro(MinimumStep, double);
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Relative refinement tolerance (default 0, off): also accept a sub-step
   * whose one- and two-piece depths agree to this fraction of its depth.
   */
  vtkSetClampMacro(RelativeTolerance, double, 0.0, 1.0);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  ///@{
  /** Stop a ray once its transmittance is below this. Default 1e-7. */
  vtkSetClampMacro(TerminationTransmittance, double, 0.0, 1.0);
  vtkGetMacro(TerminationTransmittance, double);
  ///@}

  ///@{
  /** 0 (default): the mean-colour sub-step formula; n: Gauss-Legendre colour. */
  vtkSetClampMacro(ColorQuadratureNodes, int, 0, 16);
  vtkGetMacro(ColorQuadratureNodes, int);
  ///@}

  enum GradientMagnitudeDefinitions
  {
    MAGNITUDE_OF_INTERPOLATED_GRADIENT = 0,
    INTERPOLATED_VOXEL_MAGNITUDE = 1
  };

  ///@{
  /**
   * The gradient-magnitude feature (VALUE_GRADIENT_MAGNITUDE) at a point.
   * MAGNITUDE_OF_INTERPOLATED_GRADIENT (default): |trilinear interpolation of
   * the voxel central-difference gradients|, what the GPU mapper's
   * ON_THE_FLY computes. INTERPOLATED_VOXEL_MAGNITUDE: the trilinear
   * interpolation of the voxel |gradient| (the histogram's per-voxel
   * magnitude), what the mapper's UPLOADED reads; it is >= the other.
   * INTERPOLATED_VOXEL_MAGNITUDE computes the voxel magnitudes with the
   * histogram's code (Core/GradientMagnitudeField.h): NaN where the value or
   * a neighbour is not finite, as in the mapper's uploaded image. The
   * reference has no treatment of non-finite data in either definition (the
   * mapper draws such samples transparent): its pixels for such an input are
   * not defined.
   */
  vtkSetClampMacro(GradientMagnitudeDefinition, int, 0, 1);
  vtkGetMacro(GradientMagnitudeDefinition, int);
  ///@}

  /** Render; false (with vtkErrorMacro) on missing or invalid input. */
  bool Render();

  /** The last rendered image (empty before the first Render). */
  vtkImageData* GetOutput();

  /** Sub-steps integrated by the last Render (a cost measure). */
  vtkGetMacro(LastSubSteps, long long);

  /**
   * Features at a world point (for tests); false without input or when the
   * feature space cannot be read from it. Uses the same field as Render, in
   * the transfer function's feature space (VALUE_GRADIENT_MAGNITUDE of the
   * active scalars without one).
   */
  bool EvaluateFeatures(const double worldPoint[3], double features[2]);

protected:
  vtkEllipsoidalGaussianReferenceRenderer();
  ~vtkEllipsoidalGaussianReferenceRenderer() override;

  int ImageSize[2] = { 256, 256 };
  double MaximumStep = 0.25;
  double MinimumStep = 1.0 / 128.0;
  double Tolerance = 1e-6;
  double RelativeTolerance = 0.0;
  double TerminationTransmittance = 1e-7;
  int ColorQuadratureNodes = 0;
  int GradientMagnitudeDefinition = MAGNITUDE_OF_INTERPOLATED_GRADIENT;
  long long LastSubSteps = 0;

private:
  vtkEllipsoidalGaussianReferenceRenderer(const vtkEllipsoidalGaussianReferenceRenderer&) = delete;
  void operator=(const vtkEllipsoidalGaussianReferenceRenderer&) = delete;

  struct Internals;
  Internals* Impl;
};

#endif
