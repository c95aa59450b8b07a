// Issue 8 item 7: the fit is the same bit for bit whatever the number of
// threads. On a noisy 64^3 volume the histogram samples (bin centroids: sums
// of features, whose value depends on the order of the additions), the
// component table and the ETF set must be identical with
// vtkSMPTools::Initialize(8), 2 and 1, three runs each, with every SMP backend
// this VTK has. The old filter merged
// per-thread tables in vtkSMPThreadLocal order: with 2 threads 1 of 6 fits was
// identical (max relative difference 7.6e-14).
#include "vtkGMMHistogramFilter.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"

#include "GaussianMixture.h"
#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <thread>
#include <random>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> MakeNoisyVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int n = 64;
  image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  std::mt19937 random(17);
  std::normal_distribution<double> noise(0.0, 9.0);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    const int k = static_cast<int>(p / (n * n));
    const int i = static_cast<int>(p % n);
    values->SetValue(p, static_cast<float>((k < 24 ? 30.0 : 140.0) + (i > 40 ? 60.0 : 0.0) + noise(random)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// Every number a fit produces: samples, table, ETF set.
std::vector<double> Fit(vtkImageData* image)
{
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputData(image);
  fit->SetComponentCountCriterionToFixed();
  fit->SetMaximumNumberOfComponents(5);
  fit->Update();
  const etf::WeightedSamples& samples = fit->GetHistogramSamples();
  std::vector<double> all(samples.Coordinates);
  all.insert(all.end(), samples.Weights.begin(), samples.Weights.end());
  vtkTable* table = fit->GetTableOutput();
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      all.push_back(table->GetValue(r, c).ToDouble());
    }
  }
  const std::vector<double> etfs = Snapshot(fit->GetTransferFunction());
  all.insert(all.end(), etfs.begin(), etfs.end());
  std::cout << samples.Size() << " samples, " << table->GetNumberOfRows() << " components\n";
  return all;
}
// Three fits with the current threads, each compared with reference (the
// first fit of the test).
void CheckRuns(vtkImageData* image, std::vector<double>& reference, int threads)
{
  for (int run = 0; run < 3; ++run)
  {
    const std::vector<double> result = Fit(image);
    if (reference.empty())
    {
      reference = result;
      ETF_CHECK(reference.size() > 1000);
      continue;
    }
    std::size_t differing = 0;
    for (std::size_t i = 0; i < result.size() && i < reference.size(); ++i)
    {
      differing += result[i] != reference[i];
    }
    if (!BitwiseEqual(result, reference))
    {
      std::cerr << threads << " threads, run " << run << ": " << differing << " of " << reference.size()
                << " numbers differ from the first fit\n";
    }
    ETF_CHECK(BitwiseEqual(result, reference));
  }
}
} // namespace

int main(int, char*[])
{
  auto image = MakeNoisyVolume();
  std::vector<double> reference;
  // Every backend this VTK has. A machine with fewer cores runs fewer
  // threads than asked for (8 are real on 8 cores or more); TBB is asked for
  // no more than the cores, as it prints a warning otherwise. The slab
  // grouping of 8 tables on few cores is checked in Core's TestFeatureHistogram.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const char* backend : { "TBB", "STDThread", "Sequential" })
  {
    if (!vtkSMPTools::SetBackend(backend))
    {
      continue;
    }
    for (int threads : { 8, 2, 1 })
    {
      vtkSMPTools::Initialize(std::string(backend) == "TBB" ? std::min(threads, cores) : threads);
      std::cout << vtkSMPTools::GetBackend() << ", " << threads << " thread(s) asked, "
                << vtkSMPTools::GetEstimatedNumberOfThreads() << " estimated: ";
      CheckRuns(image, reference, threads);
    }
  }
  return ETF_TEST_RESULT();
}
