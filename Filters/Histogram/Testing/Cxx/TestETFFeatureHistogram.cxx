// vtkETFFeatureHistogram against references computed here:
// - counts and bin centroids against brute force (plain loops), the samples
//   table laid out as documented, the used feature space naming the array;
// - the bin limits (issue 8 item 2): SetNumberOfBins(100000, 100000) and the
//   per-axis and total limits give an error and empty outputs before anything
//   is allocated (the old filter aborted with std::bad_alloc); the limit
//   itself is accepted;
// - ranges that cannot be binned (issue 8 item 5): a gradient that overflows
//   to inf (spacing 1e-300), values of +-1e308 whose width overflows, a range
//   too narrow for its bins: an error naming the axis (the old filter binned
//   with NaN indices, fitted 0 components and only warned); SetRange with an
//   overflowing width is refused;
// - the reduction hooks a distributed subclass overrides (issue 11) are
//   called between the range and the count steps, with this piece's data;
// - pieces (issue 11): with OwnedExtent on a piece that holds one ghost layer,
//   the counts, the centroids and the automatic range are those of the owned
//   points of the whole volume (brute force with the whole volume's
//   neighbours), and two pieces add up to the whole bin for bin; points that
//   vtkGhostType marks DUPLICATEPOINT or HIDDENPOINT are left out of the range
//   and the counts (other bits are not), and a ghost layer marked so gives the
//   same histogram bit for bit as the owned extent; a piece that owns no point
//   still calls both hooks and gets the other pieces' histogram; an owned
//   extent outside the input and a vtkGhostType of the wrong type are errors;
// - the kept gradient magnitudes (issue 9): a re-execution with other bins or
//   ranges reuses them and gives the outputs of a fresh filter bit for bit;
//   an edited array (Modified), a new spacing, another component or owned
//   extent recompute them (and match a fresh filter); KeepFeatures off and
//   ReleaseFeatures free them.
#include "vtkETFFeatureHistogram.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define ETF_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ETF_TEST_ASAN 1
#endif
#endif

