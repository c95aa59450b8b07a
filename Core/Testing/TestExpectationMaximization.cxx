// Weighted EM: recovery of known mixtures (points and histograms, 2D and 3D),
// monotone likelihood, the covariance floor on a point mass, locked
// components, determinism and invalid input.
#include "ExpectationMaximization.h"
#include "GaussianMixture.h"
#include "etfTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>

namespace
{
using etf_test::Histogram;
using etf_test::SameBits;


etf::GaussianComponent MakeComponent(double weight, const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov)
{
  etf::GaussianComponent c;
  c.Weight = weight;
  c.Mean = mean;
  c.Covariance = cov;
  return c;
}

Eigen::VectorXd Vec(std::initializer_list<double> values)
{
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values)
  {
    v(i++) = x;
  }
  return v;
}

Eigen::MatrixXd Mat2(double a, double b, double c)
{
  Eigen::MatrixXd m(2, 2);
  m << a, b, b, c;
  return m;
}

/// Unit-weight samples drawn from a known mixture (fixed seed).
etf::WeightedSamples Draw(const etf::GaussianMixture& truth, int count, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int d = truth.GetDimension();
  etf::WeightedSamples samples;
  samples.Dimension = d;
  std::vector<Eigen::MatrixXd> factors;
  for (const auto& c : truth.GetComponents())
  {
    factors.push_back(Eigen::LLT<Eigen::MatrixXd>(c.Covariance).matrixL());
  }
  for (int i = 0; i < count; ++i)
  {
    double u = uniform(rng);
    std::size_t j = 0;
    while (j + 1 < truth.Size() && u > truth[j].Weight)
    {
      u -= truth[j].Weight;
      ++j;
    }
    Eigen::VectorXd z(d);
    for (int a = 0; a < d; ++a)
    {
      z(a) = normal(rng);
    }
    const Eigen::VectorXd x = truth[j].Mean + factors[j] * z;
    samples.Add(x.data(), 1.0);
  }
  return samples;
}

/// A deliberately poor start: means shifted, unit covariances, equal weights.
etf::GaussianMixture PerturbedStart(const etf::GaussianMixture& truth, double shift)
{
  etf::GaussianMixture start(truth.GetDimension());
  const int d = truth.GetDimension();
  for (std::size_t j = 0; j < truth.Size(); ++j)
  {
    Eigen::VectorXd mean = truth[j].Mean;
    mean(0) += (j % 2 == 0 ? shift : -shift);
    start.Add(MakeComponent(1.0 / truth.Size(), mean, Eigen::MatrixXd::Identity(d, d)));
  }
  return start;
}

/// Matches each true component to the nearest fitted mean (undoing label
/// switching) and checks means (in true sigmas), covariances and weights.
void CheckRecovery(const etf::GaussianMixture& truth, const etf::GaussianMixture& fit, double meanSigmas,
  double covarianceFraction, double weightTolerance)
{
  ETF_CHECK(fit.Size() == truth.Size());
  if (fit.Size() != truth.Size())
  {
    return;
  }
  std::vector<bool> used(fit.Size(), false);
  for (std::size_t t = 0; t < truth.Size(); ++t)
  {
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < fit.Size(); ++j)
    {
      const double distance = (fit[j].Mean - truth[t].Mean).norm();
      if (!used[j] && distance < bestDistance)
      {
        bestDistance = distance;
        best = j;
      }
    }
    used[best] = true;
    const auto& a = fit[best];
    const auto& b = truth[t];
    const int d = truth.GetDimension();
    for (int i = 0; i < d; ++i)
    {
      const double sigma = std::sqrt(b.Covariance(i, i));
      ETF_CHECK_NEAR(a.Mean(i), b.Mean(i), meanSigmas * sigma);
      for (int k = 0; k < d; ++k)
      {
        const double scale = std::sqrt(b.Covariance(i, i) * b.Covariance(k, k));
        ETF_CHECK_NEAR(a.Covariance(i, k), b.Covariance(i, k), covarianceFraction * scale);
      }
    }
    ETF_CHECK_NEAR(a.Weight, b.Weight, weightTolerance);
  }
}

etf::GaussianMixture TwoComponentTruth()
{
  etf::GaussianMixture truth(2);
  truth.Add(MakeComponent(0.4, Vec({ 0.0, 0.0 }), Mat2(1.0, 0.3, 0.5)));
  truth.Add(MakeComponent(0.6, Vec({ 5.0, 3.0 }), Mat2(0.8, -0.2, 1.5)));
  return truth;
}

