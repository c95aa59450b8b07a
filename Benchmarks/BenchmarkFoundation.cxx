// Foundation benchmark on the Engine CT (256x256x128 uint8):
//  (a) the (value, gradient magnitude) histogram (vtkETFFeatureHistogram)
//      against VTK's stock pipeline for the same bins (vtkImageCast to float ->
//      vtkImageGradientMagnitude -> vtkImageAppendComponents ->
//      vtkImageAccumulate, range from the gradient's scalar range): cold,
//      warm and re-bin on the Engine, the tooth and two float volumes, the
//      stages and the machine's bandwidth (HistogramBenchmark.cxx, which
//      writes histogram.csv and histogram_stages.csv); --histogram-only stops
//      after it;
//  (b) greedy EM on the histogram: one-round FitGreedyMixture with Fixed
//      k = 3..6 and multi-round insertion 3 -> 4 -> 5 -> 6, next to the paper's
//      Table 1 (2007 Core 2 Duo);
//  (c) the voxels' features and the fitted mixtures, for benchmark_sklearn.py.
// Usage: BenchmarkFoundation <Data dir> <output dir> [--histogram-only] [--rounds N]
// Writes <out>/foundation.csv, <out>/engine_features.npy (float32, N x 2, all
// voxels), <out>/engine_histogram.csv and <out>/engine_mixtures.csv.
#include "vtkETFFeatureHistogram.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"

