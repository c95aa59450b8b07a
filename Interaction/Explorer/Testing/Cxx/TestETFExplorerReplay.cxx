// The whole explorer (vtkETFExplorer: 3D view, histogram editor, preview
// strip in one off-screen window) on the Engine with a fixed ETF set
// (../engine_explorer_state.json), driven by vtkInteractorEventRecorder logs
// played into a display-less interactor, as etf-explore --replay does.
// Asserts, numerically:
// - a 30-move drag of (-45, +18) pixels on the largest visible ETF moves its
//   centre by exactly 45 and 18 pixels' worth of feature units (from the
//   editor's view range and plot rectangle), radii unchanged, one undo step;
// - every frame between press and release renders at 2x the sample distance
//   and 2-pixel image sampling, the frame after the release at full quality;
// - the drag's edits cost no shader build and no upload: the two builds seen
//   are the sampling switches (to coarse and back);
// - thumbnails: one per ETF at first, none during the drag, exactly one (the
//   edited ETF's) after it;
// - a click on thumbnail k selects ETF k in the editor too; "v" over the
//   histogram hides it (no thumbnail re-rendered); Ctrl+Z shows it again;
// - the window with the fixed state matches the baseline
//   (ETFExplorer_engine.png: RMSE <= 4 levels, <= 2% of pixels off by > 48);
// - the viewports are laid out once per window size / strip height, not per
//   frame: all the frames above did it once (SetRenderWindow); a resize and a
//   new StripHeight each lay out once more, with the viewports they ask for.
#include "etfTestArguments.h"
#include "etfImageComparison.h"
#include "etfTestCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkETFComponentPreviews.h"
#include "vtkETFExplorer.h"
#include "vtkETFHistogramEditorItem.h"
#include "vtkETFInteractiveSampling.h"
#include "vtkETFJSONReader.h"
#include "vtkETFPreviewStrip.h"
#include "vtkETFVolumeReader.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using etf_test::Check;

namespace
{
struct Frames
{
  vtkEllipsoidalGaussianVolumeMapper* Mapper = nullptr;
  std::vector<double> SampleDistance;
  std::vector<double> ImageSampleDistance;
};

void OnFrame(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* frames = static_cast<Frames*>(clientData);
  frames->SampleDistance.push_back(frames->Mapper->GetSampleDistance());
  frames->ImageSampleDistance.push_back(frames->Mapper->GetImageSampleDistance());
}

void Play(vtkRenderWindowInteractor* interactor, const std::string& log)
{
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(("# StreamVersion 1.1\n" + log).c_str());
  recorder->Play();
}

// Window pixel of feature point f in the editor.
void EditorPixel(vtkETFExplorer* explorer, const double f[2], int pixel[2])
{
  double scene[2];
  explorer->GetEditor()->FeatureToScene(f, scene);
  int origin[2], size[2];
  explorer->GetEditorRenderer()->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  pixel[0] = static_cast<int>(std::lround(scene[0])) + origin[0];
  pixel[1] = static_cast<int>(std::lround(scene[1])) + origin[1];
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string data = etf_test::Argument(argc, argv, "-D", ".");
  const std::string baselines = etf_test::Argument(argc, argv, "-V", ".");
  const std::string temporary = etf_test::Argument(argc, argv, "-T", ".");

  vtkNew<vtkETFVolumeReader> reader;
  reader->SetFileName((data + "/engine_ct.nhdr").c_str());
  reader->Update();
  vtkNew<vtkGMMHistogramFilter> fitter;
  fitter->SetInputConnection(reader->GetOutputPort());
  fitter->SetSeed(1);
  fitter->Update();
  vtkNew<vtkEllipsoidalGaussianTransferFunction> set;
  vtkNew<vtkETFJSONReader> state;
  state->SetFileName((baselines + "/../engine_explorer_state.json").c_str());
  if (!Check(state->ReadInto(set), "the fixed state reads"))
  {
    return ETF_TEST_RESULT();
  }
  set->ClearHistory();
  const int count = set->GetNumberOfFunctions();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(900, 570);
  vtkNew<vtkETFExplorer> explorer;
  explorer->SetStripHeight(120);
  explorer->SetInputData(reader->GetOutput());
  explorer->SetTransferFunction(set);
  explorer->SetMixtureFilter(fitter);
  explorer->SetSampleDistance(1.0);
  explorer->SetRenderWindow(window);
  explorer->ResetCamera();
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  explorer->SetupInteractor(interactor);
  interactor->Initialize();
  explorer->Render();
  vtkEllipsoidalGaussianVolumeMapper* mapper = explorer->GetMapper();
  vtkETFComponentPreviews* previews = explorer->GetPreviewStrip()->GetPreviews();
  Check(previews->GetNumberOfPreviewRenders() == count, "one thumbnail per ETF at first",
    previews->GetNumberOfPreviewRenders());

  // The baseline: the fixed state, nothing edited.
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    const std::string baseline = baselines + "/ETFExplorer_engine.png";
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((temporary + "/ETFExplorer_engine.png").c_str());
    writer->SetInputData(grab->GetOutput());
    writer->Write();
    if (Check(vtksys::SystemTools::FileExists(baseline, true), "baseline " + baseline))
    {
      vtkNew<vtkPNGReader> png;
      png->SetFileName(baseline.c_str());
      png->Update();
      const etf_test::ImageDifference d =
        etf_test::CompareImages(grab->GetOutput(), png->GetOutput(), 3, 48.0);
      Check(d.Valid && d.Rmse <= 4.0 && d.FractionOver <= 0.02,
        "the explorer window matches its baseline (RMSE, fraction)", d.Rmse, d.FractionOver);
    }
  }

