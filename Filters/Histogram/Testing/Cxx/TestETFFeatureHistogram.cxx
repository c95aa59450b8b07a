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
//   called between the range and the count steps, with this piece's data.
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

#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include <algorithm>
#include <cmath>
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
} // namespace

int TestETFFeatureHistogram(int, char*[])
{
  TestAgainstBruteForce();
  TestBinLimits();
  TestOutOfMemory();
  TestUnbinnableRanges();
  TestReductionHooks();
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestETFFeatureHistogram(argc, argv);
}