#include "vtkDataArray.h"
#include "vtkImageAccumulate.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageCast.h"
#include "vtkImageData.h"
#include "vtkImageGradientMagnitude.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include "ExpectationMaximization.h"
#include "FeatureSpace.h"
#include "GaussianMixture.h"
#include "GreedyMixtureFitter.h"
#include "HistogramBenchmark.h"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
double Milliseconds(const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

struct Row
{
  std::string Name;
  double Ours;
  double Reference;
  std::string ReferenceName;
};


void WriteFeaturesNpy(const std::string& path, vtkImageData* image)
{
  int dims[3];
  double spacing[3], factors[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  etf::CentralDifferenceFactors(spacing, factors);
  const auto* data = static_cast<const unsigned char*>(image->GetPointData()->GetScalars()->GetVoidPointer(0));
  const std::int64_t strides[3] = { 1, dims[0], static_cast<std::int64_t>(dims[0]) * dims[1] };
  const std::int64_t n = strides[2] * dims[2];
  std::vector<float> features(static_cast<std::size_t>(2 * n));
  std::size_t p = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        double v, g;
        etf::ValueAndGradientMagnitude(data, strides, dims, factors, i, j, k, v, g);
        features[p++] = static_cast<float>(v);
        features[p++] = static_cast<float>(g);
      }
  std::ostringstream header;
  header << "{'descr': '<f4', 'fortran_order': False, 'shape': (" << n << ", 2), }";
  std::string h = header.str();
  while ((10 + h.size() + 1) % 64 != 0)
  {
    h += ' ';
  }
  h += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t length = static_cast<std::uint16_t>(h.size());
  out.write(reinterpret_cast<const char*>(&length), 2);
  out.write(h.data(), static_cast<std::streamsize>(h.size()));
  out.write(reinterpret_cast<const char*>(features.data()), static_cast<std::streamsize>(features.size() * sizeof(float)));
}

void WriteMixture(std::ostream& csv, const std::string& mode, const etf::GaussianMixture& m, double ms, double ll)
{
  for (std::size_t j = 0; j < m.Size(); ++j)
  {
    csv << mode << "," << m.Size() << "," << j << "," << std::setprecision(17) << m[j].Weight << ","
        << m[j].Mean(0) << "," << m[j].Mean(1) << "," << m[j].Covariance(0, 0) << "," << m[j].Covariance(0, 1)
        << "," << m[j].Covariance(1, 1) << "," << ms << "," << ll << "\n";
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "Usage: " << argv[0] << " <Data dir> <output dir> [--histogram-only] [--rounds N]\n";
    return 1;
  }
  const std::string dataDir = argv[1];
  const std::string outDir = argv[2];
  const int bins = 256;
  bool histogramOnly = false;
  int rounds = 7;
  for (int a = 3; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--histogram-only")
    {
      histogramOnly = true;
    }
    else if (arg == "--rounds" && a + 1 < argc)
    {
      rounds = std::max(1, std::atoi(argv[++a]));
    }
  }

  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((dataDir + "/engine_ct.nhdr").c_str());
  reader->Update();
  vtkImageData* engine = reader->GetOutput();
  if (engine->GetNumberOfPoints() == 0 || !engine->GetPointData()->GetScalars())
  {
    std::cerr << "could not read " << dataDir << "/engine_ct.nhdr\n";
    return 1;
  }
  std::cout << "Engine: " << engine->GetNumberOfPoints() << " voxels, SMP backend "
            << vtkSMPTools::GetBackend() << ", " << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads\n";

  // (a) Histogram: ours (vtkETFFeatureHistogram, what vtkGMMHistogramFilter
  // runs before the fit) vs the stock pipeline, cold / warm / re-bin, with
  // the stage breakdown and the bandwidth (HistogramBenchmark.cxx).
  const std::vector<HistogramBenchmarkRow> histogramRows = RunHistogramBenchmark(dataDir, outDir, rounds);
  if (histogramOnly)
  {
    return histogramRows.empty() ? 1 : 0;
  }
  vtkNew<vtkETFFeatureHistogram> filter;
  filter->SetInputData(engine);
  filter->SetNumberOfBins(bins, bins);
  filter->Update();
  vtkNew<vtkImageCast> cast;
  cast->SetInputData(engine);
  cast->SetOutputScalarTypeToFloat();
  vtkNew<vtkImageGradientMagnitude> gradient;
  gradient->SetInputConnection(cast->GetOutputPort());
  gradient->SetDimensionality(3);
  gradient->HandleBoundariesOn();
  vtkNew<vtkImageAppendComponents> append;
  append->AddInputConnection(cast->GetOutputPort());
  append->AddInputConnection(gradient->GetOutputPort());
  vtkNew<vtkImageAccumulate> accumulate;
  accumulate->SetInputConnection(append->GetOutputPort());
  {
    append->Update();
    double r0[2], r1[2];
    cast->GetOutput()->GetScalarRange(r0);
    gradient->GetOutput()->GetScalarRange(r1);
    accumulate->SetComponentExtent(0, bins - 1, 0, bins - 1, 0, 0);
    accumulate->SetComponentOrigin(r0[0], r1[0], 0.0);
    accumulate->SetComponentSpacing((r0[1] - r0[0]) / bins, (r1[1] - r1[0]) / bins, 1.0);
    accumulate->Update();
  }

  // Same histogram? (vtkImageAccumulate drops x == max, which we keep in the last bin.)
  vtkDataArray* a = filter->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = accumulate->GetOutput()->GetPointData()->GetScalars();
  vtkIdType differing = 0;
  double moved = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples() && i < b->GetNumberOfTuples(); ++i)
  {
    const double d = a->GetComponent(i, 0) - b->GetComponent(i, 0);
    differing += d != 0.0;
    moved += std::abs(d);
  }
  std::cout << "Histogram vs stock: " << differing << " of " << a->GetNumberOfTuples()
            << " bins differ, |difference| summed " << moved << " voxels; non-empty bins "
            << filter->GetNumberOfNonEmptyBins() << "\n";

  // (b) Greedy EM on the histogram.
  // Exactly the samples the filter fits (bin centroids weighted by counts).
  vtkNew<vtkGMMHistogramFilter> gmm;
  gmm->SetInputData(engine);
  gmm->SetNumberOfBins(bins, bins);
  gmm->FitMixtureOff();
  gmm->Update();
  const etf::WeightedSamples samples = gmm->GetHistogramSamples();
  double binWidths[2];
  gmm->GetBinWidths(binWidths);
  const Eigen::VectorXd widths = Eigen::Vector2d(binWidths[0], binWidths[1]);
  etf::GreedySettings settings;
  settings.Criterion = etf::ComponentCountCriterion::Fixed;
  settings.Seed = 1;
  settings.EM.CovarianceFloor = etf::BinCovarianceFloor(widths);
  const double paperOne[4] = { 413, 795, 1301, 2289 };
  const double paperMulti[4] = { 413, 262, 273, 293 };
  std::vector<Row> rows;
  for (const HistogramBenchmarkRow& h : histogramRows)
  {
    if (h.Volume.rfind("engine (", 0) == 0)
    {
      rows.push_back({ "histogram 256x256 " + h.Mode + ", wall", h.OursWall, h.StockWall, "stock VTK pipeline" });
      rows.push_back({ "histogram 256x256 " + h.Mode + ", CPU", h.OursCpu, h.StockCpu, "stock VTK pipeline" });
      rows.push_back({ "histogram KeepFeatures " + h.Mode + ", wall", h.KeptWall, h.StockWall, "stock VTK pipeline" });
    }
  }

  std::ofstream mixtures(outDir + "/engine_mixtures.csv");
  mixtures << "mode,k,component,weight,mean0,mean1,cov00,cov01,cov11,time_ms,bin_mean_loglik\n";
  etf::GaussianMixture three;
  for (int k = 3; k <= 6; ++k)
  {
    settings.MaximumComponents = k;
    etf::GaussianMixture m;
    const double ms = Milliseconds([&] { m = etf::FitGreedyMixture(samples, settings); });
    const double ll = m.MeanLogLikelihood(samples);
    rows.push_back({ "one-round greedy EM k=" + std::to_string(k), ms, paperOne[k - 3], "paper Table 1" });
    WriteMixture(mixtures, "one-round", m, ms, ll);
    if (k == 3)
    {
      three = m;
    }
  }
  etf::GaussianMixture grown = three;
  WriteMixture(mixtures, "multi-round", grown, 0.0, grown.MeanLogLikelihood(samples));
  for (int k = 4; k <= 6; ++k)
  {
    settings.MaximumComponents = k;
    bool ok = false;
    const double ms = Milliseconds([&] { ok = etf::InsertComponent(samples, grown, settings); });
    rows.push_back({ "multi-round insertion " + std::to_string(k - 1) + "->" + std::to_string(k) +
        (ok ? "" : " (none)"),
      ms, paperMulti[k - 3], "paper Table 1" });
    WriteMixture(mixtures, "multi-round", grown, ms, grown.MeanLogLikelihood(samples));
  }

  // (b') The bin weighting: time and log-likelihood per voxel of the fit for
  // each, through the filter as a user runs it (default criterion, k <= 6),
  // and how many of the components sit on air or its noise near (0, 0).
  std::ofstream weightingCsv(outDir + "/engine_weighting.csv");
  weightingCsv << "weighting,k,fit_ms,loglik_per_voxel,components_near_air,visible,test_ray_opacity\n";
  std::cout << "\nweighting     k   fit ms   log-lik/voxel  near air  visible  test-ray opacity\n";
  for (int weighting : { vtkGMMHistogramFilter::COUNTS, vtkGMMHistogramFilter::LOG_COUNTS })
  {
    vtkNew<vtkGMMHistogramFilter> fit;
    fit->SetInputData(engine);
    fit->SetBinWeighting(weighting);
    fit->Update(); // the histogram (cached), then the timed refit alone
    fit->SetSeed(2);
    const double ms = Milliseconds([&] { fit->Update(); });
    vtkEllipsoidalGaussianTransferFunction* set = fit->GetTransferFunction();
    int nearAir = 0, visible = 0;
    for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
    {
      double c[2];
      set->GetCenter(j, c);
      nearAir += c[0] < 40.0 && c[1] < 40.0;
      visible += set->GetVisibility(j);
    }
    std::cout << std::left << std::setw(12) << fit->GetBinWeightingAsString() << std::right
              << std::setw(3) << set->GetNumberOfFunctions() << std::setw(9) << std::fixed
              << std::setprecision(1) << ms << std::setw(16) << std::setprecision(3)
              << fit->GetMeanLogLikelihood() << std::setw(10) << nearAir << std::setw(9) << visible
              << std::setw(18) << std::setprecision(4) << fit->GetBackgroundRayOpacity() << "\n";
    std::cout.unsetf(std::ios::fixed);
    weightingCsv << fit->GetBinWeightingAsString() << "," << set->GetNumberOfFunctions() << "," << ms
                 << "," << fit->GetMeanLogLikelihood() << "," << nearAir << "," << visible << ","
                 << fit->GetBackgroundRayOpacity() << "\n";
  }

  // (c) Features and histogram geometry for benchmark_sklearn.py.
  WriteFeaturesNpy(outDir + "/engine_features.npy", engine);
  double r0[2], r1[2];
  filter->GetUsedRange(0, r0);
  filter->GetUsedRange(1, r1);
  std::ofstream histogram(outDir + "/engine_histogram.csv");
  histogram << "min0,max0,min1,max1,bins0,bins1,h0,h1,non_empty_bins\n"
            << std::setprecision(17) << r0[0] << "," << r0[1] << "," << r1[0] << "," << r1[1] << "," << bins << ","
            << bins << "," << widths(0) << "," << widths(1) << "," << samples.Size() << "\n";

  std::ofstream csv(outDir + "/foundation.csv");
  csv << "measurement,ours_ms,reference_ms,reference,ratio\n";
  std::cout << "\n" << std::left << std::setw(40) << "measurement" << std::right << std::setw(12) << "ours ms"
            << std::setw(14) << "reference ms" << std::setw(10) << "ratio" << "  reference\n";
  for (const Row& r : rows)
  {
    const double ratio = r.Reference / r.Ours;
    std::cout << std::left << std::setw(40) << r.Name << std::right << std::fixed << std::setprecision(2)
              << std::setw(12) << r.Ours << std::setw(14) << r.Reference << std::setw(10) << ratio << "  "
              << r.ReferenceName << "\n";
    csv << r.Name << "," << r.Ours << "," << r.Reference << "," << r.ReferenceName << "," << ratio << "\n";
  }
  std::cout << "ratio = reference time / our time (paper: 2007 Core 2 Duo; ours: this machine)\n";
  return 0;
}
