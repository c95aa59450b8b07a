// vtkGMMHistogramFilter on two CT scans: the components must separate air /
// background, the materials and the boundaries. The value ranges checked come
// from the 1D value histograms of the data (not from a fit):
//   Engine (256x256x128 uint8): 38% of voxels at 0 (air), the engine block
//     peaks at 128-152, the dense parts (wheel) sit at 190-255.
//   Tooth (103x94x161 uint8): background 64-96 (70% of voxels), dentin
//     peaks at 152-176, enamel at 224-248.
// Checked per volume: weights sum to 1, 3 <= k <= 6 (default LikelihoodGain
// criterion), a heavy low-gradient component in the background range, a
// low-gradient component in the main material range, and a boundary
// component: mean gradient at least twice both of theirs, mean value between
// them. Tooth only: also a component in the enamel range (the Engine's dense
// parts hold under 2% of its voxels and get no component of their own).
#include "vtkGMMHistogramFilter.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include "etfTestUtilities.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
struct Expectation
{
  const char* File;
  double Background[2]; // value range of air / background
  double MinimumBackgroundWeight;
  double Material[2]; // value range of the main material
  double SecondMaterial[2]; // checked when not empty
};

// The heaviest component whose mean value lies in [range[0], range[1]].
vtkIdType HeaviestIn(vtkTable* t, const double range[2])
{
  vtkIdType best = -1;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    const double m = t->GetValueByName(r, "Mean0").ToDouble();
    if (m >= range[0] && m <= range[1] &&
      (best < 0 || t->GetValueByName(r, "Weight").ToDouble() > t->GetValueByName(best, "Weight").ToDouble()))
    {
      best = r;
    }
  }
  return best;
}

void CheckVolume(const std::string& dataDir, const Expectation& e)
{
  const std::string label = e.File;
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((dataDir + "/" + e.File).c_str());
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  // The paper's weighting (Eq. 4): these expectations are about count-weighted
  // fits; TestGMMHistogramFilterSuggestions covers the default.
  filter->SetBinWeightingToCounts();
  reader->Update();
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkTable* t = filter->GetTableOutput();
  const vtkIdType k = t->GetNumberOfRows();
  std::cout << label << ": " << k << " components in " << seconds << " s, "
            << filter->GetNumberOfNonEmptyBins() << " non-empty bins, mean log-likelihood "
            << filter->GetMeanLogLikelihood() << "\n";
  double weights = 0.0;
  for (vtkIdType r = 0; r < k; ++r)
  {
    std::cout << "  w " << t->GetValueByName(r, "Weight").ToDouble() << " mean ("
              << t->GetValueByName(r, "Mean0").ToDouble() << ", " << t->GetValueByName(r, "Mean1").ToDouble()
              << ") cov (" << t->GetValueByName(r, "Cov00").ToDouble() << ", "
              << t->GetValueByName(r, "Cov01").ToDouble() << ", " << t->GetValueByName(r, "Cov11").ToDouble()
              << ")\n";
    weights += t->GetValueByName(r, "Weight").ToDouble();
  }
  ETF_CHECK(std::abs(weights - 1.0) < 1e-9);
  ETF_CHECK(k >= 3 && k <= 6);
  ETF_CHECK(filter->GetTransferFunction()->GetNumberOfFunctions() == k);

  const vtkIdType background = HeaviestIn(t, e.Background);
  const vtkIdType material = HeaviestIn(t, e.Material);
  ETF_CHECK(background >= 0 && t->GetValueByName(background, "Weight").ToDouble() >= e.MinimumBackgroundWeight);
  ETF_CHECK(material >= 0);
  if (e.SecondMaterial[1] > e.SecondMaterial[0])
  {
    ETF_CHECK(HeaviestIn(t, e.SecondMaterial) >= 0);
  }
  if (background < 0 || material < 0)
  {
    return;
  }
  const double gBackground = t->GetValueByName(background, "Mean1").ToDouble();
  const double gMaterial = t->GetValueByName(material, "Mean1").ToDouble();
  const double vBackground = t->GetValueByName(background, "Mean0").ToDouble();
  const double vMaterial = t->GetValueByName(material, "Mean0").ToDouble();
  bool boundary = false;
  for (vtkIdType r = 0; r < k; ++r)
  {
    const double v = t->GetValueByName(r, "Mean0").ToDouble();
    const double g = t->GetValueByName(r, "Mean1").ToDouble();
    boundary = boundary || (g >= 2.0 * gBackground && g >= 2.0 * gMaterial && v > vBackground && v < vMaterial);
  }
  ETF_CHECK(boundary);
}
} // namespace

int main(int argc, char* argv[])
{
  std::string dataDir = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-D")
    {
      dataDir = argv[i + 1];
    }
  }
  const Expectation volumes[2] = { { "engine_ct.nhdr", { 0.0, 10.0 }, 0.25, { 120.0, 160.0 }, { 0.0, 0.0 } },
    { "tooth_ct.nhdr", { 64.0, 96.0 }, 0.4, { 150.0, 180.0 }, { 220.0, 250.0 } } };
  for (const Expectation& e : volumes)
  {
    const int failures = etf_test::FailureCount();
    CheckVolume(dataDir, e);
    if (etf_test::FailureCount() != failures)
    {
      std::cerr << "  (in " << e.File << ")\n";
    }
  }
  return ETF_TEST_RESULT();
}
