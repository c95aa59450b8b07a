#include "etfMixtureFit.h"

#include "OpacitySuggestion.h"
#include "vtkImageData.h"

#include "vtkDoubleArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace etf_filters
{
namespace
{
void AddStrings(vtkFieldData* fields, const char* name, std::initializer_list<std::string> values)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  for (const std::string& value : values)
  {
    array->InsertNextValue(value);
  }
  fields->AddArray(array);
}

void AddDoubles(vtkFieldData* fields, const char* name, const double* values, int count)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(count);
  for (int i = 0; i < count; ++i)
  {
    array->SetValue(i, values[i]);
  }
  fields->AddArray(array);
}

// The user's edits of a locked ETF, restored after the set is rebuilt.
struct LockedEdits
{
  double Center[2];
  double Covariance[3];
  double Color[3];
  double PeakOpacity;
  bool Visible;
};

std::vector<LockedEdits> SaveLockedEdits(vtkEllipsoidalGaussianTransferFunction* tf)
{
  std::vector<LockedEdits> saved;
  for (int j = 0; j < tf->GetNumberOfFunctions(); ++j)
  {
    if (!tf->GetLocked(j))
    {
      continue;
    }
    LockedEdits e;
    tf->GetCenter(j, e.Center);
    tf->GetCovariance(j, e.Covariance);
    tf->GetColor(j, e.Color);
    e.PeakOpacity = tf->GetPeakOpacity(j);
    e.Visible = tf->GetVisibility(j);
    saved.push_back(e);
  }
  return saved;
}

bool SameGaussian(const LockedEdits& e, const etf::GaussianComponent& g)
{
  return e.Center[0] == g.Mean(0) && e.Center[1] == g.Mean(1) && e.Covariance[0] == g.Covariance(0, 0) &&
    e.Covariance[1] == g.Covariance(0, 1) && e.Covariance[2] == g.Covariance(1, 1);
}

double BayesianInformationCriterion(const etf::GaussianMixture& mixture, const etf::WeightedSamples& samples)
{
  const double n = samples.TotalWeight();
  return -2.0 * n * mixture.MeanLogLikelihood(samples) + mixture.FreeParameterCount() * std::log(n);
}

// Multi-round growth: whether an inserted component is kept under criterion.
bool AcceptInsertion(etf::ComponentCountCriterion criterion, double minimumGain, const etf::GaussianMixture& before,
  const etf::GaussianMixture& after, const etf::WeightedSamples& samples)
{
  switch (criterion)
  {
    case etf::ComponentCountCriterion::Fixed:
      return true;
    case etf::ComponentCountCriterion::BIC:
      return BayesianInformationCriterion(after, samples) < BayesianInformationCriterion(before, samples);
    default:
      return after.MeanLogLikelihood(samples) - before.MeanLogLikelihood(samples) >= minimumGain;
  }
}

// Insert one component at a time while the criterion accepts it.
void Grow(const etf::WeightedSamples& samples, etf::GaussianMixture& mixture, const etf::GreedySettings& settings)
{
  while (static_cast<int>(mixture.Size()) < settings.MaximumComponents)
  {
    etf::GaussianMixture candidate = mixture;
    if (!etf::InsertComponent(samples, candidate, settings) ||
      !AcceptInsertion(settings.Criterion, settings.MinimumGain, mixture, candidate, samples))
    {
      break;
    }
    mixture = candidate;
    if (settings.Progress)
    {
      settings.Progress(static_cast<int>(mixture.Size()), settings.MaximumComponents);
    }
  }
}

