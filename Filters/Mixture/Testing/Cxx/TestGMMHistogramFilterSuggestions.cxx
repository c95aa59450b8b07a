// The automatic first picture (issue 7, Documentation/suggestions.md) with no
// option set:
//  - Engine: at most one visible ETF on air or the noise around it (mean
//    value and gradient both below 40), a visible ETF on the dense metal
//    (mean value above 180), and the visible ETFs leave at most 5% opacity on
//    a ray through the box's smallest extent at the histogram's most common
//    feature point, measured from the output set itself (EvaluateExtinction).
//  - tooth: visible ETFs for the pulp (mean value below the background's),
//    the dentin (140..190) and the enamel (200..250).
//  - a phantom (67% air, four materials, one 0.4% of the voxels, blur and
//    noise): each material gets its own visible ETF; the air none. k = 12
//    fixed: every material touches the air, so the air-material boundaries
//    (arcs in the histogram) take components of their own; at k = 8 the two
//    smallest materials were absorbed by boundary components.
//  - the same phantom padded with air: the same materials stay visible with
//    the same peak opacities (the weights, which the padding changes, play no
//    part).
//  - COUNTS weighting, SuggestOpacities off: peak opacity = weight, all visible.
#include "etfTestUtilities.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkSmartPointer.h"

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace
{
std::string DataDirectory(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-D")
    {
      return argv[i + 1];
    }
  }
  return "Data";
}

void Print(const char* label, vtkGMMHistogramFilter* fit)
{
  vtkEllipsoidalGaussianTransferFunction* set = fit->GetTransferFunction();
  std::printf("%s: %d ETFs, test-ray opacity %.4f\n", label, set->GetNumberOfFunctions(),
    fit->GetBackgroundRayOpacity());
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    double c[2];
    set->GetCenter(j, c);
    std::printf("  %d mean (%.1f, %.1f) opacity %.4f %s\n", j, c[0], c[1], set->GetPeakOpacity(j),
      set->GetVisibility(j) ? "visible" : "hidden");
  }
}

// Visible ETFs whose mean value lies in [lo, hi] (and mean gradient below gMax).
int CountVisible(vtkEllipsoidalGaussianTransferFunction* set, double lo, double hi, double gMax = 1e300)
{
  int n = 0;
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    double c[2];
    set->GetCenter(j, c);
    n += set->GetVisibility(j) && c[0] >= lo && c[0] <= hi && c[1] < gMax;
  }
  return n;
}

// 1 - exp(-extinction at the most common bin's centroid x the smallest side).
double TestRayOpacity(vtkGMMHistogramFilter* fit, double smallestExtent)
{
  const etf::WeightedSamples& samples = fit->GetHistogramSamples();
  std::size_t mode = 0;
  for (std::size_t i = 1; i < samples.Size(); ++i)
  {
    mode = samples.Weights[i] > samples.Weights[mode] ? i : mode;
  }
  const double extinction = fit->GetTransferFunction()->EvaluateExtinction(samples.Point(mode));
  return 1.0 - std::exp(-extinction * smallestExtent);
}

void TestEngine(const std::string& data)
{
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((data + "/engine_ct.nhdr").c_str());
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputConnection(reader->GetOutputPort());
  fit->Update();
  Print("engine", fit);
  vtkEllipsoidalGaussianTransferFunction* set = fit->GetTransferFunction();
  ETF_CHECK(set->GetNumberOfFunctions() >= 3);
  ETF_CHECK(CountVisible(set, -1e300, 40.0, 40.0) <= 1);
  ETF_CHECK(CountVisible(set, 180.0, 1e300) >= 1);
  const double fog = TestRayOpacity(fit, 127.0); // 256 x 256 x 128 voxels of size 1
  std::printf("engine: test-ray opacity measured on the set %.5f\n", fog);
  ETF_CHECK(fog <= 0.05);
  ETF_CHECK_NEAR(fog, fit->GetBackgroundRayOpacity(), 0.01);
}

void TestTooth(const std::string& data)
{
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((data + "/tooth_ct.nhdr").c_str());
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputConnection(reader->GetOutputPort());
  fit->Update();
  Print("tooth", fit);
  vtkEllipsoidalGaussianTransferFunction* set = fit->GetTransferFunction();
  // The background: the histogram's mode value (the medium around the tooth).
  const etf::WeightedSamples& samples = fit->GetHistogramSamples();
  std::size_t mode = 0;
  for (std::size_t i = 1; i < samples.Size(); ++i)
  {
    mode = samples.Weights[i] > samples.Weights[mode] ? i : mode;
  }
  const double background = samples.Point(mode)[0];
  std::printf("tooth: background value %.1f\n", background);
  ETF_CHECK(CountVisible(set, -1e300, background - 20.0) >= 1); // the pulp
  ETF_CHECK(CountVisible(set, 140.0, 190.0) >= 1);              // dentin
  ETF_CHECK(CountVisible(set, 200.0, 250.0) >= 1);              // enamel
  ETF_CHECK(TestRayOpacity(fit, 92.0) <= 0.05);
}

