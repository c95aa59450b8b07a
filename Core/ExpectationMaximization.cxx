// Weighted EM for full-covariance Gaussian mixtures.
//
// The samples are weighted points: for a histogram, the centre of each
// non-empty bin weighted by its count. The E-step and the M-step's sufficient
// statistics are fused into one pass over blocks of points, vectorised over
// the points of a block (coordinates are stored column-wise). The pass needs
// no allocation: each thread owns its scratch arrays, each block writes its
// own partial sums, and the partial sums are reduced in block order, so the
// result is bit-identical whatever the thread count.
//
// Covariance floor. A bin centre stands for all the values in the bin, so the
// spread inside one bin is hidden: for bin widths h_i it is the variance of a
// uniform distribution, h_i^2 / 12 per axis (BinCovarianceFloor). Adding it
// to every fitted covariance after each M-step puts that spread back, and it
// stops a component collapsing onto a single bin, such as the Engine CT's
// point mass of air at (0, 0) that holds a third of the voxels (a
// collapsed component would have an unbounded likelihood).
//
// Locked components take part in the E-step with their fixed parameters but
// are never written: their Weight, Mean and Covariance stay bit-identical.
// The unlocked weights share 1 - sum(locked weights), in proportion to their
// responsibilities (the constrained maximum of the M-step).
//
// Empty components. An unlocked component whose responsibility mass falls
// below 1e-12 of the total weight keeps its Mean and Covariance frozen (they
// cannot be estimated) and gets the weight of its mass, i.e. about 0; it is
// not dropped, so component indices stay stable for callers. A covariance
// that is not positive definite after the update (possible only without a
// floor) also keeps the previous mean and covariance.
#include "ExpectationMaximization.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

