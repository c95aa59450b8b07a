// vtkEllipsoidalGaussianVolumeMapper on small synthetic volumes, every mode:
// closed-form opacity of a uniform slab, where two spheres' ETFs appear,
// hidden ETFs vanish, analytic vs point-sampled at a fine step, edits change
// the image without shader builds or volume uploads, skipping on == off, and
// no NaN / alpha out of [0,1]. Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkETFFeatureSpace.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using etf_test::AllFinite;
using etf_test::MaxDifference;
using etf_test::PixelAt;
using etf_test::Scene;

const char* ModeName(int mode)
{
  const char* names[] = { "analytic", "numerical", "point-sampled", "adaptive" };
  return mode >= 0 && mode < 4 ? names[mode] : "?";
}

// A uniform volume of value 200 (gradient 0): along a ray of length L the
// opacity is 1 - exp(-tau L g) with g = exp(-z^2/2) the ETF at (200, 0).
void TestUniformSlab()
{
  auto image = etf_test::MakeVolume([](int, int, int) { return 200; });
  Scene scene(image, 0.5);
  const double center[2] = { 196.0, 0.0 };
  const double covariance[3] = { 16.0, 0.0, 16.0 }; // sigma 4: z = 1
  const double white[3] = { 1.0, 1.0, 1.0 };
  scene.Functions->AddFunction(center, covariance, 0.05, white);
  const double tau = -std::log(1.0 - 0.05);
  // Samples start one step inside the box; segments start at the entry point
  // and end at the last sample, point samples weigh D each: the integrated
  // length is between L - D and L, L = 31, in every mode.
  const double g = std::exp(-0.5);
  for (int mode = 0; mode < 4; ++mode)
  {
    const double lengthHigh = 31.0;
    const double lengthLow = 31.0 - 0.5;
    const double alphaLow = 1.0 - std::exp(-tau * g * lengthLow);
    const double alphaHigh = 1.0 - std::exp(-tau * g * lengthHigh);
    scene.Mapper->SetIntegrationMode(mode);
    std::vector<float> rgba = scene.Render();
    const int p = PixelAt(15.5, 15.5);
    const double alpha = rgba[p + 3];
    std::printf("%s: uniform slab alpha %.4f in [%.4f, %.4f] (+-0.004), grey %.4f\n",
      ModeName(mode), alpha, alphaLow, alphaHigh, rgba[p]);
    ETF_CHECK(alpha > alphaLow - 0.004 && alpha < alphaHigh + 0.004);
    ETF_CHECK_NEAR(rgba[p], alpha, 0.003); // a white ETF gives grey = alpha
    ETF_CHECK(AllFinite(rgba));
  }
}

// Two spheres: A (value 200, left, red ETF) and B (value 100, right, green ETF).
void TestSpheres()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  const int a = 0, b = 1;
  const int pA = PixelAt(8.0, 15.5), pB = PixelAt(23.0, 15.5);
  const int pCorner = PixelAt(1.0, 1.0), pMiddle = PixelAt(15.5, 15.5);

  for (int mode = 0; mode < 3; ++mode)
  {
    scene.Mapper->SetIntegrationMode(mode);
    scene.Functions->SetVisibility(b, true);
    std::vector<float> both = scene.Render();
    std::printf("%s: spheres\n", ModeName(mode));
    ETF_CHECK(both[pA] > 0.5 && both[pA + 1] < 0.02 && both[pA + 3] > 0.5); // A red
    ETF_CHECK(both[pB + 1] > 0.5 && both[pB] < 0.02 && both[pB + 3] > 0.5); // B green
    ETF_CHECK(both[pCorner + 3] < 1e-3 && both[pMiddle + 3] < 1e-3);        // air transparent
    ETF_CHECK(AllFinite(both));

    const int builds = scene.Mapper->GetNumberOfShaderBuilds();
    const int uploads = scene.Mapper->GetNumberOfVolumeUploads();
    scene.Functions->SetVisibility(b, false);
    std::vector<float> hidden = scene.Render();
    ETF_CHECK(hidden[pB + 3] < 1e-3);                   // hidden ETF B vanishes
    ETF_CHECK_NEAR(hidden[pA], both[pA], 2e-3);         // sphere A unchanged
    ETF_CHECK(scene.Mapper->GetNumberOfRenderedFunctions() == 1); // hidden ETF not sent
    scene.Functions->SetVisibility(b, true);

    // Edits: translate, opacity, colour. Each must change the image, none may
    // rebuild the shader or upload the volume.
    std::vector<float> previous = scene.Render();
    scene.Functions->Translate(a, 8.0, 0.0);
    std::vector<float> moved = scene.Render();
    ETF_CHECK(moved[pA + 3] < previous[pA + 3] - 0.05); // translating ETF A dims sphere A
    scene.Functions->SetPeakOpacity(b, 0.05);
    std::vector<float> fainter = scene.Render();
    ETF_CHECK(fainter[pB + 3] < moved[pB + 3] - 0.1); // lower opacity dims sphere B
    scene.Functions->SetColor(b, 0.0, 0.0, 1.0);
    std::vector<float> blue = scene.Render();
    ETF_CHECK(blue[pB + 2] > 0.05 && blue[pB + 1] < 1e-3); // recoloured ETF B turns blue
    std::printf("%s: edits: shader builds %d -> %d, uploads %d -> %d\n", ModeName(mode), builds,
      scene.Mapper->GetNumberOfShaderBuilds(), uploads, scene.Mapper->GetNumberOfVolumeUploads());
    ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
    ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploads && uploads == 1);
    scene.Functions->Undo();
    scene.Functions->Undo();
    scene.Functions->Undo();

    // Empty-space skipping must not change the image beyond its bound.
    scene.Mapper->EmptySpaceSkippingOff();
    std::vector<float> noSkip = scene.Render();
    scene.Mapper->EmptySpaceSkippingOn();
    std::vector<float> skip = scene.Render();
    const double d = MaxDifference(noSkip, skip);
    std::printf("%s: skipping on vs off max difference %.2e <= 1/256 (%d of %d blocks active)\n",
      ModeName(mode), d, scene.Mapper->GetNumberOfActiveBlocks(), 64);
    ETF_CHECK(d <= 1.0 / 256.0 && scene.Mapper->GetNumberOfActiveBlocks() < 64);
    ETF_CHECK(MaxDifference(skip, both) < 1e-6); // undo restores the first image
  }

  // A mode switch rebuilds the shader exactly once.
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Mapper->SetIntegrationModeToAnalytic();
  scene.Render();
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1); // a mode switch rebuilds once
}

