// Checks the ellipse <-> covariance algebra against independent references:
// Eigen's iterative SelfAdjointEigenSolver, long double inverses and moment sums.
#include "etfTestCheck.h"
#include "EllipseAlgebra.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace
{
using etf_test::Check;
const double pi = 3.14159265358979323846;


double RelativeDifference(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b)
{
  return (a - b).norm() / std::max(a.norm(), b.norm());
}

// Distance between two axis angles (axes are sign-free, period pi).
double AxisAngleDistance(double a, double b)
{
  return std::fabs(std::remainder(a - b, pi));
}

void TestRoundTrips(std::mt19937& rng)
{
  std::uniform_real_distribution<double> logRadius(-3.0, 3.0);
  std::uniform_real_distribution<double> angle(-4.0 * pi, 4.0 * pi);
  double worstRadius = 0.0, worstAngle = 0.0, worstCovariance = 0.0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    double r0 = std::pow(10.0, logRadius(rng));
    double r1 = r0 * std::pow(10.0, -std::fabs(logRadius(rng)) / 2.0);
    const double phi = angle(rng);
    const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(Eigen::Vector2d(r0, r1), phi);
    const etf::Ellipse e = etf::EllipseFromCovariance(Eigen::Vector2d(1, 2), sigma);
    // Independent reference: Eigen's iterative symmetric solver (ascending).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(sigma);
    const double refMajor = std::sqrt(solver.eigenvalues()[1]);
    worstRadius = std::max(worstRadius, std::fabs(e.Radii[0] - refMajor) / refMajor);
    worstRadius = std::max(worstRadius, std::fabs(e.Radii[0] - r0) / r0);
    if (r1 / r0 > 1e-3)
    {
      worstRadius = std::max(worstRadius, std::fabs(e.Radii[1] - r1) / r1);
    }
    Check(e.Radii[0] >= e.Radii[1], "radii major first", e.Radii[0] - e.Radii[1]);
    Check(e.Angle > -pi / 2 && e.Angle <= pi / 2, "angle in (-pi/2, pi/2]", e.Angle);
    if (r1 / r0 < 0.99)
    {
      const Eigen::Vector2d v = solver.eigenvectors().col(1);
      worstAngle = std::max(worstAngle, AxisAngleDistance(e.Angle, std::atan2(v[1], v[0])));
      worstAngle = std::max(worstAngle, AxisAngleDistance(e.Angle, phi));
    }
    worstCovariance = std::max(
      worstCovariance, RelativeDifference(sigma, etf::CovarianceFromRadii(e.Radii, e.Angle)));
  }
  std::printf("round trip: radius rel %.3g, angle %.3g rad, covariance rel %.3g\n", worstRadius,
    worstAngle, worstCovariance);
  Check(worstRadius < 1e-12, "radii round trip", worstRadius);
  Check(worstAngle < 1e-9, "angle round trip", worstAngle);
  Check(worstCovariance < 1e-14, "covariance round trip", worstCovariance);
}

void TestDegenerate()
{
  const etf::Ellipse circle =
    etf::EllipseFromCovariance(Eigen::Vector2d::Zero(), 4.0 * Eigen::Matrix2d::Identity());
  Check(circle.Angle == 0.0, "circle angle is 0", circle.Angle);
  Check(circle.Radii[0] == 2.0 && circle.Radii[1] == 2.0, "circle radii", circle.Radii[1]);
  // A vertical ellipse: major axis along y, angle +pi/2 (not -pi/2).
  Eigen::Matrix2d vertical;
  vertical << 1.0, 0.0, 0.0, 9.0;
  const etf::Ellipse v = etf::EllipseFromCovariance(Eigen::Vector2d::Zero(), vertical);
  Check(std::fabs(v.Angle - pi / 2) < 1e-15, "vertical angle pi/2", v.Angle);
  Check(v.Radii[0] == 3.0 && v.Radii[1] == 1.0, "vertical radii", v.Radii[0]);
  // An extremely thin axis-aligned ellipse keeps its minor radius exactly.
  Eigen::Matrix2d thin;
  thin << 1.0, 0.0, 0.0, 1e-16;
  const etf::Ellipse t = etf::EllipseFromCovariance(Eigen::Vector2d::Zero(), thin);
  Check(std::fabs(t.Radii[1] - 1e-8) < 1e-22, "thin minor radius", t.Radii[1]);
}