namespace etf
{
namespace detail
{

namespace
{
constexpr double LogTwoPi = 1.8378770664093454835606594728112;
constexpr double MinusInfinity = -std::numeric_limits<double>::infinity();

/// Runs work(block, thread) for every block, thread t taking blocks t, t+T...
template <typename Work>
void ForEachBlock(Eigen::Index blocks, int threads, const Work& work)
{
  if (threads <= 1 || blocks < 2)
  {
    for (Eigen::Index b = 0; b < blocks; ++b)
    {
      work(b, 0);
    }
    return;
  }
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
  {
    workers.emplace_back([&, t]() {
      for (Eigen::Index b = t; b < blocks; b += threads)
      {
        work(b, t);
      }
    });
  }
  for (Eigen::Index b = 0; b < blocks; b += threads)
  {
    work(b, 0);
  }
  for (std::thread& worker : workers)
  {
    worker.join();
  }
}

int ThreadCount(int requested, Eigen::Index points, std::size_t components)
{
  if (requested <= 0)
  {
    const unsigned hardware = std::thread::hardware_concurrency();
    requested = static_cast<int>(std::min(2u, std::max(1u, hardware)));
  }
  // Below this much work a thread start costs more than it saves.
  const double work = static_cast<double>(points) * static_cast<double>(components);
  return work < 40000.0 ? 1 : requested;
}

bool IsFiniteMatrix(const Eigen::MatrixXd& m)
{
  return m.allFinite();
}

bool ValidComponentShapes(const GaussianMixture& mixture)
{
  const int d = mixture.GetDimension();
  for (const GaussianComponent& c : mixture.GetComponents())
  {
    if (c.Mean.size() != d || c.Covariance.rows() != d || c.Covariance.cols() != d ||
      !c.Mean.allFinite() || !IsFiniteMatrix(c.Covariance) || !std::isfinite(c.Weight) ||
      c.Weight < 0.0)
    {
      return false;
    }
  }
  return true;
}

double LockedWeight(const GaussianMixture& mixture)
{
  double locked = 0.0;
  for (const GaussianComponent& c : mixture.GetComponents())
  {
    locked += c.Locked ? c.Weight : 0.0;
  }
  return locked;
}

/// Sufficient statistics of one component over one block, taken about the
/// component's current mean (so the covariance update does not cancel).
struct ComponentSums
{
  double Mass = 0.0;
  Eigen::VectorXd First;  // sum r (x - mu)
  Eigen::MatrixXd Second; // sum r (x - mu)(x - mu)^T, lower triangle
};

struct BlockSums
{
  double WeightedLogLikelihood = 0.0;
  std::vector<ComponentSums> Components;
};

struct Scratch
{
  Eigen::ArrayXXd LogDensities; // B x k
  Eigen::ArrayXd Largest;
  Eigen::ArrayXd Sum;
  Eigen::ArrayXXd Offsets;      // B x d
  Eigen::ArrayXd Weighted;
  std::vector<char> Absent; // per component: no responsibility in this block
};

/// E-step on one block plus the M-step sums of the unlocked components.
void AccumulateBlock(const ColumnSamples& samples, Eigen::Index block,
  const std::vector<PreparedComponent>& prepared, const std::vector<char>& updated,
  Scratch& scratch, BlockSums& sums)
{
  const Eigen::Index start = block * BlockSize;
  const Eigen::Index n = std::min(BlockSize, samples.Size() - start);
  const int d = samples.Dimension;
  const std::size_t k = prepared.size();
  BlockLogDensities(samples, start, n, prepared, scratch.LogDensities);

  auto largest = scratch.Largest.head(n);
  largest = scratch.LogDensities.col(0).head(n);
  for (std::size_t j = 1; j < k; ++j)
  {
    largest = largest.max(scratch.LogDensities.col(j).head(n));
  }
  auto sum = scratch.Sum.head(n);
  sum.setZero();
  for (std::size_t j = 0; j < k; ++j)
  {
    auto column = scratch.LogDensities.col(j).head(n);
    // A component more than e^40 below the best one at every point of the
    // block is below rounding there: skip it (blocks are spatially compact,
    // see MakeColumnSamples, so most far components are skipped).
    scratch.Absent[j] =
      prepared[j].LogScale == MinusInfinity || (column - largest).maxCoeff() < -40.0 ? 1 : 0;
    if (scratch.Absent[j])
    {
      continue;
    }
    // Clamped: far smaller values would make denormals that slow the pass.
    column = (column - largest).max(-40.0).exp();
    sum += column;
  }
  const auto weights = samples.Weights.segment(start, n);
  sums.WeightedLogLikelihood = (weights * (largest + sum.log())).sum();
  // Weighted responsibilities w_i r_ij, reusing the sum buffer for w_i / s_i.
  sum = weights / sum;

  for (std::size_t j = 0; j < k; ++j)
  {
    ComponentSums& c = sums.Components[j];
    if (!updated[j])
    {
      continue;
    }
    if (scratch.Absent[j])
    {
      c.Mass = 0.0;
      c.First.setZero();
      c.Second.setZero();
      continue;
    }
    auto r = scratch.Weighted.head(n);
    r = scratch.LogDensities.col(j).head(n) * sum;
    c.Mass = r.sum();
    for (int a = 0; a < d; ++a)
    {
      scratch.Offsets.col(a).head(n) =
        samples.Coordinates.col(a).segment(start, n) - prepared[j].Mean(a);
    }
    for (int a = 0; a < d; ++a)
    {
      const auto offset = scratch.Offsets.col(a).head(n);
      c.First(a) = (r * offset).sum();
      for (int b = 0; b <= a; ++b)
      {
        c.Second(a, b) = (r * offset * scratch.Offsets.col(b).head(n)).sum();
      }
    }
  }
}

/// One fused pass: returns the weighted log-likelihood sum and the M-step
/// sums (reduced in block order) of every component marked in updated.
double EvaluateAndAccumulate(const ColumnSamples& samples,
  const std::vector<PreparedComponent>& prepared, const std::vector<char>& updated, int threads,
  std::vector<Scratch>& scratch, std::vector<BlockSums>& blocks, std::vector<ComponentSums>& total)
{
  ForEachBlock(static_cast<Eigen::Index>(blocks.size()), threads,
    [&](Eigen::Index b, int t) { AccumulateBlock(samples, b, prepared, updated, scratch[t], blocks[b]); });
  double logLikelihood = 0.0;
  for (ComponentSums& c : total)
  {
    c.Mass = 0.0;
    c.First.setZero();
    c.Second.setZero();
  }
  for (const BlockSums& block : blocks)
  {
    logLikelihood += block.WeightedLogLikelihood;
    for (std::size_t j = 0; j < total.size(); ++j)
    {
      if (updated[j])
      {
        total[j].Mass += block.Components[j].Mass;
        total[j].First += block.Components[j].First;
        total[j].Second += block.Components[j].Second;
      }
    }
  }
  return logLikelihood;
}

/// The M-step of the unlocked components, from sums about the old means.
void MaximizationStep(const std::vector<ComponentSums>& sums, const std::vector<char>& updated,
  double unlockedShare, double totalWeight, const Eigen::MatrixXd& floor, GaussianMixture& mixture)
{
  double unlockedMass = 0.0;
  for (std::size_t j = 0; j < sums.size(); ++j)
  {
    unlockedMass += updated[j] ? sums[j].Mass : 0.0;
  }
  if (!(unlockedMass > 0.0))
  {
    return; // the locked components explain every point: nothing to learn
  }
  const double emptyMass = 1e-12 * totalWeight;
  for (std::size_t j = 0; j < sums.size(); ++j)
  {
    if (!updated[j])
    {
      continue;
    }
    GaussianComponent& component = mixture[j];
    const ComponentSums& s = sums[j];
    component.Weight = unlockedShare * (s.Mass / unlockedMass);
    if (!(s.Mass > emptyMass))
    {
      continue; // empty: mean and covariance frozen
    }
    const Eigen::VectorXd shift = s.First / s.Mass;
    Eigen::MatrixXd covariance = s.Second.selfadjointView<Eigen::Lower>();
    covariance /= s.Mass;
    covariance -= shift * shift.transpose();
    if (floor.size() != 0)
    {
      covariance += floor;
    }
    covariance = 0.5 * (covariance + covariance.transpose()).eval();
    Eigen::LLT<Eigen::MatrixXd> check(covariance);
    if (check.info() != Eigen::Success || !covariance.allFinite() || !shift.allFinite())
    {
      continue; // not positive definite: keep the previous estimate
    }
    component.Mean += shift;
    component.Covariance = covariance;
  }
}

bool Converged(double previous, double current, double tolerance)
{
  return current - previous <= tolerance * std::max(1.0, std::abs(previous));
}

/// Orders points along a Morton (Z-order) curve of their first (up to three)
/// coordinates, so that each block of the passes covers a compact region and
/// far components can be skipped per block. Ties keep input order.
void SortSpatially(const WeightedSamples& samples, std::vector<std::size_t>& order)
{
  const int d = std::min(samples.Dimension, 3);
  const int bits = d == 1 ? 16 : (d == 2 ? 8 : 6); // cells much finer than a block
  std::vector<double> low(d, std::numeric_limits<double>::infinity());
  std::vector<double> high(d, -std::numeric_limits<double>::infinity());
  for (std::size_t i : order)
  {
    for (int a = 0; a < d; ++a)
    {
      low[a] = std::min(low[a], samples.Point(i)[a]);
      high[a] = std::max(high[a], samples.Point(i)[a]);
    }
  }
  const double cells = static_cast<double>((1u << bits) - 1);
  std::vector<std::uint32_t> keys(order.size());
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    std::uint32_t key = 0;
    for (int a = 0; a < d; ++a)
    {
      const double range = high[a] - low[a];
      const std::uint32_t cell = range > 0.0
        ? static_cast<std::uint32_t>((samples.Point(order[r])[a] - low[a]) / range * cells)
        : 0u;
      for (int bit = 0; bit < bits; ++bit)
      {
        key |= ((cell >> bit) & 1u) << (bit * d + a);
      }
    }
    keys[r] = key;
  }
  // Counting sort on the key: linear time, stable (ties keep input order).
  std::vector<std::size_t> offsets((std::size_t(1) << (bits * d)) + 1, 0);
  for (std::uint32_t key : keys)
  {
    ++offsets[key + 1];
  }
  for (std::size_t c = 1; c < offsets.size(); ++c)
  {
    offsets[c] += offsets[c - 1];
  }
  std::vector<std::size_t> sorted(order.size());
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    sorted[offsets[keys[r]]++] = order[r];
  }
  order.swap(sorted);
}

} // namespace

