// vtkGMMHistogramFilter against references computed here, independently:
// a brute-force histogram (plain loops), an analytic gradient on a linear ramp
// with anisotropic spacing, known clusters, two-field mode, and a locked ETF
// of an input model kept bit-identical through InsertComponents and a
// multi-round update.
#include "vtkGMMHistogramFilter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include "FeatureSpace.h"
#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
bool Near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}

vtkSmartPointer<vtkImageData> MakeImage(int nx, int ny, int nz, const double spacing[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(-3.0, 1.5, 7.0); // the origin must not matter
  return image;
}

vtkSmartPointer<vtkFloatArray> AddArray(vtkImageData* image, const char* name, int components)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(array);
  return array;
}

// Reference gradient magnitude, written out by hand: clamped neighbours, / (2h).
double ReferenceGradientMagnitude(vtkDataArray* a, const int d[3], const double h[3], int i, int j, int k)
{
  auto v = [&](int x, int y, int z) { return a->GetComponent(x + d[0] * (y + d[1] * z), 0); };
  const double gx = (v(std::min(i + 1, d[0] - 1), j, k) - v(std::max(i - 1, 0), j, k)) / (2.0 * h[0]);
  const double gy = (v(i, std::min(j + 1, d[1] - 1), k) - v(i, std::max(j - 1, 0), k)) / (2.0 * h[1]);
  const double gz = (v(i, j, std::min(k + 1, d[2] - 1)) - v(i, j, std::max(k - 1, 0))) / (2.0 * h[2]);
  return std::sqrt(gx * gx + gy * gy + gz * gz);
}

// Brute-force 2D histogram of feature pairs over the data range.
std::vector<long> BruteForceHistogram(const std::vector<double>& f0, const std::vector<double>& f1, int n0,
  int n1, double range[2][2])
{
  const std::vector<double>* f[2] = { &f0, &f1 };
  for (int a = 0; a < 2; ++a)
  {
    range[a][0] = *std::min_element(f[a]->begin(), f[a]->end());
    range[a][1] = *std::max_element(f[a]->begin(), f[a]->end());
  }
  const int n[2] = { n0, n1 };
  std::vector<long> counts(static_cast<size_t>(n0) * n1, 0);
  for (size_t v = 0; v < f0.size(); ++v)
  {
    int b[2];
    for (int a = 0; a < 2; ++a)
    {
      const double x = (*f[a])[v];
      b[a] = static_cast<int>(std::floor((x - range[a][0]) * (n[a] / (range[a][1] - range[a][0]))));
      b[a] = std::min(b[a], n[a] - 1);
    }
    ++counts[b[0] + static_cast<size_t>(n0) * b[1]];
  }
  return counts;
}

void CompareCounts(vtkImageData* histogram, const std::vector<long>& reference, int n0, int n1,
  double range[2][2], long voxels)
{
  int dims[3];
  histogram->GetDimensions(dims);
  ETF_CHECK(dims[0] == n0 && dims[1] == n1 && dims[2] == 1);
  vtkDataArray* counts = histogram->GetPointData()->GetArray("Count");
  ETF_CHECK(counts != nullptr && histogram->GetPointData()->GetScalars() == counts);
  if (!counts || counts->GetNumberOfTuples() != static_cast<vtkIdType>(reference.size()))
  {
    ETF_CHECK(counts && counts->GetNumberOfTuples() == static_cast<vtkIdType>(reference.size()));
    return;
  }
  double total = 0.0;
  int wrong = 0;
  for (size_t b = 0; b < reference.size(); ++b)
  {
    total += counts->GetComponent(static_cast<vtkIdType>(b), 0);
    wrong += counts->GetComponent(static_cast<vtkIdType>(b), 0) != static_cast<double>(reference[b]);
  }
  ETF_CHECK(total == static_cast<double>(voxels));
  if (wrong != 0)
  {
    std::cerr << wrong << " bins differ from the brute-force histogram\n";
  }
  ETF_CHECK(wrong == 0);
  double origin[3], spacing[3];
  histogram->GetOrigin(origin);
  histogram->GetSpacing(spacing);
  for (int a = 0; a < 2; ++a)
  {
    const double w = (range[a][1] - range[a][0]) / (a == 0 ? n0 : n1);
    ETF_CHECK_NEAR(spacing[a], w, 1e-12 * std::max(1.0, w));
    ETF_CHECK_NEAR(origin[a], range[a][0] + 0.5 * w, 1e-12 * std::max(1.0, std::abs(range[a][0]) + w));
  }
}

