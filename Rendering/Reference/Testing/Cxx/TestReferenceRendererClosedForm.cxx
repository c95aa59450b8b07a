// The reference renderer, pixel by pixel, against a closed form.
//
// Scene: v(x, y, z) = V0 + S z on a 9 x 9 x 41 grid (spacing 0.5, 0.5, 0.25),
// seen along -z with a parallel projection that keeps every ray inside the
// x-y extent. Every ray then runs z = 10 -> 0 and sees the same features,
// linear in three pieces: the value falls linearly; the gradient magnitude is
// S in the interior and, because the central differences clamp their indices
// at the border, rises linearly from S/2 to S across the first and last cell.
// The optical depth of one ETF on each piece has an erf closed form (computed
// here, independently of Core/SegmentIntegral), the colour of a single ETF is
// its own colour times the opacity, and a mixture's opacity is
// 1 - exp(-sum of the pieces).
//
// The GPU part (vtkEllipsoidalGaussianVolumeMapper, each integration mode,
// needs an X display: ctest runs under xvfb-run) renders the same scene at
// sample distance 1/2 voxel and is checked against the same closed form with
// the tolerance each mode achieves (see Documentation/reference-renderer.md).
#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkEllipsoidalGaussianReferenceRenderer.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
constexpr double V0 = 20.0;
constexpr double S = 8.0;
constexpr int Dims[3] = { 9, 9, 41 };
constexpr double Spacing[3] = { 0.5, 0.5, 0.25 };
constexpr double UnitDistance = 2.0;
// GPU tolerances per mode (analytic, numerical, point sampled), absolute.
// Measured worst (llvmpipe, 8-bit framebuffer): 0.00196, 0.00196, 0.0275
// (point sampling misses the very narrow, the thin rotated and the entry-only
// ETF, and overshoots the exit-only one; as expected of it); bounds ~2x / 1.3x.
// ETF_SD=<voxels> overrides the GPU sample distance of the eight scenes
// (diagnosis). The exit-cell scene always runs at 0.37 voxel, a distance that
// does not divide the ray: it checks the partial last segment.
constexpr double GPUTolerance[3] = { 0.004, 0.004, 0.035 };

