// The explorer's parts without the editor: a 3D view (top viewport) and a
// vtkETFPreviewStrip (bottom viewport, in a vtkContextActor) in one window,
// driven through vtkETFExplorerInteractorStyle with synthesized mouse events.
// Asserts: thumbnails render once, then only the edited ETF's (counted);
// hiding an ETF renders no thumbnail but dims its picture in the strip
// (pixels measured); a click on thumbnail 1 (window pixels, offset by the
// viewport) selects ETF 1 with one SelectionChangedEvent; a camera drag in
// the 3D viewport renders every drag frame at the coarse sample distance and
// image sample distance (read inside each frame) and the frame after it at
// full quality; an ETF edit costs no shader build and no volume upload.
#include "etfTestCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkETFComponentPreviews.h"
#include "vtkETFExplorerInteractorStyle.h"
#include "vtkETFInteractiveSampling.h"
#include "vtkETFPreviewStrip.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <vector>

using etf_test::Check;

namespace
{
constexpr int Width = 480, Height = 360, StripHeight = 120;

// Mean brightness of a window rectangle (RGB, window pixels).
double MeanBrightness(vtkRenderWindow* window, int x0, int y0, int w, int h)
{
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(x0, y0, x0 + w - 1, y0 + h - 1, 0, pixels);
  double sum = 0.0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
    sum += pixels->GetValue(i);
  return sum / pixels->GetNumberOfValues();
}

struct FrameLog
{
  vtkEllipsoidalGaussianVolumeMapper* Mapper = nullptr;
  std::vector<double> SampleDistances;
  std::vector<double> ImageSampleDistances;
};

void OnFrame(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* log = static_cast<FrameLog*>(clientData);
  log->SampleDistances.push_back(log->Mapper->GetSampleDistance());
  log->ImageSampleDistances.push_back(log->Mapper->GetImageSampleDistance());
}

void OnSelection(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* seen = static_cast<std::vector<int>*>(clientData);
  seen->push_back(*static_cast<int*>(callData));
}
} // namespace