// A phantom n^3 voxels, the materials in the central 48^3 of it: a slab of
// value 80, a ball of 150, a ball of 220 inside the slab, a small ball of 250
// (0.4% of the voxels at n = 52); air 0 around (67% at n = 52). Box-blurred,
// then Gaussian noise (sigma 3).
vtkSmartPointer<vtkImageData> Phantom(int n)
{
  const int o = (n - 48) / 2;
  std::vector<float> v(static_cast<std::size_t>(n) * n * n, 0.0f);
  auto at = [&](int i, int j, int k) -> float& { return v[i + n * (j + static_cast<std::size_t>(n) * k)]; };
  auto r2 = [](double x, double y, double z) { return x * x + y * y + z * z; };
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 48; ++i)
      {
        float value = 0.0f;
        if (k >= 4 && k < 44 && j >= 4 && j < 44 && i >= 2 && i < 24)
          value = 80.0f;
        if (r2(i - 35.0, j - 20.0, k - 24.0) < 11.0 * 11.0)
          value = 150.0f;
        if (r2(i - 13.0, j - 24.0, k - 24.0) < 6.0 * 6.0)
          value = 220.0f;
        if (r2(i - 37.0, j - 39.0, k - 39.0) < 5.0 * 5.0)
          value = 250.0f;
        at(i + o, j + o, k + o) = value;
      }
  // 3x3x3 box blur once: partial-volume boundaries as in a scan.
  std::vector<float> blurred(v.size(), 0.0f);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        double sum = 0.0;
        int count = 0;
        for (int c = -1; c <= 1; ++c)
          for (int b = -1; b <= 1; ++b)
            for (int a = -1; a <= 1; ++a)
            {
              const int x = i + a, y = j + b, z = k + c;
              if (x >= 0 && y >= 0 && z >= 0 && x < n && y < n && z < n)
              {
                sum += at(x, y, z);
                ++count;
              }
            }
        blurred[i + n * (j + static_cast<std::size_t>(n) * k)] = static_cast<float>(sum / count);
      }
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 3.0f);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* out = static_cast<float*>(image->GetScalarPointer());
  for (std::size_t i = 0; i < blurred.size(); ++i)
  {
    out[i] = blurred[i] + noise(rng);
  }
  return image;
}

void TestPhantom()
{
  auto compact = Phantom(52);
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputData(compact);
  fit->SetNumberOfBins(128, 128);
  fit->SetComponentCountCriterionToFixed();
  fit->SetMaximumNumberOfComponents(12);
  fit->Update();
  Print("phantom", fit);
  vtkEllipsoidalGaussianTransferFunction* set = fit->GetTransferFunction();
  ETF_CHECK(CountVisible(set, -15.0, 15.0, 10.0) == 0); // air is background
  const double materials[4] = { 80.0, 150.0, 220.0, 250.0 };
  for (double m : materials)
  {
    const int n = CountVisible(set, m - 12.0, m + 12.0);
    if (n < 1)
    {
      std::printf("no visible ETF for the material of value %g\n", m);
    }
    ETF_CHECK(n >= 1);
  }
  ETF_CHECK(fit->GetBackgroundRayOpacity() <= 0.05);

  // More air around the same object: the weights change, the picture does not.
  auto padded = Phantom(76);
  vtkNew<vtkGMMHistogramFilter> paddedFit;
  paddedFit->SetInputData(padded);
  paddedFit->SetNumberOfBins(128, 128);
  paddedFit->SetComponentCountCriterionToFixed();
  paddedFit->SetMaximumNumberOfComponents(12);
  paddedFit->Update();
  Print("phantom padded with air", paddedFit);
  vtkEllipsoidalGaussianTransferFunction* paddedSet = paddedFit->GetTransferFunction();
  for (double m : materials)
  {
    ETF_CHECK(CountVisible(paddedSet, m - 12.0, m + 12.0) >= 1);
  }
  // The slab's ETF: same peak opacity (the material extinction) in both.
  auto slabOpacity = [](vtkEllipsoidalGaussianTransferFunction* s) {
    double best = 0.0;
    for (int j = 0; j < s->GetNumberOfFunctions(); ++j)
    {
      double c[2];
      s->GetCenter(j, c);
      if (s->GetVisibility(j) && std::abs(c[0] - 80.0) < 12.0 && c[1] < 15.0)
        best = std::max(best, s->GetPeakOpacity(j));
    }
    return best;
  };
  std::printf("slab opacity: %.4f, padded %.4f\n", slabOpacity(set), slabOpacity(paddedSet));
  ETF_CHECK(slabOpacity(set) > 0.1);
  ETF_CHECK_NEAR(slabOpacity(paddedSet), slabOpacity(set), 1e-9);

  // The paper's settings: opacity = weight, everything visible.
  fit->SetBinWeightingToCounts();
  fit->SuggestOpacitiesOff();
  fit->Update();
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    ETF_CHECK(fit->GetTransferFunction()->GetVisibility(j));
    ETF_CHECK(fit->GetTransferFunction()->GetPeakOpacity(j) ==
      std::min(1.0, fit->GetTransferFunction()->GetWeight(j)));
  }
  ETF_CHECK(fit->GetBackgroundRayOpacity() == 0.0);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string data = DataDirectory(argc, argv);
  TestEngine(data);
  TestTooth(data);
  TestPhantom();
  return ETF_TEST_RESULT();
}
