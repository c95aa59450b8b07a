// The binning kernel (FeatureHistogram.h) and BinIndex (FeatureSpace.h):
// - BinIndex returns -1 or a bin in [0, n) for every input, including the
//   degenerate axes that made it convert NaN or inf to int (issue 8 item 5:
//   binsPerUnit 0 from an overflowed width, inf * 0 = NaN; an infinite
//   binsPerUnit); the old code returned INT_MIN there;
// - MakeHistogramAxis and CheckHistogramBins name each bad case;
// - the slab partition depends on nz only and covers it exactly, and slab
//   tables merged in slab order give the same bits whatever order the slabs
//   were binned in, on however many threads, and however many tables were in
//   use (issue 8 item 7); every slab table is left zeroed for reuse;
// - a piece (issue 11): ValueGradientSource over an owned box visits exactly
//   the box's points with the features of the whole grid at those points
//   (gradients reading the ghost layer, clamped only at the grid's border),
//   two pieces' counts add up to the whole's, and points whose flags have a
//   bit of the filter's mask are left out of the range and the counts (not
//   counted as skipped) while other bits are binned.
#include "FeatureHistogram.h"

#include "etfSlabOrders.h"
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

using etf_test::InOrder;
using etf_test::Reversed;
using etf_test::Threaded;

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
// The whole grid's features by the plain definition (FeatureSpace.h).
struct GridFeatures
{
  int Dims[3];
  std::vector<double> Values, Gradients;
  std::vector<bool> Valid;
  GridFeatures(const std::vector<double>& v, const int dims[3], const double spacing[3])
  {
    std::copy_n(dims, 3, this->Dims);
    double factors[3];
    etf::CentralDifferenceFactors(spacing, factors);
    auto at = [&](int i, int j, int k) { return v[i + dims[0] * (j + dims[1] * static_cast<std::size_t>(k))]; };
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
        {
          double g[3];
          const bool ok = etf::ClampedCentralGradient(at, dims, factors, i, j, k, g);
          this->Values.push_back(at(i, j, k));
          this->Gradients.push_back(etf::GradientMagnitude(g[0], g[1], g[2]));
          this->Valid.push_back(ok && std::isfinite(at(i, j, k)));
        }
  }
  std::size_t Index(int i, int j, int k) const { return i + this->Dims[0] * (j + this->Dims[1] * static_cast<std::size_t>(k)); }
};