void CompareHistogram(vtkImageData* histogram, const std::vector<long>& reference, int n0, int n1,
  double range[2][2], long voxels, const std::string& label)
{
  const int failures = etf_test::FailureCount();
  CompareCounts(histogram, reference, n0, n1, range, voxels);
  if (etf_test::FailureCount() != failures)
  {
    std::cerr << "  (comparing the histogram: " << label << ")\n";
  }
}

//------------------------------------------------------------------------------
void TestBruteForceHistogram()
{
  const double spacing[3] = { 1.0, 0.5, 2.0 };
  const int d[3] = { 9, 7, 6 };
  auto image = MakeImage(d[0], d[1], d[2], spacing);
  auto values = AddArray(image, "density", 1);
  image->GetPointData()->SetScalars(values);
  std::mt19937 random(7);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    values->SetValue(p, static_cast<float>(random() % 10));
  }
  std::vector<double> f0, f1;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        f0.push_back(values->GetValue(i + d[0] * (j + d[1] * k)));
        f1.push_back(ReferenceGradientMagnitude(values, d, spacing, i, j, k));
      }
  const int n0 = 10, n1 = 13;
  double range[2][2];
  const std::vector<long> reference = BruteForceHistogram(f0, f1, n0, n1, range);

  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->SetNumberOfBins(n0, n1);
  filter->SetMaximumNumberOfComponents(3);
  filter->Update();
  CompareHistogram(filter->GetOutput(), reference, n0, n1, range, static_cast<long>(f0.size()), "brute force");
  ETF_CHECK(filter->GetNumberOfSkippedVoxels() == 0);
  long nonEmpty = 0;
  for (long c : reference)
  {
    nonEmpty += c > 0;
  }
  ETF_CHECK(filter->GetNumberOfNonEmptyBins() == nonEmpty);

  // A user range on axis 0 that leaves voxels out: they are counted, not binned.
  filter->SetRange(0, 2.0, 7.0);
  filter->Update();
  long outside = 0;
  for (double v : f0)
  {
    outside += (v < 2.0 || v > 7.0);
  }
  ETF_CHECK(filter->GetNumberOfOutOfRangeVoxels() == outside);
  double used[2];
  filter->GetUsedRange(0, used);
  ETF_CHECK(used[0] == 2.0 && used[1] == 7.0);
}

//------------------------------------------------------------------------------
// v = 0.5 i + 6 j + 0.5 k with spacing (0.5, 2, 0.25) is the world-space ramp
// x + 3y + 2z: interior |g| = sqrt(14); on a border along an axis the
// derivative halves ((v[i+1]-v[i])/(2h)).
void TestGradientDefinitionOnRamp()
{
  const double spacing[3] = { 0.5, 2.0, 0.25 };
  const double slope[3] = { 1.0, 3.0, 2.0 };
  const int d[3] = { 8, 6, 7 };
  auto image = MakeImage(d[0], d[1], d[2], spacing);
  auto values = AddArray(image, "ramp", 1);
  image->GetPointData()->SetScalars(values);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const double x = i * spacing[0], y = j * spacing[1], z = k * spacing[2];
        values->SetValue(i + d[0] * (j + d[1] * k), static_cast<float>(slope[0] * x + slope[1] * y + slope[2] * z));
      }

  // The header's definition itself, at every voxel, against the analytic value.
  double factors[3];
  etf::CentralDifferenceFactors(spacing, factors);
  const float* base = values->GetPointer(0);
  const std::int64_t strides[3] = { 1, d[0], static_cast<std::int64_t>(d[0]) * d[1] };
  int wrong = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const int index[3] = { i, j, k };
        double expected = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          const bool border = index[a] == 0 || index[a] == d[a] - 1;
          const double g = border ? 0.5 * slope[a] : slope[a];
          expected += g * g;
        }
        expected = std::sqrt(expected);
        double value, magnitude, g[3];
        const bool valid = etf::ValueAndGradientMagnitude(base, strides, d, factors, i, j, k, value, magnitude);
        auto at = [&](int x, int y, int z) { return static_cast<double>(base[x + d[0] * (y + d[1] * z)]); };
        etf::ClampedCentralGradient(at, d, factors, i, j, k, g);
        wrong += !valid || magnitude != expected ||
          etf::GradientMagnitude(g[0], g[1], g[2]) != magnitude;
      }
  if (wrong != 0)
  {
    std::cerr << wrong << " voxels differ from the analytic gradient magnitude\n";
  }
  ETF_CHECK(wrong == 0);

  // Through the filter: the interior voxels fall in the bin of sqrt(14).
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->SetNumberOfBins(1, 4000);
  filter->SetRange(1, 0.0, 4.0);
  filter->SetMaximumNumberOfComponents(2);
  filter->Update();
  vtkDataArray* counts = filter->GetOutput()->GetPointData()->GetScalars();
  const int interiorBin = static_cast<int>(std::sqrt(14.0) / 4.0 * 4000);
  const double interior = (d[0] - 2) * (d[1] - 2) * (d[2] - 2);
  ETF_CHECK(counts && counts->GetComponent(interiorBin, 0) == interior);
  // All eight corners: sqrt(0.25 + 2.25 + 1) = sqrt(3.5).
  const int cornerBin = static_cast<int>(std::sqrt(3.5) / 4.0 * 4000);
  ETF_CHECK(counts && counts->GetComponent(cornerBin, 0) == 8.0);
}

