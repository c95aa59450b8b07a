// Plain C++ (no VTK): the binning kernel of the 2D feature histogram
// (vtkETFFeatureHistogram drives it with vtkSMPTools).
//
// The work is split in two separable steps, so that a distributed version can
// reduce each exactly between them (issue 11): the feature range (min/max,
// exact in any order) and then the counts and per-bin feature sums over a
// range every piece agrees on.
//
// Reproducibility: the per-bin sums of the features (the fit uses the bin
// centroids) are floating-point sums, whose value depends on the order of the
// additions. The z-slices are therefore cut into slabs by MakeSlabPartition,
// which looks at nz only, never at the thread count; each slab is binned
// sequentially in scan order into a table of its own, and the tables are
// added into the result in slab order (MergeAndClear). The result is the same
// bit for bit whatever the number of threads and however they are scheduled.
#ifndef etf_FeatureHistogram_h
#define etf_FeatureHistogram_h

#include "FeatureSpace.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace etf
{

/// Limits checked before anything is allocated. Per axis: keeps bin indices
/// and image extents far inside int. In all: one table (a 64-bit count and
/// two double sums per bin, 24 bytes) stays at 96 MiB; the histogram holds
/// the result table, the output image (8 bytes a bin) and at most
/// HistogramSlabTableBudget bytes of slab tables, about 350 MiB at the limit.
constexpr int MaximumHistogramBinsPerAxis = 65536;
constexpr std::int64_t MaximumHistogramBins = std::int64_t(1) << 22; // 4,194,304 (2048 x 2048)
/// Bytes of slab tables binned at the same time (at least one table).
constexpr std::size_t HistogramSlabTableBudget = std::size_t(256) << 20;
/// Bytes per bin of a HistogramTable.
constexpr std::size_t HistogramBytesPerBin = sizeof(std::int64_t) + 2 * sizeof(double);

/// Why a histogram cannot be built (None: it can).
enum class HistogramProblem
{
  None,
  NonPositiveBins,    // a bin count < 1
  TooManyBinsPerAxis, // a bin count > MaximumHistogramBinsPerAxis
  TooManyBins,        // n0 * n1 > MaximumHistogramBins
  NonFiniteRange,     // a range bound is NaN or +-inf (e.g. a gradient that overflowed)
  EmptyRange,         // !(maximum > minimum)
  WidthOverflow,      // maximum - minimum overflows (e.g. [-1e308, 1e308])
  WidthUnderflow,     // the bin width, or bins per unit, is not a normal positive number
};

/// A sentence for messages, e.g. "the range width overflows a double".
const char* DescribeHistogramProblem(HistogramProblem problem);

/// Checks a pair of bin counts against the limits.
HistogramProblem CheckHistogramBins(int n0, int n1);

/// One axis: Bins bins of width Width on [Minimum, Maximum]. Set the fields
/// with MakeHistogramAxis only: Index relies on what it checked.
struct HistogramAxis
{
  double Minimum = 0.0;
  double Maximum = 1.0;
  int Bins = 1;
  double Width = 1.0;
  double BinsPerUnit = 1.0;

  /// BinIndex(x, Minimum, Maximum, BinsPerUnit, Bins), with the same result,
  /// without its guards: MakeHistogramAxis checked finite bounds and width
  /// and a normal positive BinsPerUnit, so for x in range (x - Minimum) *
  /// BinsPerUnit lies in [0, Bins (1 + 2^-52)] and its conversion to int is
  /// defined. (The guards cost 10 instructions per call in the hot loop, a
  /// quarter of the binning.)
  int Index(double x) const
  {
    if (!(x >= this->Minimum && x <= this->Maximum))
    {
      return -1;
    }
    const int b = static_cast<int>((x - this->Minimum) * this->BinsPerUnit);
    return b < this->Bins ? b : this->Bins - 1;
  }
};

/// Sets up an axis, or says why it cannot be (axis untouched then).
HistogramProblem MakeHistogramAxis(double minimum, double maximum, int bins, HistogramAxis& axis);

/// A constant feature has no width: widen [v, v] to [v - 0.5, v + 0.5].
void WidenDegenerateRange(double range[2]);

/// The range of the valid features seen so far.
struct FeatureRange
{
  double Minimum[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  double Maximum[2] = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  std::int64_t Valid = 0;
  std::int64_t Skipped = 0;

  bool Empty() const { return this->Valid == 0; }
  void Merge(const FeatureRange& other);
};

/// A dense partial histogram: per bin the voxel count and the sums of both
/// features (bin centroid = sums / count), plus the bins it touched
/// (Touched[0 .. TouchedCount)), so that merging and clearing cost what it
/// holds, not the number of bins.
struct HistogramTable
{
  std::vector<std::int64_t> Counts;
  std::vector<double> Sums; // 2 per bin: feature 0, feature 1
  std::vector<std::int64_t> Touched;
  std::size_t TouchedCount = 0;
  std::int64_t Skipped = 0;
  std::int64_t OutOfRange = 0;

  /// Zeroed storage for bins bins and room for min(bins, touched) touched
  /// bins (0 for a table that is only merged into). Binning then writes into
  /// preallocated memory only; this may throw std::bad_alloc.
  void Allocate(std::size_t bins, std::size_t touched);
  /// Adds slab into this bin by bin, then zeroes slab for its next use.
  void MergeAndClear(HistogramTable& slab);
};

/// Fixed z-slabs: a function of nz only (see the file comment).
struct SlabPartition
{
  int Slices = 0;
  int Slabs = 0;
  int Begin(int slab) const { return static_cast<int>(static_cast<std::int64_t>(slab) * this->Slices / this->Slabs); }
  int End(int slab) const { return this->Begin(slab + 1); }
};
/// Slabs of nearly equal thickness: as many as the volume has groups of
/// 16384 voxels, at least 1 and at most min(nz, 32). A function of the volume
/// only. Each slab costs a merge of the bins it touched, so small volumes get
/// few; 32 keep 16 threads busy with two slabs each.
SlabPartition MakeSlabPartition(int nz, std::int64_t voxelsPerSlice);
/// Slab tables binned at once: min(threads, slabs) within the memory budget, >= 1.
int ConcurrentSlabTables(int threads, int slabs, std::size_t bins);

/// A Source has int Dims[3] (the points it visits: a piece's owned points)
/// and VisitRow(j, k, visit) calling visit(f0, f1, valid) for each voxel i of
/// row (j, k) in order, except the points it leaves out (ghosts).
template <typename Source>
ETF_FORCE_INLINE void AccumulateRange(const Source& src, int kBegin, int kEnd, FeatureRange& range)
{
  double lo0 = range.Minimum[0], hi0 = range.Maximum[0], lo1 = range.Minimum[1], hi1 = range.Maximum[1];
  std::int64_t valid = 0, skipped = 0;
  for (int k = kBegin; k < kEnd; ++k)
  {
    for (int j = 0; j < src.Dims[1]; ++j)
    {
      src.VisitRow(j, k, [&](double f0, double f1, bool ok) {
        if (!ok)
        {
          ++skipped;
          return;
        }
        ++valid;
        lo0 = f0 < lo0 ? f0 : lo0;
        hi0 = f0 > hi0 ? f0 : hi0;
        lo1 = f1 < lo1 ? f1 : lo1;
        hi1 = f1 > hi1 ? f1 : hi1;
      });
    }
  }
  range.Minimum[0] = lo0;
  range.Maximum[0] = hi0;
  range.Minimum[1] = lo1;
  range.Maximum[1] = hi1;
  range.Valid += valid;
  range.Skipped += skipped;
}

/// Bins the slices [kBegin, kEnd) into table, sequentially in scan order.
/// table must have room for min(bins, voxels of the slices) touched bins.
template <typename Source>
ETF_FORCE_INLINE void AccumulateHistogram(const Source& src, int kBegin, int kEnd, const HistogramAxis axes[2], HistogramTable& table)
{
  std::int64_t* counts = table.Counts.data();
  double* sums = table.Sums.data();
  // A raw cursor, not push_back: the capacity check cost 15% of the binning.
  std::int64_t* touched = table.Touched.data();
  std::size_t touchedCount = table.TouchedCount;
  std::int64_t skipped = 0, outOfRange = 0;
  const HistogramAxis a0 = axes[0], a1 = axes[1];
  for (int k = kBegin; k < kEnd; ++k)
  {
    for (int j = 0; j < src.Dims[1]; ++j)
    {
      src.VisitRow(j, k, [&](double f0, double f1, bool valid) {
        if (!valid)
        {
          ++skipped;
          return;
        }
        const int b0 = a0.Index(f0);
        const int b1 = a1.Index(f1);
        if (b0 < 0 || b1 < 0)
        {
          ++outOfRange;
          return;
        }
        const std::int64_t b = b0 + static_cast<std::int64_t>(a0.Bins) * b1;
        if (counts[b]++ == 0)
        {
          touched[touchedCount++] = b;
        }
        sums[2 * b] += f0;
        sums[2 * b + 1] += f1;
      });
    }
  }
  table.TouchedCount = touchedCount;
  table.Skipped += skipped;
  table.OutOfRange += outOfRange;
}

/// The range step over fixed slabs. parallelFor(first, last, body) must call
/// body(s0, s1) on sub-ranges covering [first, last), in any order and on any
/// threads (the filter passes vtkSMPTools::For).
template <typename Source, typename ParallelFor>
FeatureRange ComputeFeatureRange(const Source& src, const SlabPartition& slabs, ParallelFor&& parallelFor)
{
  std::vector<FeatureRange> ranges(slabs.Slabs);
  parallelFor(0, slabs.Slabs, [&](int first, int last) {
    for (int s = first; s < last; ++s)
    {
      AccumulateRange(src, slabs.Begin(s), slabs.End(s), ranges[s]);
    }
  });
  FeatureRange range; // min and max are exact in any order
  for (const FeatureRange& r : ranges)
  {
    range.Merge(r);
  }
  return range;
}

/// The slab-ordered driver of ComputeHistogram and ComputeFieldHistogram:
/// runs binSlabs(s0, s1, tableOf) on groups of `tables` slabs in parallel,
/// each slab s binning into its own table tableOf(s), then adds the group's
/// tables into result in slab order, so the sums do not depend on the thread
/// count. May throw std::bad_alloc (allocation only, never inside parallelFor).
template <typename ParallelFor, typename Progress, typename BinSlabs>
void ForEachSlabGroup(const int dims[3], const SlabPartition& slabs, const HistogramAxis axes[2], int tables,
  HistogramTable& result, ParallelFor&& parallelFor, Progress&& progress, BinSlabs&& binSlabs)
{
  const std::size_t bins = static_cast<std::size_t>(axes[0].Bins) * axes[1].Bins;
  std::size_t slabVoxels = 0;
  for (int s = 0; s < slabs.Slabs; ++s)
  {
    const std::size_t slices = static_cast<std::size_t>(slabs.End(s) - slabs.Begin(s));
    slabVoxels = std::max(slabVoxels, slices * dims[0] * dims[1]);
  }
  result.Allocate(bins, 0);
  std::vector<HistogramTable> slots(static_cast<std::size_t>(std::max(1, tables)));
  for (HistogramTable& t : slots)
  {
    t.Allocate(bins, slabVoxels);
  }
  const int group = static_cast<int>(slots.size());
  for (int first = 0; first < slabs.Slabs; first += group)
  {
    const int last = std::min(slabs.Slabs, first + group);
    const auto tableOf = [&slots, first](int s) -> HistogramTable& { return slots[s - first]; };
    parallelFor(first, last, [&](int s0, int s1) { binSlabs(s0, s1, tableOf); });
    for (int s = first; s < last; ++s)
    {
      result.MergeAndClear(slots[s - first]);
    }
    progress(static_cast<double>(last) / slabs.Slabs);
  }
}

/// The count step: slabs binned `tables` at a time (one table each, in
/// parallel), then added into result in slab order, so the sums do not depend
/// on tables, on the threads or on the order the slabs ran in. progress(f)
/// is called after each group with the fraction done. May throw
/// std::bad_alloc (allocation only, never inside parallelFor).
template <typename Source, typename ParallelFor, typename Progress>
void ComputeHistogram(const Source& src, const SlabPartition& slabs, const HistogramAxis axes[2], int tables,
  HistogramTable& result, ParallelFor&& parallelFor, Progress&& progress)
{
  ForEachSlabGroup(src.Dims, slabs, axes, tables, result, parallelFor, progress,
    [&](int s0, int s1, const auto& tableOf) {
      for (int s = s0; s < s1; ++s)
      {
        AccumulateHistogram(src, slabs.Begin(s), slabs.End(s), axes, tableOf(s));
      }
    });
}

/// The points a piece owns and bins: the index box [Begin, End) of a grid.
/// The rest of the grid (a ghost layer) is read by the gradient only.
struct PointBox
{
  int Begin[3] = { 0, 0, 0 };
  int End[3] = { 0, 0, 0 };

  /// The whole grid dims.
  static PointBox Whole(const int dims[3])
  {
    PointBox box;
    for (int a = 0; a < 3; ++a)
    {
      box.End[a] = std::max(dims[a], 0);
    }
    return box;
  }
  bool Empty() const { return !(this->End[0] > this->Begin[0] && this->End[1] > this->Begin[1] && this->End[2] > this->Begin[2]); }
  /// Whether the box is empty or lies inside a grid of dims.
  bool Inside(const int dims[3]) const
  {
    if (this->Empty())
    {
      return true;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (this->Begin[a] < 0 || this->End[a] > dims[a])
      {
        return false;
      }
    }
    return true;
  }
  /// Points per axis (0 on every axis when empty).
  void Size(int size[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      size[a] = this->Empty() ? 0 : this->End[a] - this->Begin[a];
    }
  }
};

/// Points to leave out entirely (not binned, not counted as skipped): those
/// whose flag has a bit of Mask set, e.g. vtkGhostType & (DUPLICATEPOINT |
/// HIDDENPOINT). Flags: one byte per grid point in scan order, or nullptr.
struct PointFilter
{
  const unsigned char* Flags = nullptr;
  unsigned char Mask = 0;
  bool Active() const { return this->Flags != nullptr && this->Mask != 0; }
};

/// Calls visitRow(gridJ, gridK, iBegin, iEnd, visit) for row (j, k) of box,
/// with visit wrapped to drop the points filter leaves out. A Source built on
/// a grid uses it for VisitRow with Dims = the box's size.
template <typename VisitGridRow, typename Visit>
ETF_FORCE_INLINE void VisitBoxRow(const PointBox& box, const int gridDims[3], const PointFilter& filter, int j, int k,
  VisitGridRow&& visitRow, Visit&& visit)
{
  const int gj = box.Begin[1] + j, gk = box.Begin[2] + k;
  if (!filter.Active())
  {
    visitRow(gj, gk, box.Begin[0], box.End[0], visit);
    return;
  }
  const unsigned char* flag =
    filter.Flags + box.Begin[0] + static_cast<std::int64_t>(gridDims[0]) * (gj + static_cast<std::int64_t>(gridDims[1]) * gk);
  const unsigned char mask = filter.Mask;
  visitRow(gj, gk, box.Begin[0], box.End[0], [&](double f0, double f1, bool valid) {
    if (!(*flag++ & mask))
    {
      visit(f0, f1, valid);
    }
  });
}

/// (value, gradient magnitude) straight from a strided array (FeatureSpace.h).
/// Visits the points of Owned (Dims is its size; j and k of VisitRow count
/// from its corner), the gradient reading the whole grid GridDims.
template <typename T>
struct ValueGradientSource
{
  const T* Base = nullptr;
  std::int64_t Strides[3] = { 0, 0, 0 };
  int GridDims[3] = { 0, 0, 0 };
  int Dims[3] = { 0, 0, 0 };
  double Factors[3] = { 0.0, 0.0, 0.0 };
  PointBox Owned;
  PointFilter Filter;

  /// data: the first tuple; component c of numberOfComponents per tuple;
  /// dims: the grid. owned must be empty or inside the grid (PointBox::Inside).
  ValueGradientSource(const T* data, int numberOfComponents, int component, const int dims[3], const double spacing[3],
    const PointBox& owned, const PointFilter& filter = PointFilter())
    : Base(data + component)
    , Owned(owned)
    , Filter(filter)
  {
    this->Strides[0] = numberOfComponents;
    this->Strides[1] = static_cast<std::int64_t>(numberOfComponents) * dims[0];
    this->Strides[2] = this->Strides[1] * dims[1];
    for (int a = 0; a < 3; ++a)
    {
      this->GridDims[a] = dims[a];
    }
    owned.Size(this->Dims);
    CentralDifferenceFactors(spacing, this->Factors);
  }
  /// All points of the grid.
  ValueGradientSource(const T* data, int numberOfComponents, int component, const int dims[3], const double spacing[3])
    : ValueGradientSource(data, numberOfComponents, component, dims, spacing, PointBox::Whole(dims))
  {
  }

  template <typename Visit>
  ETF_FORCE_INLINE void VisitRow(int j, int k, Visit&& visit) const
  {
    VisitBoxRow(this->Owned, this->GridDims, this->Filter, j, k,
      [this](int gj, int gk, int i0, int i1, auto&& v) {
        ForEachVoxelInRow(this->Base, this->Strides, this->GridDims, this->Factors, gj, gk, i0, i1, v);
      },
      visit);
  }
};

} // namespace etf

#endif
