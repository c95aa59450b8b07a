#include "vtkETFEditorMixtureActions.h"

#include "vtkDataArray.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>

namespace etf_editor
{
vtkMTimeType VoxelFractionCache::TimeOf(
  vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram)
{
  return std::max(set ? set->GetMTime() : 0, histogram ? histogram->GetMTime() : 0);
}

bool VoxelFractionCache::IsCurrent(
  vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram) const
{
  return this->FractionsTime != 0 && TimeOf(set, histogram) <= this->FractionsTime &&
    (!set || this->Fractions.size() == static_cast<std::size_t>(set->GetNumberOfFunctions()));
}

void VoxelFractionCache::Invalidate()
{
  this->Samples = etf::WeightedSamples();
  this->SamplesTime = 0;
  this->Fractions.clear();
  this->FractionsTime = 0;
}

const std::vector<double>& VoxelFractionCache::Get(
  vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram)
{
  vtkDataArray* counts = histogram ? histogram->GetPointData()->GetScalars() : nullptr;
  if (!set || !counts)
  {
    this->Fractions.clear();
    this->FractionsTime = 0;
    return this->Fractions;
  }
  if (this->IsCurrent(set, histogram))
  {
    return this->Fractions;
  }
  if (histogram->GetMTime() > this->SamplesTime)
  {
    this->Samples = etf::WeightedSamples();
    this->Samples.Dimension = 2;
    for (vtkIdType b = 0; b < counts->GetNumberOfTuples(); ++b)
    {
      const double c = counts->GetComponent(b, 0);
      if (c > 0.0)
      {
        double x[3];
        histogram->GetPoint(b, x);
        this->Samples.Add(x, c);
      }
    }
    this->SamplesTime = histogram->GetMTime();
  }
  this->Fractions = etf::VoxelFractions(set->ToMixture(), this->Samples);
  this->FractionsTime = TimeOf(set, histogram);
  ++this->Computations;
  return this->Fractions;
}

bool FitWithFilter(vtkGMMHistogramFilter* filter, vtkEllipsoidalGaussianTransferFunction* set,
  int insert, const char* label, std::string& error)
{
  if (!set || !filter)
  {
    error = std::string(label) + " needs a transfer function and a mixture filter (SetMixtureFilter)";
    return false;
  }
  if (set == filter->GetTransferFunction())
  {
    error = std::string(label) +
      ": the edited set is the filter's own output, which the fit rewrites; give the editor a "
      "copy (DeepCopy)";
    return false;
  }
  const int k = set->GetNumberOfFunctions();
  if (insert == 0 && k == 0)
  {
    error = std::string(label) + ": the set has no ETF to refit";
    return false;
  }
  // The application owns the filter: keep its settings.
  const int mode = filter->GetFittingMode();
  const int toInsert = filter->GetNumberOfComponentsToInsert();
  const int maximum = filter->GetMaximumNumberOfComponents();
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> previousModel = filter->GetInputModel();

  vtkNew<vtkEllipsoidalGaussianTransferFunction> model;
  model->DeepCopy(set);
  filter->SetInputModel(model);
  filter->SetFittingModeToMultiRound();
  const int limit = vtkGMMHistogramFilter::GetComponentLimit();
  bool ok = false;
  if (insert > 0)
  {
    filter->SetMaximumNumberOfComponents(std::min(limit, std::max(maximum, k + insert)));
    ok = filter->InsertComponents(insert) > 0;
  }
  else
  {
    // As many components as the model has: greedy EM inserts none and only
    // refits the unlocked ETFs.
    filter->SetNumberOfComponentsToInsert(0);
    filter->SetMaximumNumberOfComponents(std::min(k, limit));
    filter->Update();
    ok = filter->GetTransferFunction()->GetNumberOfFunctions() == k;
  }
  if (ok)
  {
    set->BeginEdit(label);
    set->CopyFunctions(filter->GetTransferFunction());
    set->EndEdit();
  }
  else
  {
    error = std::string(label) + ": the fit failed or inserted nothing (see the filter's messages)";
  }
  filter->SetInputModel(previousModel);
  filter->SetFittingMode(mode);
  filter->SetNumberOfComponentsToInsert(toInsert);
  filter->SetMaximumNumberOfComponents(maximum);
  return ok;
}
} // namespace etf_editor