etf::GaussianMixture ThreeComponentTruth()
{
  etf::GaussianMixture truth(2);
  truth.Add(MakeComponent(0.25, Vec({ -4.0, 0.0 }), Mat2(0.6, 0.2, 0.9)));
  truth.Add(MakeComponent(0.35, Vec({ 3.0, 4.0 }), Mat2(1.2, -0.4, 0.7)));
  truth.Add(MakeComponent(0.40, Vec({ 2.0, -3.0 }), Mat2(0.5, 0.0, 0.5)));
  return truth;
}

void TestMixtureDensity()
{
  // Closed form of a 2D Gaussian, written out by hand.
  etf::GaussianMixture mixture(2);
  mixture.Add(MakeComponent(0.3, Vec({ 1.0, -2.0 }), Mat2(2.0, 0.5, 1.0)));
  mixture.Add(MakeComponent(0.7, Vec({ -1.0, 0.5 }), Mat2(0.5, 0.0, 0.25)));
  const double x[2] = { 0.4, -0.7 };
  const double det = 2.0 * 1.0 - 0.25;
  const double dx = x[0] - 1.0, dy = x[1] + 2.0;
  const double q = (1.0 * dx * dx - 2 * 0.5 * dx * dy + 2.0 * dy * dy) / det;
  const double expected0 = -std::log(2 * M_PI) - 0.5 * std::log(det) - 0.5 * q;
  ETF_CHECK_NEAR(mixture.ComponentLogDensity(0, x), expected0, 1e-12);
  const double ex = x[0] + 1.0, ey = x[1] - 0.5;
  const double expected1 = -std::log(2 * M_PI) - 0.5 * std::log(0.125) - 0.5 * (ex * ex / 0.5 + ey * ey / 0.25);
  const double mixtureExpected = std::log(0.3 * std::exp(expected0) + 0.7 * std::exp(expected1));
  ETF_CHECK_NEAR(mixture.LogDensity(x), mixtureExpected, 1e-12);

  // Far away every exp underflows; log-sum-exp must stay finite and exact.
  const double far[2] = { 400.0, 0.5 };
  const double fx = far[0] - 1.0, fy = far[1] + 2.0;
  const double farExpected = std::log(0.3) - std::log(2 * M_PI) - 0.5 * std::log(det) -
    0.5 * (1.0 * fx * fx - 2 * 0.5 * fx * fy + 2.0 * fy * fy) / det;
  const double farLog = mixture.LogDensity(far);
  ETF_CHECK(std::isfinite(farLog));
  ETF_CHECK_NEAR(farLog, farExpected, 1e-6 * std::abs(farExpected));

  // Singular covariance: -inf, never NaN.
  etf::GaussianMixture singular(2);
  singular.Add(MakeComponent(1.0, Vec({ 0.0, 0.0 }), Mat2(1.0, 1.0, 1.0)));
  ETF_CHECK(singular.ComponentLogDensity(0, x) == -std::numeric_limits<double>::infinity());

  mixture[1].Locked = true;
  ETF_CHECK(mixture.FreeParameterCount() == 5);
  mixture[1].Locked = false;
  ETF_CHECK(mixture.FreeParameterCount() == 2 * 5 + 1);

  const Eigen::MatrixXd floor = etf::BinCovarianceFloor(Vec({ 2.0, 0.5 }));
  ETF_CHECK_NEAR(floor(0, 0), 4.0 / 12.0, 1e-15);
  ETF_CHECK_NEAR(floor(1, 1), 0.25 / 12.0, 1e-15);
  ETF_CHECK(floor(0, 1) == 0.0 && floor(1, 0) == 0.0);
}

