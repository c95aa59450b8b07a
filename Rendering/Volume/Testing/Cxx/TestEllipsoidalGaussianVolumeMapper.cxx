// vtkEllipsoidalGaussianVolumeMapper on small synthetic volumes, every mode:
// closed-form opacity of a uniform slab, where two spheres' ETFs appear,
// hidden ETFs vanish, analytic vs point-sampled at a fine step, edits change
// the image without shader builds or volume uploads, skipping on == off, and
// no NaN / alpha out of [0,1]. Run under xvfb-run.
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "etfMessageObserver.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 200;
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok)
  {
    ++Failures;
  }
}

// A 32^3 uint8 volume filled by f(i, j, k).
vtkSmartPointer<vtkImageData> MakeVolume(const std::function<int(int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 32);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
        *p++ = static_cast<unsigned char>(f(i, j, k));
  return image;
}

// One window (one X connection) for every scene: opening many connections in
// a row was seen to fail intermittently on a loaded Xvfb.
vtkRenderWindow* SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetSize(Size, Size);
    window->SetMultiSamples(0);
  }
  return window;
}

struct Scene
{
  vtkRenderWindow* Window = SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> Mapper;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> Functions;

  Scene(vtkImageData* image, double sampleDistance)
  {
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    this->Mapper->SetInputData(image);
    this->Mapper->SetTransferFunction(this->Functions);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(sampleDistance);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->SetScalarOpacityUnitDistance(1.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(15.5, 15.5, 15.5);
    camera->SetPosition(15.5, 15.5, 100.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(18.0);
    this->Renderer->ResetCameraClippingRange();
  }

  ~Scene() { this->Window->RemoveRenderer(this->Renderer); }

  // Renders and returns RGBA floats, bottom row first.
  std::vector<float> Render()
  {
    this->Window->Render();
    vtkNew<vtkFloatArray> pixels;
    this->Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 0, pixels);
    std::vector<float> rgba(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * Size * Size);
    return rgba;
  }
};

// World point (x, y) in the view plane to a pixel index (parallel camera above).
int PixelAt(double x, double y)
{
  const double scale = Size / (2.0 * 18.0);
  int px = static_cast<int>(std::floor(Size / 2.0 + (x - 15.5) * scale));
  int py = static_cast<int>(std::floor(Size / 2.0 + (y - 15.5) * scale));
  return py * Size + px;
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    m = std::max(m, std::fabs(static_cast<double>(a[i]) - b[i]));
  }
  return m;
}

bool AllFinite(const std::vector<float>& rgba)
{
  for (size_t i = 0; i < rgba.size(); i += 4)
  {
    for (int c = 0; c < 4; ++c)
    {
      if (!std::isfinite(rgba[i + c]) || rgba[i + c] < 0.0f || rgba[i + c] > 1.0f)
      {
        return false;
      }
    }
    if (rgba[i] > rgba[i + 3] + 1e-3f || rgba[i + 1] > rgba[i + 3] + 1e-3f ||
      rgba[i + 2] > rgba[i + 3] + 1e-3f)
    {
      return false; // premultiplied colour never exceeds alpha
    }
  }
  return true;
}

const char* ModeName(int mode)
{
  return mode == 0 ? "analytic" : (mode == 1 ? "numerical" : "point-sampled");
}

// A uniform volume of value 200 (gradient 0): along a ray of length L the
// opacity is 1 - exp(-tau L g) with g = exp(-z^2/2) the ETF at (200, 0).
void TestUniformSlab()
{
  auto image = MakeVolume([](int, int, int) { return 200; });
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
  for (int mode = 0; mode < 3; ++mode)
  {
    const double lengthHigh = 31.0;
    const double lengthLow = 31.0 - 0.5;
    const double alphaLow = 1.0 - std::exp(-tau * g * lengthLow);
    const double alphaHigh = 1.0 - std::exp(-tau * g * lengthHigh);
    scene.Mapper->SetIntegrationMode(mode);
    std::vector<float> rgba = scene.Render();
    const int p = 4 * PixelAt(15.5, 15.5);
    const double alpha = rgba[p + 3];
    char text[200];
    std::snprintf(text, sizeof(text), "%s: uniform slab alpha %.4f in [%.4f, %.4f] (+-0.004)",
      ModeName(mode), alpha, alphaLow, alphaHigh);
    Check(alpha > alphaLow - 0.004 && alpha < alphaHigh + 0.004, text);
    std::snprintf(text, sizeof(text), "%s: white ETF gives grey = alpha (%.4f vs %.4f)",
      ModeName(mode), rgba[p], alpha);
    Check(std::fabs(rgba[p] - alpha) < 0.003, text);
    Check(AllFinite(rgba), std::string(ModeName(mode)) + ": all pixels finite, in [0,1]");
  }
}

