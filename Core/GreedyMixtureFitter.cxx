// Greedy EM after Verbeek, Vlassis and Kroese, "Efficient greedy learning of
// Gaussian mixture models", Neural Computation 15(2), 2003.
//
// Start from one component (the weighted mean and covariance of the data).
// To insert a component: every existing component's support (the points it is
// most responsible for) proposes candidates. A candidate comes from a random
// pair of support points: the support is split by the nearer of the two, a few
// weighted 2-means steps follow, and each half gives a candidate (its weighted
// mean and covariance plus the floor, mixing weight half the half's share).
// Each candidate is fitted by partial EM, the old mixture held fixed:
//   p_new = p_locked + (1 - L - a) / (1 - L) p_unlocked + a phi,
// L the locked weight. With L = 0 this is the paper's (1 - a) p_old + a phi;
// taking the new weight only from the unlocked components keeps locked ones
// bit-identical, so new components are fitted around user-edited ones (which
// removes the paper's restriction to a mixture built by the method itself).
// The candidate with the highest log-likelihood is inserted, then full EM
// refits all unlocked components.
//
// Speed: candidates are built and fitted on a weight-proportional systematic
// subsample of the support (GreedySettings::SupportSampleSize points; a heavy
// bin keeps its weight), the points outside the support enter the partial EM
// through their responsibility mass only (they are far from the candidate), and
// the few best candidates are then scored exactly on all points.
//
// Randomness: one std::mt19937_64 per insertion, seeded from Seed and the
// current component count, so a run is deterministic for a seed and the
// one-round and multi-round paths draw the same numbers.
#include "GreedyMixtureFitter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace etf
{

namespace
{
using detail::ColumnSamples;
using detail::PreparedComponent;
constexpr double MinusInfinity = -std::numeric_limits<double>::infinity();
constexpr int TwoMeansSteps = 3;
constexpr int ExactlyScoredCandidates = 3;

/// The current mixture seen from every point: log p_locked, log p_unlocked and
/// the component with the highest responsibility.
struct MixtureState
{
  Eigen::ArrayXd LogLocked;
  Eigen::ArrayXd LogUnlocked;
  Eigen::ArrayXd LogDensity;
  /// The unlocked components' share of p(x_i), and w_i times it.
  Eigen::ArrayXd UnlockedShare;
  Eigen::ArrayXd UnlockedMass;
  std::vector<int> Owner;
  double LockedWeight = 0.0;
  bool AnyLocked = false;
  bool AnyUnlocked = false;
  double MeanLogLikelihood = 0.0;
};

/// log(exp(a) + exp(b)) for arrays where either may be -inf (not both); the
/// smaller term is clamped to exp(-40) of the larger, below rounding.
using ArrayRef = Eigen::Ref<const Eigen::ArrayXd>;

Eigen::ArrayXd LogAddExp(const ArrayRef& a, const ArrayRef& b)
{
  const Eigen::ArrayXd larger = a.max(b);
  return larger + (1.0 + (a.min(b) - larger).max(-40.0).exp()).log(); // vectorised log
}

/// Log of the sum of the selected columns of one block, -inf if none.
void LogSumColumns(const Eigen::ArrayXXd& logDensities, Eigen::Index n,
  const std::vector<PreparedComponent>& prepared, const GaussianMixture& mixture, bool locked,
  Eigen::Ref<Eigen::ArrayXd> out)
{
  Eigen::ArrayXd largest = Eigen::ArrayXd::Constant(n, MinusInfinity);
  for (std::size_t j = 0; j < prepared.size(); ++j)
  {
    if (mixture[j].Locked == locked && prepared[j].LogScale != MinusInfinity)
    {
      largest = largest.max(logDensities.col(j).head(n));
    }
  }
  if (largest(0) == MinusInfinity)
  {
    out.setConstant(MinusInfinity); // no usable component in this group
    return;
  }
  Eigen::ArrayXd sum = Eigen::ArrayXd::Zero(n);
  for (std::size_t j = 0; j < prepared.size(); ++j)
  {
    if (mixture[j].Locked == locked && prepared[j].LogScale != MinusInfinity)
    {
      sum += (logDensities.col(j).head(n) - largest).max(-40.0).exp(); // no denormals
    }
  }
  out = largest + sum.log();
}

bool ComputeState(const ColumnSamples& samples, const GaussianMixture& mixture, MixtureState& state)
{
  std::vector<PreparedComponent> prepared;
  if (!detail::PrepareComponents(mixture, prepared))
  {
    return false;
  }
  const Eigen::Index n = samples.Size();
  state.LogLocked.resize(n);
  state.LogUnlocked.resize(n);
  state.Owner.assign(n, 0);
  state.LockedWeight = 0.0;
  state.AnyLocked = state.AnyUnlocked = false;
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    const bool usable = prepared[j].LogScale != MinusInfinity;
    state.LockedWeight += mixture[j].Locked ? mixture[j].Weight : 0.0;
    state.AnyLocked = state.AnyLocked || (usable && mixture[j].Locked);
    state.AnyUnlocked = state.AnyUnlocked || (usable && !mixture[j].Locked);
  }
  Eigen::ArrayXXd logDensities(detail::BlockSize, static_cast<Eigen::Index>(mixture.Size()));
  for (Eigen::Index start = 0; start < n; start += detail::BlockSize)
  {
    const Eigen::Index count = std::min(detail::BlockSize, n - start);
    detail::BlockLogDensities(samples, start, count, prepared, logDensities);
    LogSumColumns(logDensities, count, prepared, mixture, true, state.LogLocked.segment(start, count));
    LogSumColumns(logDensities, count, prepared, mixture, false, state.LogUnlocked.segment(start, count));
    for (Eigen::Index i = 0; i < count; ++i)
    {
      Eigen::Index owner = 0;
      logDensities.row(i).maxCoeff(&owner);
      state.Owner[start + i] = static_cast<int>(owner);
    }
  }
  state.LogDensity = LogAddExp(state.LogLocked, state.LogUnlocked);
  state.UnlockedShare = (state.LogUnlocked - state.LogDensity).max(-40.0).exp();
  state.UnlockedMass = samples.Weights * state.UnlockedShare;
  state.MeanLogLikelihood = (samples.Weights * state.LogDensity).sum() / samples.TotalWeight;
  return std::isfinite(state.MeanLogLikelihood);
}

/// A subset of the points with their fixed mixture terms.
struct Subset
{
  ColumnSamples Points;
  Eigen::ArrayXd LogDensity;    // log p_old
  Eigen::ArrayXd UnlockedShare; // p_unlocked / p_old
  /// Unlocked responsibility mass of the points left out of the subset.
  double OutsideUnlockedMass = 0.0;
};

double UniformDouble(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

/// The support of one component, or a weight-proportional systematic sample of
/// it of at most maximumSize points (each kept point weighs a multiple of
/// supportWeight / maximumSize, so heavy bins keep their weight).
Subset SampleSupport(const ColumnSamples& samples, const MixtureState& state, int component,
  int maximumSize, std::mt19937_64& rng)
{
  std::vector<Eigen::Index> members;
  double supportWeight = 0.0;
  double supportUnlocked = 0.0;
  double totalUnlocked = 0.0;
  for (Eigen::Index i = 0; i < samples.Size(); ++i)
  {
    const double unlockedMass = state.UnlockedMass(i);
    totalUnlocked += unlockedMass;
    if (state.Owner[i] == component)
    {
      members.push_back(i);
      supportWeight += samples.Weights(i);
      supportUnlocked += unlockedMass;
    }
  }
  std::vector<std::pair<Eigen::Index, double>> chosen;
  if (maximumSize <= 0 || members.size() <= static_cast<std::size_t>(maximumSize))
  {
    for (Eigen::Index i : members)
    {
      chosen.emplace_back(i, samples.Weights(i));
    }
  }
  else
  {
    const double step = supportWeight / maximumSize;
    double next = step * UniformDouble(rng);
    double cumulative = 0.0;
    for (Eigen::Index i : members)
    {
      cumulative += samples.Weights(i);
      int hits = 0;
      while (next < cumulative && hits + static_cast<int>(chosen.size()) < 10 * maximumSize)
      {
        ++hits;
        next += step;
      }
      if (hits > 0)
      {
        chosen.emplace_back(i, hits * step);
      }
    }
  }
  Subset subset;
  const int d = samples.Dimension;
  const Eigen::Index m = static_cast<Eigen::Index>(chosen.size());
  subset.Points.Dimension = d;
  subset.Points.Coordinates.resize(m, d);
  subset.Points.Weights.resize(m);
  subset.LogDensity.resize(m);
  subset.UnlockedShare.resize(m);
  for (Eigen::Index r = 0; r < m; ++r)
  {
    const Eigen::Index i = chosen[r].first;
    subset.Points.Coordinates.row(r) = samples.Coordinates.row(i);
    subset.Points.Weights(r) = chosen[r].second;
    subset.LogDensity(r) = state.LogDensity(i);
    subset.UnlockedShare(r) = state.UnlockedShare(i);
  }
  subset.Points.TotalWeight = subset.Points.Weights.sum();
  subset.OutsideUnlockedMass = std::max(0.0, totalUnlocked - supportUnlocked);
  return subset;
}

/// Weighted mean and covariance (plus floor) of the points where mask is set.
bool WeightedMoments(const ColumnSamples& points, const Eigen::ArrayXd& weights,
  const Eigen::MatrixXd& floor, Eigen::VectorXd& mean, Eigen::MatrixXd& covariance, double& mass)
{
  mass = weights.sum();
  if (!(mass > 0.0))
  {
    return false;
  }
  const Eigen::MatrixXd x = points.Coordinates.matrix();
  mean = (x.transpose() * weights.matrix()) / mass;
  const Eigen::MatrixXd centred = x.rowwise() - mean.transpose();
  covariance = (centred.transpose() * (centred.array().colwise() * weights).matrix()) / mass;
  if (floor.size() != 0)
  {
    covariance += floor;
  }
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
  Eigen::LLT<Eigen::MatrixXd> check(covariance);
  return check.info() == Eigen::Success && covariance.allFinite() && mean.allFinite();
}

/// Splits the points in two by a few weighted 2-means steps from two seeds.
void TwoMeans(const ColumnSamples& points, Eigen::Index first, Eigen::Index second,
  Eigen::ArrayXd& nearFirst)
{
  Eigen::RowVectorXd a = points.Coordinates.row(first).matrix();
  Eigen::RowVectorXd b = points.Coordinates.row(second).matrix();
  const Eigen::MatrixXd x = points.Coordinates.matrix();
  nearFirst.resize(points.Size());
  for (int step = 0; step < TwoMeansSteps; ++step)
  {
    const Eigen::ArrayXd da = (x.rowwise() - a).rowwise().squaredNorm().array();
    const Eigen::ArrayXd db = (x.rowwise() - b).rowwise().squaredNorm().array();
    nearFirst = (da <= db).cast<double>();
    const double wa = (points.Weights * nearFirst).sum();
    const double wb = points.Weights.sum() - wa;
    if (!(wa > 0.0) || !(wb > 0.0))
    {
      return;
    }
    a = (x.transpose() * (points.Weights * nearFirst).matrix()).transpose() / wa;
    b = (x.transpose() * (points.Weights * (1.0 - nearFirst)).matrix()).transpose() / wb;
  }
}

struct Candidate
{
  GaussianComponent Component;
  double ApproximateGain = MinusInfinity;
};

/// p_new / p_old for a candidate of weight a, with p_new = p_L + c p_U + a phi,
/// c = (1 - L - a) / (1 - L): (1 - f) + c f + a phi / p_old, f = p_U / p_old.
/// One exp per point; the ratio is clamped to e^+-300 (no overflow, no
/// denormals).
Eigen::ArrayXd DensityRatio(const ArrayRef& logOld, const ArrayRef& unlockedShare, const ArrayRef& logPhi,
  double a, const MixtureState& state, Eigen::ArrayXd& phiRatio)
{
  const double share = 1.0 - state.LockedWeight;
  const double c = state.AnyUnlocked ? (share - a) / share : 0.0;
  phiRatio = a * (logPhi - logOld).max(-300.0).min(300.0).exp();
  return (1.0 - unlockedShare) + c * unlockedShare + phiRatio;
}

Eigen::ArrayXd ComponentLogDensities(const ColumnSamples& points, const GaussianComponent& component,
  bool& usable)
{
  GaussianMixture single(points.Dimension);
  GaussianComponent unit = component;
  unit.Weight = 1.0;
  single.Add(unit);
  std::vector<PreparedComponent> prepared;
  usable = detail::PrepareComponents(single, prepared);
  Eigen::ArrayXXd logDensities(points.Size(), 1);
  if (usable)
  {
    detail::BlockLogDensities(points, 0, points.Size(), prepared, logDensities);
  }
  return logDensities.col(0);
}

/// Partial EM: only the candidate (mean, covariance, weight) moves.
void PartialEM(const Subset& subset, const MixtureState& state, double totalWeight,
  const GreedySettings& settings, Candidate& candidate)
{
  const double share = 1.0 - state.LockedWeight;
  const double largestWeight = share * (1.0 - 1e-6);
  const Eigen::ArrayXd& weights = subset.Points.Weights;
  GaussianComponent& phi = candidate.Component;
  Eigen::ArrayXd phiRatio;
  for (int iteration = 0; iteration <= settings.PartialEMIterations; ++iteration)
  {
    bool usable = false;
    const Eigen::ArrayXd logPhi = ComponentLogDensities(subset.Points, phi, usable);
    if (!usable)
    {
      candidate.ApproximateGain = MinusInfinity;
      return;
    }
    const Eigen::ArrayXd ratio =
      DensityRatio(subset.LogDensity, subset.UnlockedShare, logPhi, phi.Weight, state, phiRatio);
    const double c = state.AnyUnlocked ? (share - phi.Weight) / share : 0.0;
    if (iteration == settings.PartialEMIterations)
    {
      // Points outside the support lose the factor c on their unlocked part.
      const double outside = state.AnyUnlocked ? subset.OutsideUnlockedMass * std::log(c) : 0.0;
      candidate.ApproximateGain = (weights * ratio.log()).sum() + outside;
      return;
    }
    const Eigen::ArrayXd responsibility = weights * phiRatio / ratio;
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance;
    double mass = 0.0;
    if (!WeightedMoments(subset.Points, responsibility, settings.EM.CovarianceFloor, mean, covariance, mass) ||
      mass < 1e-12 * totalWeight)
    {
      candidate.ApproximateGain = MinusInfinity;
      return;
    }
    phi.Mean = mean;
    phi.Covariance = covariance;
    if (state.AnyUnlocked)
    {
      const double unlockedMass =
        (weights * c * subset.UnlockedShare / ratio).sum() + subset.OutsideUnlockedMass;
      phi.Weight = std::min(largestWeight, share * mass / (mass + unlockedMass));
    }
  }
}

/// Exact gain in total weighted log-likelihood from adding the candidate,
/// block by block (no large temporaries).
double ExactGain(const ColumnSamples& samples, const MixtureState& state, const GaussianComponent& phi)
{
  GaussianMixture single(samples.Dimension);
  GaussianComponent unit = phi;
  unit.Weight = 1.0;
  single.Add(unit);
  std::vector<PreparedComponent> prepared;
  if (!detail::PrepareComponents(single, prepared))
  {
    return MinusInfinity;
  }
  Eigen::ArrayXXd logPhi(detail::BlockSize, 1);
  double gain = 0.0;
  for (Eigen::Index start = 0; start < samples.Size(); start += detail::BlockSize)
  {
    const Eigen::Index n = std::min(detail::BlockSize, samples.Size() - start);
    detail::BlockLogDensities(samples, start, n, prepared, logPhi);
    Eigen::ArrayXd phiRatio;
    const Eigen::ArrayXd ratio = DensityRatio(state.LogDensity.segment(start, n),
      state.UnlockedShare.segment(start, n), logPhi.col(0).head(n), phi.Weight, state, phiRatio);
    gain += (samples.Weights.segment(start, n) * ratio.log()).sum();
  }
  return std::isfinite(gain) ? gain : MinusInfinity;
}

/// Candidates from one component's support.
void ProposeCandidates(const ColumnSamples& samples, const MixtureState& state, int component,
  const GreedySettings& settings, std::mt19937_64& rng, std::vector<Candidate>& candidates)
{
  const Subset subset = SampleSupport(samples, state, component, settings.SupportSampleSize, rng);
  const Eigen::Index m = subset.Points.Size();
  if (m < 2)
  {
    return;
  }
  const double share = 1.0 - state.LockedWeight;
  const int pairs = (settings.CandidatesPerComponent + 1) / 2;
  int made = 0;
  for (int pair = 0; pair < pairs; ++pair)
  {
    Eigen::Index first = static_cast<Eigen::Index>(rng() % static_cast<std::uint64_t>(m));
    Eigen::Index second = first;
    for (int attempt = 0; attempt < 16 && (second == first ||
      subset.Points.Coordinates.row(second).isApprox(subset.Points.Coordinates.row(first), 0.0));
         ++attempt)
    {
      second = static_cast<Eigen::Index>(rng() % static_cast<std::uint64_t>(m));
    }
    if (second == first)
    {
      continue;
    }
    Eigen::ArrayXd nearFirst;
    TwoMeans(subset.Points, first, second, nearFirst);
    for (int half = 0; half < 2 && made < settings.CandidatesPerComponent; ++half, ++made)
    {
      const Eigen::ArrayXd weights =
        subset.Points.Weights * (half == 0 ? nearFirst : (1.0 - nearFirst));
      Candidate candidate;
      double mass = 0.0;
      if (!WeightedMoments(subset.Points, weights, settings.EM.CovarianceFloor,
            candidate.Component.Mean, candidate.Component.Covariance, mass))
      {
        continue;
      }
      // The paper's initial weight: half the half's share of the data.
      candidate.Component.Weight = state.AnyUnlocked
        ? std::min(0.5 * share, 0.5 * mass / samples.TotalWeight)
        : share;
      PartialEM(subset, state, samples.TotalWeight, settings, candidate);
      if (candidate.ApproximateGain != MinusInfinity)
      {
        candidates.push_back(candidate);
      }
    }
  }
}

std::uint64_t InsertionSeed(std::uint64_t seed, std::size_t components)
{
  return seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(components) + 1));
}

