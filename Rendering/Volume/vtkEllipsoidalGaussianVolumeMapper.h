/**
 * @class   vtkEllipsoidalGaussianVolumeMapper
 * @brief   GPU ray casting of ellipsoidal Gaussian transfer functions (ETFs)
 *
 * A vtkOpenGLGPUVolumeRayCastMapper whose classification and compositing are
 * replaced (through the rendered volume's vtkShaderProperty) by the ETF model
 * of Documentation/renderer.md: every ray segment between consecutive samples
 * is pre-integrated analytically (erf in GLSL), with an erf table (NUMERICAL)
 * or point sampled (POINT_SAMPLED). Only COMPOSITE_BLEND is drawn: another
 * blend mode gives a warning on every render and draws nothing.
 *
 * Feature space. The features are those of the ETF set's vtkETFFeatureSpace
 * (there is no feature mode on the mapper): VALUE_GRADIENT_MAGNITUDE reads one
 * component of the rendered scalars and its gradient magnitude in world
 * units, computed per sample or uploaded per voxel (SetGradientMagnitudeSource);
 * TWO_FIELDS reads two components of the rendered scalars (the array
 * the superclass uploads, see SetScalarMode / SelectScalarArray). A feature
 * space the input cannot supply (an array it does not have or that is not the
 * rendered one, two different arrays, a missing component, the magnitude
 * component -1) is an error on every render that has it, and nothing is drawn.
 *
 * ETFs. The visible ETFs with a peak opacity above 0 travel as one uniform
 * array of GetMaximumNumberOfFunctions() = 64 entries (the most the mixture fit
 * produces). When more are visible, the first 64 by index are drawn and every
 * such render gives an error naming the ETFs drawn and the ones left out. An
 * ETF that single precision cannot represent (centre or whitening overflow a
 * float: a covariance of 1e-150, a centre at 1e300) is not drawn, with a
 * warning naming it, once per edit of the set. An edit of the set changes
 * uniforms only: no shader rebuild and no volume upload (see
 * GetNumberOfShaderBuilds(), GetNumberOfVolumeUploads()), except an edit
 * that takes the scene across the skipping threshold (see
 * GetRenderedEmptySpaceSkipping()), which rebuilds once. Changing
 * IntegrationMode, EmptySpaceSkipping, the feature mode or the components read
 * rebuilds the shader once (compile-time switches of the ray loop).
 *
 * MTime. GetMTime() includes the transfer function's MTime, which includes
 * its feature space's: an edit of the set makes the mapper newer, and the
 * mapper fires ModifiedEvent for every ModifiedEvent of the set or of its
 * feature space, so an interactor, a view or any MTime-driven cache sees the
 * edit. The superclass rebuilds its shader whenever GetMTime() is newer than
 * its last build (vtkOpenGLGPUVolumeRayCastMapper's ShaderRebuildNeeded), so
 * while it renders (inside Superclass::GPURender) GetMTime() reports only the
 * mapper's shader configuration: Superclass::GetMTime(), which every setter
 * of this class and of the superclass bumps, but not the transfer function.
 *
 * Shader replacements. On every render the mapper checks the replacements of
 * the volume being rendered (so a mapper shared by several volumes renders
 * all of them, and a property whose replacements were cleared gets them back).
 * It owns //VTK::Shading::Dec, ::Init, ::Impl, ::Exit and
 * //VTK::Termination::Dec (replaceFirst = true): a replacement of one of them
 * by the user is overwritten at the next render with a warning (the mapper
 * wins: the ETF model cannot run without them), and a replaceFirst = false
 * replacement of one of them is reported as having no effect. Replacements of
 * every other tag are left to VTK and apply as usual. VTK 9.1 keeps one
 * shader program and one volume texture per mapper: when consecutive renders
 * draw different volumes the mapper makes the superclass rebuild its shader
 * (the compiled program comes from the window's shader cache) and the
 * superclass uploads the volume again; use one mapper per volume where frame
 * time matters.
 *
 * Input. Non-finite voxels (NaN, Inf) are transparent: a sample whose value or
 * gradient reads one is not composited, nor the segments that start or end at
 * it; the first render after each change of the input gives one warning with
 * their number. A volume with fewer than two voxels along an axis gives a
 * warning on every render and draws nothing.
 *
 * Shading. When the rendered volume's property has ShadeOn (GetShade(), of
 * component 0), each composited colour, the ETF colour of a segment (or a
 * point sample), is shaded Blinn-Phong style with the property's
 * GetAmbient(0), GetDiffuse(0), GetSpecular(0), GetSpecularPower(0) and the
 * renderer's lights:
 *   c (ka + kd sum_k Ld_k max(0, n.l_k)) + ks sum_k [n.l_k > 0] Ls_k max(0, n.h_k)^p,
 * clamped to [0, 1]; opacity is not changed. l_k points towards light k
 * (GetTransformedPosition() - GetTransformedFocalPoint(), so headlights, camera
 * lights, scene lights and vtkLightKit's five lights are all supported), Ld_k and
 * Ls_k are its diffuse and specular colours times its intensity (lights' ambient
 * colours are not used: the ambient light is white), h_k = normalize(l_k + v),
 * v towards the eye along the ray. At most 6 switched-on lights are used (as in
 * VTK's own volume shader); a positional light is shaded as a directional one
 * along its position -> focal point axis (no attenuation, no cone); both are
 * reported with a warning once per light configuration. The normal is
 * n = -g / |g|, g the gradient of the first feature component that the shader
 * computes for the gradient-magnitude feature (central differences, taken to
 * world space through the inverse transpose of the volume matrix times the
 * image's direction matrix), averaged over the segment's two ends; it points
 * from high to low values and, with the renderer's TwoSidedLighting (on by
 * default), is turned towards the viewer. VALUE_GRADIENT_MAGNITUDE shading needs
 * no extra texture fetch with ON_THE_FLY; with UPLOADED the gradient is
 * computed only for the contributions that are shaded (twelve fetches for a
 * segment, six for a point sample); TWO_FIELDS computes the gradient of its first field's
 * component for shading (six more fetches per sample). Homogeneous regions:
 * where |g| is below 1% of (finite range of that component / mean spacing)
 * the colour is unshaded (a zero or non-finite gradient forms no normal: no
 * NaN), above 4% fully shaded, a smoothstep blend between (the noise
 * gradients of homogeneous materials, 1-2% on the shipped CTs, would
 * otherwise shade with random normals). Along each ray, faint contributions
 * keep their unshaded colour while their summed share of the pixel stays
 * below 1/512 (the colour error bound; most samples in the Gaussian tails).
 * Shading and the number of lights are compile-time switches of the shader:
 * toggling ShadeOn, or switching a light on or off, rebuilds it once. A
 * light's direction or colour, the camera and ETF edits change uniforms
 * only; a material change (SetAmbient, ...) is a change of the volume
 * property, which the superclass answers with one rebuild, as for any volume
 * property change. Cost: see Documentation/renderer.md (the target is at
 * most 1.3x the unshaded frame).
 *
 * Opacity follows vtkVolumeProperty::GetScalarOpacityUnitDistance() of the
 * rendered volume; the volume property's colour and opacity functions are
 * ignored. Use linear interpolation on the volume property. Leave
 * AutoAdjustSampleDistances off when images are compared.
 */