  // The drag: on the visible ETF owning most voxels.
  vtkETFHistogramEditorItem* editor = explorer->GetEditor();
  int target = -1;
  for (int j = 0; j < count; ++j)
    if (set->GetVisibility(j) &&
      (target < 0 || editor->GetVoxelFraction(j) > editor->GetVoxelFraction(target)))
      target = j;
  double before[2], radiiBefore[2];
  set->GetCenter(target, before);
  set->GetRadii(target, radiiBefore);
  int at[2];
  EditorPixel(explorer, before, at);
  const double* range = editor->GetViewRange();
  double plot[4];
  editor->GetPlotRectangle(plot);
  const double perPixel[2] = { (range[1] - range[0]) / plot[2], (range[3] - range[2]) / plot[3] };

  Frames frames;
  frames.Mapper = mapper;
  vtkNew<vtkCallbackCommand> frameObserver;
  frameObserver->SetCallback(OnFrame);
  frameObserver->SetClientData(&frames);
  window->AddObserver(vtkCommand::StartEvent, frameObserver);
  const int builds = mapper->GetNumberOfShaderBuilds();
  const int uploads = mapper->GetNumberOfVolumeUploads();
  const int thumbnails = previews->GetNumberOfPreviewRenders();
  const int undoSteps = set->GetNumberOfUndoSteps();
  std::ostringstream drag;
  drag << "MouseMoveEvent " << at[0] << " " << at[1] << " 0 0 0 0\n";
  drag << "LeftButtonPressEvent " << at[0] << " " << at[1] << " 0 0 0 0\n";
  const int moves = 30;
  for (int i = 1; i <= moves; ++i)
    drag << "MouseMoveEvent " << at[0] - (45 * i) / moves << " " << at[1] + (18 * i) / moves
         << " 0 0 0 0\n";
  drag << "LeftButtonReleaseEvent " << at[0] - 45 << " " << at[1] + 18 << " 0 0 0 0\n";
  Play(interactor, drag.str());

  double after[2], radiiAfter[2];
  set->GetCenter(target, after);
  set->GetRadii(target, radiiAfter);
  ETF_CHECK_NEAR(after[0] - before[0], -45.0 * perPixel[0], 1e-6 * (range[1] - range[0]));
  ETF_CHECK_NEAR(after[1] - before[1], 18.0 * perPixel[1], 1e-6 * (range[3] - range[2]));
  ETF_CHECK_NEAR(radiiAfter[0], radiiBefore[0], 1e-9 * radiiBefore[0]);
  ETF_CHECK_NEAR(radiiAfter[1], radiiBefore[1], 1e-9 * radiiBefore[1]);
  Check(set->GetNumberOfUndoSteps() == undoSteps + 1, "the drag is one undo step",
    set->GetNumberOfUndoSteps());
  const std::size_t n = frames.SampleDistance.size();
  Check(n >= static_cast<std::size_t>(moves) + 1, "a frame per move and one after",
    static_cast<double>(n));
  int coarse = 0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    coarse += frames.SampleDistance[i] == 2.0 && frames.ImageSampleDistance[i] == 2.0;
  Check(coarse == static_cast<int>(n) - 1, "every drag frame coarse (2 x 1.0, 2 pixels)", coarse);
  Check(n > 0 && frames.SampleDistance[n - 1] == 1.0 && frames.ImageSampleDistance[n - 1] == 1.0,
    "the frame after the release at full quality", n ? frames.SampleDistance[n - 1] : -1);
  Check(explorer->GetNumberOfInteractiveFrames() == static_cast<int>(n) - 1,
    "the explorer counted the drag frames", explorer->GetNumberOfInteractiveFrames());
  Check(mapper->GetNumberOfShaderBuilds() - builds == 2,
    "two shader builds: the sampling switches, none for the 30 edits",
    mapper->GetNumberOfShaderBuilds() - builds);
  Check(mapper->GetNumberOfVolumeUploads() == uploads, "no volume upload",
    mapper->GetNumberOfVolumeUploads());
  Check(previews->GetNumberOfPreviewRenders() - thumbnails == 1,
    "after the drag only the edited ETF's thumbnail re-rendered",
    previews->GetNumberOfPreviewRenders() - thumbnails);