void TestRotation(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double worstFull = 0.0, worstCompose = 0.0, worstAngle = 0.0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const Eigen::Vector2d radii(std::exp(u(rng)), std::exp(u(rng)));
    const double phi = u(rng);
    const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(radii, phi);
    // 360 degrees in 360 steps of one degree and in one step: the identity.
    Eigen::Matrix2d stepped = sigma;
    for (int step = 0; step < 360; ++step)
    {
      stepped = etf::RotateCovariance(stepped, pi / 180.0);
    }
    worstFull = std::max(worstFull, RelativeDifference(stepped, sigma));
    worstFull = std::max(worstFull, RelativeDifference(etf::RotateCovariance(sigma, 2 * pi), sigma));
    const double a = u(rng), b = u(rng);
    worstCompose = std::max(worstCompose,
      RelativeDifference(etf::RotateCovariance(etf::RotateCovariance(sigma, a), b),
        etf::RotateCovariance(sigma, a + b)));
    // Rotation adds its angle to the major axis (the paper's "adds beta to phi").
    if (std::fabs(std::log(radii[0] / radii[1])) > 0.1)
    {
      const double before = etf::EllipseFromCovariance(Eigen::Vector2d::Zero(), sigma).Angle;
      const double after =
        etf::EllipseFromCovariance(Eigen::Vector2d::Zero(), etf::RotateCovariance(sigma, a)).Angle;
      worstAngle = std::max(worstAngle, AxisAngleDistance(after - before, a));
    }
  }
  std::printf("rotation: 360 deg rel %.3g, composition rel %.3g, angle shift %.3g\n", worstFull,
    worstCompose, worstAngle);
  Check(worstFull < 1e-12, "rotation by 360 degrees is the identity", worstFull);
  Check(worstCompose < 1e-13, "rotation composition", worstCompose);
  Check(worstAngle < 1e-10, "rotation shifts the angle", worstAngle);
}

// Reference inverse of the matrix as stored, in __float128: products of
// doubles are exact there, so the determinant's cancellation costs nothing.
Eigen::Matrix2d ReferenceInverse(const Eigen::Matrix2d& s)
{
  const __float128 a = s(0, 0), b = 0.5 * (s(0, 1) + s(1, 0)), c = s(1, 1);
  const __float128 det = a * c - b * b;
  Eigen::Matrix2d inverse;
  inverse << static_cast<double>(c / det), static_cast<double>(-b / det),
    static_cast<double>(-b / det), static_cast<double>(a / det);
  return inverse;
}

void TestScaling(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worstInverse = 0.0, worstRadii = 0.0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const Eigen::Vector2d radii(std::exp(u(rng)) + 2.0, std::exp(u(rng) - 2.0));
    const double phi = u(rng);
    const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(radii, phi);
    const Eigen::Vector2d f(std::exp(u(rng) / 4), std::exp(u(rng) / 4));
    const Eigen::Matrix2d scaled = etf::ScaleCovariance(sigma, f);
    const Eigen::Matrix2d back = etf::ScaleCovariance(scaled, f.cwiseInverse());
    worstInverse = std::max(worstInverse, RelativeDifference(back, sigma));
    // Scaling stretches along the current principal axes: v^T S^-1 v checks.
    const Eigen::Vector2d major(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d minor(-std::sin(phi), std::cos(phi));
    // Major variance read off Sigma, minor off Sigma^-1: each where it dominates.
    const Eigen::Matrix2d inverse = ReferenceInverse(scaled);
    const double scaledMajor = std::sqrt(major.dot(scaled * major));
    const double scaledMinor = 1.0 / std::sqrt(minor.dot(inverse * minor));
    // Storing Sigma perturbs the minor variance by ~eps r0^2: normalise by the
    // condition number (r0/r1)^2, the error no algorithm can avoid.
    const double condition = (radii[0] / radii[1]) * (radii[0] / radii[1]);
    worstRadii = std::max(worstRadii, std::fabs(scaledMajor / (f[0] * radii[0]) - 1.0));
    worstRadii = std::max(worstRadii, std::fabs(scaledMinor / (f[1] * radii[1]) - 1.0) / condition);
  }
  std::printf("scaling: inverse rel %.3g, radii rel (minor / condition) %.3g\n", worstInverse, worstRadii);
  Check(worstInverse < 1e-12, "scaling then inverse scaling is the identity", worstInverse);
  Check(worstRadii < 1e-14, "scaling multiplies the principal radii", worstRadii);
}

