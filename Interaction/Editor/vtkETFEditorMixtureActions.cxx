#include "vtkETFEditorMixtureActions.h"

#include "vtkDataArray.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf_editor
{
std::vector<double> VoxelFractions(vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram)
{
  vtkDataArray* counts = histogram ? histogram->GetPointData()->GetScalars() : nullptr;
  if (!set || !counts)
  {
    return {};
  }
  const int k = set->GetNumberOfFunctions();
  std::vector<double> fractions(k, 0.0);
  // log(w_j) - log det(Sigma_j) / 2, the whitening and the centre of each ETF.
  std::vector<double> offsets(k), whitening(4 * k), centers(2 * k);
  for (int j = 0; j < k; ++j)
  {
    double cov[3];
    set->GetCovariance(j, cov);
    set->GetWhitening(j, &whitening[4 * j]);
    set->GetCenter(j, &centers[2 * j]);
    offsets[j] = std::log(std::max(set->GetWeight(j), 1e-300)) -
      0.5 * std::log(cov[0] * cov[2] - cov[1] * cov[1]);
  }
  double total = 0.0;
  for (vtkIdType b = 0; b < counts->GetNumberOfTuples() && k > 0; ++b)
  {
    const double c = counts->GetComponent(b, 0);
    if (!(c > 0.0))
    {
      continue;
    }
    double x[3];
    histogram->GetPoint(b, x);
    int best = 0;
    double bestLog = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < k; ++j)
    {
      const double* w = &whitening[4 * j];
      const double dx = x[0] - centers[2 * j], dy = x[1] - centers[2 * j + 1];
      const double u = w[0] * dx + w[1] * dy, v = w[2] * dx + w[3] * dy;
      const double l = offsets[j] - 0.5 * (u * u + v * v);
      if (l > bestLog)
      {
        bestLog = l;
        best = j;
      }
    }
    fractions[best] += c;
    total += c;
  }
  for (double& f : fractions)
  {
    f = total > 0.0 ? f / total : 0.0;
  }
  return fractions;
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