//------------------------------------------------------------------------------
// Three slabs of constant material plus noise: features cluster at
// (c, small gradient) for c in {20, 100, 180}; the two interfaces have large
// gradients.
vtkSmartPointer<vtkImageData> MakeThreeMaterialVolume()
{
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const int d[3] = { 40, 40, 48 };
  auto image = MakeImage(d[0], d[1], d[2], spacing);
  auto values = AddArray(image, "density", 1);
  image->GetPointData()->SetScalars(values);
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0.0, 2.0);
  const double materials[3] = { 20.0, 100.0, 180.0 };
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        values->SetValue(i + d[0] * (j + d[1] * k), static_cast<float>(materials[k / 16] + noise(random)));
      }
  return image;
}

// The table: documented columns, one row per ETF equal to it, weights sum to 1.
void CheckTableRows(vtkGMMHistogramFilter* filter)
{
  vtkTable* table = filter->GetTableOutput();
  vtkEllipsoidalGaussianTransferFunction* tf = filter->GetTransferFunction();
  const char* names[6] = { "Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11" };
  for (const char* name : names)
  {
    ETF_CHECK(table->GetColumnByName(name) != nullptr);
  }
  ETF_CHECK(table->GetNumberOfColumns() == 7);
  ETF_CHECK(table->GetNumberOfRows() == tf->GetNumberOfFunctions());
  // Every voxel is owned by exactly one component.
  double owned = 0.0;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    const double f = table->GetValueByName(r, "VoxelFraction").ToDouble();
    ETF_CHECK(f >= 0.0 && f <= 1.0);
    owned += f;
  }
  ETF_CHECK_NEAR(owned, 1.0, 1e-9);
  double weights = 0.0;
  for (vtkIdType r = 0; r < table->GetNumberOfRows() && r < tf->GetNumberOfFunctions(); ++r)
  {
    weights += table->GetValueByName(r, "Weight").ToDouble();
    double c[2], s[3];
    tf->GetCenter(static_cast<int>(r), c);
    tf->GetCovariance(static_cast<int>(r), s);
    const double row[5] = { c[0], c[1], s[0], s[1], s[2] };
    for (int col = 0; col < 5; ++col)
    {
      ETF_CHECK(row[col] == table->GetValueByName(r, names[col + 1]).ToDouble());
    }
  }
  ETF_CHECK_NEAR(weights, 1.0, 1e-9);
}

void CheckTable(vtkGMMHistogramFilter* filter, const std::string& label)
{
  const int failures = etf_test::FailureCount();
  CheckTableRows(filter);
  if (etf_test::FailureCount() != failures)
  {
    std::cerr << "  (checking the component table: " << label << ")\n";
  }
}

void TestKnownClusters()
{
  auto image = MakeThreeMaterialVolume();
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->SetMaximumNumberOfComponents(6);
  filter->Update();
  CheckTable(filter, "clusters");
  vtkTable* table = filter->GetTableOutput();
  ETF_CHECK(table->GetNumberOfRows() >= 3);
  // Interior voxels of a slab: noise gradient, mean |g| about 2 * 1.6 = 3.2.
  const double materials[3] = { 20.0, 100.0, 180.0 };
  for (double m : materials)
  {
    bool found = false;
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      found = found ||
        (Near(table->GetValueByName(r, "Mean0").ToDouble(), m, 3.0) &&
          table->GetValueByName(r, "Mean1").ToDouble() < 6.0 &&
          table->GetValueByName(r, "Weight").ToDouble() > 0.15);
    }
    ETF_CHECK(found);
  }
}

