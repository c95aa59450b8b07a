// vtkGMMHistogramFilter on bad input: each case must raise an error (seen by
// an ErrorEvent observer on the filter, and on its executive, so nothing
// prints "ERR|"), leave every output empty and not crash. Two decided,
// non-error cases: a constant volume (one component at the constant) and more
// components than non-empty bins (clamped, with a warning).
//
// Issue 8, through the filter users apply (each failed on the old filter):
// item 2, SetNumberOfBins(100000, 100000) aborted with std::bad_alloc; item
// 5, a gradient overflowing to inf (spacing 1e-300) or values of +-1e308
// fitted 0 components and only warned, SetRange(0, -1e308, 1e308) was
// accepted; item 11, SetMaximumNumberOfComponents(0) and (100) were clamped
// silently (to 1 and 64).
#include "vtkGMMHistogramFilter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <string>

namespace
{
struct Observed
{
  vtkNew<vtkGMMHistogramFilter> Filter;
  vtkNew<etf_test::MessageObserver> Messages;
  vtkNew<etf_test::MessageObserver> Executive;

  Observed()
  {
    this->Messages->Observe(this->Filter);
    this->Executive->Observe(this->Filter->GetExecutive());
  }
  // The text of the last message, without the "ERROR: In file, line" header.
  std::string Last() const
  {
    const std::string& text = this->Messages->GetLast();
    const std::size_t header = text.find("): ");
    return header == std::string::npos ? text : text.substr(header + 3);
  }
};

vtkSmartPointer<vtkImageData> MakeFloatVolume(int nx, int ny, int nz, float value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("density");
  scalars->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    scalars->SetValue(p, value + static_cast<float>(p % 7));
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

bool OutputsEmpty(vtkGMMHistogramFilter* filter)
{
  vtkImageData* image = filter->GetOutput();
  vtkTable* table = filter->GetTableOutput();
  return image->GetNumberOfPoints() == 0 && image->GetPointData()->GetNumberOfArrays() == 0 &&
    table->GetNumberOfRows() == 0 && table->GetNumberOfColumns() == 0 &&
    filter->GetTransferFunction()->GetNumberOfFunctions() == 0;
}

// One bad case: an error on the filter and the executive, empty outputs;
// text must be in the message. InsertComponents re-executes and fails again.
void ExpectError(vtkImageData* input, const std::string& label,
  const std::function<void(vtkGMMHistogramFilter*)>& configure = nullptr, const char* text = "")
{
  Observed o;
  o.Filter->SetInputData(input);
  if (configure)
  {
    configure(o.Filter);
  }
  o.Filter->Update();
  ETF_CHECK(o.Messages->GetErrors() >= 1);
  ETF_CHECK(o.Executive->GetErrors() >= 1);
  ETF_CHECK(OutputsEmpty(o.Filter));
  ETF_CHECK(o.Messages->LastContains(text));
  std::cout << label << ": " << o.Last();
  const int errors = o.Messages->GetErrors();
  ETF_CHECK(o.Filter->InsertComponents(1) == 0 && o.Messages->GetErrors() == errors + 1);
  ETF_CHECK(OutputsEmpty(o.Filter));
}

void SelectMissingArray(vtkGMMHistogramFilter* f)
{
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "no-such-array");
}

void SelectMissingFeatureArray(vtkGMMHistogramFilter* f)
{
  f->SetFeatureModeToTwoFields();
  f->SetFeatureArray(0, "density", 0);
  f->SetFeatureArray(1, "velocity", -1);
}

void SelectBadComponent(vtkGMMHistogramFilter* f)
{
  f->SetValueComponent(3);
}

//------------------------------------------------------------------------------
void TestErrors()
{
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(4, 4, 4);
  ExpectError(noScalars, "no scalars");

  ExpectError(MakeFloatVolume(4, 4, 4, 1.0f), "wrong array name", SelectMissingArray);
  ExpectError(MakeFloatVolume(4, 4, 4, 1.0f), "wrong feature array name", SelectMissingFeatureArray);
  ExpectError(MakeFloatVolume(4, 4, 4, 1.0f), "component out of range", SelectBadComponent);

  vtkNew<vtkImageData> empty;
  empty->SetExtent(0, -1, 0, -1, 0, -1);
  ExpectError(empty, "empty extent");

  ExpectError(MakeFloatVolume(1, 1, 1, 5.0f), "1-voxel image");

  auto allNaN = MakeFloatVolume(3, 3, 3, std::numeric_limits<float>::quiet_NaN());
  ExpectError(allNaN, "all voxels NaN");
  Observed counter;
  counter.Filter->SetInputData(allNaN);
  counter.Filter->Update();
  ETF_CHECK(counter.Messages->GetErrors() == 1);
  ETF_CHECK(counter.Filter->GetNumberOfSkippedVoxels() == 27);
}

// NaN and Inf voxels are skipped, and so is every voxel whose gradient reads one.
void TestNonFiniteVoxelsSkipped()
{
  const int d[3] = { 6, 5, 4 };
  auto image = MakeFloatVolume(d[0], d[1], d[2], 10.0f);
  auto* scalars = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int bad[2][3] = { { 2, 2, 1 }, { 0, 0, 3 } }; // interior NaN, corner +Inf
  scalars->SetValue(bad[0][0] + d[0] * (bad[0][1] + d[1] * bad[0][2]), std::numeric_limits<float>::quiet_NaN());
  scalars->SetValue(bad[1][0] + d[0] * (bad[1][1] + d[1] * bad[1][2]), std::numeric_limits<float>::infinity());
  // Expected: the voxel itself and its in-extent 6-neighbours, for each.
  long skipped = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        bool touches = false;
        for (const auto& b : bad)
        {
          const int manhattan = std::abs(i - b[0]) + std::abs(j - b[1]) + std::abs(k - b[2]);
          touches = touches || manhattan <= 1;
        }
        skipped += touches;
      }
  Observed o;
  o.Filter->SetInputData(image);
  o.Filter->SetMaximumNumberOfComponents(2);
  o.Filter->Update();
  ETF_CHECK(o.Messages->GetErrors() == 0 && o.Executive->GetErrors() == 0);
  ETF_CHECK(o.Filter->GetNumberOfSkippedVoxels() == skipped);
  vtkDataArray* counts = o.Filter->GetOutput()->GetPointData()->GetScalars();
  double total = 0.0;
  for (vtkIdType b = 0; counts && b < counts->GetNumberOfTuples(); ++b)
  {
    total += counts->GetComponent(b, 0);
  }
  ETF_CHECK(total == d[0] * d[1] * d[2] - skipped);
  double range[2];
  o.Filter->GetUsedRange(0, range);
  ETF_CHECK(std::isfinite(range[0]) && std::isfinite(range[1]));
}