void TestSubdivision(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worstMean = 0.0, worstCovariance = 0.0, worstShape = 0.0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const Eigen::Vector2d radii(std::exp(u(rng)) + 1.5, std::exp(u(rng) - 1.5));
    const double phi = u(rng);
    const Eigen::Vector2d mu(u(rng), u(rng));
    const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(radii, phi);
    const auto children = etf::SubdivideAlongMajorAxis(mu, sigma);
    const Eigen::Vector2d& m1 = children.first.first;
    const Eigen::Vector2d& m2 = children.second.first;
    // Moments of the 50/50 mixture: mean, and E[(x-mu)(x-mu)^T] summed by hand.
    const Eigen::Vector2d mixtureMean = 0.5 * (m1 + m2);
    const Eigen::Matrix2d mixtureCovariance = 0.5 * (children.first.second + children.second.second) +
      0.5 * ((m1 - mixtureMean) * (m1 - mixtureMean).transpose() +
              (m2 - mixtureMean) * (m2 - mixtureMean).transpose());
    worstMean = std::max(worstMean, (mixtureMean - mu).norm() / radii[0]);
    worstCovariance = std::max(worstCovariance, RelativeDifference(mixtureCovariance, sigma));
    // Each child: major radius halved, minor kept, same orientation, offset
    // sqrt(3)/2 r0 along the major axis.
    // (Compared as covariances: a child's halved major may become its minor.)
    const Eigen::Vector2d major(std::cos(phi), std::sin(phi));
    const double offset = (m1 - mu).dot(major);
    const Eigen::Matrix2d expectedChild =
      etf::CovarianceFromRadii(Eigen::Vector2d(0.5 * radii[0], radii[1]), phi);
    worstShape = std::max(worstShape, RelativeDifference(children.first.second, expectedChild));
    worstShape = std::max(worstShape, RelativeDifference(children.second.second, expectedChild));
    worstShape = std::max(worstShape, std::fabs(std::fabs(offset) - 0.5 * std::sqrt(3.0) * radii[0]) / radii[0]);
    worstShape = std::max(worstShape, ((m1 - mu) - offset * major).norm() / radii[0]);
  }
  std::printf("subdivision: mean %.3g, mixture covariance rel %.3g, child shape %.3g\n", worstMean,
    worstCovariance, worstShape);
  Check(worstMean < 1e-14, "subdivision preserves the mean", worstMean);
  Check(worstCovariance < 1e-13, "subdivision preserves the covariance", worstCovariance);
  Check(worstShape < 1e-12, "subdivision child shape", worstShape);
}

void TestWhitening(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-pi, pi);
  double worst = 0.0, worstThin = 0.0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const double ratio = std::pow(10.0, -8.0 * (trial % 9) / 8.0); // 1 .. 1e-8
    const double phi = trial % 2 ? u(rng) : 0.0;
    const Eigen::Vector2d radii(3.0, 3.0 * ratio);
    const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(radii, phi);
    Eigen::Matrix2d w;
    if (ratio >= 1e-6 || phi == 0.0)
    {
      // Sigma as stored can still be inverted meaningfully: W^T W = Sigma^-1.
      const bool ok = etf::WhiteningMatrix(sigma, w);
      Check(ok, "whitening of a positive definite covariance", ratio);
      const double e = RelativeDifference(w.transpose() * w, ReferenceInverse(sigma));
      worst = std::max(worst, e);
    }
    // From the ellipse the whitening is exact at any ratio.
    etf::Ellipse ellipse;
    ellipse.Radii = radii;
    ellipse.Angle = phi;
    etf::WhiteningMatrix(ellipse, w);
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(phi).toRotationMatrix();
    const Eigen::Matrix2d exactInverse =
      r * radii.cwiseProduct(radii).cwiseInverse().asDiagonal() * r.transpose();
    worstThin = std::max(worstThin, RelativeDifference(w.transpose() * w, exactInverse));
    // Whitened major and minor axes have the lengths 1/r.
    const Eigen::Vector2d zMajor = w * r.col(0);
    const Eigen::Vector2d zMinor = w * r.col(1);
    worstThin = std::max(worstThin, std::fabs(zMajor.norm() * radii[0] - 1.0));
    worstThin = std::max(worstThin, std::fabs(zMinor.norm() * radii[1] - 1.0));
  }
  std::printf("whitening: W^T W vs Sigma^-1 rel %.3g, from ellipse (ratio to 1e-8) %.3g\n", worst,
    worstThin);
  Check(worst < 1e-13, "W^T W = Sigma^-1 from the covariance", worst);
  Check(worstThin < 1e-13, "W^T W = Sigma^-1 from the ellipse", worstThin);
  Eigen::Matrix2d w;
  Eigen::Matrix2d bad;
  bad << 1.0, 2.0, 2.0, 1.0; // indefinite
  Check(!etf::WhiteningMatrix(bad, w) && w.isZero(), "indefinite covariance rejected", 0);
  bad << NAN, 0.0, 0.0, 1.0;
  Check(!etf::WhiteningMatrix(bad, w) && w.isZero(), "NaN covariance rejected", 0);
  Check(!etf::WhiteningMatrix(Eigen::Matrix2d::Zero(), w), "zero covariance rejected", 0);
}
} // namespace

int main()
{
  std::mt19937 rng(20260514);
  TestRoundTrips(rng);
  TestDegenerate();
  TestRotation(rng);
  TestScaling(rng);
  TestSubdivision(rng);
  TestWhitening(rng);
  return ETF_TEST_RESULT();
}
