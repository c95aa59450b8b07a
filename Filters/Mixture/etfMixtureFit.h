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
#include <vector>

class vtkETFFeatureSpace;
class vtkImageData;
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
  const char* Weighting = "VoxelCount";
  /// Per component, the fraction of voxels it owns (may be empty).
  std::vector<double> VoxelFractions;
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
/// The samples with each weight w replaced by log(1 + w) (LOG_COUNTS).
etf::WeightedSamples LogWeighted(const etf::WeightedSamples& counts);

/// The mean voxel spacing of an image (1 when none is usable).
double MeanVoxelSize(vtkImageData* image);

/// The smallest side of an image's box in world units, over the axes with
/// more than one point (0 for a single point or no image).
double SmallestExtent(vtkImageData* image);
/// The same for the box of an extent with a spacing (e.g. the pipeline's
/// WHOLE_EXTENT, so that every piece of a distributed volume gets the value
/// of the whole volume).
double SmallestExtent(const int extent[6], const double spacing[3]);

/// Peak opacities and hidden background of the unlocked ETFs of set (which
/// holds mixture) by etf::SuggestOpacities, with the test ray at the most
/// common sample of counts. Returns the test ray's opacity.
double ApplySuggestedOpacities(vtkEllipsoidalGaussianTransferFunction* set,
  const etf::GaussianMixture& mixture, const etf::WeightedSamples& counts, double smallestExtent,
  double voxelSize, double unitDistance);
} // namespace etf_filters

#endif