namespace
{
vtkSmartPointer<vtkImageData> MakeVolume(const int d[3], const double spacing[3], const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(d[0], d[1], d[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  vtkNew<vtkDoubleArray> values;
  values->SetName(name);
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  image->GetPointData()->SetScalars(values);
  return image;
}

double GradientMagnitude(vtkDataArray* a, const int d[3], const double h[3], int i, int j, int k)
{
  auto v = [&](int x, int y, int z) { return a->GetComponent(x + d[0] * (y + d[1] * z), 0); };
  const double g[3] = { (v(std::min(i + 1, d[0] - 1), j, k) - v(std::max(i - 1, 0), j, k)) / (2.0 * h[0]),
    (v(i, std::min(j + 1, d[1] - 1), k) - v(i, std::max(j - 1, 0), k)) / (2.0 * h[1]),
    (v(i, j, std::min(k + 1, d[2] - 1)) - v(i, j, std::max(k - 1, 0))) / (2.0 * h[2]) };
  return std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

bool OutputsEmpty(vtkETFFeatureHistogram* h)
{
  return h->GetOutput()->GetNumberOfPoints() == 0 && h->GetOutput()->GetPointData()->GetNumberOfArrays() == 0 &&
    h->GetSamplesOutput()->GetNumberOfRows() == 0 && h->GetSamplesOutput()->GetNumberOfColumns() == 0;
}

// Updates h expecting exactly one error containing `text` and empty outputs.
void ExpectError(vtkETFFeatureHistogram* h, const char* text)
{
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(h);
  vtkNew<etf_test::MessageObserver> executive;
  executive->Observe(h->GetExecutive());
  h->Update();
  ETF_CHECK(messages->GetErrors() == 1 && executive->GetErrors() == 1);
  ETF_CHECK(messages->LastContains(text));
  ETF_CHECK(OutputsEmpty(h));
  const std::string& last = messages->GetLast();
  std::cout << "expected error: " << (last.find("): ") == std::string::npos ? last : last.substr(last.find("): ") + 3));
  h->RemoveAllObservers();
  h->GetExecutive()->RemoveAllObservers();
}

//------------------------------------------------------------------------------
void TestAgainstBruteForce()
{
  const int d[3] = { 9, 7, 6 };
  const double h[3] = { 1.0, 0.5, 2.0 };
  auto image = MakeVolume(d, h, "density");
  vtkDataArray* values = image->GetPointData()->GetScalars();
  std::mt19937 random(7);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    values->SetComponent(p, 0, static_cast<double>(random() % 10));
  }
  std::vector<double> f[2];
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        f[0].push_back(values->GetComponent(i + d[0] * (j + d[1] * k), 0));
        f[1].push_back(GradientMagnitude(values, d, h, i, j, k));
      }
  const int n[2] = { 10, 13 };
  double range[2][2];
  for (int a = 0; a < 2; ++a)
  {
    range[a][0] = *std::min_element(f[a].begin(), f[a].end());
    range[a][1] = *std::max_element(f[a].begin(), f[a].end());
  }
  // Brute force: counts and feature sums per bin.
  std::map<vtkIdType, std::vector<double>> bins; // bin -> {count, sum0, sum1}
  for (std::size_t v = 0; v < f[0].size(); ++v)
  {
    int b[2];
    for (int a = 0; a < 2; ++a)
    {
      b[a] = static_cast<int>(std::floor((f[a][v] - range[a][0]) * (n[a] / (range[a][1] - range[a][0]))));
      b[a] = std::min(b[a], n[a] - 1);
    }
    std::vector<double>& bin = bins[b[0] + static_cast<vtkIdType>(n[0]) * b[1]];
    bin.resize(3, 0.0);
    bin[0] += 1.0;
    bin[1] += f[0][v];
    bin[2] += f[1][v];
  }

  vtkNew<vtkETFFeatureHistogram> histogram;
  histogram->SetInputData(image);
  histogram->SetNumberOfBins(n[0], n[1]);
  histogram->Update();
  vtkImageData* out = histogram->GetOutput();
  vtkDataArray* counts = out->GetPointData()->GetScalars();
  ETF_CHECK(counts && std::string(counts->GetName()) == "Count" && counts->GetNumberOfTuples() == n[0] * n[1]);
  vtkTable* samples = histogram->GetSamplesOutput();
  ETF_CHECK(samples->GetNumberOfRows() == static_cast<vtkIdType>(bins.size()));
  ETF_CHECK(histogram->GetNumberOfNonEmptyBins() == static_cast<vtkIdType>(bins.size()));
  ETF_CHECK(samples->GetNumberOfColumns() == 4);
  vtkIdType row = 0;
  for (const auto& bin : bins)
  {
    if (!counts || row >= samples->GetNumberOfRows())
    {
      break;
    }
    ETF_CHECK(counts->GetComponent(bin.first, 0) == bin.second[0]);
    ETF_CHECK(samples->GetValueByName(row, "Bin").ToLongLong() == bin.first);
    ETF_CHECK(samples->GetValueByName(row, "Count").ToDouble() == bin.second[0]);
    for (int a = 0; a < 2; ++a)
    {
      const double centroid = bin.second[1 + a] / bin.second[0];
      const std::string column = a == 0 ? "Centroid0" : "Centroid1";
      ETF_CHECK_NEAR(samples->GetValueByName(row, column.c_str()).ToDouble(), centroid, 1e-12 * (1 + std::abs(centroid)));
    }
    ++row;
  }
  for (int a = 0; a < 2; ++a)
  {
    const double* used = histogram->GetUsedRange(a);
    const double w = (range[a][1] - range[a][0]) / n[a];
    ETF_CHECK(used[0] == range[a][0] && used[1] == range[a][1]);
    ETF_CHECK_NEAR(histogram->GetBinWidths()[a], w, 1e-15);
    ETF_CHECK_NEAR(out->GetSpacing()[a], w, 1e-15);
    ETF_CHECK_NEAR(out->GetOrigin()[a], range[a][0] + 0.5 * w, 1e-12);
  }
  // The feature space as executed names the active scalars and labels the axes.
  vtkETFFeatureSpace* used = histogram->GetUsedFeatureSpace();
  ETF_CHECK(std::string(used->GetArrayName(0)) == "density");
  ETF_CHECK(used->GetAxisLabel(0) == "value (density)");
  ETF_CHECK(used->GetAxisLabel(1).find("gradient magnitude") == 0);
  ETF_CHECK(used->IsCompatible(histogram->GetFeatureSpace()));
  ETF_CHECK(std::string(histogram->GetFeatureSpace()->GetArrayName(0)).empty()); // the setting is not rewritten
}

//------------------------------------------------------------------------------
void TestBinLimits()
{
  const int d[3] = { 6, 5, 4 };
  const double h[3] = { 1.0, 1.0, 1.0 };
  auto image = MakeVolume(d, h, "v");
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    image->GetPointData()->GetScalars()->SetComponent(p, 0, static_cast<double>(p % 11));
  }
  vtkNew<vtkETFFeatureHistogram> histogram;
  histogram->SetInputData(image);
  histogram->SetNumberOfBins(100000, 100000);
  ExpectError(histogram, "65536");
  histogram->SetNumberOfBins(65537, 1);
  ExpectError(histogram, "65536");
  histogram->SetNumberOfBins(2049, 2048);
  ExpectError(histogram, "4194304");
  histogram->SetNumberOfBins(0, 10);
  ExpectError(histogram, "at least 1");
  ETF_CHECK(vtkETFFeatureHistogram::GetMaximumNumberOfBinsPerAxis() == 65536);
  ETF_CHECK(vtkETFFeatureHistogram::GetMaximumNumberOfBins() == 4194304);

  // The limits themselves are accepted (65536 per axis, 2^22 in all).
  histogram->SetNumberOfBins(65536, 64);
  histogram->Update();
  ETF_CHECK(histogram->GetOutput()->GetNumberOfPoints() == 65536 * 64);
  double total = 0.0;
  vtkDataArray* counts = histogram->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType b = 0; counts && b < counts->GetNumberOfTuples(); ++b)
  {
    total += counts->GetComponent(b, 0);
  }
  ETF_CHECK(total == image->GetNumberOfPoints());
}

