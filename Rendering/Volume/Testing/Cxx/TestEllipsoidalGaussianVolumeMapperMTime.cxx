// The mapper's MTime tells the truth about its ETF set (issue 6, point 2):
// - every edit of the set, and of its feature space, makes GetMTime() newer
//   and fires one ModifiedEvent on the mapper (before: neither);
// - SetTransferFunction does the same;
// - an observer on the mapper that calls interactor->Render() re-renders
//   exactly once per edit, the new frame shows the edit, and none of those
//   renders builds a shader or uploads the volume (the superclass compares
//   GetMTime() with its shader build time: the mapper must not look newer to it).
// Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkETFFeatureSpace.h"
#include "vtkRenderWindowInteractor.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
using etf_test::PixelAt;
using etf_test::Scene;

// Counts the events it observes and runs an optional action for each.
class Counter : public vtkCommand
{
public:
  static Counter* New() { return new Counter; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    ++this->Count;
    if (this->Action)
    {
      this->Action();
    }
  }
  int Count = 0;
  std::function<void()> Action;
};

void TestMTimeAndEvents()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  scene.Render();
  vtkNew<Counter> modified;
  scene.Mapper->AddObserver(vtkCommand::ModifiedEvent, modified);
  const std::vector<std::pair<std::string, std::function<void()>>> edits = {
    { "Translate", [&] { scene.Functions->Translate(0, 4.0, 0.0); } },
    { "SetPeakOpacity", [&] { scene.Functions->SetPeakOpacity(1, 0.1); } },
    { "SetColor", [&] { scene.Functions->SetColor(0, 0.0, 0.0, 1.0); } },
    { "Undo", [&] { scene.Functions->Undo(); } },
    { "feature space label", [&] { scene.Functions->GetFeatureSpace()->SetAxisLabel(0, "density"); } },
  };
  for (const auto& edit : edits)
  {
    const vtkMTimeType before = scene.Mapper->GetMTime();
    const int events = modified->Count;
    edit.second();
    std::printf("%s: mapper MTime %llu -> %llu, %d ModifiedEvent(s)\n", edit.first.c_str(),
      static_cast<unsigned long long>(before),
      static_cast<unsigned long long>(scene.Mapper->GetMTime()), modified->Count - events);
    ETF_CHECK(scene.Mapper->GetMTime() > before);
    ETF_CHECK(modified->Count == events + 1);
  }
  // Another set: newer, one event, and the next render builds no shader.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> other;
  other->DeepCopy(scene.Functions);
  scene.Render();
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  const vtkMTimeType before = scene.Mapper->GetMTime();
  const int events = modified->Count;
  scene.Mapper->SetTransferFunction(other);
  ETF_CHECK(scene.Mapper->GetMTime() > before);
  ETF_CHECK(modified->Count == events + 1);
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
  // The old set is no longer observed.
  scene.Functions->Translate(1, 1.0, 0.0);
  ETF_CHECK(modified->Count == events + 1);
  // A mapper setting is a shader change: one build.
  scene.Mapper->SetIntegrationModeToNumerical();
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1);
}

void TestInteractorRendersEachEdit()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(scene.Window);
  interactor->Initialize();
  scene.Render();
  vtkNew<Counter> frames;
  scene.Window->AddObserver(vtkCommand::EndEvent, frames);
  vtkNew<Counter> renderOnEdit;
  renderOnEdit->Action = [&] { interactor->Render(); };
  const unsigned long tag = scene.Mapper->AddObserver(vtkCommand::ModifiedEvent, renderOnEdit);
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  const int uploads = scene.Mapper->GetNumberOfVolumeUploads();
  const int renders = scene.Mapper->GetNumberOfRenders();
  const int pA = PixelAt(8.0, 15.5);

  const std::vector<float> before = etf_test::ReadPixels(scene.Window);
  scene.Functions->Translate(0, 8.0, 0.0); // no render of our own: the observer renders
  const std::vector<float> moved = etf_test::ReadPixels(scene.Window);
  std::printf("after Translate: %d frame(s), sphere A alpha %.3f -> %.3f\n", frames->Count,
    before[pA + 3], moved[pA + 3]);
  ETF_CHECK(frames->Count == 1);
  ETF_CHECK(moved[pA + 3] < before[pA + 3] - 0.05); // the frame shows the edit
  scene.Functions->SetPeakOpacity(1, 0.05);
  scene.Functions->SetColor(1, 0.0, 0.0, 1.0);
  scene.Functions->Undo();
  scene.Functions->GetFeatureSpace()->SetAxisLabel(1, "|gradient|");
  std::printf("five edits: %d frame(s), %d mapper render(s), shader builds %d -> %d, uploads "
              "%d -> %d\n",
    frames->Count, scene.Mapper->GetNumberOfRenders() - renders, builds,
    scene.Mapper->GetNumberOfShaderBuilds(), uploads, scene.Mapper->GetNumberOfVolumeUploads());
  ETF_CHECK(frames->Count == 5);
  ETF_CHECK(scene.Mapper->GetNumberOfRenders() == renders + 5);
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
  ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploads);
  scene.Mapper->RemoveObserver(tag);
  interactor->SetRenderWindow(nullptr);
}
} // namespace

int main(int, char*[])
{
  TestMTimeAndEvents();
  TestInteractorRendersEachEdit();
  return ETF_TEST_RESULT();
}