// Exactly request.Insert more components, whatever the criterion.
void InsertExactly(const etf::WeightedSamples& samples, etf::GaussianMixture& mixture, FitRequest request,
  std::ostringstream& warning)
{
  etf::GreedySettings& settings = request.Settings;
  const int n = request.Insert;
  const int cap = static_cast<int>(std::min<std::size_t>(
    { mixture.Size() + n, request.NonEmptyBins, static_cast<std::size_t>(request.ComponentLimit) }));
  settings.Criterion = etf::ComponentCountCriterion::Fixed;
  settings.MaximumComponents = cap;
  int inserted = 0;
  if (mixture.Empty() && cap > 0)
  {
    // Nothing to grow from: start with the one-component fit.
    settings.MaximumComponents = 1;
    mixture = etf::FitGreedyMixture(samples, settings);
    settings.MaximumComponents = cap;
    ++inserted;
  }
  while (static_cast<int>(mixture.Size()) < cap && etf::InsertComponent(samples, mixture, settings))
  {
    ++inserted;
    if (settings.Progress)
    {
      settings.Progress(inserted, n);
    }
  }
  if (inserted < n)
  {
    warning << "NumberOfComponentsToInsert " << n << ": inserted " << inserted << " (" << request.NonEmptyBins
            << " non-empty bins, at most " << request.ComponentLimit
            << " components, or no candidate raised the likelihood).";
  }
}
} // namespace

FitOutcome FitMixture(const etf::WeightedSamples& samples, etf::GaussianMixture& mixture, FitRequest request)
{
  FitOutcome outcome;
  etf::GreedySettings& settings = request.Settings;
  std::ostringstream warning;
  if (request.Insert > 0)
  {
    InsertExactly(samples, mixture, request, warning);
  }
  else
  {
    if (static_cast<std::size_t>(settings.MaximumComponents) > request.NonEmptyBins)
    {
      warning << "MaximumNumberOfComponents " << settings.MaximumComponents << " exceeds the " << request.NonEmptyBins
              << " non-empty bins: clamped to the number of non-empty bins.";
      settings.MaximumComponents = static_cast<int>(request.NonEmptyBins);
    }
    if (mixture.Empty())
    {
      mixture = etf::FitGreedyMixture(samples, settings);
    }
    else if (static_cast<int>(mixture.Size()) >= settings.MaximumComponents)
    {
      // As many as asked for already: refit the unlocked ones only.
      etf::GaussianMixture refit = mixture;
      if (!etf::FitExpectationMaximization(samples, refit, settings.EM).InputValid)
      {
        outcome.Ok = false;
        outcome.Error = "the input model cannot be refitted: its locked weights sum above 1 or an ETF is degenerate";
        return outcome;
      }
      mixture = refit;
    }
    else
    {
      Grow(samples, mixture, settings);
    }
  }
  outcome.Warning = warning.str();
  return outcome;
}

void FillMixtureTable(vtkTable* table, const etf::GaussianMixture& mixture, const FitProvenance& provenance)
{
  table->Initialize();
  const char* names[6] = { "Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11" };
  vtkNew<vtkDoubleArray> columns[6];
  for (int c = 0; c < 6; ++c)
  {
    columns[c]->SetName(names[c]);
    columns[c]->SetNumberOfTuples(static_cast<vtkIdType>(mixture.Size()));
  }
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    const etf::GaussianComponent& g = mixture[j];
    const double row[6] = { g.Weight, g.Mean(0), g.Mean(1), g.Covariance(0, 0), g.Covariance(0, 1),
      g.Covariance(1, 1) };
    for (int c = 0; c < 6; ++c)
    {
      columns[c]->SetValue(static_cast<vtkIdType>(j), row[c]);
    }
  }
  for (int c = 0; c < 6; ++c)
  {
    table->AddColumn(columns[c]);
  }
  if (provenance.VoxelFractions.size() == mixture.Size())
  {
    vtkNew<vtkDoubleArray> fractions;
    fractions->SetName("VoxelFraction");
    fractions->SetNumberOfTuples(static_cast<vtkIdType>(mixture.Size()));
    for (std::size_t j = 0; j < mixture.Size(); ++j)
    {
      fractions->SetValue(static_cast<vtkIdType>(j), provenance.VoxelFractions[j]);
    }
    table->AddColumn(fractions);
  }
  vtkFieldData* fields = table->GetFieldData();
  vtkETFFeatureSpace* space = provenance.FeatureSpace;
  AddStrings(fields, "FeatureSpace", { space->Describe() });
  AddStrings(fields, "FeatureMode", { space->GetModeAsString() });
  AddStrings(fields, "FeatureArrays", { space->GetArrayName(0), space->GetArrayName(1) });
  AddStrings(fields, "AxisLabels", { space->GetAxisLabel(0), space->GetAxisLabel(1) });
  AddStrings(fields, "Weighting", { provenance.Weighting });
  AddStrings(fields, "FittingMode", { provenance.FittingMode });
  AddDoubles(fields, "BinWidths", provenance.BinWidths, 2);
  AddDoubles(fields, "UsedRange", provenance.UsedRange, 4);
  AddDoubles(fields, "MeanLogLikelihood", &provenance.MeanLogLikelihood, 1);
}

