// etf::GaussianWhitening (the Cholesky whitening behind
// GaussianMixture::ComponentLogDensity and VoxelFractions) against a
// long-double reference that shares nothing with it: Gaussian elimination
// with partial pivoting solves cov y = x - mean (|z|^2 = (x - mean) . y) and
// its pivots give det cov. On random covariances of dimension 1 to 4 (also
// strongly anisotropic ones) the squared distance and the log density agree
// to a few ulps scaled by the condition number; GaussianMixture's
// ComponentLogDensity is the helper's value bit for bit; singular,
// indefinite, non-finite and mis-sized covariances are not Valid() and give
// -inf.
#include "etfTestCheck.h"
#include "GaussianMixture.h"
#include "GaussianWhitening.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
using etf_test::Check;

struct Reference
{
  long double SquaredDistance;
  long double LogDensity;
};

Reference Solve(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const double* x)
{
  const int d = static_cast<int>(mean.size());
  std::vector<std::vector<long double>> a(d, std::vector<long double>(d + 1));
  std::vector<long double> dx(d);
  for (int r = 0; r < d; ++r)
  {
    dx[r] = static_cast<long double>(x[r]) - mean[r];
    for (int c = 0; c < d; ++c)
    {
      a[r][c] = cov(r, c);
    }
    a[r][d] = dx[r];
  }
  long double logDet = 0.0L;
  for (int p = 0; p < d; ++p)
  {
    int pivot = p;
    for (int r = p + 1; r < d; ++r)
    {
      pivot = std::fabs(a[r][p]) > std::fabs(a[pivot][p]) ? r : pivot;
    }
    std::swap(a[p], a[pivot]); // a row swap flips the sign of det, not |det|
    logDet += std::log(std::fabs(a[p][p]));
    for (int r = p + 1; r < d; ++r)
    {
      const long double f = a[r][p] / a[p][p];
      for (int c = p; c <= d; ++c)
      {
        a[r][c] -= f * a[p][c];
      }
    }
  }
  std::vector<long double> y(d);
  for (int r = d - 1; r >= 0; --r)
  {
    long double s = a[r][d];
    for (int c = r + 1; c < d; ++c)
    {
      s -= a[r][c] * y[c];
    }
    y[r] = s / a[r][r];
  }
  long double q = 0.0L;
  for (int r = 0; r < d; ++r)
  {
    q += dx[r] * y[r];
  }
  const long double logTwoPi = std::log(2.0L * 3.14159265358979323846264338327950288L);
  return { q, -0.5L * (d * logTwoPi + logDet + q) };
}

// A random symmetric positive definite matrix Q diag(eigenvalues) Q^T.
Eigen::MatrixXd RandomCovariance(int d, double condition, std::mt19937& random)
{
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd g(d, d);
  for (int r = 0; r < d; ++r)
  {
    for (int c = 0; c < d; ++c)
    {
      g(r, c) = normal(random);
    }
  }
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
  Eigen::VectorXd eigenvalues(d);
  for (int i = 0; i < d; ++i)
  {
    // From 1 / sqrt(condition) to sqrt(condition), spread evenly in log.
    const double t = d == 1 ? 0.5 : static_cast<double>(i) / (d - 1);
    eigenvalues[i] = std::pow(condition, t - 0.5);
  }
  Eigen::MatrixXd cov = q * eigenvalues.asDiagonal() * q.transpose();
  return 0.5 * (cov + cov.transpose());
}