/// Scales the unlocked weights so that all weights sum to 1. An edited set's
/// weights need not (an ETF added by hand has weight 1), and insertion
/// compares likelihoods: an unnormalised start is credited log(sum of
/// weights) that no refit, whose weights do sum to 1, can match, so nothing
/// would ever be inserted. Locked components keep their weights.
void NormalizeUnlockedWeights(GaussianMixture& mixture)
{
  double locked = 0.0;
  double unlocked = 0.0;
  for (const GaussianComponent& component : mixture.GetComponents())
  {
    (component.Locked ? locked : unlocked) += component.Weight;
  }
  if (!(unlocked > 0.0) || !std::isfinite(unlocked) || !(locked < 1.0))
  {
    return; // nothing to scale, or no weight left: the caller refuses
  }
  const double scale = (1.0 - locked) / unlocked;
  for (GaussianComponent& component : mixture.GetComponents())
  {
    if (!component.Locked)
    {
      component.Weight *= scale;
    }
  }
}

/// One greedy insertion on prepared columns; false leaves mixture untouched.
bool InsertIntoColumns(const ColumnSamples& samples, GaussianMixture& input,
  const GreedySettings& settings, double& meanLogLikelihood, int& emIterations)
{
  GaussianMixture mixture = input;
  NormalizeUnlockedWeights(mixture);
  MixtureState state;
  if (mixture.Empty() || !ComputeState(samples, mixture, state) ||
    !(state.LockedWeight < 1.0 - 1e-9))
  {
    return false; // nothing to evaluate, or no weight left for a new component
  }
  std::mt19937_64 rng(InsertionSeed(settings.Seed, mixture.Size()));
  std::vector<Candidate> candidates;
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    ProposeCandidates(samples, state, static_cast<int>(j), settings, rng, candidates);
  }
  if (candidates.empty())
  {
    return false;
  }
  // Stable: ties keep proposal order, so the choice is deterministic.
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b) { return a.ApproximateGain > b.ApproximateGain; });
  const std::size_t scored = std::min<std::size_t>(ExactlyScoredCandidates, candidates.size());
  double bestGain = MinusInfinity;
  std::size_t best = 0;
  for (std::size_t c = 0; c < scored; ++c)
  {
    const double gain = ExactGain(samples, state, candidates[c].Component);
    if (gain > bestGain)
    {
      bestGain = gain;
      best = c;
    }
  }
  // A best gain <= 0 still goes on to full EM: on exactly Gaussian clusters
  // partial EM gains almost nothing, yet the refit may still raise the
  // likelihood; only the refit's result decides.
  if (bestGain == MinusInfinity)
  {
    return false;
  }
  GaussianMixture grown = mixture;
  const double share = 1.0 - state.LockedWeight;
  const double a = candidates[best].Component.Weight;
  for (GaussianComponent& component : grown.GetComponents())
  {
    if (!component.Locked)
    {
      component.Weight *= (share - a) / share;
    }
  }
  grown.Add(candidates[best].Component);
  const EMReport em = detail::FitColumns(samples, grown, settings.EM);
  if (!em.InputValid || !(em.MeanLogLikelihood > state.MeanLogLikelihood))
  {
    return false;
  }
  input = grown;
  meanLogLikelihood = em.MeanLogLikelihood;
  emIterations += em.Iterations;
  return true;
}

