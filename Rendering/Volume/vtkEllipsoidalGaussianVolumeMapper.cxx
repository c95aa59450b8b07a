#include "vtkEllipsoidalGaussianVolumeMapper.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeFunctions.h"
#include "vtkEllipsoidalGaussianVolumeGradientSource.h"
#include "vtkEllipsoidalGaussianVolumeInput.h"
#include "vtkEllipsoidalGaussianVolumeLighting.h"
#include "vtkEllipsoidalGaussianVolumeRenderCounter.h"
#include "vtkEllipsoidalGaussianVolumeShader.h"
#include "vtkEllipsoidalGaussianVolumeSkipping.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeTexture.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{
constexpr int MaximumFunctions = vtkEllipsoidalGaussianVolumeFunctions::MaximumFunctions;
// Total optical depth empty-space skipping may drop along a ray (1/256: at
// most one 8-bit grey level of opacity or colour).
constexpr double SkippingOpticalDepth = 1.0 / 256.0;
} // namespace

struct vtkEllipsoidalGaussianVolumeMapper::Internals
{
  vtkEllipsoidalGaussianVolumeMapper* Self = nullptr;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> TransferFunction;
  vtkNew<vtkCallbackCommand> ModifiedForwarder;
  unsigned long FunctionsObserverTag = 0;
  vtkTimeStamp TransferFunctionTime; // SetTransferFunction: not a shader change
  vtkTimeStamp ShaderRebuildTime;    // forces the superclass to rebuild (volume switch)
  bool ReportShaderConfiguration = false;

  vtkEllipsoidalGaussianVolumeRenderCounter Counter; // shader builds, volume uploads
  vtkWeakPointer<vtkShaderProperty> LastProperty;

  vtkEllipsoidalGaussianVolumeShader Shader;
  vtkEllipsoidalGaussianVolumeInput Input;
  vtkEllipsoidalGaussianVolumeLighting Lighting;
  bool Shade = false; // the last render's volume was shaded
  vtkEllipsoidalGaussianVolumeFunctions Functions;
  vtkEllipsoidalGaussianVolumeSkipping Skipping;             // the blocks and their textures
  vtkEllipsoidalGaussianVolumeGradientSource GradientSource; // per sample or UPLOADED's image
  bool SkippingRendered = false; // the last prepared render's shader leaps blocks
  vtkMTimeType WarnedUnrepresentableTime = 0;
  bool WarnedNoTransferFunction = false;

  static void OnFunctionsModified(vtkObject*, unsigned long, void* clientData, void*)
  {
    // The set (or its feature space) changed: the mapper's GetMTime() already
    // includes it; tell observers without touching the mapper's own MTime,
    // which would rebuild the superclass's shader.
    static_cast<Internals*>(clientData)->Self->InvokeEvent(vtkCommand::ModifiedEvent, nullptr);
  }

  void Observe(vtkEllipsoidalGaussianTransferFunction* functions)
  {
    if (this->TransferFunction)
    {
      this->TransferFunction->RemoveObserver(this->FunctionsObserverTag);
    }
    this->TransferFunction = functions;
    if (functions)
    {
      // The set forwards its feature space's edits as its own ModifiedEvent.
      this->FunctionsObserverTag =
        functions->AddObserver(vtkCommand::ModifiedEvent, this->ModifiedForwarder);
    }
  }
};

