// More than 16 visible ETFs (issue 6 point 4, issue 8 item 6). A uniform
// volume of value 200; n - 1 visible ETFs that match nothing (gradient 500),
// then, last by index, the one ETF that matches the data:
// - n = 20 and n = 64: the last ETF is drawn (before: only the first 16 were,
//   the image was empty, one warning per mapper lifetime), no message;
// - n = 65: the first 64 are drawn, the last is not, and every render gives an
//   error naming the ETFs drawn and the one left out;
// - hidden and transparent ETFs do not count against the limit.
// Also: the mapper's uniforms and a reserve for VTK's fit the GL's
// GL_MAX_FRAGMENT_UNIFORM_COMPONENTS in every configuration.
// Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include <cstdio>
#include <vector>

namespace
{
using etf_test::PixelAt;
using etf_test::Scene;

// n ETFs, the matching one last.
void MakeFunctions(vtkEllipsoidalGaussianTransferFunction* functions, int n)
{
  functions->RemoveAllFunctions();
  const double covariance[3] = { 16.0, 0.0, 16.0 }, white[3] = { 1.0, 1.0, 1.0 };
  for (int i = 0; i + 1 < n; ++i)
  {
    const double center[2] = { 3.0 * i, 500.0 };
    functions->AddFunction(center, covariance, 0.5, white);
  }
  const double match[2] = { 200.0, 0.0 };
  functions->AddFunction(match, covariance, 0.05, white);
}

float CentreAlpha(Scene& scene)
{
  return scene.Render()[PixelAt(15.5, 15.5) + 3];
}

void TestCounts(Scene& scene, etf_test::MessageObserver* messages)
{
  const int maximum = vtkEllipsoidalGaussianVolumeMapper::GetMaximumNumberOfFunctions();
  ETF_CHECK(maximum == 64);
  for (int n : { 16, 20, 64 })
  {
    MakeFunctions(scene.Functions, n);
    messages->Reset();
    const float alpha = CentreAlpha(scene);
    std::printf("%d visible ETFs, the matching one last: %d drawn, centre alpha %.3f, %d error(s)\n",
      n, scene.Mapper->GetNumberOfRenderedFunctions(), alpha, messages->GetErrors());
    ETF_CHECK(scene.Mapper->GetNumberOfRenderedFunctions() == n);
    ETF_CHECK(scene.Mapper->GetRenderedFunctionIndex(n - 1) == n - 1);
    ETF_CHECK(alpha > 0.5f);
    ETF_CHECK(messages->GetErrors() == 0 && messages->GetWarnings() == 0);
  }

  MakeFunctions(scene.Functions, maximum + 1);
  messages->Reset();
  CentreAlpha(scene);
  const float alpha = CentreAlpha(scene);
  std::printf("%d visible ETFs: %d drawn, centre alpha %.3f, %d error(s): %s", maximum + 1,
    scene.Mapper->GetNumberOfRenderedFunctions(), alpha, messages->GetErrors(),
    etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(scene.Mapper->GetNumberOfRenderedFunctions() == maximum);
  ETF_CHECK(alpha == 0.0f); // the matching ETF is the one left out
  ETF_CHECK(messages->GetErrors() == 2); // on every render, not once
  ETF_CHECK(messages->LastContains("65 visible ETFs exceed the limit of 64") &&
    messages->LastContains("(ETFs 0-63)") && messages->LastContains("not drawn: ETFs 64"));

  // Hidden and transparent ETFs do not count.
  scene.Functions->SetVisibility(3, false);
  messages->Reset();
  ETF_CHECK(CentreAlpha(scene) > 0.5f);
  ETF_CHECK(messages->GetErrors() == 0);
  scene.Functions->SetVisibility(3, true);
  scene.Functions->SetPeakOpacity(5, 0.0);
  ETF_CHECK(CentreAlpha(scene) > 0.5f);
  ETF_CHECK(scene.Mapper->GetRenderedFunctionIndex(63) == 64);
  ETF_CHECK(messages->GetErrors() == 0);
}

void TestUniformBudget(Scene& scene, etf_test::MessageObserver* messages)
{
  MakeFunctions(scene.Functions, 8);
  for (int mode = 0; mode < 3; ++mode)
  {
    for (bool skipping : { false, true })
    {
      scene.Mapper->SetIntegrationMode(mode);
      scene.Mapper->SetEmptySpaceSkipping(skipping);
      messages->Reset();
      const float alpha = CentreAlpha(scene);
      std::printf("mode %d, skipping %d: %d uniform components + 512 reserved of %d, alpha %.3f\n",
        mode, skipping ? 1 : 0, scene.Mapper->GetNumberOfUniformComponents(),
        scene.Mapper->GetMaximumFragmentUniformComponents(), alpha);
      ETF_CHECK(scene.Mapper->GetMaximumFragmentUniformComponents() >= 1024);
      ETF_CHECK(scene.Mapper->GetNumberOfUniformComponents() + 512 <=
        scene.Mapper->GetMaximumFragmentUniformComponents());
      ETF_CHECK(alpha > 0.5f && messages->GetErrors() == 0);
    }
  }
}
} // namespace

int main(int, char*[])
{
  auto image = etf_test::MakeVolume([](int, int, int) { return 200.0; });
  Scene scene(image, 0.5);
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  TestCounts(scene, messages);
  TestUniformBudget(scene, messages);
  return ETF_TEST_RESULT();
}
