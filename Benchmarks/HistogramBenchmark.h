// The histogram benchmark of BenchmarkFoundation (HistogramBenchmark.cxx).
#ifndef HistogramBenchmark_h
#define HistogramBenchmark_h

#include <string>
#include <vector>

struct HistogramBenchmarkRow
{
  std::string Volume;
  std::string Mode; // cold, warm, re-bin
  double OursWall, StockWall, OursCpu, StockCpu;
  double KeptWall, KeptCpu; // ours with KeepFeatures on
};

/// Runs the comparison and the stage breakdown, prints them and writes
/// <outDir>/histogram.csv and <outDir>/histogram_stages.csv.
std::vector<HistogramBenchmarkRow> RunHistogramBenchmark(const std::string& dataDir, const std::string& outDir, int rounds);

#endif
