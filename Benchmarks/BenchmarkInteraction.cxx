// Interaction benchmark: the explorer (vtkETFExplorer) on the Engine CT with
// the fixed ETF set of the explorer's tests, its 3D view 512 x 512, driven by
// mouse events through a display-less interactor exactly as a user's drag
// arrives. Per round (rounds alternate, so machine load hits all alike):
//   still   3 window renders with nothing changed (full quality, thumbnails
//           up to date): the still frame;
//   drag    a 60-move drag of one ETF on the histogram: every move is an edit
//           and one frame, rendered coarse by vtkETFInteractiveSampling;
//   thumb   one edit (a 1-unit translate) then the strip's UpdatePreviews():
//           the one thumbnail it re-renders.
// Frame time: from the window's StartEvent to its EndEvent plus
// WaitForCompletion() (the GPU, llvmpipe here, has finished). Targets (issue
// 10): median and worst drag frame <= 1/3 of the median still frame; the
// thumbnail refresh < one still frame.
//
//   BenchmarkInteraction -D <Data dir> -S <state.json> [-o <output dir>] [-r rounds]
//
// Prints a table and writes interaction.csv (one row per round and measure).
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
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

struct FrameClock
{
  Clock::time_point Start;
  std::vector<double> Seconds;
  bool Recording = false;
};

void OnStart(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<FrameClock*>(clientData)->Start = Clock::now();
}

void OnEnd(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* clock = static_cast<FrameClock*>(clientData);
  static_cast<vtkRenderWindow*>(caller)->WaitForCompletion();
  if (clock->Recording)
  {
    clock->Seconds.push_back(std::chrono::duration<double>(Clock::now() - clock->Start).count());
  }
}