// Analytic pre-integration and point sampling converge to the same image at a
// fine step; at a coarse step (value changes by 36 per step) point sampling
// misses most of a narrow ETF (sigma 2 in value) that analytic still catches.
void TestAnalyticVersusPointSampled()
{
  auto image = etf_test::MakeVolume([](int i, int j, int k) {
    double r = std::sqrt((i - 15.5) * (i - 15.5) + (j - 15.5) * (j - 15.5) + (k - 15.5) * (k - 15.5));
    return static_cast<int>(std::max(0.0, 250.0 - 18.0 * r)); // smooth radial ramp
  });
  Scene scene(image, 0.1);
  const double center[2] = { 150.0, 18.0 }, covariance[3] = { 4.0, 0.0, 400.0 };
  const double orange[3] = { 1.0, 0.5, 0.1 };
  scene.Functions->AddFunction(center, covariance, 0.2, orange);
  scene.Mapper->SetIntegrationModeToAnalytic();
  std::vector<float> analyticFine = scene.Render();
  scene.Mapper->SetIntegrationModeToPointSampled();
  std::vector<float> pointFine = scene.Render();
  const double d = MaxDifference(analyticFine, pointFine);
  const float peak = etf_test::MaxAlpha(analyticFine);
  std::printf("analytic vs point-sampled at step 0.1: max difference %.4f < 0.01; shell peak "
              "alpha %.3f > 0.1\n",
    d, peak);
  ETF_CHECK(d < 0.01);
  ETF_CHECK(peak > 0.1f);

  scene.Mapper->SetSampleDistance(2.0);
  std::vector<float> pointCoarse = scene.Render();
  scene.Mapper->SetIntegrationModeToAnalytic();
  std::vector<float> analyticCoarse = scene.Render();
  scene.Mapper->SetIntegrationModeToNumerical();
  std::vector<float> numericalCoarse = scene.Render();
  const double ea = MaxDifference(analyticCoarse, analyticFine);
  const double ep = MaxDifference(pointCoarse, analyticFine);
  const double en = MaxDifference(numericalCoarse, analyticCoarse);
  std::printf("step 2: analytic error %.4f < point-sampled error %.4f; numerical (table erf) vs "
              "analytic %.4f < 0.006\n",
    ea, ep, en);
  ETF_CHECK(ea < ep);
  ETF_CHECK(en < 0.006);

  // ADAPTIVE. At step 2 the narrow ETF's whitened segments are ~18 long
  // where the ramp is crossed; shorter ones (rays grazing the shell) are
  // evaluated at their midpoint. With the default threshold (1) the image is
  // ANALYTIC's to one 8-bit level (measured: 0); with threshold 3 the grazing
  // rays' midpoints err visibly (measured 0.035, 0.020 at 2); with 64 every
  // segment is a midpoint and the narrow ETF is missed as point sampling
  // misses it. At step 0.1 (whitened length ~0.9): within the fine check.
  scene.Mapper->SetIntegrationModeToAdaptive();
  ETF_CHECK(scene.Mapper->GetAdaptiveThreshold() == 1.0);
  std::vector<float> adaptiveCoarse = scene.Render();
  const double eAdaptiveCoarse = MaxDifference(adaptiveCoarse, analyticCoarse);
  scene.Mapper->SetAdaptiveThreshold(3.0);
  const double eThreshold3 = MaxDifference(scene.Render(), analyticCoarse);
  scene.Mapper->SetAdaptiveThreshold(1.0);
  scene.Mapper->SetSampleDistance(0.1);
  std::vector<float> adaptiveFine = scene.Render();
  const double eAdaptiveFine = MaxDifference(adaptiveFine, analyticFine);
  std::printf("adaptive vs analytic: step 2 %.4f <= 1/255 (threshold 3: %.4f > 4/255), step 0.1 "
              "%.4f < 0.01\n",
    eAdaptiveCoarse, eThreshold3, eAdaptiveFine);
  ETF_CHECK(eAdaptiveCoarse <= 1.0 / 255.0 + 1e-6);
  ETF_CHECK(eThreshold3 > 4.0 / 255.0);
  ETF_CHECK(eAdaptiveFine < 0.01);
  scene.Mapper->SetSampleDistance(2.0);
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Mapper->SetAdaptiveThreshold(64.0);
  std::vector<float> midpointCoarse = scene.Render();
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1); // a threshold change rebuilds once
  const double eMidpoint = MaxDifference(midpointCoarse, analyticFine);
  std::printf("adaptive with threshold 64 (midpoints only) at step 2: error %.4f > 2x analytic's "
              "%.4f\n",
    eMidpoint, ea);
  ETF_CHECK(eMidpoint > 2.0 * ea);
  // Out of range: an error, nothing changes.
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Mapper->SetAdaptiveThreshold(0.1);
  scene.Mapper->SetAdaptiveThreshold(std::nan(""));
  ETF_CHECK(messages->GetErrors() == 2 && scene.Mapper->GetAdaptiveThreshold() == 64.0);
}

