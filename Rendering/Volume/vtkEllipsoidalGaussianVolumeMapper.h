/**
 * @class   vtkEllipsoidalGaussianVolumeMapper
 * @brief   GPU ray casting of ellipsoidal Gaussian transfer functions (ETFs)
 *
 * A vtkOpenGLGPUVolumeRayCastMapper whose classification and compositing are
 * replaced (through the volume's vtkShaderProperty) by the ETF model of
 * Documentation/renderer.md: features are (value, gradient magnitude in world
 * units) or, in TWO_FIELDS mode, the two components of the input; every ray
 * segment between consecutive samples is pre-integrated analytically (erf in
 * GLSL), with an erf table (NUMERICAL) or point sampled (POINT_SAMPLED).
 *
 * The ETFs travel as fixed-size uniform arrays (at most
 * GetMaximumNumberOfFunctions() visible ETFs with non-zero opacity): an edit
 * of the transfer function changes uniforms only, no shader rebuild and no
 * volume upload (see GetNumberOfShaderBuilds(), GetNumberOfVolumeUploads()).
 * Changing IntegrationMode, FeatureMode or EmptySpaceSkipping rebuilds the
 * shader once (they are compile-time switches of the ray loop).
 *
 * Opacity follows vtkVolumeProperty::GetScalarOpacityUnitDistance() of the
 * rendered volume; the volume property's colour and opacity functions and its
 * shading flag are ignored. Use linear interpolation on the volume property.
 * Leave AutoAdjustSampleDistances off when images are compared.
 */
#ifndef vtkEllipsoidalGaussianVolumeMapper_h
#define vtkEllipsoidalGaussianVolumeMapper_h

#include "vtketfRenderingVolumeModule.h" // For export macro
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <memory> // For std::unique_ptr

class vtkEllipsoidalGaussianTransferFunction;

class VTKETFRENDERINGVOLUME_EXPORT vtkEllipsoidalGaussianVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkEllipsoidalGaussianVolumeMapper* New();
  vtkTypeMacro(vtkEllipsoidalGaussianVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum IntegrationModes
  {
    ANALYTIC = 0,
    NUMERICAL = 1,
    POINT_SAMPLED = 2
  };

  enum FeatureModes
  {
    VALUE_GRADIENT_MAGNITUDE = 0,
    TWO_FIELDS = 1
  };

  ///@{
  /**
   * The ETF set rendered. Edits of the set are picked up at the next render
   * (its MTime is compared); they change uniforms only. Initial value: none
   * (nothing is drawn and a warning is given once).
   */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* transferFunction);
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();
  ///@}

  ///@{
  /**
   * How a ray segment is integrated. ANALYTIC (initial value): exact segment
   * integral with erf by Abramowitz-Stegun 7.1.26 in float; NUMERICAL: the
   * same segment formula with erf from a 1024-entry table over [-4, 4]
   * (linear interpolation); POINT_SAMPLED: the ETF sum at each sample.
   * A change rebuilds the shader once.
   */
  vtkSetClampMacro(IntegrationMode, int, ANALYTIC, POINT_SAMPLED);
  vtkGetMacro(IntegrationMode, int);
  void SetIntegrationModeToAnalytic() { this->SetIntegrationMode(ANALYTIC); }
  void SetIntegrationModeToNumerical() { this->SetIntegrationMode(NUMERICAL); }
  void SetIntegrationModeToPointSampled() { this->SetIntegrationMode(POINT_SAMPLED); }
  const char* GetIntegrationModeAsString();
  ///@}

  ///@{
  /**
   * The feature space: VALUE_GRADIENT_MAGNITUDE (initial value; component 0
   * and its gradient magnitude in world units) or TWO_FIELDS (components 0 and
   * 1 of a two-component input, no gradient fetches). Rebuilds the shader.
   */
  vtkSetClampMacro(FeatureMode, int, VALUE_GRADIENT_MAGNITUDE, TWO_FIELDS);
  vtkGetMacro(FeatureMode, int);
  void SetFeatureModeToValueGradientMagnitude() { this->SetFeatureMode(VALUE_GRADIENT_MAGNITUDE); }
  void SetFeatureModeToTwoFields() { this->SetFeatureMode(TWO_FIELDS); }
  ///@}

  ///@{
  /**
   * Empty-space skipping over blocks of voxels whose feature bounding box no
   * visible ETF can reach (initial value: on). The optical depth skipped along
   * any ray is below GetSkippingOpticalDepthBound(). Rebuilds the shader.
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  /** The most ETFs sent to the shader (the uniform arrays' size): 16. */
  static int GetMaximumNumberOfFunctions();

  /** Total optical depth that empty-space skipping may drop along one ray. */
  static double GetSkippingOpticalDepthBound();

  ///@{
  /**
   * Counters for tests: shader builds (renders in which the superclass built
   * its shader program, i.e. no UpdateShaderEvent came with a cached program),
   * volume uploads (the volume texture's upload time changed), block flag
   * updates (the CPU recomputed the active blocks) and renders.
   */
  vtkGetMacro(NumberOfShaderBuilds, int);
  vtkGetMacro(NumberOfVolumeUploads, int);
  vtkGetMacro(NumberOfBlockUpdates, int);
  vtkGetMacro(NumberOfRenders, int);
  ///@}

  ///@{
  /** The block grid of the last render: block edge in voxels, block counts, active blocks. */
  int GetBlockSize();
  void GetBlockCounts(int counts[3]);
  int GetNumberOfActiveBlocks();
  /** ETFs sent to the shader at the last render (visible, opacity > 0, at most 16). */
  int GetNumberOfRenderedFunctions();
  ///@}

protected:
  vtkEllipsoidalGaussianVolumeMapper();
  ~vtkEllipsoidalGaussianVolumeMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;

  int IntegrationMode = ANALYTIC;
  int FeatureMode = VALUE_GRADIENT_MAGNITUDE;
  bool EmptySpaceSkipping = true;
  int NumberOfShaderBuilds = 0;
  int NumberOfVolumeUploads = 0;
  int NumberOfBlockUpdates = 0;
  int NumberOfRenders = 0;

private:
  vtkEllipsoidalGaussianVolumeMapper(const vtkEllipsoidalGaussianVolumeMapper&) = delete;
  void operator=(const vtkEllipsoidalGaussianVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
