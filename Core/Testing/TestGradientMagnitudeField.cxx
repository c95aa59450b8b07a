// The one-pass histogram kernel (GradientMagnitudeField.h) against the
// definition and against the two-pass kernel (FeatureHistogram.h):
// - the stored magnitudes are those of ClampedCentralGradient on the whole
//   grid bit for bit (a box of owned points, contiguous and strided values,
//   uint8 and float with NaN and inf), NaN where a read is not finite, -1
//   where the point filter leaves the point out; the range is the two-pass
//   kernel's range exactly, with or without keeping the magnitudes;
// - the counts, skipped and out-of-range counts equal the two-pass kernel's
//   exactly, and the sums agree to rounding (they are grouped by runs);
// - the result is the same bit for bit for 1 to 32 slab tables, in order,
//   reversed and on one std::thread per slab, and when the magnitudes are
//   computed again row by row instead of read from the field;
// - the field's storage is reused when it is large enough.
#include "GradientMagnitudeField.h"

#include "etfSlabOrders.h"
#include "etfTestUtilities.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace
{
const double nan = std::numeric_limits<double>::quiet_NaN();

using etf_test::InOrder;
using etf_test::Reversed;
using etf_test::Threaded;

template <typename T>
struct Case
{
  int Dims[3];
  double Spacing[3];
  int Components;
  int Component;
  std::vector<T> Data;
  std::vector<unsigned char> Flags;
  etf::PointBox Owned;
  etf::PointFilter Filter;

  double Value(int i, int j, int k) const
  {
    return static_cast<double>(this->Data[(i + this->Dims[0] * (j + static_cast<std::size_t>(this->Dims[1]) * k)) * this->Components + this->Component]);
  }
  etf::ValueGradientSource<T> Source() const
  {
    return etf::ValueGradientSource<T>(this->Data.data(), this->Components, this->Component, this->Dims, this->Spacing,
      this->Owned, this->Filter);
  }
};

template <typename T>
void CheckCase(const Case<T>& c, const char* what)
{
  const etf::ValueGradientSource<T> src = c.Source();
  const etf::SlabPartition slabs = etf::MakeSlabPartition(src.Dims[2], static_cast<std::int64_t>(src.Dims[0]) * src.Dims[1]);
  etf::GradientMagnitudeField field;
  const etf::FeatureRange range = etf::ComputeGradientMagnitudes(src, slabs, field, Threaded);

  // The stored magnitudes against the definition.
  double factors[3];
  etf::CentralDifferenceFactors(c.Spacing, factors);
  auto at = [&](int i, int j, int k) { return c.Value(i, j, k); };
  std::size_t wrong = 0, leftOut = 0, invalid = 0;
  for (int k = 0; k < src.Dims[2]; ++k)
    for (int j = 0; j < src.Dims[1]; ++j)
      for (int i = 0; i < src.Dims[0]; ++i)
      {
        const int gi = c.Owned.Begin[0] + i, gj = c.Owned.Begin[1] + j, gk = c.Owned.Begin[2] + k;
        double g[3];
        const bool ok = etf::ClampedCentralGradient(at, c.Dims, factors, gi, gj, gk, g) && std::isfinite(at(gi, gj, gk));
        const double stored = field.Row(j, k)[i];
        const std::size_t p = gi + c.Dims[0] * (gj + static_cast<std::size_t>(c.Dims[1]) * gk);
        if (c.Filter.Active() && (c.Flags[p] & c.Filter.Mask))
        {
          wrong += stored == etf::LeftOutMagnitude ? 0 : 1;
          ++leftOut;
        }
        else if (!ok)
        {
          wrong += std::isnan(stored) ? 0 : 1;
          ++invalid;
        }
        else
        {
          const double expected = etf::GradientMagnitude(g[0], g[1], g[2]);
          wrong += std::memcmp(&stored, &expected, sizeof(double)) == 0 ? 0 : 1;
        }
      }
  std::cout << what << ": " << field.Size() << " points, " << invalid << " invalid, " << leftOut << " left out\n";
  ETF_CHECK(wrong == 0);

  // The range against the two-pass kernel's.
  const etf::FeatureRange reference = etf::ComputeFeatureRange(src, slabs, InOrder);
  ETF_CHECK(range.Valid == reference.Valid && range.Skipped == reference.Skipped && range.Valid > 0);
  for (int a = 0; a < 2; ++a)
  {
    ETF_CHECK(range.Minimum[a] == reference.Minimum[a] && range.Maximum[a] == reference.Maximum[a]);
  }

  // The range without keeping the magnitudes: the same.
  const etf::FeatureRange rowRange = etf::ComputeGradientMagnitudeRange(src, slabs, Reversed);
  ETF_CHECK(rowRange.Valid == range.Valid && rowRange.Skipped == range.Skipped);
  for (int a = 0; a < 2; ++a)
  {
    ETF_CHECK(rowRange.Minimum[a] == range.Minimum[a] && rowRange.Maximum[a] == range.Maximum[a]);
  }

  // Counts: a range narrower than the data, so that some points are out of range.
  etf::HistogramAxis axes[2];
  const double lo0 = range.Minimum[0], hi0 = range.Maximum[0];
  const double hi1 = std::isfinite(range.Maximum[1]) ? range.Maximum[1] : 100.0;
  ETF_CHECK(etf::MakeHistogramAxis(lo0, lo0 + 0.9 * (hi0 - lo0), 23, axes[0]) == etf::HistogramProblem::None);
  ETF_CHECK(etf::MakeHistogramAxis(range.Minimum[1], 0.8 * hi1, 17, axes[1]) == etf::HistogramProblem::None);
  etf::HistogramTable twoPass, onePass;
  etf::ComputeHistogram(src, slabs, axes, 2, twoPass, InOrder, [](double) {});
  etf::ComputeFieldHistogram(src, &field, slabs, axes, 1, onePass, InOrder, [](double) {});
  ETF_CHECK(onePass.Counts == twoPass.Counts && onePass.Skipped == twoPass.Skipped &&
    onePass.OutOfRange == twoPass.OutOfRange && onePass.OutOfRange > 0);
  std::size_t far = 0;
  for (std::size_t s = 0; s < onePass.Sums.size(); ++s)
  {
    far += std::abs(onePass.Sums[s] - twoPass.Sums[s]) <= 1e-12 * (1.0 + std::abs(twoPass.Sums[s])) ? 0 : 1;
  }
  ETF_CHECK(far == 0);

  // Bit for bit whatever the tables and the order.
  for (int tables : { 2, 3, 32 })
  {
    for (auto parallelFor : { InOrder, Reversed, Threaded })
    {
      etf::HistogramTable t;
      etf::ComputeFieldHistogram(src, &field, slabs, axes, tables, t, parallelFor, [](double) {});
      ETF_CHECK(t.Counts == onePass.Counts && t.Skipped == onePass.Skipped && t.OutOfRange == onePass.OutOfRange);
      ETF_CHECK(std::memcmp(t.Sums.data(), onePass.Sums.data(), sizeof(double) * t.Sums.size()) == 0);
      // Without a field (magnitudes computed again row by row): the same bits.
      etf::HistogramTable rows;
      etf::ComputeFieldHistogram(src, nullptr, slabs, axes, tables, rows, parallelFor, [](double) {});
      ETF_CHECK(rows.Counts == onePass.Counts && rows.Skipped == onePass.Skipped && rows.OutOfRange == onePass.OutOfRange);
      ETF_CHECK(std::memcmp(rows.Sums.data(), onePass.Sums.data(), sizeof(double) * rows.Sums.size()) == 0);
    }
  }
}

void TestUInt8()
{
  Case<unsigned char> c{ { 37, 29, 41 }, { 1.0, 0.5, 2.0 }, 1, 0, {}, {}, {}, {} };
  std::mt19937 random(1);
  const std::size_t n = static_cast<std::size_t>(c.Dims[0]) * c.Dims[1] * c.Dims[2];
  for (std::size_t p = 0; p < n; ++p)
  {
    // Air (0) in long runs and noisy material: both kinds of runs.
    const int i = static_cast<int>(p % c.Dims[0]);
    c.Data.push_back(static_cast<unsigned char>(i < 12 ? 0 : 100 + random() % 120));
  }
  c.Owned = etf::PointBox::Whole(c.Dims);
  CheckCase(c, "uint8, whole grid");
  // A box with a ghost layer on every side but one, and flags.
  c.Owned.Begin[0] = 1;
  c.Owned.End[0] = 36;
  c.Owned.Begin[1] = 0;
  c.Owned.End[1] = 28;
  c.Owned.Begin[2] = 1;
  c.Owned.End[2] = 41;
  c.Flags.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p)
  {
    c.Flags[p] = static_cast<unsigned char>(random() % 7 == 0 ? 1u << (random() % 3) : 0u);
  }
  c.Filter.Flags = c.Flags.data();
  c.Filter.Mask = 3;
  CheckCase(c, "uint8, owned box, flags");
}