// Two spheres: A (value 200, left, red ETF) and B (value 100, right, green ETF).
void TestSpheres()
{
  auto image = MakeVolume([](int i, int j, int k) {
    auto inside = [&](double cx) {
      return (i - cx) * (i - cx) + (j - 15.5) * (j - 15.5) + (k - 15.5) * (k - 15.5) < 36.0;
    };
    return inside(8.0) ? 200 : (inside(23.0) ? 100 : 0);
  });
  Scene scene(image, 0.5);
  const double covariance[3] = { 25.0, 0.0, 25.0 };
  const double cA[2] = { 200.0, 0.0 }, cB[2] = { 100.0, 0.0 };
  const double red[3] = { 1.0, 0.0, 0.0 }, green[3] = { 0.0, 1.0, 0.0 };
  const int a = scene.Functions->AddFunction(cA, covariance, 0.3, red);
  const int b = scene.Functions->AddFunction(cB, covariance, 0.3, green);
  const int pA = 4 * PixelAt(8.0, 15.5), pB = 4 * PixelAt(23.0, 15.5);
  const int pCorner = 4 * PixelAt(1.0, 1.0), pMiddle = 4 * PixelAt(15.5, 15.5);

  for (int mode = 0; mode < 3; ++mode)
  {
    scene.Mapper->SetIntegrationMode(mode);
    scene.Functions->SetVisibility(b, true);
    std::vector<float> both = scene.Render();
    const std::string m = ModeName(mode);
    Check(both[pA] > 0.5 && both[pA + 1] < 0.02 && both[pA + 3] > 0.5,
      m + ": sphere A is red where expected");
    Check(both[pB + 1] > 0.5 && both[pB] < 0.02 && both[pB + 3] > 0.5,
      m + ": sphere B is green where expected");
    Check(both[pCorner + 3] < 1e-3 && both[pMiddle + 3] < 1e-3, m + ": air stays transparent");
    Check(AllFinite(both), m + ": all pixels finite, alpha in [0,1]");

    const int builds = scene.Mapper->GetNumberOfShaderBuilds();
    const int uploads = scene.Mapper->GetNumberOfVolumeUploads();
    scene.Functions->SetVisibility(b, false);
    std::vector<float> hidden = scene.Render();
    Check(hidden[pB + 3] < 1e-3, m + ": hidden ETF B vanishes");
    Check(std::fabs(hidden[pA] - both[pA]) < 2e-3, m + ": sphere A unchanged when B is hidden");
    Check(scene.Mapper->GetNumberOfRenderedFunctions() == 1, m + ": hidden ETF not sent");
    scene.Functions->SetVisibility(b, true);

    // Edits: translate, opacity, colour. Each must change the image, none may
    // rebuild the shader or upload the volume.
    std::vector<float> previous = scene.Render();
    scene.Functions->Translate(a, 8.0, 0.0);
    std::vector<float> moved = scene.Render();
    Check(moved[pA + 3] < previous[pA + 3] - 0.05, m + ": translating ETF A dims sphere A");
    scene.Functions->SetPeakOpacity(b, 0.05);
    std::vector<float> fainter = scene.Render();
    Check(fainter[pB + 3] < moved[pB + 3] - 0.1, m + ": lower opacity dims sphere B");
    scene.Functions->SetColor(b, 0.0, 0.0, 1.0);
    std::vector<float> blue = scene.Render();
    Check(blue[pB + 2] > 0.05 && blue[pB + 1] < 1e-3, m + ": recoloured ETF B turns blue");
    char text[200];
    std::snprintf(text, sizeof(text), "%s: edits cost no shader build (%d -> %d) and no upload (%d -> %d)",
      m.c_str(), builds, scene.Mapper->GetNumberOfShaderBuilds(), uploads,
      scene.Mapper->GetNumberOfVolumeUploads());
    Check(scene.Mapper->GetNumberOfShaderBuilds() == builds &&
        scene.Mapper->GetNumberOfVolumeUploads() == uploads && uploads == 1,
      text);
    scene.Functions->Undo();
    scene.Functions->Undo();
    scene.Functions->Undo();

    // Empty-space skipping must not change the image beyond its bound.
    scene.Mapper->EmptySpaceSkippingOff();
    std::vector<float> noSkip = scene.Render();
    scene.Mapper->EmptySpaceSkippingOn();
    std::vector<float> skip = scene.Render();
    const double d = MaxDifference(noSkip, skip);
    std::snprintf(text, sizeof(text), "%s: skipping on vs off max difference %.2e <= 1/256 (%d of %d blocks active)",
      m.c_str(), d, scene.Mapper->GetNumberOfActiveBlocks(), 64);
    Check(d <= 1.0 / 256.0 && scene.Mapper->GetNumberOfActiveBlocks() < 64, text);
    Check(MaxDifference(skip, both) < 1e-6, m + ": undo restores the first image");
  }

  // A mode switch rebuilds the shader exactly once.
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Mapper->SetIntegrationModeToAnalytic();
  scene.Render();
  scene.Render();
  Check(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1, "a mode switch rebuilds once");
}