bool MakeColumnSamples(const WeightedSamples& samples, ColumnSamples& columns)
{
  columns = ColumnSamples();
  const int d = samples.Dimension;
  if (d < 1 || samples.Coordinates.size() != samples.Weights.size() * static_cast<std::size_t>(d))
  {
    return false;
  }
  Eigen::Index used = 0;
  double total = 0.0;
  for (std::size_t i = 0; i < samples.Size(); ++i)
  {
    const double w = samples.Weights[i];
    if (!std::isfinite(w) || w < 0.0)
    {
      return false;
    }
    const double* x = samples.Point(i);
    for (int a = 0; a < d; ++a)
    {
      if (!std::isfinite(x[a]))
      {
        return false;
      }
    }
    used += w > 0.0 ? 1 : 0;
    total += w;
  }
  if (!(total > 0.0) || !std::isfinite(total))
  {
    return false;
  }
  std::vector<std::size_t> order;
  order.reserve(used);
  for (std::size_t i = 0; i < samples.Size(); ++i)
  {
    if (samples.Weights[i] > 0.0)
    {
      order.push_back(i);
    }
  }
  SortSpatially(samples, order);
  columns.Dimension = d;
  columns.Coordinates.resize(used, d);
  columns.Weights.resize(used);
  for (Eigen::Index row = 0; row < used; ++row)
  {
    for (int a = 0; a < d; ++a)
    {
      columns.Coordinates(row, a) = samples.Point(order[row])[a];
    }
    columns.Weights(row) = samples.Weights[order[row]];
  }
  columns.TotalWeight = total;
  return true;
}