void TestOwnedBoxAndGhosts()
{
  const int dims[3] = { 9, 8, 7 };
  const double spacing[3] = { 1.0, 0.5, 2.0 };
  std::mt19937 random(3);
  std::vector<double> values(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (double& v : values)
  {
    v = static_cast<double>(random() % 50);
  }
  values[13] = nan; // invalidates itself and its neighbours' gradients
  const GridFeatures whole(values, dims, spacing);

  // An interior box and boxes touching the grid's border on each side.
  const int boxes[][6] = { { 2, 7, 1, 6, 1, 6 }, { 0, 4, 0, 8, 0, 7 }, { 4, 9, 0, 8, 0, 7 }, { 3, 9, 5, 8, 6, 7 },
    { 0, 1, 0, 1, 0, 1 }, { 8, 9, 7, 8, 3, 4 } };
  for (const auto& b : boxes)
  {
    etf::PointBox box;
    for (int a = 0; a < 3; ++a)
    {
      box.Begin[a] = b[2 * a];
      box.End[a] = b[2 * a + 1];
    }
    ETF_CHECK(box.Inside(dims) && !box.Empty());
    const etf::ValueGradientSource<double> src(values.data(), 1, 0, dims, spacing, box);
    ETF_CHECK(src.Dims[0] == b[1] - b[0] && src.Dims[1] == b[3] - b[2] && src.Dims[2] == b[5] - b[4]);
    std::size_t visited = 0, mismatches = 0;
    for (int k = 0; k < src.Dims[2]; ++k)
      for (int j = 0; j < src.Dims[1]; ++j)
      {
        int i = 0;
        src.VisitRow(j, k, [&](double f0, double f1, bool ok) {
          const std::size_t p = whole.Index(b[0] + i, b[2] + j, b[4] + k);
          const bool same = ok == whole.Valid[p] && (!ok || (f0 == whole.Values[p] && f1 == whole.Gradients[p]));
          mismatches += same ? 0 : 1;
          ++visited;
          ++i;
        });
      }
    ETF_CHECK(visited == static_cast<std::size_t>(src.Dims[0]) * src.Dims[1] * src.Dims[2] && mismatches == 0);
  }
  etf::PointBox outside;
  outside.End[0] = 10;
  outside.End[1] = outside.End[2] = 1;
  ETF_CHECK(!outside.Inside(dims));
  etf::PointBox empty;
  empty.Begin[0] = 3;
  empty.End[0] = 3;
  empty.End[1] = empty.End[2] = 5;
  int size[3];
  empty.Size(size);
  ETF_CHECK(empty.Empty() && empty.Inside(dims) && size[0] == 0 && size[1] == 0 && size[2] == 0);

  // Two pieces split at i = 4 add up to the whole, bin for bin.
  etf::HistogramAxis axes[2];
  ETF_CHECK(etf::MakeHistogramAxis(0.0, 49.0, 7, axes[0]) == etf::HistogramProblem::None);
  ETF_CHECK(etf::MakeHistogramAxis(0.0, 20.0, 5, axes[1]) == etf::HistogramProblem::None);
  auto binBox = [&](const etf::PointBox& box, const etf::PointFilter& filter) {
    const etf::ValueGradientSource<double> src(values.data(), 1, 0, dims, spacing, box, filter);
    etf::HistogramTable t;
    etf::ComputeHistogram(src, etf::MakeSlabPartition(src.Dims[2], src.Dims[0] * src.Dims[1]), axes, 2, t, Threaded,
      [](double) {});
    return t;
  };
  etf::PointBox left = etf::PointBox::Whole(dims), right = etf::PointBox::Whole(dims);
  left.End[0] = 4;
  right.Begin[0] = 4;
  const etf::HistogramTable all = binBox(etf::PointBox::Whole(dims), etf::PointFilter());
  const etf::HistogramTable l = binBox(left, etf::PointFilter()), r = binBox(right, etf::PointFilter());
  bool added = l.Skipped + r.Skipped == all.Skipped && l.OutOfRange + r.OutOfRange == all.OutOfRange;
  for (std::size_t c = 0; c < all.Counts.size(); ++c)
  {
    added = added && l.Counts[c] + r.Counts[c] == all.Counts[c];
  }
  ETF_CHECK(added && all.Skipped == 6); // the NaN (k = 0) and its five neighbours

  // Flags: bits 1 and 2 in the mask leave points out, bit 4 does not.
  std::vector<unsigned char> flags(values.size(), 0);
  for (std::size_t p = 0; p < flags.size(); ++p)
  {
    flags[p] = static_cast<unsigned char>(random() % 4 == 0 ? 1u << (random() % 3) : 0u);
  }
  flags[13] = 1; // the NaN point itself is a ghost: not skipped
  etf::PointFilter filter;
  filter.Flags = flags.data();
  filter.Mask = 3;
  const etf::HistogramTable masked = binBox(etf::PointBox::Whole(dims), filter);
  std::vector<std::int64_t> expected(all.Counts.size(), 0);
  std::int64_t skipped = 0, outOfRange = 0, left0 = 0;
  etf::FeatureRange expectedRange;
  for (std::size_t p = 0; p < values.size(); ++p)
  {
    if (flags[p] & 3)
    {
      ++left0;
      continue;
    }
    if (!whole.Valid[p])
    {
      ++skipped;
      continue;
    }
    ++expectedRange.Valid;
    const double f[2] = { whole.Values[p], whole.Gradients[p] };
    for (int a = 0; a < 2; ++a)
    {
      expectedRange.Minimum[a] = std::min(expectedRange.Minimum[a], f[a]);
      expectedRange.Maximum[a] = std::max(expectedRange.Maximum[a], f[a]);
    }
    const int b0 = axes[0].Index(f[0]), b1 = axes[1].Index(f[1]);
    if (b0 < 0 || b1 < 0)
    {
      ++outOfRange;
      continue;
    }
    ++expected[b0 + axes[0].Bins * b1];
  }
  ETF_CHECK(left0 > 20 && masked.Counts == expected && masked.Skipped == skipped && masked.OutOfRange == outOfRange);
  std::cout << "pieces: skipped " << skipped << " of " << all.Skipped << ", out of range " << outOfRange << ", left out " << left0 << "\n";
  ETF_CHECK(skipped < all.Skipped && outOfRange > 0); // the NaN point itself is left out, not skipped
  const etf::ValueGradientSource<double> maskedSource(values.data(), 1, 0, dims, spacing, etf::PointBox::Whole(dims), filter);
  const etf::FeatureRange range = etf::ComputeFeatureRange(maskedSource, etf::SlabPartition{ 7, 3 }, Threaded);
  ETF_CHECK(range.Valid == expectedRange.Valid && range.Skipped == skipped);
  for (int a = 0; a < 2; ++a)
  {
    ETF_CHECK(range.Minimum[a] == expectedRange.Minimum[a] && range.Maximum[a] == expectedRange.Maximum[a]);
  }
  // Mask 0 (or no flags): every point.
  filter.Mask = 0;
  ETF_CHECK(binBox(etf::PointBox::Whole(dims), filter).Counts == all.Counts);
}
} // namespace

int main()
{
  TestBinIndex();
  TestAxisProblems();
  TestSlabsAndDeterminism();
  TestMergeAndClear();
  TestRange();
  TestOwnedBoxAndGhosts();
  return ETF_TEST_RESULT();
}
