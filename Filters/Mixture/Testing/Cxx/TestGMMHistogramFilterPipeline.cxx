// vtkGMMHistogramFilter on the pipeline (issue 6 points 3 and 4):
// - the ETF set is output port 2 (GetTransferFunction() returns it), carries
//   the feature space with the arrays named, and the component table says
//   what produced it (field data);
// - an edited, locked set goes back in as the input model (port 1): after
//   RemoveFunction twice on the model, Update() alone refits (the old filter
//   owned its set as input and output and did nothing until Modified());
//   outputs change only in RequestData, the model is never written;
// - locked edits in the model survive a change of NumberOfBins (the old
//   one-round filter silently reset the user's colours); in ONE_ROUND the
//   output is regenerated, as any VTK output is;
// - InsertComponents and NumberOfComponentsToInsert go through RequestData,
//   and a fit-only change does not recompute the histogram;
// - two fits chained through port 2 -> port 1 update together.
#include "vtkGMMHistogramFilter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include <random>
#include <string>
#include <vector>

namespace
{
// Three noisy slabs: clusters at values 20, 100, 180 and two boundaries.
vtkSmartPointer<vtkImageData> MakeVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(24, 24, 36);
  vtkNew<vtkFloatArray> values;
  values->SetName("density");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    const int k = static_cast<int>(p / (24 * 24));
    values->SetValue(p, static_cast<float>(20.0 + 80.0 * (k / 12) + noise(random)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// Counts executions (EndEvent fires once per RequestData).
struct ExecutionCounter
{
  int Count = 0;
  void Observe(vtkGMMHistogramFilter* filter)
  {
    filter->AddObserver(vtkCommand::EndEvent, this, &ExecutionCounter::Executed);
  }
  void Executed() { ++this->Count; }
};

std::string FieldString(vtkTable* table, const char* name, int index = 0)
{
  auto* array = vtkStringArray::SafeDownCast(table->GetFieldData()->GetAbstractArray(name));
  return array && index < array->GetNumberOfValues() ? array->GetValue(index) : std::string("(missing)");
}

double FieldDouble(vtkTable* table, const char* name, int index = 0)
{
  vtkDataArray* array = table->GetFieldData()->GetArray(name);
  return array && index < array->GetNumberOfTuples() ? array->GetComponent(index, 0) : -12345.0;
}

// The stored values of ETF j (a slice of the shared set snapshot).
std::vector<double> FunctionSnapshot(vtkEllipsoidalGaussianTransferFunction* tf, int j)
{
  const std::vector<double> all = Snapshot(tf);
  const std::size_t per = all.size() / std::max(1, tf->GetNumberOfFunctions());
  return std::vector<double>(all.begin() + j * per, all.begin() + (j + 1) * per);
}

bool Contains(vtkEllipsoidalGaussianTransferFunction* tf, const std::vector<double>& etf)
{
  for (int j = 0; j < tf->GetNumberOfFunctions(); ++j)
  {
    if (BitwiseEqual(FunctionSnapshot(tf, j), etf))
    {
      return true;
    }
  }
  return false;
}

// A model: a fixed-k fit copied out of the pipeline, ETF 0 edited and locked.
vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> LockedModel(vtkImageData* image, int k)
{
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputData(image);
  fit->SetComponentCountCriterionToFixed();
  fit->SetMaximumNumberOfComponents(k);
  fit->Update();
  auto model = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  model->DeepCopy(fit->GetTransferFunction());
  model->Translate(0, 0.75, 0.25);
  model->SetColor(0, 0.1, 0.2, 0.3);
  model->SetPeakOpacity(0, 0.42);
  model->SetLocked(0, true);
  return model;
}

//------------------------------------------------------------------------------
void TestOutputsOnPorts()
{
  auto image = MakeVolume();
  vtkNew<vtkGMMHistogramFilter> fit;
  ETF_CHECK(fit->GetNumberOfInputPorts() == 2 && fit->GetNumberOfOutputPorts() == 3);
  fit->SetInputData(image);
  fit->SetMaximumNumberOfComponents(4);
  fit->Update();
  vtkEllipsoidalGaussianTransferFunction* set = fit->GetTransferFunction();
  ETF_CHECK(set != nullptr && set == fit->GetOutputDataObject(vtkGMMHistogramFilter::OUTPUT_MODEL));
  ETF_CHECK(fit->GetTableOutput() == fit->GetOutputDataObject(vtkGMMHistogramFilter::OUTPUT_COMPONENTS));
  ETF_CHECK(set && set->GetNumberOfFunctions() == fit->GetTableOutput()->GetNumberOfRows() &&
    set->GetNumberOfFunctions() >= 3);
  ETF_CHECK(set && !set->CanUndo()); // a fresh output, not a history of edits

  // The set's feature space: the filter's, with the array read named.
  vtkETFFeatureSpace* space = set->GetFeatureSpace();
  ETF_CHECK(space->GetMode() == vtkETFFeatureSpace::VALUE_GRADIENT_MAGNITUDE);
  ETF_CHECK(std::string(space->GetArrayName(0)) == "density");
  ETF_CHECK(space->GetAxisLabel(0) == "value (density)");
  ETF_CHECK(space->GetAxisLabel(1) == "gradient magnitude (per world unit)");
  ETF_CHECK(space->IsCompatible(fit->GetFeatureSpace()));

  // The table says what produced it.
  vtkTable* table = fit->GetTableOutput();
  ETF_CHECK(table->GetNumberOfColumns() == 7);
  ETF_CHECK(table->GetColumnByName("VoxelFraction") != nullptr);
  ETF_CHECK(FieldString(table, "FeatureSpace") == space->Describe());
  ETF_CHECK(FieldString(table, "FeatureMode") == "ValueGradientMagnitude");
  ETF_CHECK(FieldString(table, "FeatureArrays", 0) == "density");
  ETF_CHECK(FieldString(table, "AxisLabels", 1) == "gradient magnitude (per world unit)");
  ETF_CHECK(FieldString(table, "Weighting") == "LogVoxelCount");
  fit->SetBinWeightingToCounts();
  fit->Update();
  ETF_CHECK(FieldString(fit->GetTableOutput(), "Weighting") == "VoxelCount");
  fit->SetBinWeightingToLogCounts();
  fit->Update();
  table = fit->GetTableOutput();
  ETF_CHECK(FieldString(table, "FittingMode") == "OneRound");
  ETF_CHECK(FieldDouble(table, "UsedRange", 1) == fit->GetUsedRange(0)[1]);
  ETF_CHECK(FieldDouble(table, "BinWidths", 1) == fit->GetBinWidths()[1]);
  ETF_CHECK(FieldDouble(table, "MeanLogLikelihood") == fit->GetMeanLogLikelihood());

  // Editing the filter's feature space counts as editing the filter.
  const vtkMTimeType before = fit->GetMTime();
  fit->GetFeatureSpace()->SetAxisLabel(0, "density [HU]");
  ETF_CHECK(fit->GetMTime() > before);
  fit->Update();
  ETF_CHECK(set->GetFeatureSpace()->GetAxisLabel(0) == "density [HU]");

  // FitMixture off: the histogram only.
  fit->FitMixtureOff();
  fit->Update();
  ETF_CHECK(fit->GetOutput()->GetNumberOfPoints() == 256 * 256);
  ETF_CHECK(fit->GetTableOutput()->GetNumberOfRows() == 0 && set->GetNumberOfFunctions() == 0);
}

//------------------------------------------------------------------------------
void TestModelEditsRefit()
{
  auto image = MakeVolume();
  auto model = LockedModel(image, 4);
  const std::vector<double> locked = FunctionSnapshot(model, 0);
  vtkNew<vtkGMMHistogramFilter> fit;
  ExecutionCounter executions;
  executions.Observe(fit);
  fit->SetInputData(image);
  fit->SetInputModel(model);
  fit->SetFittingModeToMultiRound();
  fit->SetComponentCountCriterionToFixed();
  fit->SetMaximumNumberOfComponents(4);
  fit->Update();
  vtkEllipsoidalGaussianTransferFunction* out = fit->GetTransferFunction();
  ETF_CHECK(executions.Count == 1 && out->GetNumberOfFunctions() == 4 && Contains(out, locked));
  ETF_CHECK(FieldString(fit->GetTableOutput(), "FittingMode") == "MultiRound");
  const std::vector<double> modelBefore = Snapshot(model);
  const std::vector<double> outBefore = Snapshot(out);
  const vtkMTimeType tableTime = fit->GetTableOutput()->GetMTime();

  // Edit the model: nothing changes until Update, which refits by itself.
  model->RemoveFunction(3);
  model->RemoveFunction(2);
  ETF_CHECK(BitwiseEqual(Snapshot(out), outBefore) && fit->GetTableOutput()->GetMTime() == tableTime);
  fit->Update();
  ETF_CHECK(executions.Count == 2);
  ETF_CHECK(out->GetNumberOfFunctions() == 4 && Contains(out, locked));
  ETF_CHECK(!BitwiseEqual(Snapshot(out), outBefore));
  ETF_CHECK(fit->GetTableOutput()->GetNumberOfRows() == 4);
  ETF_CHECK(model->GetNumberOfFunctions() == 2); // an input: never written
  ETF_CHECK(!BitwiseEqual(Snapshot(model), modelBefore));
  fit->Update(); // up to date: no execution
  ETF_CHECK(executions.Count == 2);

  // Removing the model: a multi-round fit from nothing.
  fit->SetInputModel(nullptr);
  fit->Update();
  ETF_CHECK(executions.Count == 3 && out->GetNumberOfFunctions() == 4 && !Contains(out, locked));
}

//------------------------------------------------------------------------------
void TestLockedEditsSurviveRebinning()
{
  auto image = MakeVolume();
  auto model = LockedModel(image, 3);
  const std::vector<double> locked = FunctionSnapshot(model, 0);
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputData(image);
  fit->SetInputModel(model);
  fit->SetFittingModeToMultiRound();
  fit->SetMaximumNumberOfComponents(5);
  fit->Update();
  ETF_CHECK(Contains(fit->GetTransferFunction(), locked));
  for (int bins : { 128, 64 })
  {
    fit->SetNumberOfBins(bins, bins);
    fit->Update();
    ETF_CHECK(fit->GetOutput()->GetDimensions()[0] == bins);
    ETF_CHECK(Contains(fit->GetTransferFunction(), locked));
  }

  // ONE_ROUND: the output is regenerated; an edit of it does not survive.
  fit->SetFittingModeToOneRound();
  fit->Update();
  vtkEllipsoidalGaussianTransferFunction* out = fit->GetTransferFunction();
  out->SetColor(0, 0.9, 0.8, 0.7);
  fit->Update(); // an edited output does not make the filter re-execute
  double rgb[3];
  out->GetColor(0, rgb);
  ETF_CHECK(rgb[0] == 0.9 && rgb[1] == 0.8 && rgb[2] == 0.7);
  fit->SetNumberOfBins(96, 96);
  fit->Update();
  out->GetColor(0, rgb);
  ETF_CHECK(!(rgb[0] == 0.9 && rgb[1] == 0.8 && rgb[2] == 0.7));
}

//------------------------------------------------------------------------------
void TestInsertionThroughRequestData()
{
  auto image = MakeVolume();
  auto model = LockedModel(image, 2);
  const std::vector<double> locked = FunctionSnapshot(model, 0);
  vtkNew<vtkGMMHistogramFilter> fit;
  ExecutionCounter executions;
  executions.Observe(fit);
  fit->SetInputData(image);
  fit->Update();
  const vtkMTimeType histogramTime = fit->GetOutput()->GetPointData()->GetScalars()->GetMTime();

  fit->SetInputModel(model);
  ETF_CHECK(fit->InsertComponents(2) == 2);
  ETF_CHECK(executions.Count == 2);
  vtkEllipsoidalGaussianTransferFunction* out = fit->GetTransferFunction();
  ETF_CHECK(out->GetNumberOfFunctions() == 4 && Contains(out, locked));
  ETF_CHECK(fit->GetTableOutput()->GetNumberOfRows() == 4);
  ETF_CHECK(fit->GetFittingMode() == vtkGMMHistogramFilter::MULTI_ROUND && fit->GetNumberOfComponentsToInsert() == 2);
  // Only the fit ran again: the histogram (its Count array) is the same.
  ETF_CHECK(fit->GetOutput()->GetPointData()->GetScalars()->GetMTime() == histogramTime);

  // The property: one more into the (unchanged) model.
  fit->SetNumberOfComponentsToInsert(1);
  fit->Update();
  ETF_CHECK(executions.Count == 3 && out->GetNumberOfFunctions() == 3 && Contains(out, locked));
  // A histogram setting recomputes it; a changed input too.
  fit->SetNumberOfBins(200, 100);
  fit->Update();
  const vtkMTimeType rebinned = fit->GetOutput()->GetPointData()->GetScalars()->GetMTime();
  ETF_CHECK(rebinned > histogramTime && out->GetNumberOfFunctions() == 3);
  image->Modified();
  fit->Update();
  ETF_CHECK(fit->GetOutput()->GetPointData()->GetScalars()->GetMTime() > rebinned);
  ETF_CHECK(executions.Count == 5);
  // ONE_ROUND ignores the number to insert and the model.
  fit->SetFittingModeToOneRound();
  fit->SetComponentCountCriterionToFixed();
  fit->SetMaximumNumberOfComponents(5);
  fit->Update();
  ETF_CHECK(out->GetNumberOfFunctions() == 5 && !Contains(out, locked));
}

//------------------------------------------------------------------------------
void TestChainedFits()
{
  auto image = MakeVolume();
  vtkNew<vtkGMMHistogramFilter> first;
  first->SetInputData(image);
  first->SetComponentCountCriterionToFixed();
  first->SetMaximumNumberOfComponents(3);
  vtkNew<vtkGMMHistogramFilter> second;
  second->SetInputData(image);
  second->SetInputModelConnection(first->GetOutputPort(vtkGMMHistogramFilter::OUTPUT_MODEL));
  second->SetFittingModeToMultiRound();
  second->SetNumberOfComponentsToInsert(2);
  second->Update();
  ETF_CHECK(first->GetTransferFunction()->GetNumberOfFunctions() == 3);
  ETF_CHECK(second->GetInputModel() == first->GetTransferFunction());
  ETF_CHECK(second->GetTransferFunction()->GetNumberOfFunctions() == 5);
  first->SetMaximumNumberOfComponents(2);
  second->Update();
  ETF_CHECK(first->GetTransferFunction()->GetNumberOfFunctions() == 2);
  ETF_CHECK(second->GetTransferFunction()->GetNumberOfFunctions() == 4);
}

//------------------------------------------------------------------------------
void TestTwoFieldsFeatureSpace()
{
  auto image = MakeVolume();
  vtkNew<vtkFloatArray> speed;
  speed->SetName("speed");
  speed->SetNumberOfComponents(3);
  speed->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    speed->SetTuple3(p, p % 5, 1.0, -2.0);
  }
  image->GetPointData()->AddArray(speed);
  vtkNew<vtkGMMHistogramFilter> fit;
  fit->SetInputData(image);
  fit->SetFeatureModeToTwoFields();
  fit->SetFeatureArray(0, "density", 0);
  fit->SetFeatureArray(1, "speed", -1);
  fit->SetMaximumNumberOfComponents(2);
  fit->Update();
  ETF_CHECK(fit->GetFeatureMode() == vtkETFFeatureSpace::TWO_FIELDS);
  vtkETFFeatureSpace* space = fit->GetTransferFunction()->GetFeatureSpace();
  ETF_CHECK(space->GetMode() == vtkETFFeatureSpace::TWO_FIELDS);
  ETF_CHECK(space->GetAxisLabel(0) == "density[0]" && space->GetAxisLabel(1) == "speed magnitude");
  ETF_CHECK(std::string(space->GetArrayName(1)) == "speed" && space->GetArrayComponent(1) == -1);
  ETF_CHECK(FieldString(fit->GetTableOutput(), "FeatureMode") == "TwoFields");
}
} // namespace

int main(int, char*[])
{
  TestOutputsOnPorts();
  TestModelEditsRefit();
  TestLockedEditsSurviveRebinning();
  TestInsertionThroughRequestData();
  TestChainedFits();
  TestTwoFieldsFeatureSpace();
  return ETF_TEST_RESULT();
}
