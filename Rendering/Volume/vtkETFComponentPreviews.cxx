#include "vtkETFComponentPreviews.h"

#include "vtkCamera.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <array>
#include <vector>

vtkStandardNewMacro(vtkETFComponentPreviews);

namespace
{
// What a thumbnail depends on, besides the shared settings.
struct FunctionKey
{
  std::array<double, 10> Values{}; // center 2, covariance 3, opacity 1, colour 3, padding

  static FunctionKey Of(vtkEllipsoidalGaussianTransferFunction* functions, int index)
  {
    FunctionKey key;
    functions->GetCenter(index, key.Values.data());
    functions->GetCovariance(index, key.Values.data() + 2);
    key.Values[5] = functions->GetPeakOpacity(index);
    functions->GetColor(index, key.Values.data() + 6);
    return key;
  }
  bool operator==(const FunctionKey& o) const { return this->Values == o.Values; }
};

} // namespace

// The shared settings: any change re-renders every thumbnail.
struct vtkETFComponentPreviews::SharedKey
{
  vtkMTimeType InputTime = 0;
  vtkMTimeType PropertyTime = 0;
  std::array<double, 10> Camera{};
  int Size[2] = { 0, 0 };
  double SampleDistance = 0.0;

  bool operator==(const SharedKey& o) const
  {
    return this->InputTime == o.InputTime && this->PropertyTime == o.PropertyTime &&
      this->Camera == o.Camera && this->Size[0] == o.Size[0] && this->Size[1] == o.Size[1] &&
      this->SampleDistance == o.SampleDistance;
  }
};

struct vtkETFComponentPreviews::Internals
{
  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Functions;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkRenderWindow> Window;

  // One ETF at a time is rendered through this private set.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> Single;
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolumeProperty> DefaultProperty;

  SharedKey LastShared;
  std::vector<FunctionKey> LastKeys;
  std::vector<vtkSmartPointer<vtkImageData>> Previews;
};

vtkETFComponentPreviews::vtkETFComponentPreviews()
  : Impl(new Internals)
{
  Internals& impl = *this->Impl;
  impl.DefaultProperty->SetInterpolationTypeToLinear();
  impl.Mapper->SetTransferFunction(impl.Single);
  impl.Mapper->SetAutoAdjustSampleDistances(0);
  impl.Volume->SetMapper(impl.Mapper);
  impl.Renderer->AddVolume(impl.Volume);
  impl.Renderer->SetBackground(0.0, 0.0, 0.0);
}

vtkETFComponentPreviews::~vtkETFComponentPreviews()
{
  if (this->Impl->Window)
  {
    this->Impl->Window->RemoveRenderer(this->Impl->Renderer);
  }
}

void vtkETFComponentPreviews::SetInputData(vtkImageData* volume)
{
  this->Impl->Input = volume;
  this->Modified();
}

void vtkETFComponentPreviews::SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions)
{
  this->Impl->Functions = functions;
  this->Modified();
}

void vtkETFComponentPreviews::SetCamera(vtkCamera* camera)
{
  this->Impl->Camera = camera;
  this->Modified();
}

void vtkETFComponentPreviews::SetVolumeProperty(vtkVolumeProperty* property)
{
  this->Impl->Property = property;
  this->Modified();
}

void vtkETFComponentPreviews::SetRenderWindow(vtkRenderWindow* window)
{
  Internals& impl = *this->Impl;
  if (impl.Window == window)
  {
    return;
  }
  if (impl.Window)
  {
    impl.Window->RemoveRenderer(impl.Renderer);
  }
  impl.Window = window;
  if (window)
  {
    window->AddRenderer(impl.Renderer);
  }
  impl.LastShared = SharedKey(); // a new window: every thumbnail is out of date
  this->Modified();
}

vtkETFComponentPreviews::SharedKey vtkETFComponentPreviews::CurrentSharedKey(vtkVolumeProperty* property)
{
  SharedKey key;
  key.InputTime = this->Impl->Input->GetMTime();
  key.PropertyTime = property->GetMTime();
  if (vtkCamera* camera = this->Impl->Camera)
  {
    camera->GetPosition(key.Camera.data());
    camera->GetFocalPoint(key.Camera.data() + 3);
    camera->GetViewUp(key.Camera.data() + 6);
    key.Camera[9] = camera->GetViewAngle();
  }
  key.Size[0] = this->Size[0];
  key.Size[1] = this->Size[1];
  key.SampleDistance = this->SampleDistance;
  return key;
}

