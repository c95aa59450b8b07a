// The mapper's shader state is checked per volume on every render (issue 6,
// point 1). On the two-sphere scene (red ETF on sphere A):
// - after ClearAllFragmentShaderReplacements() the next frame renders the
//   same ETF image (it was black before);
// - a second vtkVolume sharing the mapper renders the ETFs too, in the same
//   renderer and in a second renderer (it rendered VTK's stock shader);
// - a user's replacement of //VTK::Shading::Dec is overwritten with a
//   warning and the ETFs still render; a replaceFirst = false replacement of
//   //VTK::Shading::Impl is reported as having no effect (both were silent);
// - a user's replacement of another tag (//VTK::Picking::Exit, swapping red
//   and blue) is applied, survives a mode switch and goes when removed;
// - MAXIMUM_INTENSITY_BLEND gives a warning on every render and draws
//   nothing (it drew black with no message); COMPOSITE draws again;
// - custom template code without the mapper's tags is an error on every render.
// Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkShaderProperty.h"

#include <cstdio>
#include <vector>

namespace
{
using etf_test::PixelAt;
using etf_test::Scene;

const int PixelA = PixelAt(8.0, 15.5);

bool IsRedSphere(const std::vector<float>& rgba, int p)
{
  return rgba[p] > 0.5f && rgba[p + 1] < 0.02f && rgba[p + 2] < 0.02f && rgba[p + 3] > 0.5f;
}

void TestClearedReplacements()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  const std::vector<float> first = scene.Render();
  ETF_CHECK(IsRedSphere(first, PixelA));
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Volume->GetShaderProperty()->ClearAllFragmentShaderReplacements();
  const std::vector<float> cleared = scene.Render();
  std::printf("after ClearAllFragmentShaderReplacements: sphere A (%.3f %.3f %.3f %.3f), max "
              "difference to the first frame %.2e\n",
    cleared[PixelA], cleared[PixelA + 1], cleared[PixelA + 2], cleared[PixelA + 3],
    etf_test::MaxDifference(first, cleared));
  ETF_CHECK(IsRedSphere(cleared, PixelA));
  ETF_CHECK(etf_test::MaxDifference(first, cleared) < 1e-6);
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1);
  ETF_CHECK(messages->GetWarnings() == 0 && messages->GetErrors() == 0);
}

// Two volumes with one mapper: side by side in one renderer (B moved by +40
// in x), then each in its own half of the window.
void TestSharedMapper()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<vtkVolume> second;
  vtkNew<vtkVolumeProperty> secondProperty;
  secondProperty->SetInterpolationTypeToLinear();
  secondProperty->SetScalarOpacityUnitDistance(1.0);
  second->SetMapper(scene.Mapper);
  second->SetProperty(secondProperty);
  second->SetPosition(40.0, 0.0, 0.0);
  scene.Renderer->AddVolume(second);
  const double center = 15.5 + 20.0, scale = 36.0;
  etf_test::LookDown(scene.Renderer, center, scale);
  const std::vector<float> both = scene.Render();
  const int a = PixelAt(8.0, 15.5, center, scale), b = PixelAt(48.0, 15.5, center, scale);
  std::printf("one renderer: volume 1 sphere A (%.3f %.3f %.3f %.3f), volume 2 (%.3f %.3f %.3f "
              "%.3f)\n",
    both[a], both[a + 1], both[a + 2], both[a + 3], both[b], both[b + 1], both[b + 2], both[b + 3]);
  ETF_CHECK(IsRedSphere(both, a));
  ETF_CHECK(IsRedSphere(both, b));
  for (int c = 0; c < 4; ++c)
  {
    ETF_CHECK_NEAR(both[a + c], both[b + c], 2.0 / 255.0);
  }
  // A second frame: the volumes alternate again.
  const std::vector<float> again = scene.Render();
  ETF_CHECK(etf_test::MaxDifference(both, again) < 1e-6);

  // Two renderers, one volume each.
  scene.Renderer->RemoveVolume(second);
  scene.Renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  vtkNew<vtkRenderer> right;
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  right->SetBackground(0, 0, 0);
  second->SetPosition(0.0, 0.0, 0.0);
  right->AddVolume(second);
  scene.Window->AddRenderer(right);
  etf_test::LookDown(scene.Renderer);
  etf_test::LookDown(right);
  const std::vector<float> halves = scene.Render();
  // Each renderer is 100 x 200 pixels showing the same 36-unit tall view.
  auto pixelIn = [](double x, double y, int x0) {
    const double perUnit = etf_test::SceneSize / 36.0;
    const int px = x0 + static_cast<int>(std::floor(50.0 + (x - 15.5) * perUnit));
    const int py = static_cast<int>(std::floor(100.0 + (y - 15.5) * perUnit));
    return 4 * (py * etf_test::SceneSize + px);
  };
  const int l = pixelIn(8.0, 15.5, 0), r = pixelIn(8.0, 15.5, 100);
  std::printf("two renderers: left (%.3f %.3f %.3f %.3f), right (%.3f %.3f %.3f %.3f)\n",
    halves[l], halves[l + 1], halves[l + 2], halves[l + 3], halves[r], halves[r + 1],
    halves[r + 2], halves[r + 3]);
  ETF_CHECK(IsRedSphere(halves, l));
  ETF_CHECK(IsRedSphere(halves, r));
  for (int c = 0; c < 4; ++c)
  {
    ETF_CHECK_NEAR(halves[l + c], halves[r + c], 2.0 / 255.0);
  }
  scene.Window->RemoveRenderer(right);
}