void AgainstReference()
{
  std::mt19937 random(15122026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double condition : { 1.0, 10.0, 1e4, 1e8 })
  {
    double worstDistance = 0.0, worstDensity = 0.0;
    for (int trial = 0; trial < 200; ++trial)
    {
      const int d = 1 + trial % 4;
      const double scale = std::pow(10.0, 3.0 * unit(random)); // covariances from 1e-3 to 1e3
      const Eigen::MatrixXd cov = scale * RandomCovariance(d, condition, random);
      Eigen::VectorXd mean(d);
      std::vector<double> x(d);
      for (int a = 0; a < d; ++a)
      {
        mean[a] = 10.0 * unit(random);
        x[a] = mean[a] + 3.0 * std::sqrt(scale) * unit(random);
      }
      const etf::GaussianWhitening whitening(mean, cov);
      Check(whitening.Valid() && whitening.Dimension() == d, "a positive definite covariance is valid", condition);
      Eigen::VectorXd scratch;
      const double q = whitening.SquaredDistance(x.data(), scratch);
      const double l = whitening.LogDensity(x.data(), scratch);
      const Reference ref = Solve(mean, cov, x.data());
      worstDistance = std::max(worstDistance,
        static_cast<double>(std::fabs(q - ref.SquaredDistance) / std::max(ref.SquaredDistance, 1.0L)));
      worstDensity = std::max(worstDensity,
        static_cast<double>(std::fabs(l - ref.LogDensity) / std::max(std::fabs(ref.LogDensity), 1.0L)));
      // Both entry points give the same bits; the mixture's is the helper's.
      Check(whitening.LogDensity(x.data()) == l, "LogDensity with and without scratch agree");
      etf::GaussianMixture mixture(d);
      etf::GaussianComponent component;
      component.Mean = mean;
      component.Covariance = cov;
      mixture.Add(component);
      Check(mixture.ComponentLogDensity(0, x.data()) == l, "ComponentLogDensity is the helper's value bit for bit");
    }
    // Backward-stable Cholesky and substitution: error ~ condition x ulp.
    const double tolerance = 16.0 * std::numeric_limits<double>::epsilon() * condition;
    std::cout << "condition " << condition << ": worst relative error of |z|^2 " << worstDistance
              << ", of log N " << worstDensity << " (tolerance " << tolerance << ")\n";
    Check(worstDistance <= tolerance, "squared distance against the long-double reference", worstDistance);
    Check(worstDensity <= tolerance, "log density against the long-double reference", worstDensity);
  }
}

void NotValid()
{
  const double minusInf = -std::numeric_limits<double>::infinity();
  const double x[2] = { 0.3, -0.2 };
  const Eigen::Vector2d mean(0.0, 0.0);
  Eigen::Matrix2d singular, indefinite, infinite, notANumber;
  singular << 1.0, 1.0, 1.0, 1.0;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  infinite << std::numeric_limits<double>::infinity(), 0.0, 0.0, 1.0;
  notANumber << std::nan(""), 0.0, 0.0, 1.0;
  const char* names[4] = { "singular", "indefinite", "infinite entry", "NaN entry" };
  const Eigen::MatrixXd covariances[4] = { singular, indefinite, infinite, notANumber };
  for (int i = 0; i < 4; ++i)
  {
    const etf::GaussianWhitening whitening(mean, covariances[i]);
    Check(!whitening.Valid() && whitening.LogDensity(x) == minusInf,
      std::string("a ") + names[i] + " covariance is not valid and gives -inf");
  }
  const etf::GaussianWhitening missized(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Matrix2d::Identity());
  Check(!missized.Valid() && missized.LogDensity(x) == minusInf, "a covariance of another size is not valid");
  // Valid, but a NaN coordinate: -inf, not NaN.
  const etf::GaussianWhitening unit(mean, Eigen::Matrix2d::Identity());
  const double nanPoint[2] = { std::nan(""), 0.0 };
  Check(unit.Valid() && unit.LogDensity(nanPoint) == minusInf, "a NaN point gives -inf");
  // The standard normal in 2D at the mean: -log(2 pi), half log det 0.
  const double origin[2] = { 0.0, 0.0 };
  Check(unit.HalfLogDeterminant() == 0.0 && std::fabs(unit.LogDensity(origin) + std::log(2.0 * M_PI)) < 1e-15,
    "the standard normal at its mean", unit.LogDensity(origin));
}
} // namespace

int main()
{
  AgainstReference();
  NotValid();
  ETF_TEST_RESULT();
}