double BayesianInformationCriterion(const GaussianMixture& mixture, double meanLogLikelihood,
  double totalWeight)
{
  return -2.0 * totalWeight * meanLogLikelihood + mixture.FreeParameterCount() * std::log(totalWeight);
}

/// The weighted mean and covariance of all the data, as one component.
bool SingleComponent(const ColumnSamples& samples, const Eigen::MatrixXd& floor, GaussianMixture& mixture)
{
  GaussianComponent component;
  double mass = 0.0;
  if (!WeightedMoments(samples, samples.Weights, floor, component.Mean, component.Covariance, mass))
  {
    return false;
  }
  component.Weight = 1.0;
  mixture = GaussianMixture(samples.Dimension);
  mixture.Add(component);
  return true;
}

} // namespace

GaussianMixture FitGreedyMixture(const WeightedSamples& samples, const GreedySettings& settings,
  GreedyReport* report)
{
  GreedyReport local;
  GreedyReport& out = report ? *report : local;
  out = GreedyReport();
  GaussianMixture mixture(samples.Dimension);
  ColumnSamples columns;
  if (!detail::MakeColumnSamples(samples, columns))
  {
    out.StopReason = "invalid samples (NaN, negative or zero total weight)";
    return mixture;
  }
  if (!SingleComponent(columns, settings.EM.CovarianceFloor, mixture))
  {
    out.StopReason = "degenerate data: the covariance is singular (set a covariance floor)";
    return mixture;
  }
  const EMReport first = detail::FitColumns(columns, mixture, settings.EM);
  double current = first.MeanLogLikelihood;
  out.MeanLogLikelihood = current;
  out.StopReason = "reached MaximumComponents";
  while (static_cast<int>(mixture.Size()) < settings.MaximumComponents)
  {
    GaussianMixture grown = mixture;
    double next = current;
    int iterations = 0;
    if (!InsertIntoColumns(columns, grown, settings, next, iterations))
    {
      out.StopReason = "no candidate raises the likelihood";
      break;
    }
    if (settings.Criterion == ComponentCountCriterion::LikelihoodGain &&
      next - current < settings.MinimumGain)
    {
      out.StopReason = "likelihood gain below MinimumGain";
      break;
    }
    if (settings.Criterion == ComponentCountCriterion::BIC &&
      BayesianInformationCriterion(grown, next, columns.TotalWeight) >=
        BayesianInformationCriterion(mixture, current, columns.TotalWeight))
    {
      out.StopReason = "BIC stopped falling";
      break;
    }
    mixture = grown;
    current = next;
    out.Insertions++;
    out.EMIterations += iterations;
    out.MeanLogLikelihood = current;
    if (settings.Progress)
    {
      settings.Progress(static_cast<int>(mixture.Size()), settings.MaximumComponents);
    }
  }
  return mixture;
}

bool InsertComponent(const WeightedSamples& samples, GaussianMixture& mixture,
  const GreedySettings& settings, GreedyReport* report)
{
  GreedyReport local;
  GreedyReport& out = report ? *report : local;
  out = GreedyReport();
  ColumnSamples columns;
  if (mixture.GetDimension() != samples.Dimension || !detail::MakeColumnSamples(samples, columns))
  {
    out.StopReason = "invalid samples or dimension mismatch";
    return false;
  }
  if (mixture.Empty())
  {
    out.StopReason = "empty mixture: use FitGreedyMixture";
    return false;
  }
  double next = 0.0;
  if (!InsertIntoColumns(columns, mixture, settings, next, out.EMIterations))
  {
    out.StopReason = "no candidate raises the likelihood";
    return false;
  }
  out.Insertions = 1;
  out.MeanLogLikelihood = next;
  out.StopReason = "inserted";
  if (settings.Progress)
  {
    settings.Progress(static_cast<int>(mixture.Size()), static_cast<int>(mixture.Size()));
  }
  return true;
}

} // namespace etf
