// Greedy EM: the component count (LikelihoodGain, BIC, Fixed), insertion
// around a locked user-edited component, determinism, invalid input, and a
// timing print on a 40,000-bin 2D histogram like the Engine CT's.
#include "GreedyMixtureFitter.h"
#include "etfTestUtilities.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <map>
#include <random>

namespace
{
using etf_test::Histogram;
using etf_test::SameBits;


etf::GaussianComponent MakeComponent(double weight, const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov)
{
  etf::GaussianComponent c;
  c.Weight = weight;
  c.Mean = mean;
  c.Covariance = cov;
  return c;
}

/// k well separated clusters on a circle of radius 12, sigmas 0.6..1.1,
/// unequal weights.
etf::GaussianMixture Clusters(int k)
{
  etf::GaussianMixture truth(2);
  double total = 0.0;
  for (int j = 0; j < k; ++j)
  {
    total += 1.0 + 0.3 * j;
  }
  for (int j = 0; j < k; ++j)
  {
    const double angle = 2.0 * M_PI * j / k;
    const double s = 0.6 + 0.1 * j;
    Eigen::Matrix2d cov;
    cov << s * s, 0.3 * s * s * (j % 2 ? 1 : -1), 0.3 * s * s * (j % 2 ? 1 : -1), 0.7 * s * s;
    truth.Add(MakeComponent((1.0 + 0.3 * j) / total, 12.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle)), cov));
  }
  return truth;
}

etf::WeightedSamples Draw(const etf::GaussianMixture& truth, int count, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  etf::WeightedSamples samples;
  samples.Dimension = 2;
  for (int i = 0; i < count; ++i)
  {
    double u = uniform(rng);
    std::size_t j = 0;
    while (j + 1 < truth.Size() && u > truth[j].Weight)
    {
      u -= truth[j].Weight;
      ++j;
    }
    const Eigen::Matrix2d factor = Eigen::LLT<Eigen::Matrix2d>(Eigen::Matrix2d(truth[j].Covariance)).matrixL();
    const Eigen::Vector2d x = Eigen::Vector2d(truth[j].Mean) + factor * Eigen::Vector2d(normal(rng), normal(rng));
    samples.Add(x.data(), 1.0);
  }
  return samples;
}

/// Every true cluster has its own fitted (unlocked) component whose mean is
/// within the given number of the cluster's sigmas.
void CheckClustersFound(const etf::GaussianMixture& truth, const etf::GaussianMixture& fit, double sigmas)
{
  std::vector<bool> used(fit.Size(), false);
  for (std::size_t t = 0; t < truth.Size(); ++t)
  {
    std::size_t best = fit.Size();
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < fit.Size(); ++j)
    {
      const double distance = (fit[j].Mean - truth[t].Mean).norm();
      if (!used[j] && !fit[j].Locked && distance < bestDistance)
      {
        bestDistance = distance;
        best = j;
      }
    }
    const double sigma = std::sqrt(truth[t].Covariance.trace() / 2.0);
    ETF_CHECK(best < fit.Size());
    ETF_CHECK_NEAR(bestDistance, 0.0, sigmas * sigma);
    if (best < fit.Size())
    {
      used[best] = true;
    }
  }
}

/// Finite parameters, positive definite covariances, weights summing to 1.
bool IsValidMixture(const etf::GaussianMixture& m)
{
  double total = 0.0;
  for (const auto& c : m.GetComponents())
  {
    if (!std::isfinite(c.Weight) || c.Weight < 0.0 || !c.Mean.allFinite() || !c.Covariance.allFinite() ||
      Eigen::LLT<Eigen::MatrixXd>(c.Covariance).info() != Eigen::Success)
    {
      return false;
    }
    total += c.Weight;
  }
  return !m.Empty() && std::abs(total - 1.0) < 1e-9;
}

etf::GreedySettings DefaultSettings(double binWidth)
{
  etf::GreedySettings settings;
  settings.MaximumComponents = 10;
  settings.EM.CovarianceFloor = Eigen::Matrix2d::Identity() * (binWidth * binWidth / 12.0);
  return settings;
}