void TestRecovery2D()
{
  const etf::GaussianMixture truth = TwoComponentTruth();
  const etf::WeightedSamples points = Draw(truth, 20000, 7);
  etf::EMSettings settings;
  etf::GaussianMixture fit = PerturbedStart(truth, 1.0);
  const etf::EMReport report = etf::FitExpectationMaximization(points, fit, settings);
  std::cout << "2 components, 20000 points: " << report.Iterations << " iterations, mean log-likelihood "
            << report.MeanLogLikelihood << "\n";
  ETF_CHECK(report.InputValid && report.Converged);
  CheckRecovery(truth, fit, 0.05, 0.05, 0.01);
  ETF_CHECK_NEAR(report.MeanLogLikelihood, fit.MeanLogLikelihood(points), 1e-9);

  // The same samples as a histogram of 0.1-wide bins, with the bin floor.
  const etf::WeightedSamples histogram = Histogram(points, 0.1);
  ETF_CHECK(histogram.Size() < points.Size());
  settings.CovarianceFloor = etf::BinCovarianceFloor(Vec({ 0.1, 0.1 }));
  etf::GaussianMixture binned = PerturbedStart(truth, 1.0);
  const etf::EMReport binnedReport = etf::FitExpectationMaximization(histogram, binned, settings);
  std::cout << "  as " << histogram.Size() << " bins: " << binnedReport.Iterations << " iterations\n";
  ETF_CHECK(binnedReport.Converged);
  CheckRecovery(truth, binned, 0.05, 0.05, 0.01);

  const etf::GaussianMixture truth3 = ThreeComponentTruth();
  const etf::WeightedSamples points3 = Draw(truth3, 20000, 11);
  etf::GaussianMixture fit3 = PerturbedStart(truth3, 1.0);
  settings.CovarianceFloor.resize(0, 0);
  const etf::EMReport report3 = etf::FitExpectationMaximization(points3, fit3, settings);
  ETF_CHECK(report3.Converged);
  CheckRecovery(truth3, fit3, 0.05, 0.05, 0.01);
  etf::GaussianMixture binned3 = PerturbedStart(truth3, 1.0);
  settings.CovarianceFloor = etf::BinCovarianceFloor(Vec({ 0.1, 0.1 }));
  ETF_CHECK(etf::FitExpectationMaximization(Histogram(points3, 0.1), binned3, settings).Converged);
  CheckRecovery(truth3, binned3, 0.05, 0.05, 0.01);
}

void TestRecovery3D()
{
  etf::GaussianMixture truth(3);
  Eigen::MatrixXd a(3, 3), b(3, 3);
  a << 1.0, 0.3, 0.1, 0.3, 0.8, -0.2, 0.1, -0.2, 0.6;
  b << 0.5, 0.0, 0.1, 0.0, 1.2, 0.3, 0.1, 0.3, 0.9;
  truth.Add(MakeComponent(0.45, Vec({ 0.0, 0.0, 0.0 }), a));
  truth.Add(MakeComponent(0.55, Vec({ 4.0, -3.0, 2.0 }), b));
  const etf::WeightedSamples points = Draw(truth, 20000, 3);
  etf::GaussianMixture fit = PerturbedStart(truth, 1.0);
  const etf::EMReport report = etf::FitExpectationMaximization(points, fit, etf::EMSettings());
  ETF_CHECK(report.Converged);
  CheckRecovery(truth, fit, 0.05, 0.05, 0.01);
}

void TestMonotoneLikelihood()
{
  // Overlapping components, so that EM needs many small steps.
  etf::GaussianMixture truth(2);
  truth.Add(MakeComponent(0.3, Vec({ 0.0, 0.0 }), Mat2(1.0, 0.3, 0.8)));
  truth.Add(MakeComponent(0.3, Vec({ 1.5, 1.0 }), Mat2(0.7, -0.2, 1.1)));
  truth.Add(MakeComponent(0.4, Vec({ -1.0, 2.0 }), Mat2(1.3, 0.0, 0.6)));
  const etf::WeightedSamples points = Draw(truth, 5000, 5);
  for (int withFloor = 0; withFloor < 2; ++withFloor)
  {
    etf::EMSettings settings;
    settings.Tolerance = 0.0; // run all iterations
    settings.MaximumIterations = 60;
    if (withFloor)
    {
      settings.CovarianceFloor = etf::BinCovarianceFloor(Vec({ 0.1, 0.1 }));
    }
    etf::GaussianMixture fit = PerturbedStart(truth, 2.5);
    const etf::EMReport report = etf::FitExpectationMaximization(points, fit, settings);
    ETF_CHECK(report.History.size() == static_cast<std::size_t>(report.Iterations) + 1);
    ETF_CHECK(report.Iterations > 10);
    int decreases = 0;
    for (std::size_t i = 1; i < report.History.size(); ++i)
    {
      // EM never lowers the likelihood; allow rounding of the sums only.
      if (report.History[i] < report.History[i - 1] - 1e-12 * std::abs(report.History[i - 1]))
      {
        std::cerr << "floor " << withFloor << ": log-likelihood fell at iteration " << i << ": "
                  << report.History[i - 1] << " -> " << report.History[i] << "\n";
        ++decreases;
      }
    }
    ETF_CHECK(decreases == 0);
    ETF_CHECK(report.History.back() > report.History.front() + 0.1);
  }
}

