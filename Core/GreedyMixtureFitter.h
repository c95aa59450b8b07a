// Plain C++ (no VTK): greedy EM (Verbeek, Vlassis and Kroese, Neural
// Computation 15(2), 2003). Components are inserted one at a time.
#ifndef etf_GreedyMixtureFitter_h
#define etf_GreedyMixtureFitter_h

#include "ExpectationMaximization.h"
#include "GaussianMixture.h"

#include <cstdint>
#include <functional>

namespace etf
{

enum class ComponentCountCriterion
{
  Fixed,          // insert until MaximumComponents
  BIC,            // stop when BIC (total weight as sample count) stops falling;
                  // with voxel counts of millions the log(N) penalty is tiny
                  // per unit weight, so BIC rarely stops early on volumes
  LikelihoodGain, // stop when the mean log-likelihood gain < MinimumGain
};

struct GreedySettings
{
  int MaximumComponents = 6;
  ComponentCountCriterion Criterion = ComponentCountCriterion::LikelihoodGain;
  /// Nats per unit weight; used by LikelihoodGain.
  double MinimumGain = 0.02;
  /// Candidates generated per existing component.
  int CandidatesPerComponent = 10;
  int PartialEMIterations = 10;
  /// Candidates are built and partially fitted on at most this many points of
  /// a component's support, drawn in proportion to weight (systematic
  /// sampling), for speed; the best few are then scored on all points.
  /// 0: the whole support.
  int SupportSampleSize = 2000;
  std::uint64_t Seed = 1;
  EMSettings EM;
  /// Called after each insertion with (current k, maximum k); may be empty.
  std::function<void(int, int)> Progress;
};

struct GreedyReport
{
  int Insertions = 0;
  /// EM iterations run in all (full EM after each accepted insertion).
  int EMIterations = 0;
  double MeanLogLikelihood = 0.0;
  /// Why insertion stopped, human readable.
  const char* StopReason = "";
};

/// One-round: fit from a single component up to the stopping criterion.
GaussianMixture FitGreedyMixture(const WeightedSamples& samples, const GreedySettings& settings,
  GreedyReport* report = nullptr);

/// Multi-round: insert one component into an existing (possibly user-edited)
/// mixture and refit the unlocked components. Locked components stay
/// bit-identical; the new one takes its weight from the unlocked ones only
/// (all of 1 - sum(locked) when every component is locked). Returns false
/// (mixture untouched) when no candidate raises the likelihood after the
/// refit, when the locked weights leave no room, or for invalid input.
bool InsertComponent(const WeightedSamples& samples, GaussianMixture& mixture,
  const GreedySettings& settings, GreedyReport* report = nullptr);

} // namespace etf

#endif