// Out of memory within the limits: std::bad_alloc is caught, reported, and
// the outputs are empty (the address space is capped just above what the
// process uses, so the 2048 x 2048 tables, 96 MiB each, cannot be had).
void TestOutOfMemory()
{
#ifdef ETF_TEST_ASAN
  std::cout << "out of memory: skipped under AddressSanitizer (it reserves the address space)\n";
  return;
#endif
  const int d[3] = { 6, 5, 4 };
  const double h[3] = { 1.0, 1.0, 1.0 };
  auto image = MakeVolume(d, h, "v");
  image->GetPointData()->GetScalars()->Fill(3.0);
  vtkNew<vtkETFFeatureHistogram> histogram;
  histogram->SetInputData(image);
  histogram->Update(); // starts the SMP threads before the cap
  histogram->SetNumberOfBins(2048, 2048);
  rlimit saved;
  getrlimit(RLIMIT_AS, &saved);
  long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  rlimit capped = saved;
  capped.rlim_cur = static_cast<rlim_t>(pages) * sysconf(_SC_PAGESIZE) + (rlim_t(48) << 20);
  if (pages <= 0 || setrlimit(RLIMIT_AS, &capped) != 0)
  {
    std::cout << "out of memory: cannot cap the address space, not checked\n";
    return;
  }
  ExpectError(histogram, "Out of memory");
  setrlimit(RLIMIT_AS, &saved);
  histogram->SetNumberOfBins(64, 64);
  histogram->Update();
  ETF_CHECK(histogram->GetOutput()->GetNumberOfPoints() == 64 * 64);
}

//------------------------------------------------------------------------------
void TestUnbinnableRanges()
{
  const int d[3] = { 5, 4, 3 };
  const double unit[3] = { 1.0, 1.0, 1.0 };

  // Spacing 1e-300: next to the one voxel of value 1 the gradient is 5e299,
  // and its squared magnitude overflows: the automatic range is [0, inf].
  const double tiny[3] = { 1e-300, 1e-300, 1e-300 };
  auto steep = MakeVolume(d, tiny, "v");
  steep->GetPointData()->GetScalars()->Fill(0.0);
  steep->GetPointData()->GetScalars()->SetComponent(2 + d[0] * (1 + d[1] * 1), 0, 1.0);
  vtkNew<vtkETFFeatureHistogram> histogram;
  histogram->SetInputData(steep);
  ExpectError(histogram, "Feature axis 1");
  ETF_CHECK(histogram->GetNumberOfNonEmptyBins() == 0);

  // With a user range on the gradient, the overflowing voxels are only out of range.
  histogram->SetRange(1, 0.0, 1.0);
  histogram->Update();
  ETF_CHECK(histogram->GetOutput()->GetNumberOfPoints() == 256 * 256);
  ETF_CHECK(histogram->GetNumberOfOutOfRangeVoxels() == 6); // the six face neighbours

  // float64 values of +-1e308: the value range's width overflows.
  auto huge = MakeVolume(d, unit, "v");
  for (vtkIdType p = 0; p < huge->GetNumberOfPoints(); ++p)
  {
    huge->GetPointData()->GetScalars()->SetComponent(p, 0, p % 2 ? 1e308 : -1e308);
  }
  histogram->SetInputData(huge);
  histogram->SetAutomaticRange(1, true);
  ExpectError(histogram, "overflows");

  // A range too narrow for its bins: values 0 and 1e-310 (subnormal bin width).
  auto narrow = MakeVolume(d, unit, "v");
  for (vtkIdType p = 0; p < narrow->GetNumberOfPoints(); ++p)
  {
    narrow->GetPointData()->GetScalars()->SetComponent(p, 0, p % 2 ? 1e-310 : 0.0);
  }
  histogram->SetInputData(narrow);
  ExpectError(histogram, "too narrow");

  // SetRange refuses an overflowing width and leaves the setting as it was.
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(histogram);
  histogram->SetRange(0, -1e308, 1e308);
  ETF_CHECK(messages->GetErrors() == 1 && messages->LastContains("finite width"));
  ETF_CHECK(histogram->GetAutomaticRange(0));
  histogram->SetRange(0, 1.0, std::nan(""));
  ETF_CHECK(messages->GetErrors() == 2 && histogram->GetAutomaticRange(0));
}