// Analytic pre-integration and point sampling converge to the same image at a
// fine step; at a coarse step (value changes by 36 per step) point sampling
// misses most of a narrow ETF (sigma 2 in value) that analytic still catches.
void TestAnalyticVersusPointSampled()
{
  auto image = MakeVolume([](int i, int j, int k) {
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
  char text[200];
  std::snprintf(text, sizeof(text), "analytic vs point-sampled at step 0.1: max difference %.4f < 0.01", d);
  Check(d < 0.01, text);
  float peak = 0.0f;
  for (size_t i = 3; i < analyticFine.size(); i += 4)
  {
    peak = std::max(peak, analyticFine[i]);
  }
  std::snprintf(text, sizeof(text), "the shell is visible (peak alpha %.3f > 0.1)", peak);
  Check(peak > 0.1f, text);

  scene.Mapper->SetSampleDistance(2.0);
  std::vector<float> pointCoarse = scene.Render();
  scene.Mapper->SetIntegrationModeToAnalytic();
  std::vector<float> analyticCoarse = scene.Render();
  scene.Mapper->SetIntegrationModeToNumerical();
  std::vector<float> numericalCoarse = scene.Render();
  const double ea = MaxDifference(analyticCoarse, analyticFine);
  const double ep = MaxDifference(pointCoarse, analyticFine);
  const double en = MaxDifference(numericalCoarse, analyticCoarse);
  std::snprintf(text, sizeof(text), "step 2: analytic error %.4f < point-sampled error %.4f", ea, ep);
  Check(ea < ep, text);
  std::snprintf(text, sizeof(text), "step 2: numerical (table erf) vs analytic max difference %.4f < 0.006", en);
  Check(en < 0.006, text);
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
  scene.Mapper->SetFeatureModeToTwoFields();
  std::vector<float> rgba = scene.Render();
  const float topRight = rgba[4 * PixelAt(26.0, 26.0) + 3];
  const float topLeft = rgba[4 * PixelAt(5.0, 26.0) + 3];
  const float bottomRight = rgba[4 * PixelAt(26.0, 5.0) + 3];
  char text[200];
  std::snprintf(text, sizeof(text), "two fields: top-right alpha %.3f > 0.9, top-left %.4f and bottom-right %.4f < 1e-3",
    topRight, topLeft, bottomRight);
  Check(topRight > 0.9f && topLeft < 1e-3f && bottomRight < 1e-3f, text);
  Check(AllFinite(rgba), "two fields: all pixels finite");
}

// Bad states: no transfer function, too many ETFs. Neither may crash.
void TestBadStates()
{
  auto image = MakeVolume([](int i, int, int) { return i * 8; });
  Scene scene(image, 1.0);
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Mapper->SetTransferFunction(nullptr);
  std::vector<float> empty = scene.Render();
  Check(empty[4 * PixelAt(15.5, 15.5) + 3] == 0.0f, "no transfer function draws nothing");
  Check(messages->GetWarnings() == 1 && messages->LastContains("No ETF transfer function"),
    "no transfer function: one warning");
  messages->Reset();
  scene.Mapper->SetTransferFunction(scene.Functions);
  const double cov[3] = { 100.0, 0.0, 100.0 }, white[3] = { 1, 1, 1 };
  for (int i = 0; i < 20; ++i)
  {
    const double c[2] = { 8.0 * i, 4.0 };
    scene.Functions->AddFunction(c, cov, 0.05, white);
  }
  std::vector<float> many = scene.Render();
  Check(scene.Mapper->GetNumberOfRenderedFunctions() ==
      vtkEllipsoidalGaussianVolumeMapper::GetMaximumNumberOfFunctions(),
    "too many ETFs: the first 16 are rendered");
  Check(messages->GetWarnings() >= 1 && messages->LastContains("visible ETFs"),
    "too many ETFs: a warning");
  Check(AllFinite(many), "too many ETFs: pixels finite");
  std::ostringstream printed;
  scene.Mapper->Print(printed);
  Check(printed.str().find("IntegrationMode: Analytic") != std::string::npos &&
      printed.str().find("NumberOfVolumeUploads: 1") != std::string::npos &&
      printed.str().find("WarnedTooManyFunctions: 1") != std::string::npos,
    "PrintSelf reports mode, counters and warnings");
}
} // namespace

int TestEllipsoidalGaussianVolumeMapper(int, char*[])
{
  for (auto test : { &TestUniformSlab, &TestSpheres, &TestAnalyticVersusPointSampled, &TestTwoFields,
         &TestBadStates })
  {
    auto start = std::chrono::steady_clock::now();
    test();
    std::fflush(stdout);
    std::printf("(%.1f s)\n",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("%d failure(s)\n", Failures);
  std::fflush(stdout);
  return Failures == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestEllipsoidalGaussianVolumeMapper(argc, argv);
}
