// Plain C++ (no VTK): the one-pass (value, gradient magnitude) histogram.
//
// The gradient is the expensive feature (seven reads, three products, a
// square root per voxel) and both steps of the histogram need it: the range
// (min/max) before the bins can be laid out, then the counts. Instead of
// computing it twice, the first step stores it once per owned point in a
// GradientMagnitudeField (8 bytes a point) while it takes the range, and the
// binning step reads it back with the value. The field is also what a
// re-execution with other bins or ranges reuses (vtkETFFeatureHistogram keeps
// it while the input does not change).
//
// Each stored magnitude says what the point is:
//   >= 0 (+inf included: a valid gradient that overflowed)  a valid point;
//   NaN                                                    skipped: the value or
//                                                          a neighbour is not finite;
//   LeftOutMagnitude (-1)                                  left out by the PointFilter
//                                                          (a ghost): not counted at all.
// The numbers are those of FeatureSpace.h bit for bit (same expressions).
//
// The binning runs over the fixed slabs of FeatureHistogram.h, row by row in
// scan order within a slab: first the bin of every point of the row, in a
// branch-free loop that vectorises, then each run of consecutive points in
// the same bin is added up in registers and into the table at once (the
// Engine's air is long runs of one bin: adding each point into the table
// made every point wait for the previous one's store). The sums are
// therefore grouped by runs; the grouping is a function of the data and the
// slabs only, so the result is still the same bit for bit whatever the
// threads. Left-out points neither join nor end a run, so a ghost layer
// marked in vtkGhostType gives the same sums as an owned box without it
// (when the slabs are the same: a ghost layer in x or y).
#ifndef etf_GradientMagnitudeField_h
#define etf_GradientMagnitudeField_h

#include "FeatureHistogram.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

// The two row loops that carry the arithmetic are compiled twice on x86-64
// Linux with GCC, for AVX2 and for the baseline, and the loader picks one
// (ifunc): 4 doubles an instruction instead of 2. The "avx2" target has no
// FMA, so both give the same bits. They vectorise only where sqrt need not
// set errno and the compares may run unconditionally: the filter compiles
// them with -fno-math-errno -fno-trapping-math (Filters/Histogram/CMakeLists.txt),
// which change no result.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ETF_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ETF_VECTOR_CLONES inline
#endif

namespace etf
{

/// The magnitude stored for a point the PointFilter leaves out.
constexpr double LeftOutMagnitude = -1.0;

/// Storage for many doubles that are written once, uninitialised. On Linux
/// large blocks are aligned to 2 MiB and marked for transparent huge pages:
/// the first touch of a fresh 67 MB field (the Engine) is then about 32 page
/// faults instead of 16384, which on the shared virtual machine this was
/// measured on cost more than computing the gradient.
struct FieldStorage
{
  struct Free
  {
    void operator()(double* p) const { std::free(p); }
  };
  using Pointer = std::unique_ptr<double[], Free>;

  /// May throw std::bad_alloc.
  static Pointer Allocate(std::size_t count)
  {
    const std::size_t bytes = std::max<std::size_t>(count, 1) * sizeof(double);
    void* p = nullptr;
#if defined(__linux__)
    constexpr std::size_t hugePage = std::size_t(2) << 20;
    if (bytes >= hugePage)
    {
      const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
      if (posix_memalign(&p, hugePage, rounded) != 0)
      {
        throw std::bad_alloc();
      }
      madvise(p, rounded, MADV_HUGEPAGE); // a hint: fine if refused
      return Pointer(static_cast<double*>(p));
    }
#endif
    p = std::malloc(bytes);
    if (!p)
    {
      throw std::bad_alloc();
    }
    return Pointer(static_cast<double*>(p));
  }
};

/// The gradient magnitudes of a box of points (a piece's owned points), in
/// scan order, and the range of the valid ones.
struct GradientMagnitudeField
{
  int Dims[3] = { 0, 0, 0 };
  FeatureRange Range;
  FieldStorage::Pointer Magnitudes; // uninitialised: written by ComputeGradientMagnitudes
  std::size_t Capacity = 0;

