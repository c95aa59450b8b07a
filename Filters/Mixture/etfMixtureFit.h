// Private helpers of vtkGMMHistogramFilter: the fit itself (one round,
// multi-round growth of an input model, insertion of a fixed number of
// components) on plain mixtures, and how the result becomes the outputs (the
// component table with its provenance, the ETF set keeping the input model's
// locked edits).
#ifndef etfMixtureFit_h
#define etfMixtureFit_h

#include "GaussianMixture.h"
#include "GreedyMixtureFitter.h"

#include <cstddef>
#include <string>

class vtkETFFeatureSpace;
class vtkEllipsoidalGaussianTransferFunction;
class vtkTable;

namespace etf_filters
{
/// What to fit. The mixture handed to FitMixture is where it starts: empty
/// for a one-round fit, the input model's ETFs for a multi-round one.
struct FitRequest
{
  etf::GreedySettings Settings;
  /// > 0: insert exactly this many components whatever the criterion.
  int Insert = 0;
  std::size_t NonEmptyBins = 0;
  int ComponentLimit = 64;
};

/// Ok false: Error says why (the mixture is left as it came); Warning, when
/// not empty, says what was done instead of what was asked.
struct FitOutcome
{
  bool Ok = true;
  std::string Error;
  std::string Warning;
};

/// Empty mixture: greedy EM from one component up to the criterion. Else:
/// grows it to Settings.MaximumComponents under the criterion (or refits the
/// unlocked components when it has that many); locked components stay bit
/// for bit. Insert > 0: inserts exactly that many.
FitOutcome FitMixture(const etf::WeightedSamples& samples, etf::GaussianMixture& mixture, FitRequest request);
/// What produced a component table (saved in its field data).
struct FitProvenance
{
  vtkETFFeatureSpace* FeatureSpace = nullptr;
  const char* FittingMode = "";
  double BinWidths[2] = { 0.0, 0.0 };
  double UsedRange[4] = { 0.0, 0.0, 0.0, 0.0 };
  double MeanLogLikelihood = 0.0;
};

/// Columns Weight, Mean0, Mean1, Cov00, Cov01, Cov11, one row per component,
/// and the provenance as field data.
void FillMixtureTable(vtkTable* table, const etf::GaussianMixture& mixture, const FitProvenance& provenance);

/// Replace the ETFs of set by the mixture (colours automatic, opacity =
/// weight), then give each locked ETF back the colour, opacity and visibility
/// it had in set: set starts as a copy of the input model.
void ApplyMixtureKeepingLockedEdits(vtkEllipsoidalGaussianTransferFunction* set, const etf::GaussianMixture& mixture);
} // namespace etf_filters

#endif
