// The histogram part of BenchmarkFoundation (issue 9 item 1): the one-pass
// vtkETFFeatureHistogram against VTK's stock pipeline (vtkImageCast to float
// -> vtkImageGradientMagnitude -> vtkImageAppendComponents ->
// vtkImageAccumulate, range from the gradient's scalar range), in one run,
// rounds alternating between the two, for
//   cold      new objects each round (allocation and first touch included),
//   warm      the same objects, the input array Modified(): everything
//             recomputed, buffers reused,
//   re-bin    the same objects, the bin count changed (256 <-> 255): ours
//             with KeepFeatures bins its kept gradient magnitudes, the
//             default computes them again, the stock pipeline re-runs
//             vtkImageAccumulate only;
// ours both as initially set up (KeepFeatures off) and with KeepFeatures;
// wall and CPU time (all threads), medians, ratios stock / ours. Then where
// the time goes: our two stages (gradient + range, binning) through the Core
// kernel, the previous two-pass kernel (range pass + binning pass, each
// computing the gradient), the stock filters one by one; and the machine's
// streaming read bandwidth on 1 and 2 threads, with the bytes each of our
// stages must move and the fraction of that bandwidth it reaches.
#include "HistogramBenchmark.h"

#include "vtkETFFeatureHistogram.h"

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
#include "vtkSmartPointer.h"

#include "FeatureHistogram.h"
#include "GradientMagnitudeField.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