#ifndef vtkEllipsoidalGaussianVolumeMapper_h
#define vtkEllipsoidalGaussianVolumeMapper_h

#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkWrappingHints.h"              // For VTK_SIZEHINT
#include "vtketfRenderingVolumeModule.h"   // For export macro

#include <memory> // For std::unique_ptr

class vtkDataArray;
class vtkEllipsoidalGaussianTransferFunction;
class vtkImageData;

class VTKETFRENDERINGVOLUME_EXPORT vtkEllipsoidalGaussianVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  /** Construct a mapper with no transfer function, ADAPTIVE, skipping on. */
  static vtkEllipsoidalGaussianVolumeMapper* New();
  vtkTypeMacro(vtkEllipsoidalGaussianVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  /** Print the configuration, the counters and the last render's state. */
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum IntegrationModes
  {
    ANALYTIC = 0,
    NUMERICAL = 1,
    POINT_SAMPLED = 2,
    ADAPTIVE = 3
  };

  /**
   * The ETF set rendered, observed: its edits and its feature space's bump
   * GetMTime() and fire ModifiedEvent on the mapper; they change uniforms
   * only. Initial value: none (nothing is drawn and a warning is given once).
   */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* transferFunction);
  /** The ETF set rendered (null when none was set). */
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();

  /**
   * How a ray segment is integrated. ANALYTIC: exact segment integral with
   * erf (Numerical Recipes' erfc, float); NUMERICAL: the same
   * segment formula with erf from a 1024-entry table over [-4, 4] (linear
   * interpolation); POINT_SAMPLED: the ETF sum at each sample; ADAPTIVE
   * (initial value, the fastest at ANALYTIC's error, see
   * Documentation/renderer.md): per
   * ETF and segment, the exact integral where the ETF is narrow against the
   * feature change across the segment (whitened length at least
   * GetAdaptiveThreshold()), else one evaluation at the segment's midpoint
   * (within L^2 exp(-C/2) / 24 of the exact unit integral, L the whitened
   * length, C the squared distance of the segment's line from the ETF's
   * centre in whitened units). A change rebuilds the shader once; another
   * value is an error and changes nothing.
   */
  virtual void SetIntegrationMode(int mode);
  /** The integration mode: ANALYTIC, NUMERICAL, POINT_SAMPLED or ADAPTIVE. */
  vtkGetMacro(IntegrationMode, int);
  /** Integrate each segment exactly (erf). */
  void SetIntegrationModeToAnalytic() { this->SetIntegrationMode(ANALYTIC); }
  /** Integrate each segment with a tabulated erf. */
  void SetIntegrationModeToNumerical() { this->SetIntegrationMode(NUMERICAL); }
  /** Sample the ETFs at each ray sample (post-classification). */
  void SetIntegrationModeToPointSampled() { this->SetIntegrationMode(POINT_SAMPLED); }
  /** Exact integral for segments long against the ETF, midpoint for the rest. */
  void SetIntegrationModeToAdaptive() { this->SetIntegrationMode(ADAPTIVE); }
  /** "Analytic", "Numerical", "PointSampled" or "Adaptive". */
  const char* GetIntegrationModeAsString();

  /**
   * ADAPTIVE: the whitened segment length from which a segment is integrated
   * exactly; shorter ones are evaluated at their midpoint. Initial value 1
   * (Documentation/renderer.md: the measurements behind it). A value outside
   * [0.25, 64] is an error and changes nothing; a change rebuilds the shader
   * once (a compile-time constant).
   */
  virtual void SetAdaptiveThreshold(double length);
  /** The ADAPTIVE mode's whitened segment length threshold. */
  vtkGetMacro(AdaptiveThreshold, double);

  /**
   * Empty-space skipping over blocks of voxels (initial value: on). Each
   * block has an upper bound of the drawn ETFs' extinction over its feature
   * bounding box; a ray leaps over a block while the optical depth it has
   * skipped, these bounds times the lengths leapt, stays within
   * GetSkippingOpticalDepthBound(), so the image changes by at most that
   * (1/256) per channel. Rebuilds the shader. Where fewer than 1 in 16
   * blocks can be leapt whole (every other block's bound over its diagonal
   * exceeds the budget), rays leap almost nothing and the shader is built
   * without skipping, as if it were off (see GetRenderedEmptySpaceSkipping()).
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  /** Whether empty-space skipping is on. */
  vtkGetMacro(EmptySpaceSkipping, bool);
  /**
   * Whether the last prepared render's shader skipped empty space:
   * EmptySpaceSkipping on and at least 1 in 16 blocks leapable for the drawn
   * ETFs (an ETF edit may change it, which rebuilds the shader once per
   * change). False before the first render.
   */
  bool GetRenderedEmptySpaceSkipping();
  /** Turn empty-space skipping on. */
  virtual void EmptySpaceSkippingOn() { this->SetEmptySpaceSkipping(true); }
  /** Turn empty-space skipping off. */
  virtual void EmptySpaceSkippingOff() { this->SetEmptySpaceSkipping(false); }

  /**
   * Per-block ETF lists (with EmptySpaceSkipping; initial value: off): each
   * block keeps a mask of the drawn ETFs that can contribute in it, from the
   * same exact box bound as the skipping (the ETFs with the smallest bounds
   * are dropped while their sum over the block's diagonal stays within a
   * per-block share of GetSkippingOpticalDepthBound()), and a sample
   * evaluates only its block's list. A ray charges what a list drops to the
   * same per-ray budget as its leaps (and evaluates every ETF in a block
   * whose list it cannot afford), so the bound holds with lists too. The masks are an RGBA8 texture; an ETF edit recomputes them and,
   * while the shader skips (GetRenderedEmptySpaceSkipping()), uploads them
   * (no shader build, no volume upload). Rebuilds the shader. Where the
   * shader does not skip it reads no lists either.
   */
  vtkSetMacro(BlockFunctionLists, bool);
  /** Whether per-block ETF lists are on. */
  vtkGetMacro(BlockFunctionLists, bool);
  /** Turn per-block ETF lists on. */
  virtual void BlockFunctionListsOn() { this->SetBlockFunctionLists(true); }
  /** Turn per-block ETF lists off. */
  virtual void BlockFunctionListsOff() { this->SetBlockFunctionLists(false); }
  /**
   * Entries in all blocks' lists at the last block update (ETF evaluations
   * per sample summed over the blocks; the blocks with a non-empty list
   * times the drawn ETFs without lists). Lists are built only while they
   * are asked for (BlockFunctionLists and EmptySpaceSkipping on; also where
   * the shader then does not skip, see GetRenderedEmptySpaceSkipping()): 0 until they
   * are first built (lists turned off keep the last ones until the next
   * block update), and turning them on builds them at the next render.
   */
  vtkIdType GetNumberOfBlockListEntries();
  /** Word w (0 or 1) of the ETF mask of a block at the last block update (bit j: rendered ETF 32 w + j). */
  unsigned int GetBlockListWord(int block, int word)
    VTK_EXPECTS(0 <= word && word < 2 && 0 <= block);
  /** Seconds the last block update took (flags, lists and, with lists, the mask texture's upload). */
  vtkGetMacro(LastBlockUpdateSeconds, double);

  enum GradientMagnitudeSources
  {
    ON_THE_FLY = 0,
    UPLOADED = 1,
    AUTOMATIC = 2
  };

  /**
   * Where the gradient-magnitude feature (VALUE_GRADIENT_MAGNITUDE) of a
   * sample comes from. ON_THE_FLY: the magnitude of the central-difference
   * gradient of the interpolated value, six more texture fetches a sample.
   * UPLOADED: the mapper computes |grad| at every voxel with the
   * histogram's definition (Core/GradientMagnitudeField.h: central
   * differences in world units, neighbours clamped at the border) and gives
   * the superclass a private two-component float32 image (value, |grad|), 8
   * bytes a voxel on the GPU, in place of the input's scalars; a sample
   * reads both features in one fetch, and the shading normal's gradient is
   * computed only for the contributions that are shaded. At voxel centres
   * both definitions are the histogram's |grad|; between them UPLOADED is
   * the trilinear interpolation of the voxel magnitudes, which is >= the
   * ON_THE_FLY magnitude (a convex combination of lengths against the length
   * of the combination). The voxel magnitudes are recomputed (and uploaded)
   * only when the input or its scalars change, never for an ETF edit (see
   * GetNumberOfGradientComputations()); a change of the source rebuilds the
   * shader once and uploads the volume. TWO_FIELDS feature spaces ignore it.
   * AUTOMATIC: UPLOADED when its image (8 bytes a voxel) fits in
   * MaximumUploadedGradientMemory, ON_THE_FLY otherwise (see
   * GetRenderedGradientMagnitudeSource()). Initial value: AUTOMATIC, i.e.
   * UPLOADED up to 1 GiB (134 million voxels, 512^3): on the full Engine at
   * 512 x 512 ADAPTIVE then takes 0.68-0.87x the CPU time of VTK's TF_2D at
   * the same sample distance, against 0.94-1.28x with ON_THE_FLY (one run,
   * per process; Documentation/renderer.md). Another value is an error and
   * changes nothing.
   */
  virtual void SetGradientMagnitudeSource(int source);
  /**
   * Where the gradient magnitude comes from: ON_THE_FLY, UPLOADED or
   * AUTOMATIC (which one AUTOMATIC used: GetRenderedGradientMagnitudeSource()).
   */
  vtkGetMacro(GradientMagnitudeSource, int);
  /** Compute |grad| per sample from six more fetches. */
  void SetGradientMagnitudeSourceToOnTheFly() { this->SetGradientMagnitudeSource(ON_THE_FLY); }
  /** Upload the voxel |grad| with the value (one fetch a sample). */
  void SetGradientMagnitudeSourceToUploaded() { this->SetGradientMagnitudeSource(UPLOADED); }
  /** UPLOADED while its image fits in MaximumUploadedGradientMemory, else ON_THE_FLY. */
  void SetGradientMagnitudeSourceToAutomatic() { this->SetGradientMagnitudeSource(AUTOMATIC); }
  /** "OnTheFly", "Uploaded" or "Automatic". */
  const char* GetGradientMagnitudeSourceAsString();
  /**
   * The source the last render used, ON_THE_FLY or UPLOADED (AUTOMATIC
   * resolved; ON_THE_FLY before a render and for TWO_FIELDS).
   */
  int GetRenderedGradientMagnitudeSource();
  /**
   * The most bytes AUTOMATIC lets the (value, |grad|) image take (8 a
   * voxel, on the GPU and once more on the CPU; 16 a voxel more on the CPU
   * while it is computed). Initial value 1 GiB; a negative value is an error
   * and changes nothing. Where the image cannot be built (out of memory),
   * AUTOMATIC warns once and renders ON_THE_FLY; UPLOADED is an error.
   */
  virtual void SetMaximumUploadedGradientMemory(vtkIdType bytes);
  /** The most bytes AUTOMATIC lets the (value, |grad|) image take. */
  vtkGetMacro(MaximumUploadedGradientMemory, vtkIdType);
  /** Computations of the voxel gradient magnitudes (UPLOADED), one per input change. For tests. */
  int GetNumberOfGradientComputations();
  /**
   * The (value, |grad|) image of the last UPLOADED render (null before one,
   * or after ON_THE_FLY renders, which release it). For tests.
   */
  vtkImageData* GetUploadedGradientImage();

  /** The most ETFs drawn (the uniform array's size): 64. */
  static int GetMaximumNumberOfFunctions();

  /** Total optical depth that empty-space skipping may drop along one ray: 1/256. */
  static double GetSkippingOpticalDepthBound();

  /**
   * The mapper's MTime, including the transfer function's (and its feature
   * space's); while the superclass renders, only the shader configuration
   * (see the class description).
   */
  vtkMTimeType GetMTime() override;

  /**
   * Renders in which the superclass built its shader program (no
   * UpdateShaderEvent came with a cached program). For tests.
   */
  vtkGetMacro(NumberOfShaderBuilds, int);
  /** Changes of the volume texture's upload time (volume uploads). For tests. */
  vtkGetMacro(NumberOfVolumeUploads, int);
  /** Recomputations of the active-block flags on the CPU. For tests. */
  vtkGetMacro(NumberOfBlockUpdates, int);
  /** Renders that reached the superclass (something was drawn). For tests. */
  vtkGetMacro(NumberOfRenders, int);
  /**
   * Passes over the input's values (the block feature boxes and the count of
   * non-finite values): one per change of the input or its scalars. For tests.
   */
  vtkGetMacro(NumberOfInputScans, int);

  /** The block edge in voxels of the last render's block grid. */
  int GetBlockSize();
  /** The number of blocks along each axis of the last render's block grid. */
  int* GetBlockCounts() VTK_SIZEHINT(3);
  /** The number of blocks along each axis, copied into counts. */
  void GetBlockCounts(int counts[3]);
  /**
   * Blocks whose extinction bound over the block's diagonal exceeds
   * GetSkippingOpticalDepthBound(), at the last render: no ray can leap one
   * whole along its diagonal (rays still leap short chords through them
   * while their budget lasts). The others are leapt while a ray's budget lasts.
   */
  int GetNumberOfActiveBlocks();
  /** Blocks with a zero extinction bound (always leapt), at the last render. */
  int GetNumberOfEmptyBlocks();
  /** ETFs sent to the shader at the last render (visible, opacity > 0, at most 64). */
  int GetNumberOfRenderedFunctions();
  /** The transfer function index of the i-th ETF sent at the last render. */
  int GetRenderedFunctionIndex(int i) VTK_EXPECTS(0 <= i && i < GetNumberOfRenderedFunctions());
  /** NaN or infinite values among the components read, at the last input scan. */
  vtkIdType GetNumberOfNonFiniteValues();
  /**
   * Fragment uniform components the mapper's own uniforms take in the current
   * configuration: 770 for the ETFs, 1024 more for the NUMERICAL erf table,
   * 5 more with skipping (block counts and size, the bounds' sampler; 6 with
   * lists; when rendered, see GetRenderedEmptySpaceSkipping()), 105 more when
   * the last rendered volume was
   * shaded. When they and a reserve of 512 for VTK's own uniforms exceed
   * GetMaximumFragmentUniformComponents(), every render gives an error and
   * draws nothing.
   */
  int GetNumberOfUniformComponents();
  /** GL_MAX_FRAGMENT_UNIFORM_COMPONENTS at the last render (0 before). */
  int GetMaximumFragmentUniformComponents();
  /**
   * Lights the last render shaded with: the renderer's switched-on lights, at
   * most 6; 0 when the volume was not shaded (ShadeOff).
   */
  int GetNumberOfShadingLights();

  /** Releases the block lists' texture too. */
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkEllipsoidalGaussianVolumeMapper();
  ~vtkEllipsoidalGaussianVolumeMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;

  int IntegrationMode = ADAPTIVE;
  bool EmptySpaceSkipping = true;
  bool BlockFunctionLists = false;
  double LastBlockUpdateSeconds = 0.0;
  double AdaptiveThreshold = 1.0;
  int NumberOfShaderBuilds = 0;
  int NumberOfVolumeUploads = 0;
  int NumberOfBlockUpdates = 0;
  int NumberOfRenders = 0;
  int NumberOfInputScans = 0;
  int GradientMagnitudeSource = AUTOMATIC;
  vtkIdType MaximumUploadedGradientMemory = vtkIdType(1) << 30;