  // A click on another ETF's thumbnail selects it in the editor too.
  const int other = (target + 1) % count;
  float o[2];
  explorer->GetPreviewStrip()->GetThumbnailOrigin(other, o);
  const int size = explorer->GetPreviewStrip()->GetEffectiveThumbnailSize();
  std::ostringstream click;
  click << "MouseMoveEvent " << int(o[0]) + size / 2 << " " << int(o[1]) + size / 2 << " 0 0 0 0\n"
        << "LeftButtonPressEvent " << int(o[0]) + size / 2 << " " << int(o[1]) + size / 2
        << " 0 0 0 0\n"
        << "LeftButtonReleaseEvent " << int(o[0]) + size / 2 << " " << int(o[1]) + size / 2
        << " 0 0 0 0\n";
  Play(interactor, click.str());
  Check(explorer->GetPreviewStrip()->GetSelectedFunction() == other &&
      editor->GetSelectedFunction() == other,
    "thumbnail click selects in the strip and in the editor", editor->GetSelectedFunction());

  // "v" over the histogram hides it; no thumbnail renders; Ctrl+Z shows it.
  const bool visible = set->GetVisibility(other);
  const int thumbnailsBeforeHide = previews->GetNumberOfPreviewRenders();
  int mid[2];
  double centerOther[2];
  set->GetCenter(other, centerOther);
  EditorPixel(explorer, centerOther, mid);
  std::ostringstream keys;
  keys << "MouseMoveEvent " << mid[0] << " " << mid[1] << " 0 0 0 0\n"
       << "KeyPressEvent " << mid[0] << " " << mid[1] << " 0 118 1 v\n"
       << "CharEvent " << mid[0] << " " << mid[1] << " 0 118 1 v\n"
       << "KeyReleaseEvent " << mid[0] << " " << mid[1] << " 0 118 1 v\n";
  Play(interactor, keys.str());
  Check(set->GetVisibility(other) == !visible, "v toggled the selected ETF's visibility");
  Check(previews->GetNumberOfPreviewRenders() == thumbnailsBeforeHide,
    "hiding re-renders no thumbnail", previews->GetNumberOfPreviewRenders() - thumbnailsBeforeHide);
  std::ostringstream undo;
  undo << "KeyPressEvent " << mid[0] << " " << mid[1] << " 2 26 1 z\n";
  Play(interactor, undo.str());
  Check(set->GetVisibility(other) == visible, "Ctrl+Z restored the visibility");

  // Layout: one for all the frames so far (the window never changed size).
  Check(explorer->GetNumberOfFrames() > 30 && explorer->GetNumberOfLayouts() == 1,
    "one layout for every frame at one size", explorer->GetNumberOfLayouts());
  const auto stripFraction = [&] {
    double viewport[4];
    explorer->GetStripRenderer()->GetViewport(viewport);
    return viewport[3];
  };
  window->SetSize(700, 500);
  explorer->Render();
  explorer->Render();
  Check(explorer->GetNumberOfLayouts() == 2, "a resize lays out once", explorer->GetNumberOfLayouts());
  Check(std::fabs(stripFraction() - 120.0 / 500.0) < 1e-12, "the strip keeps 120 pixels of 500",
    stripFraction(), 120.0 / 500.0);
  Check(explorer->GetPreviewStrip()->GetRectangle()[2] == 700.0f, "the strip spans the new width",
    explorer->GetPreviewStrip()->GetRectangle()[2]);
  explorer->SetStripHeight(100);
  explorer->Render();
  explorer->Render();
  Check(explorer->GetNumberOfLayouts() == 3, "a new strip height lays out once",
    explorer->GetNumberOfLayouts());
  Check(std::fabs(stripFraction() - 100.0 / 500.0) < 1e-12, "the strip is 100 pixels of 500",
    stripFraction(), 100.0 / 500.0);
  double volumeViewport[4];
  explorer->GetVolumeRenderer()->GetViewport(volumeViewport);
  Check(volumeViewport[1] == stripFraction() && volumeViewport[2] == 0.5,
    "the 3D view sits on the strip, left half", volumeViewport[1]);
  return ETF_TEST_RESULT();
}