bool PrepareComponents(const GaussianMixture& mixture, std::vector<PreparedComponent>& prepared)
{
  const int d = mixture.GetDimension();
  prepared.resize(mixture.Size());
  bool anyUsable = false;
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    const GaussianComponent& c = mixture[j];
    PreparedComponent& p = prepared[j];
    p.Mean = c.Mean;
    p.InverseFactor = Eigen::MatrixXd::Zero(d, d);
    p.LogScale = MinusInfinity;
    Eigen::LLT<Eigen::MatrixXd> llt(c.Covariance);
    if (!(c.Weight > 0.0) || llt.info() != Eigen::Success)
    {
      continue;
    }
    const Eigen::MatrixXd factor = llt.matrixL();
    p.InverseFactor = factor.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(d, d));
    const double logDet = 2.0 * factor.diagonal().array().log().sum();
    p.LogScale = std::log(c.Weight) - 0.5 * (d * LogTwoPi + logDet);
    if (!std::isfinite(p.LogScale) || !p.InverseFactor.allFinite())
    {
      p.LogScale = MinusInfinity;
      continue;
    }
    anyUsable = true;
  }
  return anyUsable;
}

void BlockLogDensities(const ColumnSamples& samples, Eigen::Index start, Eigen::Index count,
  const std::vector<PreparedComponent>& prepared, Eigen::ArrayXXd& logDensities)
{
  const int d = samples.Dimension;
  for (std::size_t j = 0; j < prepared.size(); ++j)
  {
    const PreparedComponent& p = prepared[j];
    auto out = logDensities.col(j).head(count);
    if (p.LogScale == MinusInfinity)
    {
      out.setConstant(MinusInfinity);
    }
    else if (d == 2)
    {
      // The hot case (2D histograms), fused into one vectorised expression.
      const auto x0 = samples.Coordinates.col(0).segment(start, count) - p.Mean(0);
      const auto x1 = samples.Coordinates.col(1).segment(start, count) - p.Mean(1);
      const double a = p.InverseFactor(0, 0);
      const double b = p.InverseFactor(1, 0);
      const double c = p.InverseFactor(1, 1);
      out = p.LogScale - 0.5 * ((a * x0).square() + (b * x0 + c * x1).square());
    }
    else
    {
      // Any dimension: accumulate |L^-1 (x - mu)|^2 row by row.
      out.setConstant(0.0);
      for (int r = 0; r < d; ++r)
      {
        Eigen::ArrayXd z = Eigen::ArrayXd::Zero(count);
        for (int c = 0; c <= r; ++c)
        {
          z += p.InverseFactor(r, c) * (samples.Coordinates.col(c).segment(start, count) - p.Mean(c));
        }
        out += z.square();
      }
      out = p.LogScale - 0.5 * out;
    }
  }
}