void TestFloorOnPointMass()
{
  // A broad Gaussian histogram plus a spike of 30% of the weight in one bin.
  const double h = 1.0;
  etf::WeightedSamples histogram;
  histogram.Dimension = 2;
  double broad = 0.0;
  for (int i = -30; i <= 30; ++i)
  {
    for (int j = -30; j <= 30; ++j)
    {
      const double x[2] = { i * h, j * h };
      const double w = 1e4 * std::exp(-0.5 * ((x[0] - 5) * (x[0] - 5) + (x[1] - 3) * (x[1] - 3)) / 64.0);
      broad += w;
      histogram.Add(x, w);
    }
  }
  const double origin[2] = { 0.0, 0.0 };
  histogram.Add(origin, broad * 0.3 / 0.7);
  const Eigen::MatrixXd floor = etf::BinCovarianceFloor(Vec({ h, h }));

  auto start = []() {
    etf::GaussianMixture m(2);
    m.Add(MakeComponent(0.5, Vec({ 0.5, 0.5 }), Mat2(4.0, 0.0, 4.0)));
    m.Add(MakeComponent(0.5, Vec({ 6.0, 2.0 }), Mat2(50.0, 0.0, 50.0)));
    return m;
  };
  etf::EMSettings settings;
  settings.CovarianceFloor = floor;
  etf::GaussianMixture floored = start();
  const etf::EMReport report = etf::FitExpectationMaximization(histogram, floored, settings);
  ETF_CHECK(report.InputValid && std::isfinite(report.MeanLogLikelihood));
  const Eigen::MatrixXd& spike = floored[0].Covariance;
  ETF_CHECK(spike.allFinite());
  // The floor holds, and the spike component sits on the spike.
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(spike - floor).eigenvalues().minCoeff();
  ETF_CHECK(smallest >= -1e-12);
  ETF_CHECK(spike(0, 0) < 3.0 * floor(0, 0) && spike(1, 1) < 3.0 * floor(1, 1));
  ETF_CHECK_NEAR(floored[0].Mean.norm(), 0.0, 0.05);
  ETF_CHECK_NEAR(floored[0].Weight, 0.3, 0.01);

  // Without the floor the spike component collapses below one bin's spread,
  // yet nothing becomes NaN.
  settings.CovarianceFloor.resize(0, 0);
  etf::GaussianMixture bare = start();
  const etf::EMReport bareReport = etf::FitExpectationMaximization(histogram, bare, settings);
  ETF_CHECK(bare[0].Covariance.allFinite() && bare[0].Mean.allFinite() && std::isfinite(bare[0].Weight));
  ETF_CHECK(std::isfinite(bareReport.MeanLogLikelihood));
  ETF_CHECK(bare[0].Covariance.determinant() < 1e-3 * floor.determinant());
}

void TestLockedComponent()
{
  const etf::GaussianMixture truth = ThreeComponentTruth();
  const etf::WeightedSamples points = Draw(truth, 10000, 13);
  etf::GaussianMixture fit = PerturbedStart(truth, 1.0);
  // A user-edited component off the clusters: moved, reshaped, odd weight.
  const double lockedWeight = 0.0523456789;
  fit.Add(MakeComponent(lockedWeight, Vec({ -1.0, 5.0 }), Mat2(0.3, 0.1, 2.0)));
  fit[3].Locked = true;
  const etf::GaussianComponent before = fit[3];
  etf::EMSettings settings;
  settings.CovarianceFloor = etf::BinCovarianceFloor(Vec({ 0.1, 0.1 }));
  const etf::EMReport report = etf::FitExpectationMaximization(points, fit, settings);
  ETF_CHECK(report.Iterations > 1);
  ETF_CHECK(SameBits(fit[3], before));
  ETF_CHECK(fit[3].Locked);
  ETF_CHECK_NEAR(fit[0].Weight + fit[1].Weight + fit[2].Weight, 1.0 - lockedWeight, 1e-12);
  // The unlocked components still find their clusters.
  for (int j = 0; j < 3; ++j)
  {
    ETF_CHECK_NEAR((fit[j].Mean - truth[j].Mean).norm(), 0.0, 0.1);
  }
}

