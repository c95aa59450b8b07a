// The binning kernel (FeatureHistogram.h) and BinIndex (FeatureSpace.h):
// - BinIndex returns -1 or a bin in [0, n) for every input, including the
//   degenerate axes that made it convert NaN or inf to int (issue 8 item 5:
//   binsPerUnit 0 from an overflowed width, inf * 0 = NaN; an infinite
//   binsPerUnit); the old code returned INT_MIN there;
// - MakeHistogramAxis and CheckHistogramBins name each bad case;
// - the slab partition depends on nz only and covers it exactly, and slab
//   tables merged in slab order give the same bits whatever order the slabs
//   were binned in, on however many threads, and however many tables were in
//   use (issue 8 item 7); every slab table is left zeroed for reuse.
#include "FeatureHistogram.h"

#include "etfTestUtilities.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace
{
const double inf = std::numeric_limits<double>::infinity();
const double nan = std::numeric_limits<double>::quiet_NaN();

bool InRange(int b, int n)
{
  return b >= -1 && b < n;
}

void TestBinIndex()
{
  // Ordinary axis: the documented half-open bins, the maximum in the last.
  const int n = 10;
  for (int i = 0; i <= 100; ++i)
  {
    const double x = i / 100.0;
    const int expected = std::min(static_cast<int>(std::floor(x * n)), n - 1);
    ETF_CHECK(etf::BinIndex(x, 0.0, 1.0, n / 1.0, n) == expected);
  }
  ETF_CHECK(etf::BinIndex(-1e-300, 0.0, 1.0, 10.0, n) == -1);
  ETF_CHECK(etf::BinIndex(nan, 0.0, 1.0, 10.0, n) == -1);
  ETF_CHECK(etf::BinIndex(0.5, 0.0, 1.0, 10.0, 0) == -1);

  // Degenerate axes: whatever the answer, it must be -1 or a bin.
  const double huge = 1e308;
  const double overflowedScale = 256 / (huge - -huge); // 256 / inf = 0
  const double xs[] = { -huge, -1.0, 0.0, 1.0, 7.9e307, huge, inf, -inf, nan };
  const double scales[] = { overflowedScale, inf, nan, -1.0, 1e300 };
  for (double scale : scales)
  {
    for (double x : xs)
    {
      ETF_CHECK(InRange(etf::BinIndex(x, -huge, huge, scale, 256), 256));
      ETF_CHECK(InRange(etf::BinIndex(x, 0.0, inf, scale, 256), 256));
    }
  }
  // The cases of the issue exactly: (x - min) = inf, times 0.
  ETF_CHECK(etf::BinIndex(huge, -huge, huge, overflowedScale, 256) == -1);
  ETF_CHECK(etf::BinIndex(1.0, 0.0, 2.0, inf, 256) == 255);
}

void TestAxisProblems()
{
  etf::HistogramAxis axis;
  using P = etf::HistogramProblem;
  ETF_CHECK(etf::MakeHistogramAxis(0.0, 1.0, 4, axis) == P::None);
  ETF_CHECK(axis.Width == 0.25 && axis.BinsPerUnit == 4.0 && axis.Bins == 4);
  ETF_CHECK(etf::MakeHistogramAxis(0.0, inf, 4, axis) == P::NonFiniteRange);
  ETF_CHECK(etf::MakeHistogramAxis(nan, 1.0, 4, axis) == P::NonFiniteRange);
  ETF_CHECK(etf::MakeHistogramAxis(-1e308, 1e308, 256, axis) == P::WidthOverflow);
  ETF_CHECK(etf::MakeHistogramAxis(1.0, 1.0, 4, axis) == P::EmptyRange);
  ETF_CHECK(etf::MakeHistogramAxis(0.0, 1e-310, 256, axis) == P::WidthUnderflow);
  ETF_CHECK(etf::MakeHistogramAxis(0.0, 1.0, 0, axis) == P::NonPositiveBins);
  ETF_CHECK(axis.Width == 0.25); // a rejected axis is left untouched

  // The axis' unguarded Index gives BinIndex's answer on every valid axis.
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double ranges[][2] = { { 0.0, 1.0 }, { -1e300, 1e300 }, { 1.0, 1.0 + 1e-12 }, { -3.0, 255.0 } };
  for (const auto& r : ranges)
  {
    for (int bins : { 1, 7, 256, 65536 })
    {
      etf::HistogramAxis a;
      ETF_CHECK(etf::MakeHistogramAxis(r[0], r[1], bins, a) == P::None);
      const double w = r[1] - r[0];
      for (int i = 0; i < 2000; ++i)
      {
        const double x = i < 4 ? (i % 2 ? r[1] : r[0]) : r[0] + w * (0.5 + 0.6 * u(random));
        ETF_CHECK(a.Index(x) == etf::BinIndex(x, a.Minimum, a.Maximum, a.BinsPerUnit, a.Bins));
      }
      ETF_CHECK(a.Index(nan) == -1 && a.Index(std::nextafter(r[1], inf)) == -1 && a.Index(r[1]) == bins - 1);
    }
  }

  ETF_CHECK(etf::CheckHistogramBins(256, 256) == P::None);
  ETF_CHECK(etf::CheckHistogramBins(65536, 64) == P::None);
  ETF_CHECK(etf::CheckHistogramBins(2048, 2048) == P::None);
  ETF_CHECK(etf::CheckHistogramBins(100000, 100000) == P::TooManyBinsPerAxis);
  ETF_CHECK(etf::CheckHistogramBins(65537, 1) == P::TooManyBinsPerAxis);
  ETF_CHECK(etf::CheckHistogramBins(2049, 2048) == P::TooManyBins);
  ETF_CHECK(etf::CheckHistogramBins(0, 5) == P::NonPositiveBins);
  ETF_CHECK(std::strlen(etf::DescribeHistogramProblem(P::TooManyBins)) > 10);
}

// A noisy synthetic source: features are random doubles per voxel.
struct NoiseSource
{
  int Dims[3];
  std::vector<double> F0, F1;
  template <typename Visit>
  void VisitRow(int j, int k, Visit&& visit) const
  {
    const std::size_t row = static_cast<std::size_t>(this->Dims[0]) * (j + static_cast<std::size_t>(this->Dims[1]) * k);
    for (int i = 0; i < this->Dims[0]; ++i)
    {
      visit(this->F0[row + i], this->F1[row + i], !std::isnan(this->F0[row + i]));
    }
  }
};

// parallelFor variants: in order, in reverse order, and one std::thread per
// slab (each racing the others); the sums must not care.
void InOrder(int first, int last, const std::function<void(int, int)>& body)
{
  body(first, last);
}

void Reversed(int first, int last, const std::function<void(int, int)>& body)
{
  for (int s = last - 1; s >= first; --s)
  {
    body(s, s + 1);
  }
}

void Threaded(int first, int last, const std::function<void(int, int)>& body)
{
  std::vector<std::thread> threads;
  for (int s = first; s < last; ++s)
  {
    threads.emplace_back([&body, s] { body(s, s + 1); });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
}

etf::SlabPartition Slabs(const NoiseSource& src)
{
  return etf::MakeSlabPartition(src.Dims[2], static_cast<std::int64_t>(src.Dims[0]) * src.Dims[1]);
}

etf::HistogramTable Bin(const NoiseSource& src, const etf::HistogramAxis axes[2], int tables,
  void (*parallelFor)(int, int, const std::function<void(int, int)>&))
{
  etf::HistogramTable result;
  std::vector<double> progress;
  etf::ComputeHistogram(src, Slabs(src), axes, tables, result, parallelFor,
    [&](double done) { progress.push_back(done); });
  ETF_CHECK(!progress.empty() && progress.back() == 1.0 && std::is_sorted(progress.begin(), progress.end()));
  return result;
}

void TestSlabsAndDeterminism()
{
  ETF_CHECK(etf::MakeSlabPartition(128, 256 * 256).Slabs == 32); // the Engine
  ETF_CHECK(etf::MakeSlabPartition(64, 64 * 64).Slabs == 16);
  ETF_CHECK(etf::MakeSlabPartition(3, 10).Slabs == 1);
  ETF_CHECK(etf::MakeSlabPartition(0, 10).Slabs == 1 && etf::MakeSlabPartition(0, 10).End(0) == 0);
  for (int nz : { 1, 7, 31, 32, 33, 200 })
  {
    const etf::SlabPartition p = etf::MakeSlabPartition(nz, 1 << 20);
    ETF_CHECK(p.Slabs == std::min(nz, 32) && p.Begin(0) == 0 && p.End(p.Slabs - 1) == nz);
    for (int s = 0; s + 1 < p.Slabs; ++s)
    {
      ETF_CHECK(p.End(s) == p.Begin(s + 1) && p.End(s) > p.Begin(s));
    }
  }
  ETF_CHECK(Slabs(NoiseSource{ { 41, 37, 90 }, {}, {} }).Slabs == 8);
  ETF_CHECK(etf::ConcurrentSlabTables(8, 64, 65536) == 8);
  ETF_CHECK(etf::ConcurrentSlabTables(8, 3, 65536) == 3);
  ETF_CHECK(etf::ConcurrentSlabTables(16, 64, 1 << 22) == 2); // 96 MiB tables in a 256 MiB budget
  ETF_CHECK(etf::ConcurrentSlabTables(0, 64, 1 << 22) == 1);

  NoiseSource src{ { 41, 37, 90 }, {}, {} }; // 8 slabs
  const std::size_t voxels = static_cast<std::size_t>(src.Dims[0]) * src.Dims[1] * src.Dims[2];
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t v = 0; v < voxels; ++v)
  {
    src.F0.push_back(v % 97 == 0 ? nan : noise(random));
    src.F1.push_back(std::abs(noise(random)) * 1e3);
  }
  etf::HistogramAxis axes[2];
  ETF_CHECK(etf::MakeHistogramAxis(-1.0, 1.0, 16, axes[0]) == etf::HistogramProblem::None);
  ETF_CHECK(etf::MakeHistogramAxis(0.0, 2000.0, 8, axes[1]) == etf::HistogramProblem::None);
  const etf::HistogramTable reference = Bin(src, axes, 1, InOrder);
  std::int64_t total = reference.Skipped + reference.OutOfRange;
  for (std::int64_t c : reference.Counts)
  {
    total += c;
  }
  ETF_CHECK(total == static_cast<std::int64_t>(voxels));
  ETF_CHECK(reference.Skipped == static_cast<std::int64_t>((voxels + 96) / 97));
  for (int tables : { 2, 3, 8, 32 })
  {
    for (auto parallelFor : { InOrder, Reversed, Threaded })
    {
      const etf::HistogramTable t = Bin(src, axes, tables, parallelFor);
      ETF_CHECK(t.Counts == reference.Counts && t.Skipped == reference.Skipped && t.OutOfRange == reference.OutOfRange);
      ETF_CHECK(std::memcmp(t.Sums.data(), reference.Sums.data(), sizeof(double) * t.Sums.size()) == 0);
    }
  }
}

void TestMergeAndClear()
{
  etf::HistogramTable total, slab;
  total.Allocate(4, 0);
  slab.Allocate(4, 4);
  NoiseSource src{ { 3, 1, 1 }, { 0.1, 0.9, 0.8 }, { 0.1, 0.2, 0.3 } };
  etf::HistogramAxis axes[2];
  etf::MakeHistogramAxis(0.0, 1.0, 2, axes[0]);
  etf::MakeHistogramAxis(0.0, 1.0, 2, axes[1]);
  for (int round = 0; round < 2; ++round)
  {
    etf::AccumulateHistogram(src, 0, 1, axes, slab);
    ETF_CHECK(slab.TouchedCount == 2 && slab.Touched[0] == 0 && slab.Touched[1] == 1);
    ETF_CHECK(slab.Counts[0] == 1 && slab.Counts[1] == 2);
    total.MergeAndClear(slab);
    ETF_CHECK(slab.TouchedCount == 0 && slab.Counts[0] == 0 && slab.Counts[1] == 0 && slab.Sums[2] == 0.0);
  }
  ETF_CHECK(total.Counts[0] == 2 && total.Counts[1] == 4 && total.TouchedCount == 0);
  ETF_CHECK(total.Sums[2] == (0.9 + 0.8) + (0.9 + 0.8) && total.Sums[3] == (0.2 + 0.3) + (0.2 + 0.3));
}

void TestRange()
{
  etf::FeatureRange a, b;
  ETF_CHECK(a.Empty());
  NoiseSource src{ { 2, 1, 2 }, { 1.0, nan, -3.0, 4.0 }, { 0.5, 9.0, 2.0, 0.25 } };
  etf::AccumulateRange(src, 0, 1, a);
  etf::AccumulateRange(src, 1, 2, b);
  a.Merge(b);
  const etf::FeatureRange c = etf::ComputeFeatureRange(src, etf::SlabPartition{ 2, 2 }, Threaded);
  ETF_CHECK(c.Valid == 3 && c.Minimum[0] == -3.0 && c.Maximum[1] == 2.0);
  ETF_CHECK(a.Valid == 3 && a.Skipped == 1);
  ETF_CHECK(a.Minimum[0] == -3.0 && a.Maximum[0] == 4.0 && a.Minimum[1] == 0.25 && a.Maximum[1] == 2.0);
  double constant[2] = { 7.0, 7.0 };
  etf::WidenDegenerateRange(constant);
  ETF_CHECK(constant[0] == 6.5 && constant[1] == 7.5);
}
} // namespace

int main()
{
  TestBinIndex();
  TestAxisProblems();
  TestSlabsAndDeterminism();
  TestMergeAndClear();
  TestRange();
  return ETF_TEST_RESULT();
}