double Median(std::vector<double> v)
{
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Worst(const std::vector<double>& v)
{
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

std::string Argument(int argc, char* argv[], const char* flag, const char* fallback)
{
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == flag)
      return argv[i + 1];
  return fallback;
}

void Event(vtkRenderWindowInteractor* interactor, unsigned long event, int x, int y)
{
  interactor->SetEventInformation(x, y, 0, 0, 0, 0, nullptr);
  interactor->InvokeEvent(event);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string data = Argument(argc, argv, "-D", "Data");
  const std::string statePath =
    Argument(argc, argv, "-S", "Interaction/Explorer/Testing/Data/engine_explorer_state.json");
  const std::string output = Argument(argc, argv, "-o", "Benchmarks/results");
  const int rounds = std::max(1, std::atoi(Argument(argc, argv, "-r", "3").c_str()));

  vtkNew<vtkETFVolumeReader> reader;
  reader->SetFileName((data + "/engine_ct.nhdr").c_str());
  reader->Update();
  vtkNew<vtkGMMHistogramFilter> fitter;
  fitter->SetInputConnection(reader->GetOutputPort());
  fitter->Update();
  vtkNew<vtkEllipsoidalGaussianTransferFunction> set;
  vtkNew<vtkETFJSONReader> state;
  state->SetFileName(statePath.c_str());
  if (reader->GetOutput()->GetNumberOfPoints() == 0 || !state->ReadInto(set))
  {
    std::cerr << "BenchmarkInteraction: cannot read the Engine or " << statePath << "\n";
    return 1;
  }
  set->ClearHistory();

  // 3D view 512 x 512: the left half of a 1024-wide window above a 150-pixel strip.
  const int strip = 150;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(1024, 512 + strip);
  vtkNew<vtkETFExplorer> explorer;
  explorer->SetStripHeight(strip);
  explorer->SetInputData(reader->GetOutput());
  explorer->SetTransferFunction(set);
  explorer->SetMixtureFilter(fitter);
  explorer->SetSampleDistance(0.5);
  explorer->SetRenderWindow(window);
  explorer->ResetCamera();
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  explorer->SetupInteractor(interactor);
  interactor->Initialize();
  explorer->Render();
  explorer->Render();

  FrameClock clock;
  vtkNew<vtkCallbackCommand> start, end;
  start->SetCallback(OnStart);
  start->SetClientData(&clock);
  end->SetCallback(OnEnd);
  end->SetClientData(&clock);
  window->AddObserver(vtkCommand::StartEvent, start);
  window->AddObserver(vtkCommand::EndEvent, end);

  // The dragged ETF: the visible one owning most voxels.
  vtkETFHistogramEditorItem* editor = explorer->GetEditor();
  int target = -1;
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
    if (set->GetVisibility(j) &&
      (target < 0 || editor->GetVoxelFraction(j) > editor->GetVoxelFraction(target)))
      target = j;
  int origin[2], size[2];
  explorer->GetEditorRenderer()->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  vtkETFComponentPreviews* previews = explorer->GetPreviewStrip()->GetPreviews();
  vtkEllipsoidalGaussianVolumeMapper* mapper = explorer->GetMapper();

  std::ofstream csv(output + "/interaction.csv");
  csv << "round,measure,frames,median_s,worst_s\n";
  std::printf("Engine 256x256x128, 3D view 512x512, sample distance 0.5 (drag: x%.0f, image "
              "sample distance %.0f), %d ETFs\n",
    explorer->GetInteractiveSampling()->GetInteractiveSampleDistanceFactor(),
    explorer->GetInteractiveSampling()->GetInteractiveImageSampleDistance(),
    set->GetNumberOfFunctions());
  std::printf("%5s %-8s %6s %10s %10s %12s %12s\n", "round", "measure", "frames", "median s",
    "worst s", "median/still", "worst/still");
  std::vector<double> stillAll, dragAll, thumbAll;
  for (int round = 0; round < rounds; ++round)
  {
    clock.Seconds.clear();
    clock.Recording = true;
    for (int i = 0; i < 3; ++i)
      window->Render();
    const std::vector<double> still = clock.Seconds;

    // The drag: press on the centre, 60 moves of 1 pixel right and down
    // alternately back and forth (the ETF stays in view), release.
    double center[2], scene[2];
    set->GetCenter(target, center);
    editor->FeatureToScene(center, scene);
    const int x0 = static_cast<int>(std::lround(scene[0])) + origin[0];
    const int y0 = static_cast<int>(std::lround(scene[1])) + origin[1];
    clock.Recording = false;
    Event(interactor, vtkCommand::MouseMoveEvent, x0, y0);
    Event(interactor, vtkCommand::LeftButtonPressEvent, x0, y0);
    const int buildsBefore = mapper->GetNumberOfShaderBuilds();
    clock.Seconds.clear();
    clock.Recording = true;
    for (int i = 1; i <= 60; ++i)
    {
      const int step = i <= 30 ? i : 60 - i;
      Event(interactor, vtkCommand::MouseMoveEvent, x0 + step, y0 + step / 2);
    }
    const std::vector<double> drag = clock.Seconds;
    clock.Recording = false;
    Event(interactor, vtkCommand::LeftButtonReleaseEvent, x0, y0);
    const int builds = mapper->GetNumberOfShaderBuilds() - buildsBefore;

    // One edit, then the thumbnail refresh (timed with the same clock: the
    // preview window's own Start/End are not observed, so time the call).
    std::vector<double> thumb;
    for (int i = 0; i < 3; ++i)
    {
      set->Translate(target, i % 2 ? -1.0 : 1.0, 0.0);
      const int renderedBefore = previews->GetNumberOfPreviewRenders();
      const Clock::time_point t0 = Clock::now();
      explorer->GetPreviewStrip()->UpdatePreviews();
      explorer->GetPreviewWindow()->WaitForCompletion();
      thumb.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      if (previews->GetNumberOfPreviewRenders() - renderedBefore != 1)
      {
        std::cerr << "BenchmarkInteraction: expected one thumbnail per edit\n";
        return 1;
      }
    }
    const double stillMedian = Median(still);
    auto row = [&](const char* name, const std::vector<double>& v) {
      std::printf("%5d %-8s %6zu %10.4f %10.4f %12.3f %12.3f\n", round, name, v.size(), Median(v),
        Worst(v), Median(v) / stillMedian, Worst(v) / stillMedian);
      csv << round << "," << name << "," << v.size() << "," << Median(v) << "," << Worst(v) << "\n";
    };
    row("still", still);
    row("drag", drag);
    row("thumb", thumb);
    std::printf("      (drag: %d shader builds, for the switch to coarse sampling)\n", builds);
    stillAll.insert(stillAll.end(), still.begin(), still.end());
    dragAll.insert(dragAll.end(), drag.begin(), drag.end());
    thumbAll.insert(thumbAll.end(), thumb.begin(), thumb.end());
  }
  const double s = Median(stillAll);
  std::printf("all rounds: still %.4f s; drag median %.4f s (%.3f of still, target <= 0.333), "
              "worst %.4f s (%.3f); thumbnail %.4f s (%.3f of still, target < 1)\n",
    s, Median(dragAll), Median(dragAll) / s, Worst(dragAll), Worst(dragAll) / s, Median(thumbAll),
    Median(thumbAll) / s);
  csv << "all,still," << stillAll.size() << "," << s << "," << Worst(stillAll) << "\n";
  csv << "all,drag," << dragAll.size() << "," << Median(dragAll) << "," << Worst(dragAll) << "\n";
  csv << "all,thumb," << thumbAll.size() << "," << Median(thumbAll) << "," << Worst(thumbAll)
      << "\n";
  std::cout << "wrote " << output << "/interaction.csv\n";
  return 0;
}