int vtkETFComponentPreviews::Update()
{
  Internals& impl = *this->Impl;
  if (!impl.Input || !impl.Functions || !impl.Window)
  {
    vtkErrorMacro(<< "Update: the input volume, the transfer function and the render window "
                     "must all be set");
    return -1;
  }
  vtkVolumeProperty* property = impl.Property ? impl.Property.Get() : impl.DefaultProperty.Get();
  impl.Volume->SetProperty(property);
  impl.Mapper->SetInputData(impl.Input);
  impl.Mapper->SetSampleDistance(this->SampleDistance);
  impl.Single->SetFeatureSpace(impl.Functions->GetFeatureSpace());

  const SharedKey shared = this->CurrentSharedKey(property);
  const bool allStale = !(shared == impl.LastShared);
  if (impl.Camera)
  {
    impl.Renderer->GetActiveCamera()->DeepCopy(impl.Camera);
  }
  else if (allStale)
  {
    impl.Renderer->ResetCamera(impl.Input->GetBounds());
  }

  // Thumbnails are matched by what they show, not by index, so removing or
  // reordering ETFs re-renders nothing.
  std::vector<vtkSmartPointer<vtkImageData>> oldPreviews;
  std::vector<FunctionKey> oldKeys;
  if (!allStale)
  {
    oldPreviews.swap(impl.Previews);
    oldKeys.swap(impl.LastKeys);
  }
  const int count = impl.Functions->GetNumberOfFunctions();
  impl.Previews.assign(count, nullptr);
  impl.LastKeys.assign(count, FunctionKey());
  impl.Window->SetSize(this->Size[0], this->Size[1]);
  int rendered = 0;
  for (int j = 0; j < count; ++j)
  {
    const FunctionKey key = FunctionKey::Of(impl.Functions, j);
    impl.LastKeys[j] = key;
    for (std::size_t old = 0; old < oldKeys.size() && !impl.Previews[j]; ++old)
    {
      if (oldPreviews[old] && oldKeys[old] == key)
      {
        impl.Previews[j] = oldPreviews[old];
      }
    }
    if (impl.Previews[j])
    {
      continue;
    }
    double center[2], covariance[3], color[3];
    impl.Functions->GetCenter(j, center);
    impl.Functions->GetCovariance(j, covariance);
    impl.Functions->GetColor(j, color);
    impl.Single->RemoveAllFunctions();
    impl.Single->AddFunction(center, covariance, impl.Functions->GetPeakOpacity(j), color);
    impl.Window->Render();

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(impl.Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    impl.Previews[j] = vtkSmartPointer<vtkImageData>::New();
    impl.Previews[j]->DeepCopy(grab->GetOutput());
    ++rendered;
  }
  // Taken after rendering: the first render may create the property's default
  // functions, which modifies it.
  impl.LastShared = this->CurrentSharedKey(property);
  this->NumberOfPreviewRenders += rendered;
  return rendered;
}

vtkImageData* vtkETFComponentPreviews::GetPreview(int index)
{
  const auto& previews = this->Impl->Previews;
  return index >= 0 && index < static_cast<int>(previews.size()) ? previews[index].Get() : nullptr;
}

int vtkETFComponentPreviews::GetNumberOfPreviews()
{
  return static_cast<int>(this->Impl->Previews.size());
}

void vtkETFComponentPreviews::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "NumberOfPreviews: " << this->Impl->Previews.size() << "\n";
  os << indent << "NumberOfPreviewRenders: " << this->NumberOfPreviewRenders << "\n";
  os << indent << "Input: " << this->Impl->Input.Get() << "\n";
  os << indent << "TransferFunction: " << this->Impl->Functions.Get() << "\n";
  os << indent << "RenderWindow: " << this->Impl->Window.Get() << "\n";
}
