// vtkGMMHistogramFilter on bad input: each case must raise an error (seen by
// an ErrorEvent observer on the filter, and on its executive, so nothing
// prints "ERROR:"), leave both outputs empty and not crash. Two decided,
// non-error cases: a constant volume (one component at the constant) and more
// components than non-empty bins (clamped, with a warning).
#include "vtkGMMHistogramFilter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures;
  }
}

// Counts events and swallows them (an observed error is not printed).
class EventCounter : public vtkCommand
{
public:
  static EventCounter* New() { return new EventCounter; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    ++this->Count;
    if (callData)
    {
      // Keep the text after the "ERROR: In file, line" header: a test that
      // prints "ERROR:" fails under ctest.
      const std::string text = static_cast<const char*>(callData);
      const std::size_t header = text.find('\n');
      this->LastMessage = header == std::string::npos ? text : text.substr(header + 1);
    }
  }
  int Count = 0;
  std::string LastMessage;
};

struct Observed
{
  vtkNew<vtkGMMHistogramFilter> Filter;
  vtkNew<EventCounter> FilterErrors;
  vtkNew<EventCounter> ExecutiveErrors;
  vtkNew<EventCounter> Warnings;

  Observed()
  {
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->FilterErrors);
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Warnings);
    this->Filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->ExecutiveErrors);
  }
  void Reset()
  {
    this->FilterErrors->Count = this->ExecutiveErrors->Count = this->Warnings->Count = 0;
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
    table->GetNumberOfRows() == 0 && table->GetNumberOfColumns() == 0;
}

// One bad case: an error on the filter and the executive, empty outputs.
void ExpectError(vtkImageData* input, const std::string& label, void (*configure)(vtkGMMHistogramFilter*) = nullptr)
{
  Observed o;
  o.Filter->SetInputData(input);
  if (configure)
  {
    configure(o.Filter);
  }
  o.Filter->Update();
  Check(o.FilterErrors->Count >= 1, label + ": vtkErrorMacro on the filter");
  Check(o.ExecutiveErrors->Count >= 1, label + ": the executive reports the failed request");
  Check(OutputsEmpty(o.Filter), label + ": both outputs empty");
  std::cout << label << ": " << o.FilterErrors->LastMessage;
  const int errors = o.FilterErrors->Count;
  Check(o.Filter->InsertComponents(1) == 0 && o.FilterErrors->Count == errors + 1,
    label + ": InsertComponents refuses, with an error, without a histogram");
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
  vtkNew<vtkGMMHistogramFilter> counter;
  vtkNew<EventCounter> swallow;
  counter->AddObserver(vtkCommand::ErrorEvent, swallow);
  counter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, swallow);
  counter->SetInputData(allNaN);
  counter->Update();
  Check(counter->GetNumberOfSkippedVoxels() == 27, "all voxels NaN: all 27 counted as skipped");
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
  Check(o.FilterErrors->Count == 0 && o.ExecutiveErrors->Count == 0, "NaN/Inf voxels: no error");
  Check(o.Filter->GetNumberOfSkippedVoxels() == skipped,
    "NaN/Inf voxels: skipped " + std::to_string(o.Filter->GetNumberOfSkippedVoxels()) + ", expected " +
      std::to_string(skipped));
  vtkDataArray* counts = o.Filter->GetOutput()->GetPointData()->GetScalars();
  double total = 0.0;
  for (vtkIdType b = 0; counts && b < counts->GetNumberOfTuples(); ++b)
  {
    total += counts->GetComponent(b, 0);
  }
  Check(total == d[0] * d[1] * d[2] - skipped, "NaN/Inf voxels: histogram total = valid voxels");
  double range[2];
  o.Filter->GetUsedRange(0, range);
  Check(std::isfinite(range[0]) && std::isfinite(range[1]), "NaN/Inf voxels: finite range");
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
  Check(o.FilterErrors->Count == 0 && o.ExecutiveErrors->Count == 0, "constant volume: no error");
  double r0[2], r1[2];
  o.Filter->GetUsedRange(0, r0);
  o.Filter->GetUsedRange(1, r1);
  Check(r0[0] == 76.5 && r0[1] == 77.5 && r1[0] == -0.5 && r1[1] == 0.5, "constant volume: widened range");
  Check(o.Filter->GetNumberOfNonEmptyBins() == 1, "constant volume: one non-empty bin");
  vtkTable* table = o.Filter->GetTableOutput();
  Check(table->GetNumberOfRows() == 1, "constant volume: one component");
  const double w0 = 1.0 / 256;
  Check(table->GetNumberOfRows() == 1 && std::abs(table->GetValueByName(0, "Mean0").ToDouble() - 77.0) <= w0 &&
      std::abs(table->GetValueByName(0, "Mean1").ToDouble()) <= w0,
    "constant volume: the component sits at (77, 0) within a bin");
  Check(o.Warnings->Count >= 1, "constant volume: k clamped to 1 with a warning");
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
  Check(o.FilterErrors->Count == 0 && o.ExecutiveErrors->Count == 0, "k > bins: no error");
  Check(o.Warnings->Count >= 1, "k > bins: a warning");
  Check(o.Filter->GetNumberOfNonEmptyBins() == 4, "k > bins: 4 non-empty bins");
  Check(o.Filter->GetTableOutput()->GetNumberOfRows() <= 4 && o.Filter->GetTableOutput()->GetNumberOfRows() >= 1,
    "k > bins: at most 4 components");
}
} // namespace

int main(int, char*[])
{
  TestErrors();
  TestNonFiniteVoxelsSkipped();
  TestConstantVolume();
  TestTooManyComponents();
  if (Failures > 0)
  {
    std::cerr << Failures << " check(s) failed\n";
    return 1;
  }
  std::cout << "TestGMMHistogramFilterBadInput passed\n";
  return 0;
}