//------------------------------------------------------------------------------
// A stand-in for a distributed subclass: "another piece" widens the value
// range to [-10, range max] and holds as many voxels again, in the same bins.
class TwoPieceHistogram : public vtkETFFeatureHistogram
{
public:
  static TwoPieceHistogram* New();
  vtkTypeMacro(TwoPieceHistogram, vtkETFFeatureHistogram);
  int RangeCalls = 0;
  int HistogramCalls = 0;

protected:
  bool ReduceFeatureRange(double minimum[2], double maximum[2], std::int64_t& valid) override
  {
    ++this->RangeCalls;
    ETF_CHECK(this->HistogramCalls == 0 && valid > 0 && minimum[0] <= maximum[0]);
    minimum[0] = std::min(minimum[0], -10.0);
    valid *= 2;
    return true;
  }
  bool ReduceHistogram(std::int64_t* counts, double* sums, std::int64_t bins, std::int64_t& skipped,
    std::int64_t& outOfRange) override
  {
    ++this->HistogramCalls;
    ETF_CHECK(this->RangeCalls == 1 && bins == static_cast<std::int64_t>(this->NumberOfBins[0]) * this->NumberOfBins[1]);
    for (std::int64_t b = 0; b < bins; ++b)
    {
      counts[b] *= 2;
      sums[2 * b] *= 2.0;
      sums[2 * b + 1] *= 2.0;
    }
    skipped *= 2;
    outOfRange *= 2;
    return true;
  }
};
vtkStandardNewMacro(TwoPieceHistogram);

void TestReductionHooks()
{
  const int d[3] = { 4, 4, 4 };
  const double h[3] = { 1.0, 1.0, 1.0 };
  auto image = MakeVolume(d, h, "v");
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    image->GetPointData()->GetScalars()->SetComponent(p, 0, static_cast<double>(p % 5));
  }
  vtkNew<TwoPieceHistogram> histogram;
  histogram->SetInputData(image);
  histogram->SetNumberOfBins(15, 8); // the values 0..4 in bins of their own
  histogram->Update();
  ETF_CHECK(histogram->RangeCalls == 1 && histogram->HistogramCalls == 1);
  ETF_CHECK(histogram->GetUsedRange(0)[0] == -10.0 && histogram->GetUsedRange(0)[1] == 4.0);
  double total = 0.0;
  vtkDataArray* counts = histogram->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType b = 0; counts && b < counts->GetNumberOfTuples(); ++b)
  {
    total += counts->GetComponent(b, 0);
  }
  ETF_CHECK(total == 2.0 * image->GetNumberOfPoints());
  // Centroids are sums / counts: unchanged by doubling both.
  vtkTable* samples = histogram->GetSamplesOutput();
  for (vtkIdType r = 0; r < samples->GetNumberOfRows(); ++r)
  {
    const double c = samples->GetValueByName(r, "Centroid0").ToDouble();
    ETF_CHECK(c == std::round(c) && c >= 0.0 && c <= 4.0);
  }
}
//------------------------------------------------------------------------------
// Pieces: a copy of the extent ext of whole (same spacing and origin).
vtkSmartPointer<vtkImageData> CopyExtent(vtkImageData* whole, const int ext[6])
{
  auto piece = vtkSmartPointer<vtkImageData>::New();
  piece->SetExtent(const_cast<int*>(ext));
  piece->SetSpacing(whole->GetSpacing());
  piece->SetOrigin(whole->GetOrigin());
  vtkNew<vtkDoubleArray> values;
  values->SetName("v");
  values->SetNumberOfTuples(piece->GetNumberOfPoints());
  for (int k = ext[4]; k <= ext[5]; ++k)
    for (int j = ext[2]; j <= ext[3]; ++j)
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        values->SetValue(piece->ComputePointId(ijk), whole->GetPointData()->GetScalars()->GetComponent(whole->ComputePointId(ijk), 0));
      }
  piece->GetPointData()->SetScalars(values);
  return piece;
}

// Records this piece's range and table in the hooks (no reduction).
class RecordingHistogram : public vtkETFFeatureHistogram
{
public:
  static RecordingHistogram* New();
  vtkTypeMacro(RecordingHistogram, vtkETFFeatureHistogram);
  double Minimum[2], Maximum[2];
  std::int64_t Valid = 0, Skipped = 0, OutOfRange = 0;
  std::vector<std::int64_t> Counts;
  std::vector<double> Sums;

protected:
  bool ReduceFeatureRange(double minimum[2], double maximum[2], std::int64_t& valid) override
  {
    std::copy_n(minimum, 2, this->Minimum);
    std::copy_n(maximum, 2, this->Maximum);
    this->Valid = valid;
    return true;
  }
  bool ReduceHistogram(std::int64_t* counts, double* sums, std::int64_t bins, std::int64_t& skipped,
    std::int64_t& outOfRange) override
  {
    this->Counts.assign(counts, counts + bins);
    this->Sums.assign(sums, sums + 2 * bins);
    this->Skipped = skipped;
    this->OutOfRange = outOfRange;
    return true;
  }
};
vtkStandardNewMacro(RecordingHistogram);

