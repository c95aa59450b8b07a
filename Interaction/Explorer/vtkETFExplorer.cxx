#include "vtkETFExplorer.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkETFExplorerInteractorStyle.h"
#include "vtkETFHistogramEditorItem.h"
#include "vtkETFInteractiveSampling.h"
#include "vtkETFPreviewStrip.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkETFExplorer);

struct vtkETFExplorer::Internals
{
  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Functions;
  vtkSmartPointer<vtkGMMHistogramFilter> Mixture;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderWindow> PreviewWindow;
  unsigned long WindowStartObserver = 0;

  vtkNew<vtkRenderer> VolumeRenderer;
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;

  vtkNew<vtkRenderer> EditorRenderer;
  vtkNew<vtkContextActor> EditorActor;
  vtkNew<vtkETFHistogramEditorItem> Editor;

  vtkNew<vtkRenderer> StripRenderer;
  vtkNew<vtkContextActor> StripActor;
  vtkNew<vtkETFPreviewStrip> Strip;

  vtkNew<vtkETFInteractiveSampling> Sampling;
  vtkNew<vtkETFExplorerInteractorStyle> Style;

  // What the viewports were laid out for: window width, height, StripHeight.
  int LaidOut[3] = { -1, -1, -1 };
};

vtkETFExplorer::vtkETFExplorer()
  : Impl(new Internals)
{
  Internals& impl = *this->Impl;
  impl.Property->SetInterpolationTypeToLinear();
  impl.Property->SetScalarOpacityUnitDistance(1.0);
  impl.Mapper->SetAutoAdjustSampleDistances(0);
  impl.Mapper->SetSampleDistance(0.5);
  impl.Volume->SetMapper(impl.Mapper);
  impl.Volume->SetProperty(impl.Property);
  impl.VolumeRenderer->AddVolume(impl.Volume);
  impl.VolumeRenderer->SetBackground(0.0, 0.0, 0.0);

  impl.EditorActor->GetScene()->AddItem(impl.Editor);
  impl.EditorRenderer->AddActor(impl.EditorActor);
  impl.EditorRenderer->SetBackground(1.0, 1.0, 1.0);
  impl.EditorRenderer->InteractiveOff(); // the trackball style must not pick it
  impl.StripActor->GetScene()->AddItem(impl.Strip);
  impl.StripRenderer->AddActor(impl.StripActor);
  impl.StripRenderer->SetBackground(0.12, 0.12, 0.14);
  impl.StripRenderer->InteractiveOff();

  impl.Strip->SetCamera(impl.VolumeRenderer->GetActiveCamera());
  impl.Strip->SetVolumeProperty(impl.Property);
  impl.Strip->SetSampleDistance(0.5);

  // Drags in the editor and camera drags in the 3D view are interactions.
  impl.Sampling->SetMapper(impl.Mapper);
  impl.Sampling->AddInteractionSource(impl.Editor);
  impl.Sampling->AddInteractionSource(impl.Style);

  impl.Editor->AddObserver(
    vtkCommand::SelectionChangedEvent, this, &vtkETFExplorer::EditorSelectionChanged);
  impl.Strip->AddObserver(
    vtkCommand::SelectionChangedEvent, this, &vtkETFExplorer::StripSelectionChanged);
  impl.Style->AddScene(impl.EditorActor->GetScene(), impl.EditorRenderer);
  impl.Style->AddScene(impl.StripActor->GetScene(), impl.StripRenderer);
}

vtkETFExplorer::~vtkETFExplorer()
{
  this->SetRenderWindow(nullptr);
  delete this->Impl;
}

void vtkETFExplorer::SetInputData(vtkImageData* volume)
{
  this->Impl->Input = volume;
  this->Impl->Mapper->SetInputData(volume);
  this->Impl->Strip->SetInputData(volume);
  this->Modified();
}

void vtkETFExplorer::SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions)
{
  this->Impl->Functions = functions;
  this->Impl->Mapper->SetTransferFunction(functions);
  this->Impl->Editor->SetTransferFunction(functions);
  this->Impl->Strip->SetTransferFunction(functions);
  this->Modified();
}