void ApplyMixtureKeepingLockedEdits(vtkEllipsoidalGaussianTransferFunction* set, const etf::GaussianMixture& mixture)
{
  const std::vector<LockedEdits> saved = SaveLockedEdits(set);
  set->SetFromMixture(mixture);
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    if (!mixture[j].Locked)
    {
      continue;
    }
    const int index = static_cast<int>(j);
    if (!set->GetLocked(index))
    {
      set->SetLocked(index, true);
    }
    for (const LockedEdits& e : saved)
    {
      if (SameGaussian(e, mixture[j]))
      {
        set->SetColor(index, e.Color[0], e.Color[1], e.Color[2]);
        set->SetPeakOpacity(index, e.PeakOpacity);
        set->SetVisibility(index, e.Visible);
        break;
      }
    }
  }
}

} // namespace etf_filters

namespace etf_filters
{
etf::WeightedSamples LogWeighted(const etf::WeightedSamples& counts)
{
  etf::WeightedSamples weighted = counts;
  for (double& w : weighted.Weights)
  {
    w = std::log1p(w);
  }
  return weighted;
}

double MeanVoxelSize(vtkImageData* image)
{
  double spacing[3] = { 1.0, 1.0, 1.0 };
  if (image)
  {
    image->GetSpacing(spacing);
  }
  const double mean = (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
  return mean > 0.0 && std::isfinite(mean) ? mean : 1.0;
}

double SmallestExtent(vtkImageData* image)
{
  if (!image)
  {
    return 0.0;
  }
  int extent[6];
  double spacing[3];
  image->GetExtent(extent);
  image->GetSpacing(spacing);
  return SmallestExtent(extent, spacing);
}

double SmallestExtent(const int extent[6], const double spacing[3])
{
  double smallest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const int points = extent[2 * a + 1] - extent[2 * a] + 1;
    const double side = (points - 1) * std::abs(spacing[a]);
    if (points > 1 && side > 0.0 && (smallest == 0.0 || side < smallest))
    {
      smallest = side;
    }
  }
  return smallest;
}

double ApplySuggestedOpacities(vtkEllipsoidalGaussianTransferFunction* set,
  const etf::GaussianMixture& mixture, const etf::WeightedSamples& counts, double smallestExtent,
  double voxelSize, double unitDistance)
{
  if (counts.Size() == 0 || !(smallestExtent > 0.0) ||
    set->GetNumberOfFunctions() != static_cast<int>(mixture.Size()))
  {
    return 0.0;
  }
  std::size_t mode = 0;
  for (std::size_t i = 1; i < counts.Size(); ++i)
  {
    mode = counts.Weights[i] > counts.Weights[mode] ? i : mode;
  }
  const etf::OpacitySuggestion suggestion =
    etf::SuggestOpacities(mixture, counts.Point(mode), smallestExtent, voxelSize, unitDistance);
  if (suggestion.PeakOpacity.size() != mixture.Size())
  {
    return 0.0;
  }
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    if (mixture[j].Locked)
    {
      continue; // the user's own edits
    }
    const int index = static_cast<int>(j);
    set->SetVisibility(index, !suggestion.Background[j]);
    double opacity = suggestion.PeakOpacity[j];
    if (suggestion.Background[j])
    {
      // Shown by the user, alone it leaves the whole budget on the test ray:
      // a faint veil, not the opaque box that opacity = weight gives.
      const etf::OpacitySuggestionSettings settings;
      const double tauMax = etf::MaterialExtinction(voxelSize, settings);
      const double tau = -std::log(1.0 - settings.BackgroundOpacity) /
        (std::max(suggestion.FalloffAtMode[j], 1e-300) * smallestExtent);
      opacity = 1.0 - std::exp(-std::min(tau, tauMax) * unitDistance);
    }
    set->SetPeakOpacity(index, opacity);
  }
  return suggestion.BackgroundRayOpacity;
}
} // namespace etf_filters