namespace
{
struct Timing
{
  double Wall = 0.0;
  double Cpu = 0.0;
};

Timing Measure(const std::function<void()>& work)
{
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  work();
  Timing t;
  t.Wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  t.Cpu = 1000.0 * (std::clock() - c0) / CLOCKS_PER_SEC;
  return t;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Streaming read bandwidth: sums of a 512 MiB buffer of doubles (already
// touched), split over `threads` std::threads; best of 5, in GB/s.
double ReadBandwidth(const std::vector<double>& buffer, int threads)
{
  double best = 0.0;
  std::atomic<double> sink{ 0.0 };
  for (int round = 0; round < 5; ++round)
  {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    const std::size_t n = buffer.size();
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back([&, t] {
        const double* p = buffer.data() + n * t / threads;
        const std::size_t m = n * (t + 1) / threads - n * t / threads;
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
        for (std::size_t i = 0; i + 4 <= m; i += 4)
        {
          s0 += p[i];
          s1 += p[i + 1];
          s2 += p[i + 2];
          s3 += p[i + 3];
        }
        double expected = sink.load();
        while (!sink.compare_exchange_weak(expected, expected + s0 + s1 + s2 + s3))
        {
        }
      });
    }
    for (std::thread& t : pool)
    {
      t.join();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, n * sizeof(double) / s / 1e9);
  }
  return best;
}

// The stock pipeline for one volume, kept between rounds (warm) or made anew (cold).
struct StockPipeline
{
  vtkNew<vtkImageCast> Cast;
  vtkNew<vtkImageGradientMagnitude> Gradient;
  vtkNew<vtkImageAppendComponents> Append;
  vtkNew<vtkImageAccumulate> Accumulate;

  explicit StockPipeline(vtkImageData* input)
  {
    this->Cast->SetInputData(input);
    this->Cast->SetOutputScalarTypeToFloat();
    this->Gradient->SetInputConnection(this->Cast->GetOutputPort());
    this->Gradient->SetDimensionality(3);
    this->Gradient->HandleBoundariesOn();
    this->Append->AddInputConnection(this->Cast->GetOutputPort());
    this->Append->AddInputConnection(this->Gradient->GetOutputPort());
    this->Accumulate->SetInputConnection(this->Append->GetOutputPort());
  }
  // The histogram over the data range, as a user of the stock filters writes it.
  void Run(int bins)
  {
    this->Append->Update();
    this->Bin(bins);
  }
  void Bin(int bins)
  {
    double r0[2], r1[2];
    this->Cast->GetOutput()->GetScalarRange(r0);
    this->Gradient->GetOutput()->GetScalarRange(r1);
    this->Accumulate->SetComponentExtent(0, bins - 1, 0, bins - 1, 0, 0);
    this->Accumulate->SetComponentOrigin(r0[0], r1[0], 0.0);
    this->Accumulate->SetComponentSpacing((r0[1] - r0[0]) / bins, (r1[1] - r1[0]) / bins, 1.0);
    this->Accumulate->Update();
  }
};

struct Volume
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
};

vtkSmartPointer<vtkImageData> Read(const std::string& path)
{
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

vtkSmartPointer<vtkImageData> AsFloat(vtkImageData* image)
{
  vtkNew<vtkImageCast> cast;
  cast->SetInputData(image);
  cast->SetOutputScalarTypeToFloat();
  cast->Update();
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(cast->GetOutput());
  return copy;
}

void ParallelFor(int first, int last, const std::function<void(int, int)>& body)
{
  vtkSMPTools::For(first, last, 1, [&](vtkIdType s0, vtkIdType s1) { body(static_cast<int>(s0), static_cast<int>(s1)); });
}

// Our stages through the Core kernel, and the previous two-pass kernel.
struct Stages
{
  double Gradient = 0.0, Binning = 0.0, RowRange = 0.0, RowBinning = 0.0, OldRange = 0.0, OldBinning = 0.0;
  double ValueBytes = 0.0;
};

template <typename T>
Stages TimeStages(vtkImageData* image, int bins, int rounds)
{
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  vtkDataArray* array = image->GetPointData()->GetScalars();
  const etf::ValueGradientSource<T> src(static_cast<const T*>(array->GetVoidPointer(0)), 1, 0, dims, spacing);
  const etf::SlabPartition slabs = etf::MakeSlabPartition(dims[2], static_cast<std::int64_t>(dims[0]) * dims[1]);
  etf::GradientMagnitudeField field;
  etf::FeatureRange range = etf::ComputeGradientMagnitudes(src, slabs, field, ParallelFor); // touch the pages
  etf::HistogramAxis axes[2];
  for (int a = 0; a < 2; ++a)
  {
    double r[2] = { range.Minimum[a], range.Maximum[a] };
    etf::WidenDegenerateRange(r);
    etf::MakeHistogramAxis(r[0], r[1], bins, axes[a]);
  }
  const int tables = etf::ConcurrentSlabTables(vtkSMPTools::GetEstimatedNumberOfThreads(), slabs.Slabs,
    static_cast<std::size_t>(bins) * bins);
  std::vector<double> g, b, rr, rb, og, ob;
  for (int r = 0; r < rounds; ++r)
  {
    g.push_back(Measure([&] { etf::ComputeGradientMagnitudes(src, slabs, field, ParallelFor); }).Wall);
    b.push_back(Measure([&] {
      etf::HistogramTable t;
      etf::ComputeFieldHistogram(src, &field, slabs, axes, tables, t, ParallelFor, [](double) {});
    }).Wall);
    rr.push_back(Measure([&] { etf::ComputeGradientMagnitudeRange(src, slabs, ParallelFor); }).Wall);
    rb.push_back(Measure([&] {
      etf::HistogramTable t;
      etf::ComputeFieldHistogram(src, nullptr, slabs, axes, tables, t, ParallelFor, [](double) {});
    }).Wall);
    og.push_back(Measure([&] { etf::ComputeFeatureRange(src, slabs, ParallelFor); }).Wall);
    ob.push_back(Measure([&] {
      etf::HistogramTable t;
      etf::ComputeHistogram(src, slabs, axes, tables, t, ParallelFor, [](double) {});
    }).Wall);
  }
  Stages s;
  s.Gradient = Median(g);
  s.Binning = Median(b);
  s.RowRange = Median(rr);
  s.RowBinning = Median(rb);
  s.OldRange = Median(og);
  s.OldBinning = Median(ob);
  s.ValueBytes = sizeof(T);
  return s;
}

Stages TimeStagesOf(vtkImageData* image, int bins, int rounds)
{
  switch (image->GetPointData()->GetScalars()->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      return TimeStages<unsigned char>(image, bins, rounds);
    case VTK_FLOAT:
      return TimeStages<float>(image, bins, rounds);
    default:
      return Stages();
  }
}
} // namespace

std::vector<HistogramBenchmarkRow> RunHistogramBenchmark(const std::string& dataDir, const std::string& outDir, int rounds)
{
  const int bins = 256;
  std::vector<Volume> volumes;
  auto engine = Read(dataDir + "/engine_ct.nhdr");
  if (!engine)
  {
    std::cerr << "could not read " << dataDir << "/engine_ct.nhdr\n";
    return {};
  }
  volumes.push_back({ "engine (uint8 256x256x128)", engine });
  if (auto tooth = Read(dataDir + "/tooth_ct.nhdr"))
  {
    volumes.push_back({ "tooth (uint8 103x94x161)", tooth });
  }
  volumes.push_back({ "engine as float32", AsFloat(engine) });
  if (auto carotid = Read(dataDir + "/carotid_mra.nhdr"))
  {
    volumes.push_back({ "carotid_mra (float32 76x49x45)", carotid });
  }
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  std::cout << "Histogram " << bins << "x" << bins << ", SMP backend " << vtkSMPTools::GetBackend() << ", " << threads
            << " threads, " << rounds << " alternating rounds per mode (medians)\n";

  // Bandwidth first, on a quiet moment of this process.
  std::vector<double> buffer(std::size_t(64) << 20, 1.0); // 512 MiB
  const double bw1 = ReadBandwidth(buffer, 1), bw2 = ReadBandwidth(buffer, 2);
  buffer = std::vector<double>();
  std::cout << "streaming read bandwidth: " << std::fixed << std::setprecision(1) << bw1 << " GB/s on 1 thread, " << bw2
            << " GB/s on 2\n";

  std::vector<HistogramBenchmarkRow> rows;
  std::ofstream csv(outDir + "/histogram.csv");
  csv << "volume,voxels,mode,ours_wall_ms,kept_wall_ms,stock_wall_ms,wall_ratio,kept_wall_ratio,ours_cpu_ms,kept_cpu_ms,"
         "stock_cpu_ms,cpu_ratio,kept_cpu_ratio\n";
  std::ofstream stagesCsv(outDir + "/histogram_stages.csv");
  stagesCsv << "volume,voxels,stage,ms,ns_per_voxel,bytes,GB_per_s,fraction_of_bandwidth\n";
  stagesCsv << "machine,0,read bandwidth 1 thread,0,0,0," << bw1 << ",1\n";
  stagesCsv << "machine,0,read bandwidth 2 threads,0,0,0," << bw2 << ",1\n";
  const double bandwidth = threads >= 2 ? bw2 : bw1;

  for (const Volume& volume : volumes)
  {
    vtkImageData* image = volume.Image;
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    const double voxels = static_cast<double>(image->GetNumberOfPoints());
    std::cout << "\n" << volume.Name << ": " << static_cast<long long>(voxels) << " voxels\n";
    std::cout << "wall ms: ours (default), ours (KeepFeatures), stock, ratios stock/ours; then CPU ms the same\n";
    std::cout << std::left << std::setw(8) << "mode" << std::right << std::setw(11) << "ours" << std::setw(11) << "kept"
              << std::setw(11) << "stock" << std::setw(8) << "s/ours" << std::setw(8) << "s/kept" << std::setw(10)
              << "ours CPU" << std::setw(10) << "kept CPU" << std::setw(10) << "stock CPU" << std::setw(8) << "s/ours"
              << std::setw(8) << "s/kept" << "\n";
    vtkNew<vtkETFFeatureHistogram> ours, kept;
    ours->SetInputData(image);
    ours->SetNumberOfBins(bins, bins);
    kept->SetInputData(image);
    kept->SetNumberOfBins(bins, bins);
    kept->SetKeepFeatures(true);
    StockPipeline stock(image);
    ours->Update();
    kept->Update();
    stock.Run(bins);
    for (const char* mode : { "cold", "warm", "re-bin" })
    {
      std::vector<double> ow, oc, kw, kc, sw, sc;
      for (int r = 0; r < rounds; ++r)
      {
        const int n = (std::string(mode) == "re-bin" && r % 2 == 0) ? bins - 1 : bins;
        Timing o, k, s;
        if (std::string(mode) == "cold")
        {
          o = Measure([&] {
            vtkNew<vtkETFFeatureHistogram> fresh;
            fresh->SetInputData(image);
            fresh->SetNumberOfBins(bins, bins);
            fresh->Update();
          });
          k = Measure([&] {
            vtkNew<vtkETFFeatureHistogram> fresh;
            fresh->SetInputData(image);
            fresh->SetNumberOfBins(bins, bins);
            fresh->SetKeepFeatures(true);
            fresh->Update();
          });
          s = Measure([&] {
            StockPipeline fresh(image);
            fresh.Run(bins);
          });
        }
        else if (std::string(mode) == "warm")
        {
          scalars->Modified();
          o = Measure([&] { ours->Update(); });
          scalars->Modified();
          k = Measure([&] { kept->Update(); });
          scalars->Modified();
          s = Measure([&] { stock.Run(bins); });
        }
        else
        {
          o = Measure([&] {
            ours->SetNumberOfBins(n, n);
            ours->Update();
          });
          k = Measure([&] {
            kept->SetNumberOfBins(n, n);
            kept->Update();
          });
          s = Measure([&] { stock.Bin(n); });
        }
        ow.push_back(o.Wall);
        oc.push_back(o.Cpu);
        kw.push_back(k.Wall);
        kc.push_back(k.Cpu);
        sw.push_back(s.Wall);
        sc.push_back(s.Cpu);
      }
      const Timing o{ Median(ow), Median(oc) }, k{ Median(kw), Median(kc) }, s{ Median(sw), Median(sc) };
      std::cout << std::left << std::setw(8) << mode << std::right << std::fixed << std::setprecision(1)
                << std::setw(11) << o.Wall << std::setw(11) << k.Wall << std::setw(11) << s.Wall << std::setw(8)
                << std::setprecision(2) << s.Wall / o.Wall << std::setw(8) << s.Wall / k.Wall << std::setw(10)
                << std::setprecision(1) << o.Cpu << std::setw(10) << k.Cpu << std::setw(10) << s.Cpu << std::setw(8)
                << std::setprecision(2) << s.Cpu / std::max(o.Cpu, 1e-3) << std::setw(8)
                << s.Cpu / std::max(k.Cpu, 1e-3) << "\n";
      csv << volume.Name << "," << voxels << "," << mode << "," << o.Wall << "," << k.Wall << "," << s.Wall << ","
          << s.Wall / o.Wall << "," << s.Wall / k.Wall << "," << o.Cpu << "," << k.Cpu << "," << s.Cpu << ","
          << s.Cpu / std::max(o.Cpu, 1e-3) << "," << s.Cpu / std::max(k.Cpu, 1e-3) << "\n";
      rows.push_back({ volume.Name, mode, o.Wall, s.Wall, o.Cpu, s.Cpu, k.Wall, k.Cpu });
    }
    if (kept->GetReusedFeatures())
    {
      std::cout << "(KeepFeatures: re-bin reused the kept gradient magnitudes, " << kept->GetKeptFeatureBytes() / 1e6
                << " MB)\n";
    }

    // Where the time goes.
    const Stages st = TimeStagesOf(image, bins, rounds);
    std::vector<double> cast, gradient, append, range, accumulate;
    for (int r = 0; r < rounds; ++r)
    {
      scalars->Modified();
      cast.push_back(Measure([&] { stock.Cast->Update(); }).Wall);
      gradient.push_back(Measure([&] { stock.Gradient->Update(); }).Wall);
      append.push_back(Measure([&] { stock.Append->Update(); }).Wall);
      double r0[2], r1[2];
      range.push_back(Measure([&] {
        stock.Cast->GetOutput()->GetScalarRange(r0);
        stock.Gradient->GetOutput()->GetScalarRange(r1);
      }).Wall);
      stock.Accumulate->Modified();
      accumulate.push_back(Measure([&] { stock.Bin(bins); }).Wall);
    }
    struct StageRow
    {
      std::string Name;
      double Ms;
      double Bytes;
    };
    const double vb = st.ValueBytes;
    const std::vector<StageRow> stageRows = {
      { "ours (default): range, gradient row by row", st.RowRange, voxels * vb },
      { "ours (default): binning, gradient again row by row", st.RowBinning, voxels * vb },
      { "ours (KeepFeatures): gradient + range, writes 8 B/voxel", st.Gradient, voxels * (vb + 8.0) },
      { "ours (KeepFeatures): binning the kept field", st.Binning, voxels * (vb + 8.0) },
      { "previous kernel: range pass (gradient)", st.OldRange, voxels * vb },
      { "previous kernel: binning pass (gradient again)", st.OldBinning, voxels * vb },
      { "stock: vtkImageCast to float", Median(cast), voxels * (vb + 4.0) },
      { "stock: vtkImageGradientMagnitude", Median(gradient), voxels * 8.0 },
      { "stock: vtkImageAppendComponents", Median(append), voxels * 16.0 },
      { "stock: GetScalarRange of cast and gradient", Median(range), 0.0 },
      { "stock: vtkImageAccumulate", Median(accumulate), voxels * 8.0 },
    };
    std::cout << "  stage                                                               ms   ns/voxel   GB/s   of bandwidth\n";
    for (const StageRow& s : stageRows)
    {
      const double gbs = s.Ms > 0.0 ? s.Bytes / (s.Ms * 1e6) : 0.0;
      std::cout << "  " << std::left << std::setw(64) << s.Name << std::right << std::fixed << std::setprecision(2)
                << std::setw(8) << s.Ms << std::setw(9) << 1e6 * s.Ms / voxels << std::setw(8)
                << std::setprecision(1) << gbs << std::setw(10) << std::setprecision(1) << 100.0 * gbs / bandwidth
                << "%\n";
      stagesCsv << volume.Name << "," << voxels << "," << s.Name << "," << s.Ms << "," << 1e6 * s.Ms / voxels << ","
                << s.Bytes << "," << gbs << "," << gbs / bandwidth << "\n";
    }
    const double oneRead = voxels * vb / (bandwidth * 1e6);
    const double floor = 2.0 * voxels * (vb + 8.0) / (bandwidth * 1e6);
    std::cout << "  one read of the volume at full bandwidth: " << std::setprecision(2) << oneRead
              << " ms (the default's two passes: " << 2.0 * oneRead << " ms); KeepFeatures' traffic: " << floor
              << " ms\n";
    stagesCsv << volume.Name << "," << voxels << ",bandwidth floor: one read of the volume," << oneRead << ","
              << 1e6 * oneRead / voxels << "," << voxels * vb << "," << bandwidth << ",1\n";
    stagesCsv << volume.Name << "," << voxels << ",bandwidth floor of KeepFeatures' traffic," << floor << ","
              << 1e6 * floor / voxels << "," << 2.0 * voxels * (vb + 8.0) << "," << bandwidth << ",1\n";
  }
  std::cout << "ratio = stock time / our time; CSV: " << outDir << "/histogram.csv, " << outDir
            << "/histogram_stages.csv\n";
  return rows;
}