void TestFloatStrided()
{
  // Two components, the second binned: the strided path; NaN and inf reads.
  Case<float> c{ { 19, 23, 17 }, { 0.7, 1.3, 1.0 }, 2, 1, {}, {}, {}, {} };
  std::mt19937 random(2);
  std::normal_distribution<float> noise(0.0f, 10.0f);
  const std::size_t n = static_cast<std::size_t>(c.Dims[0]) * c.Dims[1] * c.Dims[2];
  for (std::size_t p = 0; p < n; ++p)
  {
    c.Data.push_back(noise(random));
    float v = noise(random);
    if (p % 211 == 5)
    {
      v = std::numeric_limits<float>::quiet_NaN();
    }
    else if (p % 307 == 9)
    {
      v = std::numeric_limits<float>::infinity();
    }
    c.Data.push_back(v);
  }
  c.Owned = etf::PointBox::Whole(c.Dims);
  CheckCase(c, "float, component 1 of 2");
  c.Components = 1; // the same data read as one contiguous component
  c.Dims[0] = 38;
  c.Owned = etf::PointBox::Whole(c.Dims);
  CheckCase(c, "float, contiguous");
}

void TestStorageReuse()
{
  etf::GradientMagnitudeField field;
  const int big[3] = { 10, 10, 10 }, small[3] = { 5, 4, 3 };
  field.Resize(big);
  const double* storage = field.Magnitudes.get();
  ETF_CHECK(field.Bytes() == 8000 && field.Size() == 1000);
  field.Resize(small);
  ETF_CHECK(field.Magnitudes.get() == storage && field.Size() == 60 && field.Bytes() == 8000);
  ETF_CHECK(field.Row(1, 2) == storage + 5 * (1 + 4 * 2));
  (void)nan;
}
} // namespace

int main()
{
  TestUInt8();
  TestFloatStrided();
  TestStorageReuse();
  return ETF_TEST_RESULT();
}