vtkSmartPointer<vtkImageData> MakeLinearVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Dims[0], Dims[1], Dims[2]);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  image->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkDoubleArray> values;
  values->SetName("v");
  values->SetNumberOfTuples(static_cast<vtkIdType>(Dims[0]) * Dims[1] * Dims[2]);
  for (int k = 0; k < Dims[2]; ++k)
  {
    for (int j = 0; j < Dims[1]; ++j)
    {
      for (int i = 0; i < Dims[0]; ++i)
      {
        values->SetValue((k * Dims[1] + j) * Dims[0] + i, V0 + S * k * Spacing[2]);
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

double ErfDifference(double u0, double u1)
{
  if (u0 >= 0.0 && u1 >= 0.0)
  {
    return std::erfc(u0) - std::erfc(u1);
  }
  if (u0 <= 0.0 && u1 <= 0.0)
  {
    return std::erfc(-u1) - std::erfc(-u0);
  }
  return std::erf(u1) - std::erf(u0);
}

// int over a feature segment x0 -> x1 of world length L of exp(-|W(x-mu)|^2/2).
double SegmentClosedForm(const double w[4], const double mu[2], const double x0[2],
  const double x1[2], double length)
{
  const double d[2] = { x0[0] - mu[0], x0[1] - mu[1] };
  const double v[2] = { x1[0] - x0[0], x1[1] - x0[1] };
  const double a[2] = { w[0] * d[0] + w[1] * d[1], w[2] * d[0] + w[3] * d[1] };
  const double b[2] = { w[0] * v[0] + w[1] * v[1], w[2] * v[0] + w[3] * v[1] };
  const double bb = b[0] * b[0] + b[1] * b[1];
  if (bb == 0.0)
  {
    return length * std::exp(-0.5 * (a[0] * a[0] + a[1] * a[1]));
  }
  const double nb = std::sqrt(bb);
  const double cross = a[0] * b[1] - a[1] * b[0];
  const double along = (a[0] * b[0] + a[1] * b[1]) / nb;
  const double r = std::sqrt(0.5);
  return length * std::exp(-0.5 * cross * cross / bb) * std::sqrt(3.14159265358979323846 / 2.0) /
    nb * ErfDifference(along * r, (along + nb) * r);
}

// The three linear pieces of every ray's feature path (front to back).
double ClosedFormOpticalDepth(vtkEllipsoidalGaussianTransferFunction* functions)
{
  const double h = Spacing[2];
  const double zTop = (Dims[2] - 1) * h;
  const double vTop = V0 + S * zTop;
  const double knots[4][2] = { { vTop, S / 2 }, { vTop - S * h, S }, { V0 + S * h, S },
    { V0, S / 2 } };
  const double lengths[3] = { h, zTop - 2 * h, h };
  double depth = 0.0;
  for (int j = 0; j < functions->GetNumberOfFunctions(); ++j)
  {
    if (!functions->GetVisibility(j))
    {
      continue;
    }
    double w[4], mu[2];
    functions->GetWhitening(j, w);
    functions->GetCenter(j, mu);
    const double a = std::min(functions->GetPeakOpacity(j), 1.0 - 1e-6);
    const double tau = -std::log1p(-a) / UnitDistance;
    for (int piece = 0; piece < 3; ++piece)
    {
      depth += tau * SegmentClosedForm(w, mu, knots[piece], knots[piece + 1], lengths[piece]);
    }
  }
  return depth;
}

// Features at height z on every ray (the three linear pieces).
void FeaturesAt(double z, double x[2])
{
  const double h = Spacing[2];
  const double zTop = (Dims[2] - 1) * h;
  x[0] = V0 + S * z;
  const double border = std::min(z, zTop - z);
  x[1] = border < h ? S / 2 + (S / 2) * std::max(border, 0.0) / h : S;
}

// POINT_SAMPLED's own sum (the render model's formula, computed here): samples
// at z = zTop - k D, k = 1, 2, ... inside the box, each weighted D, and the
// partial last segment weighted by its length at the exit point (z = 0).
double PointSampledOpticalDepth(vtkEllipsoidalGaussianTransferFunction* functions, double d)
{
  const double zTop = (Dims[2] - 1) * Spacing[2];
  std::vector<std::pair<double, double>> samples; // (z, weight)
  int k = 1;
  for (; zTop - k * d > 1e-9; ++k)
  {
    samples.emplace_back(zTop - k * d, d);
  }
  samples.emplace_back(0.0, zTop - (k - 1) * d);
  double depth = 0.0;
  for (int j = 0; j < functions->GetNumberOfFunctions(); ++j)
  {
    double w[4], mu[2];
    functions->GetWhitening(j, w);
    functions->GetCenter(j, mu);
    const double tau = -std::log1p(-std::min(functions->GetPeakOpacity(j), 1.0 - 1e-6)) / UnitDistance;
    for (const auto& sample : samples)
    {
      double x[2];
      FeaturesAt(sample.first, x);
      const double dx[2] = { x[0] - mu[0], x[1] - mu[1] };
      const double z0 = w[0] * dx[0] + w[1] * dx[1], z1 = w[2] * dx[0] + w[3] * dx[1];
      depth += tau * sample.second * std::exp(-0.5 * (z0 * z0 + z1 * z1));
    }
  }
  return depth;
}

void SetUpCamera(vtkCamera* camera)
{
  const double cx = 0.5 * (Dims[0] - 1) * Spacing[0];
  const double cy = 0.5 * (Dims[1] - 1) * Spacing[1];
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 5.0);
  camera->SetPosition(cx, cy, 50.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  // Half the x-y extent: every pixel's ray stays inside the box.
  camera->SetParallelScale(0.25 * (Dims[1] - 1) * Spacing[1]);
  camera->SetClippingRange(1.0, 100.0);
}

struct Scenario
{
  std::string Name;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Functions;
  bool SingleColor;
};

Scenario MakeScenario(const std::string& name,
  const std::vector<std::vector<double>>& etfs) // cx, cy, major, minor, angle, opacity, r, g, b
{
  Scenario s{ name, vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New(), true };
  for (const auto& e : etfs)
  {
    const double center[2] = { e[0], e[1] };
    const double color[3] = { e[6], e[7], e[8] };
    s.Functions->AddFunctionFromRadii(center, e[2], e[3], e[4], e[5], color);
  }
  s.SingleColor = etfs.size() == 1;
  return s;
}

bool CheckPixels(const Scenario& s, vtkDataArray* rgba, double depth, double tolerance,
  const char* who, double* worst = nullptr);

void CheckImage(const Scenario& s, vtkImageData* image, double depth, double tolerance,
  const char* who)
{
  ETF_CHECK(CheckPixels(s, image->GetPointData()->GetScalars(), depth, tolerance, who));
}

// Absolute tolerance for the GPU (8-bit framebuffer), relative for the CPU.
bool CheckPixels(const Scenario& s, vtkDataArray* rgba, double depth, double tolerance,
  const char* who, double* worst)
{
  const double opacity = -std::expm1(-depth);
  double color[3] = { 0.0, 0.0, 0.0 };
  s.Functions->GetColor(0, color);
  double worstOpacity = 0.0, worstColor = 0.0;
  bool finite = true;
  for (vtkIdType p = 0; p < rgba->GetNumberOfTuples(); ++p)
  {
    double pixel[4];
    rgba->GetTuple(p, pixel);
    finite = finite && std::isfinite(pixel[0] + pixel[1] + pixel[2] + pixel[3]);
    worstOpacity = std::max(worstOpacity, std::fabs(pixel[3] - opacity));
    if (s.SingleColor)
    {
      for (int c = 0; c < 3; ++c)
      {
        worstColor = std::max(worstColor, std::fabs(pixel[c] - opacity * color[c]));
      }
    }
  }
  const bool relative = std::string(who) == "CPU";
  const double scale = relative ? std::max(opacity, 1e-300) : 1.0;
  const bool ok = finite && worstOpacity <= tolerance * scale && worstColor <= tolerance * scale;
  if (worst)
  {
    *worst = std::max(worstOpacity, worstColor);
  }
  std::printf("%-8s %-28s opacity %.10e: max |d opacity| %.3e, max |d colour| %.3e (relative %.1e "
              "allowed) %s\n",
    who, s.Name.c_str(), opacity, worstOpacity, worstColor, tolerance, ok ? "ok" : "FAIL");
  return ok;
}

// The GPU mapper on the same scene, per integration mode, against the same
// closed form. Tolerances (absolute, RGBA in [0, 1]) are the measured worst
// errors with a margin; see Documentation/reference-renderer.md.
void CheckGPU(vtkImageData* volumeData, vtkCamera* camera, vtkVolumeProperty* property,
  const std::vector<Scenario>& scenarios, double sampleDistanceVoxels, bool pointAgainstSum)
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(24, 20);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->SetActiveCamera(camera);
  window->AddRenderer(renderer);
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  mapper->SetInputData(volumeData);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(sampleDistanceVoxels * Spacing[2]);
  std::printf("GPU at sample distance %.3g voxel (%.4g world)\n", sampleDistanceVoxels,
    sampleDistanceVoxels * Spacing[2]);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  struct Mode
  {
    int Id;
    const char* Name;
    double Tolerance;
  };
  // Point sampling is checked against its own sum where asked (the exit-cell
  // scene, an ETF narrower than a step), with the segment modes' tolerance
  // (measured 0.0020; 0.033 without the partial last segment), against the
  // integral otherwise.
  const Mode modes[] = { { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC, "analytic", GPUTolerance[0] },
    { vtkEllipsoidalGaussianVolumeMapper::NUMERICAL, "numerical", GPUTolerance[1] },
    { vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED, "point",
      pointAgainstSum ? GPUTolerance[0] : GPUTolerance[2] } };
  for (const Mode& m : modes)
  {
    mapper->SetIntegrationMode(m.Id);
    double modeWorst = 0.0;
    for (const Scenario& s : scenarios)
    {
      mapper->SetTransferFunction(s.Functions);
      window->Render();
      vtkNew<vtkFloatArray> pixels;
      window->GetRGBAPixelData(0, 0, 23, 19, 0, pixels);
      double worst = 0.0;
      const double depth = (m.Id == vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED && pointAgainstSum)
        ? PointSampledOpticalDepth(s.Functions, sampleDistanceVoxels * Spacing[2])
        : ClosedFormOpticalDepth(s.Functions);
      ETF_CHECK(CheckPixels(s, pixels, depth, m.Tolerance, m.Name, &worst));
      modeWorst = std::max(modeWorst, worst);
    }
    std::printf("GPU %s: worst absolute error %.4f over all scenes (bound %.4f)\n", m.Name,
      modeWorst, m.Tolerance);
  }
}
} // namespace

int main(int, char*[])
{
  vtkSmartPointer<vtkImageData> volume = MakeLinearVolume();
  vtkNew<vtkCamera> camera;
  SetUpCamera(camera);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacityUnitDistance(UnitDistance);
  property->SetInterpolationTypeToLinear();

  // Features: v in [20, 100], |g| = 8 (4 at the first and last cell).
  std::vector<Scenario> scenarios;
  scenarios.push_back(MakeScenario("moderate", { { 60, 8, 10, 2, 15, 0.5, 0.9, 0.5, 0.2 } }));
  scenarios.push_back(MakeScenario("very narrow", { { 47.3, 8, 0.02, 0.01, 0, 0.9, 0.2, 1.0, 0.4 } }));
  scenarios.push_back(MakeScenario("very wide", { { 0, 0, 1e4, 3e3, 30, 0.02, 1, 1, 1 } }));
  scenarios.push_back(MakeScenario("strongly rotated thin", { { 60, 7, 30, 0.05, 80, 0.8, 0.3, 0.4, 1 } }));
  scenarios.push_back(MakeScenario("border gradient only", { { 98, 4, 2, 0.5, 0, 0.7, 1, 0, 1 } }));
  scenarios.push_back(MakeScenario("exit border only", { { 22, 4, 2, 0.5, 0, 0.7, 0, 1, 1 } }));
  scenarios.push_back(MakeScenario("peak opacity 1e-6", { { 60, 8, 10, 2, 0, 1e-6, 1, 0.5, 0 } }));
  scenarios.push_back(MakeScenario("opacity near 1", { { 60, 8, 6.38, 50, 0, 1.0, 0.5, 0.6, 0.7 } }));
  scenarios.push_back(MakeScenario("two colours", { { 40, 8, 6, 2, 10, 0.6, 1, 0, 0 },
                                                     { 80, 6, 8, 3, -20, 0.4, 0, 0, 1 } }));

  vtkNew<vtkEllipsoidalGaussianReferenceRenderer> reference;
  reference->SetInputData(volume);
  reference->SetCamera(camera);
  reference->SetVolumeProperty(property);
  reference->SetImageSize(24, 20);
  // Exact checks: no early termination (it would cap the error at 1e-7).
  reference->SetTerminationTransmittance(0.0);
  for (const Scenario& s : scenarios)
  {
    reference->SetTransferFunction(s.Functions);
    if (!reference->Render())
    {
      std::printf("reference render failed for %s\n", s.Name.c_str());
      return EXIT_FAILURE;
    }
    CheckImage(s, reference->GetOutput(), ClosedFormOpticalDepth(s.Functions), 1e-9, "CPU");
  }

  const char* sd = std::getenv("ETF_SD");
  CheckGPU(volume, camera, property, scenarios, sd ? std::atof(sd) : 0.5, false);

  // The partial last segment. At 0.37 voxel the 10-unit ray holds 108.1
  // steps: the last sample lies 0.108 step (0.01 units) before the exit. An
  // opaque ETF centred on the exit features (v = V0, |g| = S/2) is seen only
  // in the exit cell, and about half of its optical depth lies in that last
  // 0.01: a mapper that stops at the last sample loses it (measured without
  // it: analytic and numerical 0.0425, point vs its own sum 0.033; with it
  // 0.0017 and 0.0020).
  std::vector<Scenario> exitCell;
  exitCell.push_back(MakeScenario("exit cell only, sd 0.37", { { V0, S / 2, 1.0, 1.0, 0, 1.0, 0.2, 0.9, 0.6 } }));
  for (const Scenario& s : exitCell)
  {
    reference->SetTransferFunction(s.Functions);
    if (!reference->Render())
    {
      std::printf("reference render failed for %s\n", s.Name.c_str());
      return EXIT_FAILURE;
    }
    CheckImage(s, reference->GetOutput(), ClosedFormOpticalDepth(s.Functions), 1e-9, "CPU");
  }
  CheckGPU(volume, camera, property, exitCell, 0.37, true);

  // The renderer must report bad input, not crash (the error is caught).
  vtkNew<vtkEllipsoidalGaussianReferenceRenderer> empty;
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(empty);
  ETF_CHECK(!empty->Render());
  ETF_CHECK(messages->GetErrors() == 1 && messages->LastContains("needs an input"));
  return ETF_TEST_RESULT();
}