void TestDeterminism()
{
  const etf::GaussianMixture truth = ThreeComponentTruth();
  const etf::WeightedSamples points = Draw(truth, 30000, 17);
  etf::EMSettings settings;
  settings.CovarianceFloor = etf::BinCovarianceFloor(Vec({ 0.1, 0.1 }));
  etf::GaussianMixture first = PerturbedStart(truth, 1.0);
  etf::GaussianMixture second = PerturbedStart(truth, 1.0);
  etf::GaussianMixture serial = PerturbedStart(truth, 1.0);
  const etf::EMReport a = etf::FitExpectationMaximization(points, first, settings);
  const etf::EMReport b = etf::FitExpectationMaximization(points, second, settings);
  settings.Threads = 1;
  const etf::EMReport c = etf::FitExpectationMaximization(points, serial, settings);
  ETF_CHECK(SameBits(first, second));
  ETF_CHECK(SameBits(first, serial));
  ETF_CHECK(a.Iterations == b.Iterations && a.Iterations == c.Iterations);
  ETF_CHECK(std::memcmp(&a.MeanLogLikelihood, &c.MeanLogLikelihood, sizeof(double)) == 0);
}

void TestInvalidInput()
{
  const etf::GaussianMixture truth = TwoComponentTruth();
  etf::WeightedSamples points = Draw(truth, 200, 19);
  const etf::GaussianMixture start = PerturbedStart(truth, 1.0);
  auto expectRejected = [&](const etf::WeightedSamples& samples, const etf::GaussianMixture& initial,
                          const etf::EMSettings& settings, const char* what) {
    etf::GaussianMixture fit = initial;
    const etf::EMReport report = etf::FitExpectationMaximization(samples, fit, settings);
    if (report.InputValid || report.Converged || report.Iterations != 0 ||
      !std::isfinite(report.MeanLogLikelihood) || !SameBits(fit, initial))
    {
      std::cerr << "not rejected cleanly: " << what << "\n";
      ++etf_test::FailureCount();
    }
  };
  const etf::EMSettings settings;
  etf::WeightedSamples zero = points;
  std::fill(zero.Weights.begin(), zero.Weights.end(), 0.0);
  expectRejected(zero, start, settings, "zero total weight");
  etf::WeightedSamples nanWeight = points;
  nanWeight.Weights[5] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(nanWeight, start, settings, "NaN weight");
  etf::WeightedSamples negative = points;
  negative.Weights[5] = -1.0;
  expectRejected(negative, start, settings, "negative weight");
  etf::WeightedSamples nanPoint = points;
  nanPoint.Coordinates[3] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(nanPoint, start, settings, "NaN coordinate");
  expectRejected(etf::WeightedSamples(), start, settings, "no samples");
  expectRejected(points, etf::GaussianMixture(2), settings, "empty mixture");
  expectRejected(points, etf::GaussianMixture(3), settings, "dimension mismatch");
  etf::GaussianMixture nanMean = start;
  nanMean[0].Mean(0) = std::numeric_limits<double>::quiet_NaN();
  expectRejected(points, nanMean, settings, "NaN mean");
  etf::GaussianMixture overLocked = start;
  overLocked[0].Locked = overLocked[1].Locked = true;
  overLocked[0].Weight = overLocked[1].Weight = 0.8;
  expectRejected(points, overLocked, settings, "locked weights above 1");
  etf::EMSettings badFloor;
  badFloor.CovarianceFloor = Eigen::MatrixXd::Identity(3, 3);
  expectRejected(points, start, badFloor, "floor of the wrong size");
  // A single point and a one-component mixture without floor: the covariance
  // cannot be estimated, EM must keep the last valid one and stay finite.
  etf::WeightedSamples single;
  const double x[2] = { 1.0, 2.0 };
  single.Add(x, 5.0);
  etf::GaussianMixture one(2);
  one.Add(MakeComponent(1.0, Vec({ 0.0, 0.0 }), Mat2(1.0, 0.0, 1.0)));
  const etf::EMReport report = etf::FitExpectationMaximization(single, one, settings);
  ETF_CHECK(std::isfinite(report.MeanLogLikelihood));
  ETF_CHECK(one[0].Covariance.allFinite() && one[0].Mean.allFinite());
}

} // namespace

int TestExpectationMaximization(int, char*[])
{
  TestMixtureDensity();
  TestRecovery2D();
  TestRecovery3D();
  TestMonotoneLikelihood();
  TestFloorOnPointMass();
  TestLockedComponent();
  TestDeterminism();
  TestInvalidInput();
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestExpectationMaximization(argc, argv);
}