// Decided: not an error. The degenerate axes are widened to [v-0.5, v+0.5];
// the mixture is one component at (v, 0).
void TestConstantVolume()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(5, 4, 3);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfTuples(image->GetNumberOfPoints());
  scalars->Fill(77);
  image->GetPointData()->SetScalars(scalars);
  Observed o;
  o.Filter->SetInputData(image);
  o.Filter->Update();
  ETF_CHECK(o.Messages->GetErrors() == 0 && o.Executive->GetErrors() == 0);
  double r0[2], r1[2];
  o.Filter->GetUsedRange(0, r0);
  o.Filter->GetUsedRange(1, r1);
  ETF_CHECK(r0[0] == 76.5 && r0[1] == 77.5 && r1[0] == -0.5 && r1[1] == 0.5);
  ETF_CHECK(o.Filter->GetNumberOfNonEmptyBins() == 1);
  vtkTable* table = o.Filter->GetTableOutput();
  ETF_CHECK(table->GetNumberOfRows() == 1);
  const double w0 = 1.0 / 256;
  ETF_CHECK(table->GetNumberOfRows() == 1 && std::abs(table->GetValueByName(0, "Mean0").ToDouble() - 77.0) <= w0 && std::abs(table->GetValueByName(0, "Mean1").ToDouble()) <= w0);
  ETF_CHECK(o.Messages->GetWarnings() >= 1);
}