void TestComponentCount()
{
  for (int k : { 3, 5 })
  {
    const etf::GaussianMixture truth = Clusters(k);
    const etf::WeightedSamples points = Draw(truth, 3000 * k, 100 + k);
    const etf::WeightedSamples histogram = Histogram(points, 0.1);
    for (auto criterion : { etf::ComponentCountCriterion::LikelihoodGain, etf::ComponentCountCriterion::BIC })
    {
      for (int binned = 0; binned < 2; ++binned)
      {
        etf::GreedySettings settings = DefaultSettings(binned ? 0.1 : 0.01);
        settings.Criterion = criterion;
        etf::GreedyReport report;
        const etf::GaussianMixture fit =
          etf::FitGreedyMixture(binned ? histogram : points, settings, &report);
        const bool ok = static_cast<int>(fit.Size()) == k;
        std::cout << "k=" << k << (criterion == etf::ComponentCountCriterion::BIC ? " BIC" : " gain")
                  << (binned ? " histogram" : " points") << ": found " << fit.Size() << " ("
                  << report.StopReason << ")\n";
        ETF_CHECK(ok);
        // The criterion itself stopped the insertion, not a failed insertion.
        ETF_CHECK(std::strcmp(report.StopReason,
                    criterion == etf::ComponentCountCriterion::BIC ? "BIC stopped falling"
                                                                   : "likelihood gain below MinimumGain") == 0);
        ETF_CHECK(report.Insertions == static_cast<int>(fit.Size()) - 1);
        ETF_CHECK(IsValidMixture(fit));
        if (ok)
        {
          CheckClustersFound(truth, fit, 0.1);
        }
        ETF_CHECK_NEAR(report.MeanLogLikelihood, fit.MeanLogLikelihood(binned ? histogram : points), 1e-9);
      }
    }
  }
}

void TestGainThreshold()
{
  // A gain threshold above any possible gain keeps the single component.
  const etf::GaussianMixture truth = Clusters(3);
  etf::GreedySettings settings = DefaultSettings(0.01);
  settings.MinimumGain = 1e3;
  etf::GreedyReport report;
  const etf::GaussianMixture fit = etf::FitGreedyMixture(Draw(truth, 3000, 4), settings, &report);
  ETF_CHECK(fit.Size() == 1 && report.Insertions == 0);
  ETF_CHECK(std::strcmp(report.StopReason, "likelihood gain below MinimumGain") == 0);
}

void TestFixedCount()
{
  const etf::GaussianMixture truth = Clusters(3);
  const etf::WeightedSamples points = Draw(truth, 6000, 5);
  etf::GreedySettings settings = DefaultSettings(0.01);
  settings.Criterion = etf::ComponentCountCriterion::Fixed;
  settings.MaximumComponents = 5;
  std::vector<int> progress;
  settings.Progress = [&](int k, int maximum) {
    progress.push_back(k);
    ETF_CHECK(maximum == 5);
  };
  etf::GreedyReport report;
  const etf::GaussianMixture fit = etf::FitGreedyMixture(points, settings, &report);
  ETF_CHECK(fit.Size() == 5);
  ETF_CHECK(report.Insertions == 4);
  ETF_CHECK((progress == std::vector<int>{ 2, 3, 4, 5 }));
  ETF_CHECK(IsValidMixture(fit));
  CheckClustersFound(truth, fit, 0.5); // a cluster may be split in two
}