void vtkETFExplorer::SetMixtureFilter(vtkGMMHistogramFilter* filter)
{
  this->Impl->Mixture = filter;
  this->Impl->Editor->SetMixtureFilter(filter);
  if (filter)
  {
    this->Impl->Editor->SetHistogram(vtkImageData::SafeDownCast(filter->GetOutputDataObject(0)));
  }
  this->Modified();
}

void vtkETFExplorer::SetRenderWindow(vtkRenderWindow* window)
{
  Internals& impl = *this->Impl;
  if (impl.Window == window)
  {
    return;
  }
  if (impl.Window)
  {
    impl.Window->RemoveObserver(impl.WindowStartObserver);
    impl.Window->RemoveRenderer(impl.VolumeRenderer);
    impl.Window->RemoveRenderer(impl.EditorRenderer);
    impl.Window->RemoveRenderer(impl.StripRenderer);
    impl.Strip->SetPreviewWindow(nullptr);
    impl.PreviewWindow = nullptr;
  }
  impl.Window = window;
  this->NumberOfFrames = 0;
  this->NumberOfInteractiveFrames = 0;
  this->NumberOfLayouts = 0;
  std::fill(impl.LaidOut, impl.LaidOut + 3, -1);
  if (window)
  {
    window->AddRenderer(impl.VolumeRenderer);
    window->AddRenderer(impl.EditorRenderer);
    window->AddRenderer(impl.StripRenderer);
    impl.WindowStartObserver =
      window->AddObserver(vtkCommand::StartEvent, this, &vtkETFExplorer::WindowStarted);
    // Thumbnails render off screen in a window of the main one's kind (an X
    // window under X, an EGL one without).
    impl.PreviewWindow.TakeReference(window->NewInstance());
    impl.PreviewWindow->SetOffScreenRendering(1);
    impl.PreviewWindow->SetMultiSamples(0);
    impl.Strip->SetPreviewWindow(impl.PreviewWindow);
    this->UpdateLayout();
  }
  this->Modified();
}

vtkRenderWindow* vtkETFExplorer::GetRenderWindow()
{
  return this->Impl->Window;
}

vtkRenderWindow* vtkETFExplorer::GetPreviewWindow()
{
  return this->Impl->PreviewWindow;
}

void vtkETFExplorer::SetupInteractor(vtkRenderWindowInteractor* interactor)
{
  if (!interactor)
  {
    return;
  }
  interactor->SetRenderWindow(this->Impl->Window);
  interactor->SetInteractorStyle(this->Impl->Style);
}

void vtkETFExplorer::SetSampleDistance(double distance)
{
  this->Impl->Mapper->SetSampleDistance(static_cast<float>(distance));
  this->Impl->Strip->SetSampleDistance(distance);
  this->Modified();
}

double vtkETFExplorer::GetSampleDistance()
{
  return this->Impl->Sampling->GetStillSampleDistance();
}

void vtkETFExplorer::UpdateLayout()
{
  // The viewports depend on the window's size and StripHeight only: lay them
  // out again when one of those changed (a resize, SetStripHeight), not on
  // every frame. The size is read here, at the frame's start, rather than
  // from WindowResizeEvent alone: an X window's GetSize can take a size the
  // window manager gave without that event reaching the window.
  Internals& impl = *this->Impl;
  if (!impl.Window)
  {
    return;
  }
  const int* size = impl.Window->GetSize();
  if (size[0] != impl.LaidOut[0] || size[1] != impl.LaidOut[1] || this->StripHeight != impl.LaidOut[2])
  {
    impl.LaidOut[0] = size[0];
    impl.LaidOut[1] = size[1];
    impl.LaidOut[2] = this->StripHeight;
    this->Layout(size);
  }
}