  std::size_t Size() const { return static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2]; }
  double* Row(int j, int k) { return this->Magnitudes.get() + static_cast<std::size_t>(this->Dims[0]) * (j + static_cast<std::size_t>(this->Dims[1]) * k); }
  const double* Row(int j, int k) const { return const_cast<GradientMagnitudeField*>(this)->Row(j, k); }
  /// Room for dims (reuses the storage when it is large enough; may throw std::bad_alloc).
  void Resize(const int dims[3])
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = dims[a];
    }
    if (this->Size() > this->Capacity)
    {
      this->Magnitudes.reset(); // free before allocating the larger one
      this->Capacity = 0;
      this->Magnitudes = FieldStorage::Allocate(this->Size());
      this->Capacity = this->Size();
    }
  }
  /// Bytes held.
  std::size_t Bytes() const { return this->Capacity * sizeof(double); }
};

/// The magnitudes of points [first, last) of a row whose six neighbours are
/// inside the grid, into out[first .. last): no branch, so that the loop
/// vectorises (Stride 1: the values are contiguous; 0: stride sx).
template <typename T, int Stride>
ETF_VECTOR_CLONES void InteriorGradientMagnitudes(const T* row, std::int64_t sx, std::int64_t sy, std::int64_t sz,
  const double factors[3], int first, int last, double* out)
{
  const std::int64_t x = Stride == 1 ? 1 : sx;
  const double f0 = factors[0], f1 = factors[1], f2 = factors[2];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = first; i < last; ++i)
  {
    const T* q = row + i * x;
    const double g = GradientMagnitude(ClampedCentralDerivative(static_cast<double>(q[-x]), static_cast<double>(q[x]), f0),
      ClampedCentralDerivative(static_cast<double>(q[-sy]), static_cast<double>(q[sy]), f1),
      ClampedCentralDerivative(static_cast<double>(q[-sz]), static_cast<double>(q[sz]), f2));
    if (std::is_floating_point<T>::value)
    {
      // x * 0 is 0 for every finite x and NaN for inf and NaN: one test for
      // the seven reads, without branches.
      const double all = static_cast<double>(*q) * 0.0 + static_cast<double>(q[-x]) * 0.0 +
        static_cast<double>(q[x]) * 0.0 + static_cast<double>(q[-sy]) * 0.0 + static_cast<double>(q[sy]) * 0.0 +
        static_cast<double>(q[-sz]) * 0.0 + static_cast<double>(q[sz]) * 0.0;
      out[i] = all == 0.0 ? g : nan;
    }
    else
    {
      out[i] = g;
    }
  }
}

/// Row (j, k) of the source's owned box: the magnitudes into out[0 ..
/// Dims[0]), the range of the row's valid points into range.
template <typename T, bool WithRange = true>
ETF_FORCE_INLINE void GradientMagnitudeRow(const ValueGradientSource<T>& s, int j, int k, double* out, FeatureRange& range)
{
  const int gj = s.Owned.Begin[1] + j, gk = s.Owned.Begin[2] + k;
  const int i0 = s.Owned.Begin[0], i1 = s.Owned.End[0], nx = s.GridDims[0];
  const bool interiorRow = gj > 0 && gj + 1 < s.GridDims[1] && gk > 0 && gk + 1 < s.GridDims[2] && nx >= 3;
  // [fast0, fast1): the points whose six neighbours are all inside the grid.
  const int fast0 = interiorRow ? std::max(i0, 1) : i1;
  const int fast1 = interiorRow ? std::max(fast0, std::min(i1, nx - 1)) : i1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto clamped = [&](int i) {
    double v, g;
    const bool valid = ValueAndGradientMagnitude(s.Base, s.Strides, s.GridDims, s.Factors, i, gj, gk, v, g);
    out[i - i0] = valid ? g : nan;
  };
  for (int i = i0; i < fast0; ++i)
  {
    clamped(i);
  }
  const std::int64_t sx = s.Strides[0], sy = s.Strides[1], sz = s.Strides[2];
  const T* row = s.Base + sy * gj + sz * gk;
  double* o = out - i0;
  if (sx == 1)
  {
    InteriorGradientMagnitudes<T, 1>(row, 1, sy, sz, s.Factors, fast0, fast1, o); // vectorised: contiguous values
  }
  else
  {
    InteriorGradientMagnitudes<T, 0>(row, sx, sy, sz, s.Factors, fast0, fast1, o);
  }
  for (int i = fast1; i < i1; ++i)
  {
    clamped(i);
  }
  const int n = i1 - i0;
  if (s.Filter.Active())
  {
    const unsigned char* flag =
      s.Filter.Flags + i0 + static_cast<std::int64_t>(nx) * (gj + static_cast<std::int64_t>(s.GridDims[1]) * gk);
    for (int i = 0; i < n; ++i)
    {
      out[i] = (flag[i] & s.Filter.Mask) ? LeftOutMagnitude : out[i];
    }
  }
  if (!WithRange)
  {
    return;
  }
  // The range of the valid points (g >= 0 is false for NaN and the left-out).
  const T* values = row + i0 * sx;
  double lo0 = range.Minimum[0], hi0 = range.Maximum[0], lo1 = range.Minimum[1], hi1 = range.Maximum[1];
  std::int64_t valid = 0, skipped = 0;
  for (int i = 0; i < n; ++i)
  {
    const double g = out[i];
    const double v = static_cast<double>(values[i * sx]);
    const bool ok = g >= 0.0;
    valid += ok;
    skipped += g != g;
    lo0 = ok && v < lo0 ? v : lo0;
    hi0 = ok && v > hi0 ? v : hi0;
    lo1 = ok && g < lo1 ? g : lo1;
    hi1 = ok && g > hi1 ? g : hi1;
  }
  range.Minimum[0] = lo0;
  range.Maximum[0] = hi0;
  range.Minimum[1] = lo1;
  range.Maximum[1] = hi1;
  range.Valid += valid;
  range.Skipped += skipped;
}