void TestUserReplacements()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  vtkShaderProperty* property = scene.Volume->GetShaderProperty();
  const std::vector<float> reference = scene.Render();

  // A tag the mapper needs: the mapper wins, with a warning.
  property->AddFragmentShaderReplacement("//VTK::Shading::Dec", true, "// mine\n", false);
  std::vector<float> rgba = scene.Render();
  std::printf("own //VTK::Shading::Dec: %d warning(s): %s", messages->GetWarnings(),
    etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("//VTK::Shading::Dec") &&
    messages->LastContains("replaced by the ETF shader"));
  ETF_CHECK(etf_test::MaxDifference(rgba, reference) < 1e-6);
  scene.Render();
  ETF_CHECK(messages->GetWarnings() == 1); // once per change of the property
  messages->Reset();
  property->AddFragmentShaderReplacement("//VTK::Shading::Impl", false, "// never\n", false);
  rgba = scene.Render();
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("//VTK::Shading::Impl") &&
    messages->LastContains("never takes effect"));
  ETF_CHECK(etf_test::MaxDifference(rgba, reference) < 1e-6);
  property->ClearFragmentShaderReplacement("//VTK::Shading::Impl", false);
  messages->Reset();

  // Another tag: VTK applies it (red and blue swapped after compositing).
  property->AddFragmentShaderReplacement(
    "//VTK::Picking::Exit", true, "g_fragColor.rgb = g_fragColor.bgr;\n//VTK::Picking::Exit\n", false);
  rgba = scene.Render();
  std::printf("own //VTK::Picking::Exit: sphere A (%.3f %.3f %.3f %.3f)\n", rgba[PixelA],
    rgba[PixelA + 1], rgba[PixelA + 2], rgba[PixelA + 3]);
  ETF_CHECK(rgba[PixelA + 2] > 0.5f && rgba[PixelA] < 0.02f); // blue now
  ETF_CHECK_NEAR(rgba[PixelA + 2], reference[PixelA], 1e-6);
  scene.Mapper->SetIntegrationModeToPointSampled();
  rgba = scene.Render();
  ETF_CHECK(rgba[PixelA + 2] > 0.5f && rgba[PixelA] < 0.02f); // survives a rebuild
  scene.Mapper->SetIntegrationModeToAdaptive(); // the initial mode, the reference's
  property->ClearFragmentShaderReplacement("//VTK::Picking::Exit", true);
  rgba = scene.Render();
  ETF_CHECK(etf_test::MaxDifference(rgba, reference) < 1e-6);
  ETF_CHECK(messages->GetWarnings() == 0 && messages->GetErrors() == 0);

  // Custom template code without the mapper's tags: an error on every render.
  // An ETF edit before it: the failing render computes (and counts) the new
  // block flags, the edit back another update.
  const int blockUpdates = scene.Mapper->GetNumberOfBlockUpdates();
  scene.Functions->Translate(0, 1.0, 0.0);
  property->SetFragmentShaderCode("//VTK::System::Dec\nvoid main() {}\n");
  scene.Render();
  rgba = scene.Render();
  ETF_CHECK(messages->GetErrors() == 2 && messages->LastContains("custom fragment shader code"));
  ETF_CHECK(etf_test::MaxAlpha(rgba) == 0.0f);
  ETF_CHECK(scene.Mapper->GetNumberOfBlockUpdates() == blockUpdates + 1);
  property->SetFragmentShaderCode(nullptr);
  scene.Functions->Translate(0, -1.0, 0.0);
  messages->Reset();
  rgba = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfBlockUpdates() == blockUpdates + 2);
  ETF_CHECK(etf_test::MaxDifference(rgba, reference) < 1e-6);
  ETF_CHECK(messages->GetWarnings() == 0 && messages->GetErrors() == 0);
}

void TestBlendModes()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  const std::vector<float> composite = scene.Render();
  scene.Mapper->SetBlendModeToMaximumIntensity();
  scene.Render();
  const std::vector<float> mip = scene.Render();
  std::printf("MAXIMUM_INTENSITY: %d warning(s), max alpha %.3f: %s", messages->GetWarnings(),
    etf_test::MaxAlpha(mip), etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(messages->GetWarnings() == 2 && messages->LastContains("COMPOSITE_BLEND"));
  ETF_CHECK(etf_test::MaxAlpha(mip) == 0.0f);
  scene.Mapper->SetBlendModeToComposite();
  messages->Reset();
  const std::vector<float> back = scene.Render();
  ETF_CHECK(messages->GetWarnings() == 0);
  ETF_CHECK(etf_test::MaxDifference(back, composite) < 1e-6);
}
} // namespace

int main(int, char*[])
{
  TestClearedReplacements();
  TestSharedMapper();
  TestUserReplacements();
  TestBlendModes();
  return ETF_TEST_RESULT();
}