// Adds one other piece (a RecordingHistogram's record) in the hooks.
class AddingHistogram : public vtkETFFeatureHistogram
{
public:
  static AddingHistogram* New();
  vtkTypeMacro(AddingHistogram, vtkETFFeatureHistogram);
  RecordingHistogram* Other = nullptr;
  int RangeCalls = 0, HistogramCalls = 0;
  std::int64_t LocalValid = -1;

protected:
  bool ReduceFeatureRange(double minimum[2], double maximum[2], std::int64_t& valid) override
  {
    ++this->RangeCalls;
    this->LocalValid = valid;
    for (int a = 0; a < 2; ++a)
    {
      minimum[a] = std::min(minimum[a], this->Other->Minimum[a]);
      maximum[a] = std::max(maximum[a], this->Other->Maximum[a]);
    }
    valid += this->Other->Valid;
    return true;
  }
  bool ReduceHistogram(std::int64_t* counts, double* sums, std::int64_t bins, std::int64_t& skipped,
    std::int64_t& outOfRange) override
  {
    ++this->HistogramCalls;
    ETF_CHECK(bins == static_cast<std::int64_t>(this->Other->Counts.size()));
    for (std::int64_t b = 0; b < bins && b < static_cast<std::int64_t>(this->Other->Counts.size()); ++b)
    {
      counts[b] += this->Other->Counts[b];
      sums[2 * b] += this->Other->Sums[2 * b];
      sums[2 * b + 1] += this->Other->Sums[2 * b + 1];
    }
    skipped += this->Other->Skipped;
    outOfRange += this->Other->OutOfRange;
    return true;
  }
};
vtkStandardNewMacro(AddingHistogram);

// Brute force over the points of `owned` (whole-volume indices) that flags
// (nullptr: none) do not mark with a bit of mask: counts and sums per bin
// with the given range, and the features' range.
struct BruteForce
{
  std::vector<double> Counts, Sums0, Sums1;
  double Minimum[2] = { 1e300, 1e300 }, Maximum[2] = { -1e300, -1e300 };
  BruteForce(vtkImageData* whole, const int owned[6], const int n[2], const double range[2][2],
    vtkImageData* flagged = nullptr, int mask = 0)
    : Counts(n[0] * n[1], 0.0)
    , Sums0(n[0] * n[1], 0.0)
    , Sums1(n[0] * n[1], 0.0)
  {
    int d[3];
    whole->GetDimensions(d);
    vtkDataArray* values = whole->GetPointData()->GetScalars();
    vtkDataArray* flags = flagged ? flagged->GetPointData()->GetArray("vtkGhostType") : nullptr;
    for (int k = owned[4]; k <= owned[5]; ++k)
      for (int j = owned[2]; j <= owned[3]; ++j)
        for (int i = owned[0]; i <= owned[1]; ++i)
        {
          int ijk[3] = { i, j, k };
          if (flags && (static_cast<int>(flags->GetComponent(flagged->ComputePointId(ijk), 0)) & mask))
          {
            continue;
          }
          const double f[2] = { values->GetComponent(whole->ComputePointId(ijk), 0),
            GradientMagnitude(values, d, whole->GetSpacing(), i, j, k) };
          int b[2];
          for (int a = 0; a < 2; ++a)
          {
            this->Minimum[a] = std::min(this->Minimum[a], f[a]);
            this->Maximum[a] = std::max(this->Maximum[a], f[a]);
            b[a] = static_cast<int>(std::floor((f[a] - range[a][0]) * (n[a] / (range[a][1] - range[a][0]))));
            b[a] = std::min(b[a], n[a] - 1);
          }
          if (b[0] < 0 || b[1] < 0 || f[0] > range[0][1] || f[1] > range[1][1])
          {
            continue;
          }
          const int bin = b[0] + n[0] * b[1];
          this->Counts[bin] += 1.0;
          this->Sums0[bin] += f[0];
          this->Sums1[bin] += f[1];
        }
  }
};

// The histogram output (counts) and the samples (centroids) against a brute force.
void CheckAgainst(vtkETFFeatureHistogram* h, const BruteForce& reference)
{
  vtkDataArray* counts = h->GetOutput()->GetPointData()->GetScalars();
  ETF_CHECK(counts && counts->GetNumberOfTuples() == static_cast<vtkIdType>(reference.Counts.size()));
  if (!counts || counts->GetNumberOfTuples() != static_cast<vtkIdType>(reference.Counts.size()))
  {
    return;
  }
  std::size_t countMismatches = 0, centroidMismatches = 0;
  vtkTable* samples = h->GetSamplesOutput();
  vtkIdType row = 0;
  for (std::size_t b = 0; b < reference.Counts.size(); ++b)
  {
    countMismatches += counts->GetComponent(b, 0) == reference.Counts[b] ? 0 : 1;
    if (reference.Counts[b] > 0 && row < samples->GetNumberOfRows())
    {
      const double c0 = reference.Sums0[b] / reference.Counts[b], c1 = reference.Sums1[b] / reference.Counts[b];
      const bool same = samples->GetValueByName(row, "Bin").ToLongLong() == static_cast<long long>(b) &&
        std::abs(samples->GetValueByName(row, "Centroid0").ToDouble() - c0) <= 1e-12 * (1 + std::abs(c0)) &&
        std::abs(samples->GetValueByName(row, "Centroid1").ToDouble() - c1) <= 1e-12 * (1 + std::abs(c1));
      centroidMismatches += same ? 0 : 1;
      ++row;
    }
  }
  ETF_CHECK(countMismatches == 0 && centroidMismatches == 0 && row == samples->GetNumberOfRows());
}