/// Step 1: the magnitudes of the source's owned points into field, and their
/// range (field.Range, also returned). parallelFor as in FeatureHistogram.h.
/// May throw std::bad_alloc (before any parallel work).
template <typename T, typename ParallelFor>
FeatureRange ComputeGradientMagnitudes(
  const ValueGradientSource<T>& src, const SlabPartition& slabs, GradientMagnitudeField& field, ParallelFor&& parallelFor)
{
  field.Resize(src.Dims);
  std::vector<FeatureRange> ranges(slabs.Slabs);
  parallelFor(0, slabs.Slabs, [&](int first, int last) {
    for (int s = first; s < last; ++s)
    {
      for (int k = slabs.Begin(s); k < slabs.End(s); ++k)
      {
        for (int j = 0; j < src.Dims[1]; ++j)
        {
          GradientMagnitudeRow(src, j, k, field.Row(j, k), ranges[s]);
        }
      }
    }
  });
  FeatureRange range;
  for (const FeatureRange& r : ranges)
  {
    range.Merge(r);
  }
  field.Range = range;
  return range;
}

/// Step 1 without keeping the magnitudes: the range only, each row's
/// magnitudes computed into a buffer of one row (nothing large allocated;
/// the binning computes them again). Same range as ComputeGradientMagnitudes.
template <typename T, typename ParallelFor>
FeatureRange ComputeGradientMagnitudeRange(const ValueGradientSource<T>& src, const SlabPartition& slabs, ParallelFor&& parallelFor)
{
  std::vector<FeatureRange> ranges(slabs.Slabs);
  parallelFor(0, slabs.Slabs, [&](int first, int last) {
    std::vector<double> row(static_cast<std::size_t>(std::max(src.Dims[0], 1)));
    for (int s = first; s < last; ++s)
    {
      for (int k = slabs.Begin(s); k < slabs.End(s); ++k)
      {
        for (int j = 0; j < src.Dims[1]; ++j)
        {
          GradientMagnitudeRow(src, j, k, row.data(), ranges[s]);
        }
      }
    }
  });
  FeatureRange range;
  for (const FeatureRange& r : ranges)
  {
    range.Merge(r);
  }
  return range;
}

/// Codes of FieldRowCodes besides bins (>= 0).
constexpr int OutOfRangeCode = -1, SkippedCode = -2, LeftOutCode = -3;

/// The bin (b0 + n0 b1) or code of each point of a row, branch-free so that
/// it vectorises: the same bins as HistogramAxis::Index.
template <typename T>
ETF_VECTOR_CLONES void FieldRowCodes(const T* values, std::int64_t stride, const double* g, int n, const HistogramAxis& a0,
  const HistogramAxis& a1, int* codes)
{
  const double min0 = a0.Minimum, max0 = a0.Maximum, scale0 = a0.BinsPerUnit;
  const double min1 = a1.Minimum, max1 = a1.Maximum, scale1 = a1.BinsPerUnit;
  const int last0 = a0.Bins - 1, last1 = a1.Bins - 1, n0 = a0.Bins;
  for (int i = 0; i < n; ++i)
  {
    const double v = static_cast<double>(values[i * stride]);
    const double m = g[i];
    // Every test evaluated (& not &&), so that the loop has no branch.
    const bool in0 = (v >= min0) & (v <= max0); // false for NaN
    const bool in1 = (m >= min1) & (m <= max1);
    const double t0 = (v - min0) * scale0, t1 = (m - min1) * scale1;
    // Out of range: index 0, so that the conversion to int is defined.
    const int b0 = std::min(static_cast<int>(in0 ? t0 : 0.0), last0);
    const int b1 = std::min(static_cast<int>(in1 ? t1 : 0.0), last1);
    const bool valid = m >= 0.0, nan = m != m;
    const int special = valid ? OutOfRangeCode : (nan ? SkippedCode : LeftOutCode);
    codes[i] = in0 & in1 ? b0 + n0 * b1 : special;
  }
}