void TestInsertionAroundLockedComponent()
{
  const etf::GaussianMixture truth = Clusters(3);
  const etf::WeightedSamples points = Draw(truth, 9000, 9);
  etf::GreedySettings settings = DefaultSettings(0.01);
  // A user's component, moved off its cluster into empty space, locked.
  etf::GaussianMixture mixture(2);
  etf::GaussianComponent moved = MakeComponent(0.1, Eigen::Vector2d(3.0, 4.0), Eigen::Matrix2d::Identity() * 2.0);
  moved.Locked = true;
  mixture.Add(moved);
  // One unlocked component: the data's mean and covariance.
  etf::GaussianComponent broad = MakeComponent(0.9, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 60.0);
  mixture.Add(broad);
  for (int insertion = 0; insertion < 2; ++insertion)
  {
    etf::GreedyReport report;
    const double before = mixture.MeanLogLikelihood(points);
    ETF_CHECK(etf::InsertComponent(points, mixture, settings, &report));
    ETF_CHECK(report.MeanLogLikelihood > before);
    ETF_CHECK(SameBits(mixture[0], moved) && mixture[0].Locked);
  }
  ETF_CHECK(mixture.Size() == 4);
  double unlocked = 0.0;
  for (std::size_t j = 1; j < mixture.Size(); ++j)
  {
    unlocked += mixture[j].Weight;
  }
  ETF_CHECK_NEAR(unlocked, 0.9, 1e-12);
  CheckClustersFound(truth, mixture, 0.1);

  // No weight left for a new component: refused, mixture untouched.
  etf::GaussianMixture full(2);
  etf::GaussianComponent all = MakeComponent(1.0, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
  all.Locked = true;
  full.Add(all);
  ETF_CHECK(!etf::InsertComponent(points, full, settings));
  ETF_CHECK(full.Size() == 1 && SameBits(full[0], all));

  // Only locked components but free weight: the new one takes all of it.
  etf::GaussianMixture partial(2);
  etf::GaussianComponent some = MakeComponent(0.3, truth[0].Mean, truth[0].Covariance);
  some.Locked = true;
  partial.Add(some);
  ETF_CHECK(etf::InsertComponent(points, partial, settings));
  ETF_CHECK(partial.Size() == 2 && SameBits(partial[0], some));
  ETF_CHECK_NEAR(partial[1].Weight, 0.7, 1e-12);
}

/// A hand-edited set's weights need not sum to 1 (an ETF added by hand has
/// weight 1). Insertion must judge the mixture as the density it describes:
/// the same result as from the normalised mixture, locked weights kept.
void TestInsertionIntoUnnormalisedMixture()
{
  // A 3-component fit of 3 clusters: one more component gains little, less
  // than the log(3) an unnormalised start would be credited.
  const etf::GaussianMixture truth = Clusters(3);
  const etf::WeightedSamples points = Draw(truth, 9000, 11);
  etf::GreedySettings settings = DefaultSettings(0.01);
  settings.Criterion = etf::ComponentCountCriterion::Fixed;
  settings.MaximumComponents = 3;
  etf::GaussianMixture reference = etf::FitGreedyMixture(points, settings);
  ETF_CHECK(reference.Size() == 3);
  reference[0].Locked = true;
  etf::GaussianMixture edited = reference;
  edited[1].Weight *= 4.0; // as a hand-edited set may carry them
  edited[2].Weight *= 4.0;
  settings.MaximumComponents = 4;

  ETF_CHECK(etf::InsertComponent(points, reference, settings));
  ETF_CHECK(etf::InsertComponent(points, edited, settings));
  ETF_CHECK(edited.Size() == 4 && reference.Size() == 4);
  ETF_CHECK(SameBits(edited[0], reference[0]) && edited[0].Locked);
  double total = 0.0;
  for (std::size_t j = 0; j < edited.Size() && j < reference.Size(); ++j)
  {
    total += edited[j].Weight;
    ETF_CHECK_NEAR(edited[j].Weight, reference[j].Weight, 1e-9);
    ETF_CHECK((edited[j].Mean - reference[j].Mean).norm() < 1e-6);
  }
  ETF_CHECK_NEAR(total, 1.0, 1e-12);
}

void TestDeterminism()
{
  const etf::GaussianMixture truth = Clusters(5);
  const etf::WeightedSamples points = Histogram(Draw(truth, 15000, 21), 0.1);
  etf::GreedySettings settings = DefaultSettings(0.1);
  const etf::GaussianMixture a = etf::FitGreedyMixture(points, settings);
  const etf::GaussianMixture b = etf::FitGreedyMixture(points, settings);
  ETF_CHECK(SameBits(a, b));
  settings.Seed = 12345;
  const etf::GaussianMixture c = etf::FitGreedyMixture(points, settings);
  ETF_CHECK(IsValidMixture(a) && IsValidMixture(c));
  ETF_CHECK(c.Size() == 5);
  ETF_CHECK_NEAR(c.MeanLogLikelihood(points), a.MeanLogLikelihood(points), 0.01);
}

void TestInvalidInput()
{
  etf::WeightedSamples nan;
  const double x[2] = { 1.0, 2.0 };
  nan.Add(x, std::numeric_limits<double>::quiet_NaN());
  etf::GreedyReport report;
  const etf::GaussianMixture fit = etf::FitGreedyMixture(nan, etf::GreedySettings(), &report);
  ETF_CHECK(fit.Empty());
  ETF_CHECK(std::strlen(report.StopReason) > 0);
  etf::WeightedSamples zero;
  zero.Add(x, 0.0);
  ETF_CHECK(etf::FitGreedyMixture(zero, etf::GreedySettings()).Empty());
  etf::GaussianMixture mixture(2);
  mixture.Add(MakeComponent(1.0, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity()));
  ETF_CHECK(!etf::InsertComponent(zero, mixture, etf::GreedySettings()));
  ETF_CHECK(mixture.Size() == 1);
}

/// A 200 x 200 histogram shaped like a CT (value, gradient) histogram: six
/// materials, a broad background, and a point mass of air at (0, 0) holding
/// 32% of the 8.4 million voxels. Nearly every bin is non-empty.
etf::WeightedSamples EngineLikeHistogram()
{
  etf::GaussianMixture materials(2);
  const double centres[6][2] = { { 30, 20 }, { 70, 60 }, { 100, 30 }, { 140, 90 }, { 170, 40 }, { 60, 140 } };
  for (int j = 0; j < 6; ++j)
  {
    Eigen::Matrix2d cov;
    cov << 60.0 + 20 * j, 15.0, 15.0, 80.0 + 10 * j;
    materials.Add(MakeComponent(1.0 / 6.0, Eigen::Vector2d(centres[j][0], centres[j][1]), cov));
  }
  const double voxels = 256.0 * 256.0 * 128.0;
  etf::WeightedSamples histogram;
  for (int i = 0; i < 200; ++i)
  {
    for (int j = 0; j < 200; ++j)
    {
      const double centre[2] = { i + 0.5, j + 0.5 };
      double count = 0.66 * voxels * std::exp(materials.LogDensity(centre)) + 0.02 * voxels / 40000.0;
      if (i == 0 && j == 0)
      {
        count += 0.32 * voxels;
      }
      count = std::floor(count);
      if (count > 0.0)
      {
        histogram.Add(centre, count);
      }
    }
  }
  return histogram;
}

/// Wall and process CPU milliseconds since a start (the machine is shared:
/// CPU time shows the cost when other jobs take the cores).
struct Stopwatch
{
  std::chrono::steady_clock::time_point Wall = std::chrono::steady_clock::now();
  std::clock_t Cpu = std::clock();
};

std::ostream& operator<<(std::ostream& os, const Stopwatch& start)
{
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start.Wall).count();
  const double cpu = 1000.0 * static_cast<double>(std::clock() - start.Cpu) / CLOCKS_PER_SEC;
  return os << wall << " ms wall, " << cpu << " ms CPU";
}