EMReport FitColumns(const ColumnSamples& samples, GaussianMixture& mixture, const EMSettings& settings)
{
  EMReport report;
  const int d = mixture.GetDimension();
  const std::size_t k = mixture.Size();
  const double locked = LockedWeight(mixture);
  const bool floorOk = settings.CovarianceFloor.size() == 0 ||
    (settings.CovarianceFloor.rows() == d && settings.CovarianceFloor.cols() == d &&
      settings.CovarianceFloor.allFinite());
  std::vector<PreparedComponent> prepared;
  if (k == 0 || samples.Dimension != d || samples.Size() == 0 || !(samples.TotalWeight > 0.0) ||
    !ValidComponentShapes(mixture) || locked > 1.0 + 1e-9 || !floorOk ||
    !PrepareComponents(mixture, prepared))
  {
    report.InputValid = false;
    return report;
  }

  std::vector<char> updated(k);
  for (std::size_t j = 0; j < k; ++j)
  {
    updated[j] = mixture[j].Locked ? 0 : 1;
  }
  const Eigen::Index blockCount = (samples.Size() + BlockSize - 1) / BlockSize;
  const int threads = ThreadCount(settings.Threads, samples.Size(), k);
  ComponentSums zero{ 0.0, Eigen::VectorXd::Zero(d), Eigen::MatrixXd::Zero(d, d) };
  std::vector<ComponentSums> total(k, zero);
  std::vector<BlockSums> blocks(blockCount, BlockSums{ 0.0, total });
  std::vector<Scratch> scratch(threads);
  for (Scratch& s : scratch)
  {
    s.LogDensities.resize(BlockSize, static_cast<Eigen::Index>(k));
    s.Largest.resize(BlockSize);
    s.Sum.resize(BlockSize);
    s.Offsets.resize(BlockSize, d);
    s.Weighted.resize(BlockSize);
    s.Absent.assign(k, 0);
  }

  const double unlockedShare = std::max(0.0, 1.0 - locked);
  const double invTotal = 1.0 / samples.TotalWeight;
  double current =
    invTotal * EvaluateAndAccumulate(samples, prepared, updated, threads, scratch, blocks, total);
  if (!std::isfinite(current))
  {
    report.InputValid = false;
    return report;
  }
  report.History.push_back(current);
  report.MeanLogLikelihood = current;
  const bool anyUnlocked = std::find(updated.begin(), updated.end(), 1) != updated.end();
  if (!anyUnlocked)
  {
    report.Converged = true; // nothing to fit
    return report;
  }
  for (int iteration = 0; iteration < settings.MaximumIterations; ++iteration)
  {
    GaussianMixture previous = mixture;
    MaximizationStep(total, updated, unlockedShare, samples.TotalWeight, settings.CovarianceFloor,
      mixture);
    const bool usable = PrepareComponents(mixture, prepared);
    const double next = usable
      ? invTotal * EvaluateAndAccumulate(samples, prepared, updated, threads, scratch, blocks, total)
      : std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(next))
    {
      mixture = previous; // never hand out a mixture whose likelihood is not finite
      break;
    }
    report.Iterations = iteration + 1;
    report.History.push_back(next);
    report.MeanLogLikelihood = next;
    const bool done = Converged(current, next, settings.Tolerance);
    current = next;
    if (done)
    {
      report.Converged = true;
      break;
    }
  }
  return report;
}

} // namespace detail

EMReport FitExpectationMaximization(const WeightedSamples& samples, GaussianMixture& mixture,
  const EMSettings& settings)
{
  detail::ColumnSamples columns;
  if (!detail::MakeColumnSamples(samples, columns))
  {
    EMReport report;
    report.InputValid = false;
    return report;
  }
  return detail::FitColumns(columns, mixture, settings);
}

Eigen::MatrixXd BinCovarianceFloor(const Eigen::VectorXd& binWidths)
{
  return (binWidths.array().square() / 12.0).matrix().asDiagonal();
}

} // namespace etf