int main()
{
  // Three blocks of values 60, 130, 200 in one 48 x 16 x 16 volume.
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(48, 16, 16);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(volume->GetScalarPointer());
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 48; ++i)
      {
        const bool inside = j > 1 && j < 14 && k > 1 && k < 14 && i > 1 && i < 46;
        *p++ = static_cast<unsigned char>(!inside ? 0 : (i < 16 ? 60 : (i < 32 ? 130 : 200)));
      }
  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  const double colors[3][3] = { { 1, 0.2, 0.2 }, { 0.2, 1, 0.2 }, { 0.3, 0.5, 1 } };
  for (int j = 0; j < 3; ++j)
  {
    const double center[2] = { 60.0 + 70.0 * j, 0.0 };
    functions->AddFunctionFromRadii(center, 8.0, 6.0, 0.0, 0.3, colors[j]);
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Width, Height);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> view;
  view->SetViewport(0.0, double(StripHeight) / Height, 1.0, 1.0);
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  mapper->SetInputData(volume);
  mapper->SetTransferFunction(functions);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);
  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  view->AddVolume(actor);
  view->ResetCamera();
  window->AddRenderer(view);

  vtkNew<vtkRenderer> stripRenderer;
  stripRenderer->SetViewport(0.0, 0.0, 1.0, double(StripHeight) / Height);
  stripRenderer->InteractiveOff();
  vtkNew<vtkContextActor> stripActor;
  vtkNew<vtkETFPreviewStrip> strip;
  stripActor->GetScene()->AddItem(strip);
  stripRenderer->AddActor(stripActor);
  window->AddRenderer(stripRenderer);
  strip->SetRectangle(0, 0, Width, StripHeight);
  strip->SetTransferFunction(functions);
  strip->SetInputData(volume);
  strip->SetCamera(view->GetActiveCamera());
  strip->SetVolumeProperty(property);
  strip->SetSampleDistance(0.5);
  vtkNew<vtkRenderWindow> previewWindow;
  previewWindow->SetOffScreenRendering(1);
  previewWindow->SetMultiSamples(0);
  strip->SetPreviewWindow(previewWindow);

  // Thumbnails: all three once, then nothing, then only the edited one.
  Check(strip->UpdatePreviews() == 3, "first update renders 3 thumbnails");
  Check(strip->UpdatePreviews() == 0, "nothing changed: none");
  const int buildsBefore = mapper->GetNumberOfShaderBuilds();
  window->Render();
  const int builds = mapper->GetNumberOfShaderBuilds();
  const int uploads = mapper->GetNumberOfVolumeUploads();
  Check(builds > buildsBefore, "the first frame builds the shader", builds);
  functions->Translate(1, 5.0, 0.0);
  Check(strip->UpdatePreviews() == 1, "after moving ETF 1: one thumbnail");
  window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == builds, "an edit: no shader build",
    mapper->GetNumberOfShaderBuilds());
  Check(mapper->GetNumberOfVolumeUploads() == uploads, "an edit: no upload",
    mapper->GetNumberOfVolumeUploads());
  Check(strip->GetPreviews()->GetNumberOfPreviewRenders() == 4, "4 thumbnails in all",
    strip->GetPreviews()->GetNumberOfPreviewRenders());

  // Hiding ETF 2: no thumbnail renders, its picture in the strip is dimmed.
  const int size = strip->GetEffectiveThumbnailSize();
  float o2[2];
  strip->GetThumbnailOrigin(2, o2);
  const double shown = MeanBrightness(window, int(o2[0]), int(o2[1]), size, size);
  functions->SetVisibility(2, false);
  Check(strip->UpdatePreviews() == 0, "hiding renders no thumbnail");
  window->Render();
  const double dimmed = MeanBrightness(window, int(o2[0]), int(o2[1]), size, size);
  Check(shown > 5.0, "thumbnail 2 shows its block", shown);
  Check(dimmed < 0.45 * shown && dimmed > 0.15 * shown, "thumbnail 2 dimmed to about a third",
    dimmed / shown);

  // The interactor: a click on thumbnail 1 selects ETF 1.
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkETFExplorerInteractorStyle> style;
  style->AddScene(stripActor->GetScene(), stripRenderer);
  interactor->SetRenderWindow(window);
  interactor->SetInteractorStyle(style);
  interactor->Initialize();
  std::vector<int> selections;
  vtkNew<vtkCallbackCommand> selectionObserver;
  selectionObserver->SetCallback(OnSelection);
  selectionObserver->SetClientData(&selections);
  strip->AddObserver(vtkCommand::SelectionChangedEvent, selectionObserver);
  float o1[2];
  strip->GetThumbnailOrigin(1, o1);
  interactor->SetEventInformation(int(o1[0]) + size / 2, int(o1[1]) + size / 2);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  Check(selections.size() == 1 && selections[0] == 1 && strip->GetSelectedFunction() == 1,
    "a click on thumbnail 1 selects ETF 1 once", selections.empty() ? -9 : selections[0]);
  // The same click 40 pixels higher is in the 3D view: no selection change.
  interactor->SetEventInformation(int(o1[0]) + size / 2, StripHeight + 40);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  Check(selections.size() == 1, "a click in the 3D view selects nothing");

  // A camera drag in the 3D view: coarse frames during, full after.
  vtkNew<vtkETFInteractiveSampling> sampling;
  sampling->SetMapper(mapper);
  sampling->SetInteractiveSampleDistanceFactor(3.0);
  sampling->SetInteractiveImageSampleDistance(2.0f);
  sampling->AddInteractionSource(style);
  FrameLog log;
  log.Mapper = mapper;
  vtkNew<vtkCallbackCommand> frameObserver;
  frameObserver->SetCallback(OnFrame);
  frameObserver->SetClientData(&log);
  window->AddObserver(vtkCommand::StartEvent, frameObserver);
  const int buildsBeforeDrag = mapper->GetNumberOfShaderBuilds();
  const int x = Width / 2, y = StripHeight + (Height - StripHeight) / 2;
  interactor->SetEventInformation(x, y);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  for (int step = 1; step <= 10; ++step)
  {
    interactor->SetEventInformation(x + 4 * step, y);
    interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  Check(sampling->GetNumberOfInteractions() == 1 && !sampling->GetInteracting(),
    "one interaction, ended", sampling->GetNumberOfInteractions());
  Check(log.SampleDistances.size() >= 11, "10 drag frames and a still one",
    static_cast<double>(log.SampleDistances.size()));
  int coarse = 0;
  for (std::size_t i = 0; i + 1 < log.SampleDistances.size(); ++i)
  {
    coarse += log.SampleDistances[i] == 1.5 && log.ImageSampleDistances[i] == 2.0;
  }
  Check(coarse == static_cast<int>(log.SampleDistances.size()) - 1,
    "every drag frame at 3 x 0.5 and 2 pixels", coarse);
  Check(!log.SampleDistances.empty() && log.SampleDistances.back() == 0.5 &&
      log.ImageSampleDistances.back() == 1.0,
    "the frame after the drag at full quality",
    log.SampleDistances.empty() ? -1 : log.SampleDistances.back());
  std::cout << "shader builds: " << mapper->GetNumberOfShaderBuilds() - buildsBeforeDrag
            << " for the drag's sampling switches (to coarse and back)\n";
  Check(mapper->GetNumberOfVolumeUploads() == uploads, "the drag uploads nothing",
    mapper->GetNumberOfVolumeUploads());
  return ETF_TEST_RESULT();
}