void PrintTimings()
{
  const etf::WeightedSamples histogram = EngineLikeHistogram();
  etf::GreedySettings settings = DefaultSettings(1.0);
  settings.Criterion = etf::ComponentCountCriterion::Fixed;
  std::cout << "timing on " << histogram.Size() << " bins (2D, total weight " << histogram.TotalWeight() << ")\n";
  for (int k = 3; k <= 6; ++k)
  {
    settings.MaximumComponents = k;
    const Stopwatch start;
    etf::GreedyReport report;
    const etf::GaussianMixture fit = etf::FitGreedyMixture(histogram, settings, &report);
    std::cout << "  one-round to k=" << k << ": " << start << ", " << report.EMIterations
              << " EM iterations, mean log-likelihood " << report.MeanLogLikelihood << "\n";
    ETF_CHECK(static_cast<int>(fit.Size()) == k && IsValidMixture(fit));
  }
  settings.MaximumComponents = 1;
  etf::GaussianMixture mixture = etf::FitGreedyMixture(histogram, settings);
  for (int k = 2; k <= 6; ++k)
  {
    const Stopwatch start;
    etf::GreedyReport report;
    ETF_CHECK(etf::InsertComponent(histogram, mixture, settings, &report));
    std::cout << "  insertion to k=" << k << ": " << start << ", " << report.EMIterations << " EM iterations\n";
  }
}

} // namespace

int main()
{
  TestComponentCount();
  TestGainThreshold();
  TestFixedCount();
  TestInsertionAroundLockedComponent();
  TestInsertionIntoUnnormalisedMixture();
  TestDeterminism();
  TestInvalidInput();
  PrintTimings();
  return ETF_TEST_RESULT();
}