bool SameOutputs(vtkETFFeatureHistogram* a, vtkETFFeatureHistogram* b)
{
  vtkDataArray* ca = a->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* cb = b->GetOutput()->GetPointData()->GetScalars();
  vtkTable* sa = a->GetSamplesOutput();
  vtkTable* sb = b->GetSamplesOutput();
  if (!ca || !cb || ca->GetNumberOfTuples() != cb->GetNumberOfTuples() || sa->GetNumberOfRows() != sb->GetNumberOfRows())
  {
    return false;
  }
  for (vtkIdType t = 0; t < ca->GetNumberOfTuples(); ++t)
  {
    if (ca->GetComponent(t, 0) != cb->GetComponent(t, 0))
    {
      return false;
    }
  }
  for (vtkIdType r = 0; r < sa->GetNumberOfRows(); ++r)
  {
    for (const char* column : { "Centroid0", "Centroid1", "Count" })
    {
      const double x = sa->GetValueByName(r, column).ToDouble(), y = sb->GetValueByName(r, column).ToDouble();
      if (std::memcmp(&x, &y, sizeof(double)) != 0)
      {
        return false;
      }
    }
  }
  return true;
}

void TestPieces()
{
  const int d[3] = { 12, 10, 8 };
  const double h[3] = { 1.0, 0.5, 2.0 };
  auto whole = MakeVolume(d, h, "v");
  std::mt19937 random(17);
  for (vtkIdType p = 0; p < whole->GetNumberOfPoints(); ++p)
  {
    whole->GetPointData()->GetScalars()->SetComponent(p, 0, static_cast<double>(random() % 40) + 0.25 * (p % 3));
  }
  const int n[2] = { 11, 9 };
  vtkNew<vtkETFFeatureHistogram> reference;
  reference->SetInputData(whole);
  reference->SetNumberOfBins(n[0], n[1]);
  reference->Update();
  double range[2][2];
  reference->GetUsedRange(0, range[0]);
  reference->GetUsedRange(1, range[1]);

  // Piece A owns i in [0, 5] and holds the ghost column i = 6; piece B owns [6, 11] and holds i = 5.
  const int ownedA[6] = { 0, 5, 0, 9, 0, 7 }, extentA[6] = { 0, 6, 0, 9, 0, 7 };
  const int ownedB[6] = { 6, 11, 0, 9, 0, 7 }, extentB[6] = { 5, 11, 0, 9, 0, 7 };
  auto pieceA = CopyExtent(whole, extentA);
  auto pieceB = CopyExtent(whole, extentB);
  vtkNew<vtkETFFeatureHistogram> a, b;
  a->SetInputData(pieceA);
  b->SetInputData(pieceB);
  a->SetOwnedExtent(const_cast<int*>(ownedA));
  b->SetOwnedExtent(const_cast<int*>(ownedB));
  a->UseOwnedExtentOn();
  b->UseOwnedExtentOn();
  for (vtkETFFeatureHistogram* piece : { a.Get(), b.Get() })
  {
    piece->SetNumberOfBins(n[0], n[1]);
    piece->SetRange(0, range[0][0], range[0][1]);
    piece->SetRange(1, range[1][0], range[1][1]);
    piece->Update();
  }
  CheckAgainst(a, BruteForce(whole, ownedA, n, range));
  CheckAgainst(b, BruteForce(whole, ownedB, n, range));
  vtkDataArray* cw = reference->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* ca = a->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* cb = b->GetOutput()->GetPointData()->GetScalars();
  std::size_t notAdded = 0;
  for (vtkIdType t = 0; cw && ca && cb && t < cw->GetNumberOfTuples(); ++t)
  {
    notAdded += ca->GetComponent(t, 0) + cb->GetComponent(t, 0) == cw->GetComponent(t, 0) ? 0 : 1;
  }
  ETF_CHECK(cw && ca && cb && notAdded == 0);

  // The automatic range of a piece is that of its owned points only.
  a->SetAutomaticRange(0, true);
  a->SetAutomaticRange(1, true);
  a->Update();
  const BruteForce ownedRange(whole, ownedA, n, range);
  for (int axis = 0; axis < 2; ++axis)
  {
    ETF_CHECK(a->GetUsedRange(axis)[0] == ownedRange.Minimum[axis] && a->GetUsedRange(axis)[1] == ownedRange.Maximum[axis]);
  }
  double rangeA[2][2];
  a->GetUsedRange(0, rangeA[0]);
  a->GetUsedRange(1, rangeA[1]);
  CheckAgainst(a, BruteForce(whole, ownedA, n, rangeA));

  // vtkGhostType: the ghost column marked DUPLICATEPOINT gives the owned extent's histogram bit for bit.
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(pieceA->GetNumberOfPoints());
  ghosts->Fill(0);
  for (int k = 0; k <= 7; ++k)
    for (int j = 0; j <= 9; ++j)
    {
      int ijk[3] = { 6, j, k };
      ghosts->SetValue(pieceA->ComputePointId(ijk), vtkDataSetAttributes::DUPLICATEPOINT);
    }
  auto flaggedA = CopyExtent(whole, extentA);
  flaggedA->GetPointData()->AddArray(ghosts);
  vtkNew<vtkETFFeatureHistogram> g;
  g->SetInputData(flaggedA);
  g->SetNumberOfBins(n[0], n[1]);
  g->Update();
  ETF_CHECK(SameOutputs(g, a));
  ETF_CHECK(g->GetUsedRange(1)[1] == a->GetUsedRange(1)[1] && g->GetNumberOfSkippedVoxels() == 0);

  // HIDDENPOINT is left out too, another bit (here 4) is not; the range follows.
  for (vtkIdType p = 0; p < flaggedA->GetNumberOfPoints(); ++p)
  {
    if (ghosts->GetValue(p) == 0 && random() % 5 == 0)
    {
      ghosts->SetValue(p, random() % 2 ? vtkDataSetAttributes::HIDDENPOINT : 4);
    }
  }
  ghosts->Modified();
  g->Update();
  const int extentInWhole[6] = { 0, 6, 0, 9, 0, 7 }; // the piece's points, same ids as the flags
  double rangeG[2][2];
  g->GetUsedRange(0, rangeG[0]);
  g->GetUsedRange(1, rangeG[1]);
  const BruteForce flaggedReference(whole, extentInWhole, n, rangeG, flaggedA, 3);
  CheckAgainst(g, flaggedReference);
  for (int axis = 0; axis < 2; ++axis)
  {
    ETF_CHECK(rangeG[axis][0] == flaggedReference.Minimum[axis] && rangeG[axis][1] == flaggedReference.Maximum[axis]);
  }
  double total = 0.0, leftOut = 0.0;
  for (double c : flaggedReference.Counts)
  {
    total += c;
  }
  for (vtkIdType p = 0; p < flaggedA->GetNumberOfPoints(); ++p)
  {
    leftOut += (ghosts->GetValue(p) & 3) ? 1.0 : 0.0;
  }
  ETF_CHECK(leftOut > 80.0 && total + leftOut == flaggedA->GetNumberOfPoints());
  // GhostPointMask 0 ignores the flags: every point of the piece.
  g->SetGhostPointMask(0);
  g->Update();
  vtkDataArray* all = g->GetOutput()->GetPointData()->GetScalars();
  double binned = 0.0;
  for (vtkIdType t = 0; all && t < all->GetNumberOfTuples(); ++t)
  {
    binned += all->GetComponent(t, 0);
  }
  ETF_CHECK(binned == flaggedA->GetNumberOfPoints());
  // ... bit for bit the histogram of the piece alone (its ghost column
  // included, the gradient clamped at the piece's border), range included.
  double rangeAll[2][2];
  g->GetUsedRange(0, rangeAll[0]);
  g->GetUsedRange(1, rangeAll[1]);
  const BruteForce unflagged(flaggedA, extentInWhole, n, rangeAll);
  CheckAgainst(g, unflagged);
  for (int axis = 0; axis < 2; ++axis)
  {
    ETF_CHECK(rangeAll[axis][0] == unflagged.Minimum[axis] && rangeAll[axis][1] == unflagged.Maximum[axis]);
  }
  g->SetGhostPointMask(1000);
  ETF_CHECK(g->GetGhostPointMask() == 255);

  // A piece that owns no point calls both hooks and gets the other piece's histogram.
  vtkNew<RecordingHistogram> recorder;
  recorder->SetInputData(pieceB);
  recorder->SetOwnedExtent(const_cast<int*>(ownedB));
  recorder->UseOwnedExtentOn();
  recorder->SetNumberOfBins(n[0], n[1]);
  recorder->Update();
  vtkNew<AddingHistogram> emptyPiece;
  emptyPiece->Other = recorder;
  emptyPiece->SetInputData(pieceA);
  emptyPiece->SetOwnedExtent(3, 2, 0, 9, 0, 7);
  emptyPiece->UseOwnedExtentOn();
  emptyPiece->SetNumberOfBins(n[0], n[1]);
  emptyPiece->Update();
  ETF_CHECK(emptyPiece->RangeCalls == 1 && emptyPiece->HistogramCalls == 1 && emptyPiece->LocalValid == 0);
  ETF_CHECK(SameOutputs(emptyPiece, recorder));
  // ... and so does an input with an empty extent and no arrays at all.
  vtkNew<vtkImageData> nothing;
  nothing->SetExtent(0, -1, 0, -1, 0, -1);
  emptyPiece->SetInputData(nothing);
  emptyPiece->UseOwnedExtentOff();
  emptyPiece->Update();
  ETF_CHECK(emptyPiece->RangeCalls == 2 && emptyPiece->HistogramCalls == 2 && SameOutputs(emptyPiece, recorder));

  // Serial: an empty owned extent is the empty-extent error; one outside the input is an error.
  vtkNew<vtkETFFeatureHistogram> serial;
  serial->SetInputData(pieceA);
  serial->SetOwnedExtent(3, 2, 0, 9, 0, 7);
  serial->UseOwnedExtentOn();
  ExpectError(serial, "empty extent");
  serial->SetOwnedExtent(0, 7, 0, 9, 0, 7);
  ExpectError(serial, "not inside the input extent");
  serial->UseOwnedExtentOff();
  vtkNew<vtkFloatArray> badGhosts;
  badGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  badGhosts->SetNumberOfTuples(pieceA->GetNumberOfPoints());
  badGhosts->Fill(0.0f);
  auto badA = CopyExtent(whole, extentA);
  badA->GetPointData()->AddArray(badGhosts);
  serial->SetInputData(badA);
  ExpectError(serial, "vtkGhostType");
}
//------------------------------------------------------------------------------
void TestKeptFeatures()
{
  const int d[3] = { 21, 17, 13 };
  const double h[3] = { 1.0, 1.0, 0.5 };
  auto image = MakeVolume(d, h, "v");
  vtkDataArray* values = image->GetPointData()->GetScalars();
  std::mt19937 random(23);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    values->SetComponent(p, 0, p % d[0] < 5 ? 0.0 : static_cast<double>(random() % 200));
  }
  vtkNew<vtkETFFeatureHistogram> kept;
  kept->SetInputData(image);
  ETF_CHECK(!kept->GetKeepFeatures()); // initially off
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures() && kept->GetKeptFeatureBytes() == 0);
  kept->SetKeepFeatures(true);
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures());
  ETF_CHECK(kept->GetKeptFeatureBytes() == 8 * image->GetNumberOfPoints());
  // A fresh filter with kept's settings: the reference for every step.
  // (fresh keeps nothing: the outputs must not depend on KeepFeatures.)
  auto matchesFresh = [&](const char* what) {
    vtkNew<vtkETFFeatureHistogram> fresh;
    fresh->SetInputData(image);
    fresh->SetNumberOfBins(kept->GetNumberOfBins());
    fresh->SetOwnedExtent(kept->GetOwnedExtent());
    fresh->SetUseOwnedExtent(kept->GetUseOwnedExtent());
    for (int a = 0; a < 2; ++a)
    {
      if (!kept->GetAutomaticRange(a))
      {
        fresh->SetRange(a, kept->GetRange(a)[0], kept->GetRange(a)[1]);
      }
    }
    fresh->Update();
    const bool same = SameOutputs(kept, fresh) && fresh->GetNumberOfNonEmptyBins() > 0;
    std::cout << what << ": reused " << kept->GetReusedFeatures() << ", same as a fresh filter " << same << "\n";
    return same;
  };
  kept->SetNumberOfBins(50, 40);
  kept->Update();
  ETF_CHECK(kept->GetReusedFeatures() && matchesFresh("new bins"));
  kept->SetRange(1, 0.0, 30.0);
  kept->Update();
  ETF_CHECK(kept->GetReusedFeatures() && matchesFresh("user range"));
  ETF_CHECK(kept->GetNumberOfOutOfRangeVoxels() > 0);
  values->SetComponent(100, 0, 1000.0);
  values->Modified();
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures() && matchesFresh("edited values"));
  image->SetSpacing(1.0, 2.0, 0.5);
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures() && matchesFresh("new spacing"));
  kept->SetOwnedExtent(2, 18, 0, 16, 1, 11);
  kept->UseOwnedExtentOn();
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures() && matchesFresh("owned extent"));
  const vtkMTimeType generated = kept->GetOutput()->GetUpdateTime();
  kept->Update(); // nothing changed: not executed (an execution would reuse the kept features)
  ETF_CHECK(kept->GetOutput()->GetUpdateTime() == generated && !kept->GetReusedFeatures());
  kept->SetNumberOfBins(64, 64);
  kept->Update();
  ETF_CHECK(kept->GetReusedFeatures() && matchesFresh("owned extent, new bins"));
  kept->ReleaseFeatures();
  ETF_CHECK(kept->GetKeptFeatureBytes() == 0);
  kept->SetNumberOfBins(32, 32);
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures() && matchesFresh("after ReleaseFeatures"));
  kept->SetKeepFeatures(false);
  ETF_CHECK(kept->GetKeptFeatureBytes() == 0);
  kept->SetNumberOfBins(33, 33);
  kept->Update();
  ETF_CHECK(!kept->GetReusedFeatures() && kept->GetKeptFeatureBytes() == 0 && matchesFresh("KeepFeatures off"));
}
} // namespace

int TestETFFeatureHistogram(int, char*[])
{
  TestAgainstBruteForce();
  TestBinLimits();
  TestOutOfMemory();
  TestUnbinnableRanges();
  TestReductionHooks();
  TestPieces();
  TestKeptFeatures();
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestETFFeatureHistogram(argc, argv);
}