void vtkETFExplorer::Layout(const int size[2])
{
  Internals& impl = *this->Impl;
  ++this->NumberOfLayouts;
  const double height = size[1] > 0 ? size[1] : 1;
  const double strip = std::min(0.5, this->StripHeight / height);
  impl.VolumeRenderer->SetViewport(0.0, strip, 0.5, 1.0);
  impl.EditorRenderer->SetViewport(0.5, strip, 1.0, 1.0);
  impl.StripRenderer->SetViewport(0.0, 0.0, 1.0, strip);
  impl.Strip->SetRectangle(0.0f, 0.0f, static_cast<float>(size[0]),
    static_cast<float>(strip * height));
}

void vtkETFExplorer::WindowStarted()
{
  Internals& impl = *this->Impl;
  this->UpdateLayout();
  ++this->NumberOfFrames;
  if (impl.Sampling->GetInteracting())
  {
    // Thumbnails wait for the drag's end: its frames are for the 3D view.
    ++this->NumberOfInteractiveFrames;
    return;
  }
  if (impl.Input && impl.Functions && impl.PreviewWindow)
  {
    // The preview window renders completely here, before the main window
    // makes its own context current (StartEvent precedes Start()).
    impl.Strip->UpdatePreviews();
  }
}

void vtkETFExplorer::Render()
{
  if (this->Impl->Window)
  {
    this->Impl->Window->Render();
  }
}

void vtkETFExplorer::ResetCamera()
{
  Internals& impl = *this->Impl;
  impl.VolumeRenderer->ResetCamera();
  vtkCamera* camera = impl.VolumeRenderer->GetActiveCamera();
  camera->Azimuth(30.0);
  camera->Elevation(20.0);
  camera->OrthogonalizeViewUp();
  impl.VolumeRenderer->ResetCamera();
  camera->Zoom(1.3);
}

// The two selections follow each other. No re-entrancy guard is needed: the
// editor's and the strip's SetSelectedFunction fire SelectionChangedEvent
// only when the index changes (both map an index out of range to -1), so the
// echo of a change finds the other side already equal and stops there.
void vtkETFExplorer::EditorSelectionChanged(vtkObject*, unsigned long, void*)
{
  this->Impl->Strip->SetSelectedFunction(this->Impl->Editor->GetSelectedFunction());
}

void vtkETFExplorer::StripSelectionChanged(vtkObject*, unsigned long, void*)
{
  Internals& impl = *this->Impl;
  impl.Editor->SetSelectedFunction(impl.Strip->GetSelectedFunction());
  if (impl.Window)
  {
    impl.EditorActor->GetScene()->SetDirty(true);
  }
}

vtkRenderer* vtkETFExplorer::GetVolumeRenderer()
{
  return this->Impl->VolumeRenderer;
}
vtkRenderer* vtkETFExplorer::GetEditorRenderer()
{
  return this->Impl->EditorRenderer;
}
vtkRenderer* vtkETFExplorer::GetStripRenderer()
{
  return this->Impl->StripRenderer;
}
vtkEllipsoidalGaussianVolumeMapper* vtkETFExplorer::GetMapper()
{
  return this->Impl->Mapper;
}
vtkVolume* vtkETFExplorer::GetVolume()
{
  return this->Impl->Volume;
}
vtkVolumeProperty* vtkETFExplorer::GetVolumeProperty()
{
  return this->Impl->Property;
}
vtkETFHistogramEditorItem* vtkETFExplorer::GetEditor()
{
  return this->Impl->Editor;
}
vtkETFPreviewStrip* vtkETFExplorer::GetPreviewStrip()
{
  return this->Impl->Strip;
}
vtkETFInteractiveSampling* vtkETFExplorer::GetInteractiveSampling()
{
  return this->Impl->Sampling;
}
vtkETFExplorerInteractorStyle* vtkETFExplorer::GetInteractorStyle()
{
  return this->Impl->Style;
}

void vtkETFExplorer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StripHeight: " << this->StripHeight << "\n";
  os << indent << "NumberOfFrames: " << this->NumberOfFrames << "\n";
  os << indent << "NumberOfInteractiveFrames: " << this->NumberOfInteractiveFrames << "\n";
  os << indent << "NumberOfLayouts: " << this->NumberOfLayouts << "\n";
  os << indent << "RenderWindow: " << this->Impl->Window.Get() << "\n";
}