private:
  vtkEllipsoidalGaussianVolumeMapper(const vtkEllipsoidalGaussianVolumeMapper&) = delete;
  void operator=(const vtkEllipsoidalGaussianVolumeMapper&) = delete;

  // False when the render must stop (messages given); prepares uniforms and blocks.
  bool PrepareRender(vtkRenderer* ren, vtkVolume* vol);
  // Its steps. UPLOADED's (value, |grad|) image and the block grid (once per
  // input change); false when the image cannot be built.
  bool PrepareBlocks(vtkImageData* input, vtkDataArray* scalars);
  // Shading uniforms, the shader replacements and the GL's uniform budget;
  // false when the shader cannot be applied or exceeds the budget.
  bool PrepareShader(vtkRenderer* ren, vtkVolume* vol, vtkImageData* input, vtkDataArray* scalars);
  // The drawn ETFs as uniform values (edits never rebuild the shader).
  void PackFunctions(vtkEllipsoidalGaussianTransferFunction* tf, vtkVolume* vol);
  // Lists in the shader: BlockFunctionLists and GetRenderedEmptySpaceSkipping().
  bool UsesBlockLists() const;
  // The superclass's copy of the input renders the (value, |grad|) array
  // with UPLOADED, the input's scalars otherwise.
  void SubstituteRenderedScalars(bool uploaded);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