vtkStandardNewMacro(vtkEllipsoidalGaussianVolumeMapper);

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeMapper::vtkEllipsoidalGaussianVolumeMapper()
  : Impl(new Internals)
{
  this->Impl->Self = this;
  this->Impl->Counter.Observe(this);
  this->Impl->ModifiedForwarder->SetClientData(this->Impl.get());
  this->Impl->ModifiedForwarder->SetCallback(&Internals::OnFunctionsModified);
}

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeMapper::~vtkEllipsoidalGaussianVolumeMapper()
{
  this->Impl->Observe(nullptr);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::SetTransferFunction(
  vtkEllipsoidalGaussianTransferFunction* transferFunction)
{
  if (this->Impl->TransferFunction == transferFunction)
  {
    return;
  }
  this->Impl->Observe(transferFunction);
  this->Impl->Skipping.InvalidateFlags();
  this->Impl->WarnedNoTransferFunction = false;
  // Not Modified(): the superclass would rebuild its shader, and another set
  // of ETFs changes uniforms only. GetMTime() includes this time stamp.
  this->Impl->TransferFunctionTime.Modified();
  this->InvokeEvent(vtkCommand::ModifiedEvent, nullptr);
}

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianTransferFunction* vtkEllipsoidalGaussianVolumeMapper::GetTransferFunction()
{
  return this->Impl->TransferFunction;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkEllipsoidalGaussianVolumeMapper::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  if (this->Impl->ReportShaderConfiguration)
  {
    return std::max(own, this->Impl->ShaderRebuildTime.GetMTime());
  }
  vtkEllipsoidalGaussianTransferFunction* tf = this->Impl->TransferFunction;
  return std::max({ own, this->Impl->TransferFunctionTime.GetMTime(), tf ? tf->GetMTime() : 0 });
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::SetIntegrationMode(int mode)
{
  if (mode < ANALYTIC || mode > ADAPTIVE)
  {
    vtkErrorMacro(<< "SetIntegrationMode(" << mode << "): not ANALYTIC (0), NUMERICAL (1), "
                  << "POINT_SAMPLED (2) or ADAPTIVE (3); the mode stays "
                  << this->GetIntegrationModeAsString());
    return;
  }
  if (this->IntegrationMode != mode)
  {
    this->IntegrationMode = mode;
    this->Modified(); // a shader change: the superclass rebuilds
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::SetGradientMagnitudeSource(int source)
{
  if (source != ON_THE_FLY && source != UPLOADED && source != AUTOMATIC)
  {
    vtkErrorMacro(<< "SetGradientMagnitudeSource(" << source
                  << "): not ON_THE_FLY (0), UPLOADED (1) or AUTOMATIC (2); it stays "
                  << this->GetGradientMagnitudeSourceAsString());
    return;
  }
  if (this->GradientMagnitudeSource != source)
  {
    this->GradientMagnitudeSource = source;
    this->Modified(); // a shader change: the superclass rebuilds
  }
}

//------------------------------------------------------------------------------
const char* vtkEllipsoidalGaussianVolumeMapper::GetGradientMagnitudeSourceAsString()
{
  switch (this->GradientMagnitudeSource)
  {
    case UPLOADED:
      return "Uploaded";
    case AUTOMATIC:
      return "Automatic";
    default:
      return "OnTheFly";
  }
}

void vtkEllipsoidalGaussianVolumeMapper::SetMaximumUploadedGradientMemory(vtkIdType bytes)
{
  if (bytes < 0)
  {
    vtkErrorMacro(<< "SetMaximumUploadedGradientMemory(" << bytes
                  << "): a negative number of bytes; it stays "
                  << this->MaximumUploadedGradientMemory);
    return;
  }
  if (this->MaximumUploadedGradientMemory != bytes)
  {
    this->MaximumUploadedGradientMemory = bytes;
    this->Modified(); // AUTOMATIC may resolve differently: the next render decides
  }
}

int vtkEllipsoidalGaussianVolumeMapper::GetRenderedGradientMagnitudeSource()
{
  return this->Impl->GradientSource.GetUploaded() ? UPLOADED : ON_THE_FLY;
}

//------------------------------------------------------------------------------
int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfGradientComputations()
{
  return this->Impl->GradientSource.GetImage().GetNumberOfComputations();
}

//------------------------------------------------------------------------------
vtkImageData* vtkEllipsoidalGaussianVolumeMapper::GetUploadedGradientImage()
{
  return this->Impl->GradientSource.GetImage().GetImage();
}

//------------------------------------------------------------------------------
const char* vtkEllipsoidalGaussianVolumeMapper::GetIntegrationModeAsString()
{
  switch (this->IntegrationMode)
  {
    case ANALYTIC:
      return "Analytic";
    case NUMERICAL:
      return "Numerical";
    case ADAPTIVE:
      return "Adaptive";
    default:
      return "PointSampled";
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::SetAdaptiveThreshold(double length)
{
  // Below 0.25 the branch-free closed form loses more than 5e-7 to the erfc
  // difference's cancellation (it has no Gauss-Legendre branch).
  if (!(length >= 0.25 && length <= 64.0))
  {
    vtkErrorMacro(<< "SetAdaptiveThreshold(" << length << "): outside [0.25, 64]; it stays "
                  << this->AdaptiveThreshold);
    return;
  }
  if (this->AdaptiveThreshold != length)
  {
    this->AdaptiveThreshold = length;
    this->Modified(); // a compile-time constant of the shader
  }
}

int vtkEllipsoidalGaussianVolumeMapper::GetMaximumNumberOfFunctions()
{
  return MaximumFunctions;
}

double vtkEllipsoidalGaussianVolumeMapper::GetSkippingOpticalDepthBound()
{
  return SkippingOpticalDepth;
}

int vtkEllipsoidalGaussianVolumeMapper::GetBlockSize()
{
  return this->Impl->Skipping.GetBlocks().GetBlockSize();
}

int* vtkEllipsoidalGaussianVolumeMapper::GetBlockCounts()
{
  return this->Impl->Skipping.GetBlocks().GetBlockCounts();
}

void vtkEllipsoidalGaussianVolumeMapper::GetBlockCounts(int counts[3])
{
  this->Impl->Skipping.GetBlocks().GetBlockCounts(counts);
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfActiveBlocks()
{
  return this->Impl->Skipping.GetBlocks().GetNumberOfActiveBlocks();
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfEmptyBlocks()
{
  return this->Impl->Skipping.GetBlocks().GetNumberOfEmptyBlocks();
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfRenderedFunctions()
{
  return this->Impl->Functions.GetCount();
}

int vtkEllipsoidalGaussianVolumeMapper::GetRenderedFunctionIndex(int i)
{
  const std::vector<int>& indices = this->Impl->Functions.GetIndices();
  if (i < 0 || i >= static_cast<int>(indices.size()))
  {
    vtkErrorMacro(<< "GetRenderedFunctionIndex: " << i << " is not in [0, " << indices.size()
                  << ")");
    return -1;
  }
  return indices[i];
}

vtkIdType vtkEllipsoidalGaussianVolumeMapper::GetNumberOfNonFiniteValues()
{
  // UPLOADED builds the boxes from the (value, |grad|) image, whose |grad|
  // is NaN around each non-finite value: count the values read instead.
  const vtkEllipsoidalGaussianVolumeGradientSource& gradient = this->Impl->GradientSource;
  return gradient.GetUploaded() ? gradient.GetImage().GetNumberOfNonFiniteValues()
                                : this->Impl->Skipping.GetBlocks().GetNumberOfNonFiniteValues();
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfUniformComponents()
{
  return vtkEllipsoidalGaussianVolumeFunctions::GetNumberOfUniformComponents(
    this->IntegrationMode == NUMERICAL, this->Impl->SkippingRendered) +
    (this->Impl->SkippingRendered ? 1 : 0) + (this->UsesBlockLists() ? 1 : 0) +
    (this->Impl->Shade ? vtkEllipsoidalGaussianVolumeLighting::GetNumberOfUniformComponents() : 0);
}

int vtkEllipsoidalGaussianVolumeMapper::GetMaximumFragmentUniformComponents()
{
  return this->Impl->Shader.GetUniformLimit();
}

int vtkEllipsoidalGaussianVolumeMapper::GetNumberOfShadingLights()
{
  return this->Impl->Shade ? this->Impl->Lighting.GetNumberOfLights() : 0;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeMapper::PrepareBlocks(vtkImageData* input, vtkDataArray* scalars)
{
  Internals& impl = *this->Impl;
  const bool twoFields = impl.Input.GetTwoFields();
  const int* components = impl.Input.GetComponents();

  // Which gradient magnitude the render reads, and so what the block boxes
  // bound: the input's scalars, or UPLOADED's (value, |grad|) image.
  vtkEllipsoidalGaussianVolumeGradientSource& gradient = impl.GradientSource;
  std::string gradientWarning, gradientError;
  const bool resolved =
    gradient.Resolve(this->GradientMagnitudeSource, this->MaximumUploadedGradientMemory, twoFields,
      input, scalars, components[0], gradientWarning, gradientError);
  if (!gradientWarning.empty())
  {
    vtkWarningMacro(<< gradientWarning);
  }
  if (!resolved)
  {
    if (!gradientError.empty()) // once per failure, not once per frame
    {
      vtkErrorMacro(<< "Cannot render: " << gradientError << ".");
    }
    return false;
  }
  const bool uploaded = gradient.GetUploaded();

  // Block grid and the count of non-finite values: once per input change.
  if (impl.Skipping.GetBlocks().Update(gradient.GetBoxInput(input),
        gradient.GetRenderedScalars(scalars), twoFields || uploaded,
        gradient.GetComponents(components)))
  {
    impl.Skipping.InvalidateFlags();
    ++this->NumberOfInputScans;
    if (this->GetNumberOfNonFiniteValues() > 0)
    {
      vtkWarningMacro(<< this->GetNumberOfNonFiniteValues() << " of "
                      << (uploaded ? input->GetNumberOfPoints()
                                   : impl.Skipping.GetBlocks().GetNumberOfValues())
                      << " input values read are NaN or infinite: they are treated as "
                         "transparent (a sample whose value or gradient reads one is not "
                         "composited, nor the segments that start or end at it).");
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeMapper::PrepareShader(
  vtkRenderer* ren, vtkVolume* vol, vtkImageData* input, vtkDataArray* scalars)
{
  Internals& impl = *this->Impl;
  const bool twoFields = impl.Input.GetTwoFields();
  const int* components = impl.Input.GetComponents();

  // Gradient shading: its uniforms first, since the number of lights is a
  // compile-time constant of the shader, as ShadeOn itself (a change rebuilds once).
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  impl.Shade = vol->GetProperty()->GetShade() != 0;
  std::string lightWarnings;
  impl.Lighting.Update(
    impl.Shade, ren, vol, input, scalars, components[0], uniforms, lightWarnings);
  if (!lightWarnings.empty())
  {
    vtkWarningMacro(<< "Shading: " << lightWarnings);
  }

  // Shader replacements of this volume, on every render.
  vtkEllipsoidalGaussianVolumeShader::Configuration configuration;
  configuration.IntegrationMode = this->IntegrationMode;
  // Only the ADAPTIVE shader depends on it: other modes do not rebuild.
  configuration.AdaptiveLength =
    this->IntegrationMode == ADAPTIVE ? this->AdaptiveThreshold : configuration.AdaptiveLength;
  configuration.TwoFields = twoFields;
  configuration.UploadedGradient = impl.GradientSource.GetUploaded();
  const int* renderedComponents = impl.GradientSource.GetComponents(components);
  configuration.Components[0] = renderedComponents[0];
  configuration.Components[1] = renderedComponents[1];
  configuration.Skipping = impl.SkippingRendered;
  configuration.BlockLists = this->UsesBlockLists();
  configuration.Shade = impl.Shade;
  configuration.Lights = impl.Shade ? impl.Lighting.GetNumberOfLights() : 0;
  impl.Shader.SetConfiguration(configuration);
  std::string warnings, error;
  const bool applied = impl.Shader.Apply(shaderProperty, warnings, error);
  if (!warnings.empty())
  {
    vtkWarningMacro(<< warnings);
  }
  if (!applied)
  {
    vtkErrorMacro(<< "Cannot render: " << error << ".");
    return false;
  }

  // The GL's uniform budget: a program over it would not link.
  std::string budgetError;
  if (!impl.Shader.CheckUniformBudget(vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()),
        this->GetNumberOfUniformComponents(), budgetError))
  {
    vtkErrorMacro(<< "Cannot render: " << budgetError << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::PackFunctions(
  vtkEllipsoidalGaussianTransferFunction* tf, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  // ETF uniforms: values only, so edits never rebuild the shader.
  double unitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0.0))
  {
    unitDistance = 1.0;
  }
  impl.Functions.Pack(tf, unitDistance);
  // Unrepresentable ETFs: once per edit of the set, not once per frame.
  if (!impl.Functions.GetUnrepresentable().empty() &&
    impl.WarnedUnrepresentableTime != tf->GetMTime())
  {
    vtkWarningMacro(<< impl.Functions.DescribeUnrepresentable());
    impl.WarnedUnrepresentableTime = tf->GetMTime();
  }
  if (!impl.Functions.GetTruncated().empty())
  {
    vtkErrorMacro(<< impl.Functions.DescribeTruncated());
  }
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeMapper::PrepareRender(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  vtkEllipsoidalGaussianTransferFunction* tf = impl.TransferFunction;
  if (!tf)
  {
    if (!impl.WarnedNoTransferFunction)
    {
      vtkWarningMacro("No ETF transfer function set: nothing is drawn.");
      impl.WarnedNoTransferFunction = true;
    }
    return false;
  }
  if (this->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    static const char* const names[] = { "COMPOSITE_BLEND", "MAXIMUM_INTENSITY_BLEND",
      "MINIMUM_INTENSITY_BLEND", "AVERAGE_INTENSITY_BLEND", "ADDITIVE_BLEND", "ISOSURFACE_BLEND",
      "SLICE_BLEND" };
    const int mode = this->GetBlendMode();
    vtkWarningMacro(<< "Blend mode " << mode << " ("
                    << (mode >= 0 && mode < 7 ? names[mode] : "unknown")
                    << ") is not supported: ETFs are composited front to back "
                       "(COMPOSITE_BLEND) only; nothing is drawn.");
    return false;
  }

  // The input against the set's feature space.
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  int cellFlag = 0;
  vtkDataArray* scalars = input
    ? vtkAbstractMapper::GetScalars(input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId,
        this->ArrayName, cellFlag)
    : nullptr;
  std::string message;
  switch (impl.Input.Check(input, scalars, cellFlag, tf->GetFeatureSpace(), vol->GetProperty(),
    message))
  {
    case vtkEllipsoidalGaussianVolumeInput::INVALID:
      vtkErrorMacro(<< "Cannot render: " << message << ".");
      return false;
    case vtkEllipsoidalGaussianVolumeInput::EMPTY:
      vtkWarningMacro(<< "Nothing to render: " << message << ".");
      return false;
    default:
      break;
  }

  if (!this->PrepareBlocks(input, scalars))
  {
    return false;
  }
  this->PackFunctions(tf, vol);
  // Block flags (when the drawn ETFs change) before the shader: where almost
  // no block can be leapt the shader is built without skipping.
  const bool blocksUpdated = impl.Skipping.UpdateFlags(
    impl.Functions, SkippingOpticalDepth, this->EmptySpaceSkipping && this->BlockFunctionLists);
  if (blocksUpdated)
  {
    // Counted here: a render that fails below keeps the flags it computed.
    this->LastBlockUpdateSeconds = impl.Skipping.GetLastUpdateSeconds();
    ++this->NumberOfBlockUpdates;
  }
  impl.SkippingRendered = this->EmptySpaceSkipping && impl.Skipping.WorthSkipping();
  if (!this->PrepareShader(ren, vol, input, scalars))
  {
    return false;
  }

  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();

  // The skipping textures the shader reads.
  std::vector<std::string> uploadErrors;
  impl.Skipping.UploadTextures(
    ren, uniforms, impl.SkippingRendered, this->UsesBlockLists(), uploadErrors);
  if (blocksUpdated)
  {
    this->LastBlockUpdateSeconds = impl.Skipping.GetLastUpdateSeconds(); // with the lists' upload
  }
  for (const std::string& uploadError : uploadErrors)
  {
    vtkErrorMacro(<< "Cannot render: " << uploadError);
  }
  if (!impl.Skipping.Uploaded(impl.SkippingRendered, this->UsesBlockLists()))
  {
    return false; // the shader would read a texture that is not there
  }

  impl.Functions.SetUniforms(shaderProperty->GetFragmentCustomUniforms(),
    vtkEllipsoidalGaussianVolumeInput::GetTexelCorrection(
      impl.GradientSource.GetRenderedScalars(scalars)->GetDataType()),
    this->IntegrationMode == NUMERICAL,
    impl.SkippingRendered ? &impl.Skipping.GetBlocks() : nullptr);

  // VTK 9.1 keeps one shader program per mapper, built for the shader
  // property it last saw: when this render draws another volume, rebuild (the
  // window's shader cache returns the compiled program when the code is the same).
  if (impl.LastProperty != shaderProperty)
  {
    impl.LastProperty = shaderProperty;
    impl.ShaderRebuildTime.Modified();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  if (!this->PrepareRender(ren, vol))
  {
    return;
  }
  impl.Counter.BeginRender();
  {
    // The superclass compares GetMTime() with its shader build time: while it
    // renders, report the shader configuration only (see the class description).
    struct ConfigurationScope
    {
      bool& Flag;
      explicit ConfigurationScope(bool& flag)
        : Flag(flag)
      {
        this->Flag = true;
      }
      ~ConfigurationScope() { this->Flag = false; }
    } scope(impl.ReportShaderConfiguration);
    impl.Skipping.Bind(vol->GetShaderProperty()->GetFragmentCustomUniforms(),
      impl.SkippingRendered, this->UsesBlockLists());
    this->SubstituteRenderedScalars(impl.GradientSource.GetUploaded());
    this->Superclass::GPURender(ren, vol);
    impl.Skipping.Unbind();
  }
  ++this->NumberOfRenders;

  if (impl.Counter.ShaderBuilt())
  {
    ++this->NumberOfShaderBuilds;
  }
  if (!this->AssembledInputs.empty() &&
    impl.Counter.VolumeUploaded(this->AssembledInputs.begin()->second.Texture))
  {
    ++this->NumberOfVolumeUploads;
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::SubstituteRenderedScalars(bool uploaded)
{
  // The superclass renders TransformedInputs[0], its shallow copy of the
  // input (remade when the input changes), through the mapper's scalar
  // selection: with UPLOADED the gradient image's array replaces the
  // rendered one in the copy, the input itself is never changed.
  auto found = this->TransformedInputs.find(0);
  vtkImageData* copy =
    found == this->TransformedInputs.end() ? nullptr : vtkImageData::SafeDownCast(found->second);
  if (!copy)
  {
    return;
  }
  int cellFlag = 0;
  vtkDataArray* rendered = vtkAbstractMapper::GetScalars(copy, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  const vtkEllipsoidalGaussianVolumeGradientImage& gradient = this->Impl->GradientSource.GetImage();
  bool substituted = uploaded && gradient.Substitute(copy, rendered);
  if (substituted &&
    vtkAbstractMapper::GetScalars(copy, this->ScalarMode, this->ArrayAccessMode, this->ArrayId,
      this->ArrayName, cellFlag) != gradient.GetArray())
  {
    // E.g. an unnamed array that is not the active scalars: the copy kept it.
    vtkErrorMacro(<< "UPLOADED: the rendered array could not be replaced by the (value, |grad|) "
                     "array (name the array or make it the active scalars); rendering its values "
                     "as they are.");
  }
  if (!uploaded && rendered && this->GetInput() &&
    rendered != vtkAbstractMapper::GetScalars(this->GetInput(), this->ScalarMode,
                  this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag))
  {
    this->TransformInput(0); // back to the input's own scalars
    substituted = true;
  }
  // The superclass sizes its per-component lookup tables once per input
  // structure (it would index past them when the component count changes
  // in place): make it build them again for the substituted array.
  auto assembled = this->AssembledInputs.find(0);
  if (substituted && assembled != this->AssembledInputs.end())
  {
    assembled->second.ForceTransferInit();
  }
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeMapper::UsesBlockLists() const
{
  return this->Impl->SkippingRendered && this->BlockFunctionLists;
}

bool vtkEllipsoidalGaussianVolumeMapper::GetRenderedEmptySpaceSkipping()
{
  return this->Impl->SkippingRendered;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Skipping.ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

vtkIdType vtkEllipsoidalGaussianVolumeMapper::GetNumberOfBlockListEntries()
{
  return this->Impl->Skipping.GetBlocks().GetNumberOfListEntries();
}

unsigned int vtkEllipsoidalGaussianVolumeMapper::GetBlockListWord(int block, int word)
{
  const vtkEllipsoidalGaussianVolumeSkipping& skipping = this->Impl->Skipping;
  if (block < 0 || block >= skipping.GetBlocks().GetNumberOfBlocks() || word < 0 || word > 1 ||
    !skipping.GetFlagsValid() || !skipping.GetBlocks().HasLists())
  {
    vtkErrorMacro(<< "GetBlockListWord: no block " << block << ", word " << word
                  << " at the last block update (lists are built only while "
                     "BlockFunctionLists and EmptySpaceSkipping are on).");
    return 0;
  }
  return skipping.GetBlocks().GetListWord(block, word);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  Internals& impl = *this->Impl;
  os << indent << "TransferFunction: " << impl.TransferFunction.GetPointer() << "\n";
  os << indent << "IntegrationMode: " << this->GetIntegrationModeAsString() << "\n";
  os << indent << "AdaptiveThreshold: " << this->AdaptiveThreshold << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "On" : "Off") << "\n";
  os << indent << "RenderedEmptySpaceSkipping: " << (this->Impl->SkippingRendered ? "On" : "Off")
     << "\n";
  os << indent << "GradientMagnitudeSource: " << this->GetGradientMagnitudeSourceAsString()
     << " (last render: " << (impl.GradientSource.GetUploaded() ? "Uploaded" : "OnTheFly") << ")\n";
  os << indent << "MaximumUploadedGradientMemory: " << this->MaximumUploadedGradientMemory
     << " bytes\n";
  os << indent
     << "NumberOfGradientComputations: " << impl.GradientSource.GetImage().GetNumberOfComputations()
     << "\n";
  os << indent << "BlockFunctionLists: " << (this->BlockFunctionLists ? "On" : "Off") << "\n";
  vtkEllipsoidalGaussianVolumeBlocks& blocks = impl.Skipping.GetBlocks();
  os << indent << "BlockListEntries: " << blocks.GetNumberOfListEntries() << "\n";
  os << indent << "LastBlockUpdateSeconds: " << this->LastBlockUpdateSeconds << "\n";
  os << indent << "Shaded (last render): " << (impl.Shade ? "yes" : "no") << ", "
     << this->GetNumberOfShadingLights() << " light(s)\n";
  os << indent << "MaximumNumberOfFunctions: " << MaximumFunctions << "\n";
  os << indent << "RenderedFunctions: " << impl.Functions.GetCount() << " of "
     << impl.Functions.GetNumberOfEligible() << " eligible\n";
  const int* counts = blocks.GetBlockCounts();
  os << indent << "BlockSize: " << blocks.GetBlockSize() << "\n";
  os << indent << "BlockCounts: " << counts[0] << " " << counts[1] << " " << counts[2] << "\n";
  os << indent << "ActiveBlocks: " << blocks.GetNumberOfActiveBlocks() << "\n";
  os << indent << "EmptyBlocks: " << blocks.GetNumberOfEmptyBlocks() << "\n";
  os << indent << "NonFiniteValues: " << this->GetNumberOfNonFiniteValues() << "\n";
  os << indent << "UniformComponents: " << impl.Shader.GetUniformComponents() << " (GL limit "
     << impl.Shader.GetUniformLimit() << ")\n";
  os << indent << "NumberOfShaderBuilds: " << this->NumberOfShaderBuilds << "\n";
  os << indent << "NumberOfVolumeUploads: " << this->NumberOfVolumeUploads << "\n";
  os << indent << "NumberOfBlockUpdates: " << this->NumberOfBlockUpdates << "\n";
  os << indent << "NumberOfRenders: " << this->NumberOfRenders << "\n";
  os << indent << "NumberOfInputScans: " << this->NumberOfInputScans << "\n";
}