// Two fields: component 0 = 100 in the left half, 200 in the right half,
// component 1 = 50 at the top (y >= 16), 0 below. An ETF at (200, 50) must
// light only the top-right quadrant; value-gradient mode ignores component 1.
void TestTwoFields()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(32, 32, 32);
  image->AllocateScalars(VTK_FLOAT, 2);
  auto* p = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i, p += 2)
      {
        p[0] = i < 16 ? 100.0f : 200.0f;
        p[1] = j < 16 ? 0.0f : 50.0f;
      }
  Scene scene(image, 0.5);
  const double center[2] = { 200.0, 50.0 }, covariance[3] = { 25.0, 0.0, 25.0 };
  const double white[3] = { 1.0, 1.0, 1.0 };
  scene.Functions->AddFunction(center, covariance, 0.2, white);
  scene.Functions->GetFeatureSpace()->SetModeToTwoFields();
  std::vector<float> rgba = scene.Render();
  const float topRight = rgba[PixelAt(26.0, 26.0) + 3];
  const float topLeft = rgba[PixelAt(5.0, 26.0) + 3];
  const float bottomRight = rgba[PixelAt(26.0, 5.0) + 3];
  std::printf("two fields: top-right alpha %.3f > 0.9, top-left %.4f and bottom-right %.4f < 1e-3\n",
    topRight, topLeft, bottomRight);
  ETF_CHECK(topRight > 0.9f && topLeft < 1e-3f && bottomRight < 1e-3f);
  ETF_CHECK(AllFinite(rgba));
}

// No transfer function: one warning, nothing drawn, no crash; PrintSelf.
void TestNoTransferFunction()
{
  auto image = etf_test::MakeVolume([](int i, int, int) { return i * 8; });
  Scene scene(image, 1.0);
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Mapper->SetTransferFunction(nullptr);
  std::vector<float> empty = scene.Render();
  scene.Render();
  ETF_CHECK(empty[PixelAt(15.5, 15.5) + 3] == 0.0f);
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("No ETF transfer function"));
  std::ostringstream printed;
  scene.Mapper->Print(printed);
  ETF_CHECK(printed.str().find("IntegrationMode: Adaptive") != std::string::npos);
  ETF_CHECK(printed.str().find("AdaptiveThreshold: 1") != std::string::npos);
  ETF_CHECK(printed.str().find("NumberOfRenders: 0") != std::string::npos);
}
} // namespace

int TestEllipsoidalGaussianVolumeMapper(int, char*[])
{
  for (auto test : { &TestUniformSlab, &TestSpheres, &TestAnalyticVersusPointSampled, &TestTwoFields,
         &TestNoTransferFunction })
  {
    auto start = std::chrono::steady_clock::now();
    test();
    std::printf("(%.1f s)\n",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestEllipsoidalGaussianVolumeMapper(argc, argv);
}