/// Bins slab [kBegin, kEnd) of (value, stored magnitude) into table: per
/// row, the codes of the points (FieldRowCodes), then in scan order each run
/// of consecutive points with one code added up in registers and into the
/// table when the code changes. Left-out points neither join nor end a run.
template <typename T>
ETF_FORCE_INLINE void AccumulateFieldHistogram(const ValueGradientSource<T>& src, const GradientMagnitudeField* field,
  int kBegin, int kEnd, const HistogramAxis axes[2], HistogramTable& table, std::vector<int>& codes, std::vector<double>& row)
{
  std::int64_t* counts = table.Counts.data();
  double* sums = table.Sums.data();
  std::int64_t* touched = table.Touched.data();
  std::size_t touchedCount = table.TouchedCount;
  std::int64_t skipped = 0, outOfRange = 0;
  const std::int64_t sx = src.Strides[0];
  const int nx = src.Dims[0];
  int run = LeftOutCode;
  std::int64_t runCount = 0;
  double run0 = 0.0, run1 = 0.0;
  const auto flush = [&]() {
    if (run >= 0)
    {
      if (counts[run] == 0)
      {
        touched[touchedCount++] = run;
      }
      counts[run] += runCount;
      sums[2 * static_cast<std::int64_t>(run)] += run0;
      sums[2 * static_cast<std::int64_t>(run) + 1] += run1;
    }
    else
    {
      outOfRange += run == OutOfRangeCode ? runCount : 0;
      skipped += run == SkippedCode ? runCount : 0;
    }
  };
  codes.resize(static_cast<std::size_t>(nx));
  row.resize(field ? 0 : static_cast<std::size_t>(nx));
  int* code = codes.data();
  for (int k = kBegin; k < kEnd; ++k)
  {
    for (int j = 0; j < src.Dims[1]; ++j)
    {
      const double* g = field ? field->Row(j, k) : row.data();
      if (!field)
      {
        FeatureRange unused;
        GradientMagnitudeRow<T, false>(src, j, k, row.data(), unused);
      }
      const T* values = src.Base + src.Strides[1] * (src.Owned.Begin[1] + j) + src.Strides[2] * (src.Owned.Begin[2] + k) +
        sx * src.Owned.Begin[0];
      FieldRowCodes(values, sx, g, nx, axes[0], axes[1], code);
      for (int i = 0; i < nx; ++i)
      {
        const int c = code[i];
        if (c == LeftOutCode)
        {
          continue;
        }
        if (c != run)
        {
          flush();
          run = c;
          runCount = 0;
          run0 = 0.0;
          run1 = 0.0;
        }
        ++runCount;
        run0 += static_cast<double>(values[i * sx]);
        run1 += g[i];
      }
    }
  }
  flush();
  table.TouchedCount = touchedCount;
  table.Skipped += skipped;
  table.OutOfRange += outOfRange;
}

/// Step 2: the counts of (value, magnitude) of src, the magnitudes read from
/// field (computed from src by ComputeGradientMagnitudes) or, when field is
/// null, computed again row by row; the same result either way. In slab
/// groups of `tables` as ComputeHistogram (FeatureHistogram.h), added in slab order.
template <typename T, typename ParallelFor, typename Progress>
void ComputeFieldHistogram(const ValueGradientSource<T>& src, const GradientMagnitudeField* field,
  const SlabPartition& slabs, const HistogramAxis axes[2], int tables, HistogramTable& result, ParallelFor&& parallelFor,
  Progress&& progress)
{
  ForEachSlabGroup(src.Dims, slabs, axes, tables, result, parallelFor, progress,
    [&](int s0, int s1, const auto& tableOf) {
      std::vector<int> codes;  // one row's codes
      std::vector<double> row; // one row's magnitudes, without a field
      for (int s = s0; s < s1; ++s)
      {
        AccumulateFieldHistogram(src, field, slabs.Begin(s), slabs.End(s), axes, tableOf(s), codes, row);
      }
    });
}

} // namespace etf

#endif