//------------------------------------------------------------------------------
void TestTwoFields()
{
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const int d[3] = { 7, 6, 5 };
  auto image = MakeImage(d[0], d[1], d[2], spacing);
  auto a = AddArray(image, "a", 1);
  auto b = AddArray(image, "b", 3);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<double> fa, fmag, fcomp;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    a->SetValue(p, static_cast<float>(u(random)));
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const float v = static_cast<float>(u(random));
      b->SetComponent(p, c, v);
      sum += static_cast<double>(v) * v;
    }
    fa.push_back(a->GetValue(p));
    fmag.push_back(std::sqrt(sum));
    fcomp.push_back(b->GetComponent(p, 1));
  }
  const int n0 = 8, n1 = 9;
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->SetFeatureModeToTwoFields();
  filter->SetFeatureArray(0, "a", 0);
  filter->SetFeatureArray(1, "b", -1);
  filter->SetNumberOfBins(n0, n1);
  filter->SetMaximumNumberOfComponents(2);
  filter->Update();
  double range[2][2];
  std::vector<long> reference = BruteForceHistogram(fa, fmag, n0, n1, range);
  CompareHistogram(filter->GetOutput(), reference, n0, n1, range, static_cast<long>(fa.size()), "two fields, magnitude");
  CheckTable(filter, "two fields");

  filter->SetFeatureArray(1, "b", 1);
  filter->Update();
  reference = BruteForceHistogram(fa, fcomp, n0, n1, range);
  CompareHistogram(filter->GetOutput(), reference, n0, n1, range, static_cast<long>(fa.size()), "two fields, component");
}

//------------------------------------------------------------------------------
// The stored values of ETF j (a slice of the shared set snapshot).
std::vector<double> FunctionSnapshot(vtkEllipsoidalGaussianTransferFunction* tf, int j)
{
  const std::vector<double> all = Snapshot(tf);
  const std::size_t per = all.size() / std::max(1, tf->GetNumberOfFunctions());
  return std::vector<double>(all.begin() + j * per, all.begin() + (j + 1) * per);
}

// Index of the locked ETF bit-identical to s (colour, opacity, weight
// included), or -1.
int FindLocked(vtkEllipsoidalGaussianTransferFunction* tf, const std::vector<double>& s)
{
  for (int j = 0; j < tf->GetNumberOfFunctions(); ++j)
  {
    if (tf->GetLocked(j) && BitwiseEqual(FunctionSnapshot(tf, j), s))
    {
      return j;
    }
  }
  return -1;
}

// The fit's output belongs to the pipeline: the user edits a copy, locks the
// edited ETF and gives the copy back as the input model (issue 6 point 3).
void TestLockedThroughInsertion()
{
  auto image = MakeThreeMaterialVolume();
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->SetComponentCountCriterionToFixed();
  filter->SetMaximumNumberOfComponents(2);
  filter->Update();
  ETF_CHECK(filter->GetTransferFunction()->GetNumberOfFunctions() == 2);
  vtkNew<vtkEllipsoidalGaussianTransferFunction> model;
  model->DeepCopy(filter->GetTransferFunction());
  if (model->GetNumberOfFunctions() < 1)
  {
    return;
  }
  model->Translate(0, 1.25, 0.5);
  model->SetColor(0, 0.1, 0.2, 0.3);
  model->SetPeakOpacity(0, 0.42);
  model->SetLocked(0, true);
  const std::vector<double> locked = FunctionSnapshot(model, 0);
  const std::vector<double> modelBefore = Snapshot(model);
  filter->SetInputModel(model);
  const vtkMTimeType histogramTime = filter->GetOutput()->GetPointData()->GetScalars()->GetMTime();

  const int inserted = filter->InsertComponents(2);
  vtkEllipsoidalGaussianTransferFunction* tf = filter->GetTransferFunction();
  ETF_CHECK(inserted == 2);
  ETF_CHECK(tf->GetNumberOfFunctions() == 4);
  ETF_CHECK(FindLocked(tf, locked) >= 0);
  ETF_CHECK(BitwiseEqual(Snapshot(model), modelBefore)); // an input: never written
  // A fit-only change: the histogram was not recomputed (the same Count array).
  ETF_CHECK(filter->GetOutput()->GetPointData()->GetScalars()->GetMTime() == histogramTime);
  CheckTable(filter, "after InsertComponents");

  // Multi-round growth by the criterion from the edited model keeps the lock.
  filter->SetNumberOfComponentsToInsert(0);
  filter->SetMaximumNumberOfComponents(5);
  filter->Update();
  ETF_CHECK(tf->GetNumberOfFunctions() == 5);
  ETF_CHECK(FindLocked(tf, locked) >= 0);
  CheckTable(filter, "multi-round");

  // One-round starts again from scratch: the model is ignored.
  filter->SetFittingModeToOneRound();
  filter->SetMaximumNumberOfComponents(3);
  filter->Update();
  ETF_CHECK(tf->GetNumberOfFunctions() == 3 && FindLocked(tf, locked) < 0);
}
} // namespace

int TestGMMHistogramFilter(int, char*[])
{
  TestBruteForceHistogram();
  TestGradientDefinitionOnRamp();
  TestKnownClusters();
  TestTwoFields();
  TestLockedThroughInsertion();
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestGMMHistogramFilter(argc, argv);
}
