#include "FeatureHistogram.h"

#include <algorithm>
#include <cmath>

namespace etf
{

const char* DescribeHistogramProblem(HistogramProblem problem)
{
  switch (problem)
  {
    case HistogramProblem::None:
      return "no problem";
    case HistogramProblem::NonPositiveBins:
      return "the number of bins must be at least 1 per axis";
    case HistogramProblem::TooManyBinsPerAxis:
      return "more bins on an axis than the limit of 65536";
    case HistogramProblem::TooManyBins:
      return "more bins in all than the limit of 4194304 (2048 x 2048)";
    case HistogramProblem::NonFiniteRange:
      return "a range bound is not finite (NaN or inf: a feature overflowed a double)";
    case HistogramProblem::EmptyRange:
      return "the range is empty (maximum not above minimum)";
    case HistogramProblem::WidthOverflow:
      return "the range width (maximum - minimum) overflows a double";
    case HistogramProblem::WidthUnderflow:
      return "the range is too narrow for the bins (bin width not a normal positive double)";
  }
  return "unknown problem";
}

HistogramProblem CheckHistogramBins(int n0, int n1)
{
  if (n0 < 1 || n1 < 1)
  {
    return HistogramProblem::NonPositiveBins;
  }
  if (n0 > MaximumHistogramBinsPerAxis || n1 > MaximumHistogramBinsPerAxis)
  {
    return HistogramProblem::TooManyBinsPerAxis;
  }
  if (static_cast<std::int64_t>(n0) * n1 > MaximumHistogramBins)
  {
    return HistogramProblem::TooManyBins;
  }
  return HistogramProblem::None;
}

HistogramProblem MakeHistogramAxis(double minimum, double maximum, int bins, HistogramAxis& axis)
{
  if (bins < 1)
  {
    return HistogramProblem::NonPositiveBins;
  }
  if (!std::isfinite(minimum) || !std::isfinite(maximum))
  {
    return HistogramProblem::NonFiniteRange;
  }
  if (!(maximum > minimum))
  {
    return HistogramProblem::EmptyRange;
  }
  const double width = maximum - minimum;
  if (!std::isfinite(width))
  {
    return HistogramProblem::WidthOverflow;
  }
  // A bin narrower than the smallest normal double (or whose reciprocal
  // overflows) cannot be indexed meaningfully: (x - min) * binsPerUnit would
  // be inf or lose all precision.
  const double binWidth = width / bins;
  const double binsPerUnit = bins / width;
  if (!std::isnormal(binWidth) || !std::isnormal(binsPerUnit))
  {
    return HistogramProblem::WidthUnderflow;
  }
  axis.Minimum = minimum;
  axis.Maximum = maximum;
  axis.Bins = bins;
  axis.Width = binWidth;
  axis.BinsPerUnit = binsPerUnit;
  return HistogramProblem::None;
}

void WidenDegenerateRange(double range[2])
{
  if (!(range[1] > range[0]))
  {
    const double v = range[0];
    range[0] = v - 0.5;
    range[1] = v + 0.5;
  }
}

void FeatureRange::Merge(const FeatureRange& other)
{
  for (int a = 0; a < 2; ++a)
  {
    this->Minimum[a] = std::min(this->Minimum[a], other.Minimum[a]);
    this->Maximum[a] = std::max(this->Maximum[a], other.Maximum[a]);
  }
  this->Valid += other.Valid;
  this->Skipped += other.Skipped;
}

void HistogramTable::Allocate(std::size_t bins, std::size_t touched)
{
  this->Counts.assign(bins, 0);
  this->Sums.assign(2 * bins, 0.0);
  this->Touched.assign(std::min(bins, touched), 0);
  this->TouchedCount = 0;
  this->Skipped = 0;
  this->OutOfRange = 0;
}

void HistogramTable::MergeAndClear(HistogramTable& slab)
{
  for (std::size_t t = 0; t < slab.TouchedCount; ++t)
  {
    const std::int64_t b = slab.Touched[t];
    this->Counts[b] += slab.Counts[b];
    this->Sums[2 * b] += slab.Sums[2 * b];
    this->Sums[2 * b + 1] += slab.Sums[2 * b + 1];
    slab.Counts[b] = 0;
    slab.Sums[2 * b] = 0.0;
    slab.Sums[2 * b + 1] = 0.0;
  }
  slab.TouchedCount = 0;
  this->Skipped += slab.Skipped;
  this->OutOfRange += slab.OutOfRange;
  slab.Skipped = 0;
  slab.OutOfRange = 0;
}

SlabPartition MakeSlabPartition(int nz, std::int64_t voxelsPerSlice)
{
  SlabPartition partition;
  partition.Slices = std::max(nz, 0);
  const std::int64_t groups = partition.Slices * std::max<std::int64_t>(voxelsPerSlice, 1) / 16384;
  partition.Slabs = static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(groups, std::min(partition.Slices, 32))));
  return partition;
}

int ConcurrentSlabTables(int threads, int slabs, std::size_t bins)
{
  const std::size_t tableBytes = std::max<std::size_t>(1, bins * HistogramBytesPerBin);
  const std::size_t affordable = std::max<std::size_t>(1, HistogramSlabTableBudget / tableBytes);
  const std::size_t wanted = static_cast<std::size_t>(std::max(1, std::min(threads, slabs)));
  return static_cast<int>(std::min(wanted, affordable));
}

} // namespace etf