// Decided: k above the number of non-empty bins is clamped, with a warning.
void TestTooManyComponents()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 1, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfTuples(4);
  const float v[4] = { 0.f, 0.f, 10.f, 10.f }; // features (0,0) (0,5) (10,5) (10,0)
  for (int i = 0; i < 4; ++i)
  {
    scalars->SetValue(i, v[i]);
  }
  image->GetPointData()->SetScalars(scalars);
  Observed o;
  o.Filter->SetInputData(image);
  o.Filter->SetComponentCountCriterionToFixed();
  o.Filter->SetMaximumNumberOfComponents(10);
  o.Filter->Update();
  ETF_CHECK(o.Messages->GetErrors() == 0 && o.Executive->GetErrors() == 0);
  ETF_CHECK(o.Messages->GetWarnings() >= 1);
  ETF_CHECK(o.Filter->GetNumberOfNonEmptyBins() == 4);
  ETF_CHECK(o.Filter->GetTableOutput()->GetNumberOfRows() <= 4 && o.Filter->GetTableOutput()->GetNumberOfRows() >= 1);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> MakeDoubleVolume(const double spacing[3], double (*value)(vtkIdType))
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 3);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    scalars->SetValue(p, value(p));
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// Issue 8 items 2 and 5: limits and unbinnable ranges are errors, no abort.
void TestHistogramLimits()
{
  ExpectError(MakeFloatVolume(4, 4, 4, 1.0f), "100000 x 100000 bins",
    [](vtkGMMHistogramFilter* f) { f->SetNumberOfBins(100000, 100000); }, "65536");
  ExpectError(MakeFloatVolume(4, 4, 4, 1.0f), "2049 x 2048 bins",
    [](vtkGMMHistogramFilter* f) { f->SetNumberOfBins(2049, 2048); }, "4194304");
  const double tiny[3] = { 1e-300, 1e-300, 1e-300 };
  ExpectError(MakeDoubleVolume(tiny, [](vtkIdType p) { return p == 27 ? 1.0 : 0.0; }), "gradient overflowing to inf",
    nullptr, "[0, inf]");
  const double unit[3] = { 1.0, 1.0, 1.0 };
  ExpectError(MakeDoubleVolume(unit, [](vtkIdType p) { return p % 2 ? 1e308 : -1e308; }), "values of +-1e308",
    nullptr, "overflows");

  Observed o;
  o.Filter->SetRange(0, -1e308, 1e308);
  ETF_CHECK(o.Messages->GetErrors() == 1 && o.Messages->LastContains("finite width"));
  ETF_CHECK(o.Filter->GetAutomaticRange(0));
  o.Filter->SetRange(3, 0.0, 1.0);
  ETF_CHECK(o.Messages->GetErrors() == 2 && o.Messages->LastContains("axis"));
}

// Issue 8 item 11: the number of components is checked, not clamped.
void TestComponentCounts()
{
  Observed o;
  ETF_CHECK(vtkGMMHistogramFilter::GetComponentLimit() == 64);
  for (int k : { 0, -3, 65, 100 })
  {
    o.Filter->SetMaximumNumberOfComponents(k);
  }
  ETF_CHECK(o.Messages->GetErrors() == 4 && o.Messages->LastContains("1..64"));
  ETF_CHECK(o.Filter->GetMaximumNumberOfComponents() == 6);
  o.Filter->SetMaximumNumberOfComponents(64);
  ETF_CHECK(o.Filter->GetMaximumNumberOfComponents() == 64 && o.Messages->GetErrors() == 4);
  o.Filter->SetNumberOfComponentsToInsert(65);
  o.Filter->SetNumberOfComponentsToInsert(-1);
  ETF_CHECK(o.Messages->GetErrors() == 6 && o.Filter->GetNumberOfComponentsToInsert() == 0);
  ETF_CHECK(o.Filter->InsertComponents(0) == 0 && o.Messages->GetErrors() == 7);
  o.Filter->SetComponentCountCriterion(7);
  o.Filter->SetFittingMode(-1);
  o.Filter->SetFeatureMode(2);
  ETF_CHECK(o.Messages->GetErrors() == 10);
  ETF_CHECK(o.Filter->GetComponentCountCriterion() == vtkGMMHistogramFilter::LIKELIHOOD_GAIN);
  ETF_CHECK(o.Filter->GetFittingMode() == vtkGMMHistogramFilter::ONE_ROUND);
  ETF_CHECK(o.Filter->GetFeatureMode() == vtkGMMHistogramFilter::VALUE_GRADIENT_MAGNITUDE);
}

// An input model from another feature space would be read as this one's.
void TestIncompatibleModel()
{
  vtkNew<vtkEllipsoidalGaussianTransferFunction> model;
  const double center[2] = { 1.0, 2.0 }, covariance[3] = { 1.0, 0.0, 1.0 }, color[3] = { 1.0, 0.0, 0.0 };
  model->AddFunction(center, covariance, 0.5, color);
  model->GetFeatureSpace()->SetModeToTwoFields();
  model->GetFeatureSpace()->SetArrayName(0, "density");
  model->GetFeatureSpace()->SetArrayName(1, "velocity");
  ExpectError(MakeFloatVolume(4, 4, 4, 1.0f), "model from another feature space",
    [&model](vtkGMMHistogramFilter* f) {
      f->SetInputModel(model);
      f->SetFittingModeToMultiRound();
    },
    "feature space");
}
} // namespace

int main(int, char*[])
{
  TestErrors();
  TestHistogramLimits();
  TestComponentCounts();
  TestIncompatibleModel();
  TestNonFiniteVoxelsSkipped();
  TestConstantVolume();
  TestTooManyComponents();
  return ETF_TEST_RESULT();
}
