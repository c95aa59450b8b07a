#include "EllipseAlgebra.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf
{
namespace
{
Eigen::Matrix2d RotationMatrix(double angle)
{
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// a*c - b*b without cancellation (Kahan's fma trick): the minor variance of a
// very elongated ellipse lives entirely in this determinant.
double AccurateDeterminant(double a, double b, double c)
{
  const double bb = b * b;
  const double bbError = std::fma(-b, b, bb);
  const double acMinusBb = std::fma(a, c, -bb);
  return acMinusBb + bbError;
}

// Folds an axis angle into (-pi/2, pi/2]: an axis, unlike a vector, has no sign.
double FoldAxisAngle(double angle)
{
  const double pi = 3.14159265358979323846;
  double folded = std::remainder(angle, pi); // in [-pi/2, pi/2]
  if (folded <= -pi / 2)
  {
    folded += pi;
  }
  return folded;
}

Eigen::Matrix2d Symmetrized(const Eigen::Matrix2d& m)
{
  return 0.5 * (m + m.transpose());
}
} // namespace

Eigen::Matrix2d CovarianceFromRadii(const Eigen::Vector2d& radii, double angle)
{
  const Eigen::Matrix2d r = RotationMatrix(angle);
  const Eigen::Vector2d variances = radii.cwiseProduct(radii);
  return Symmetrized(r * variances.asDiagonal() * r.transpose());
}

Ellipse EllipseFromCovariance(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance)
{
  // Closed form for a symmetric 2x2 matrix [a b; b c]: the major-axis angle is
  // atan2(2b, a-c)/2, which is exactly 0 for a circle (atan2(0, 0) = 0).
  const double a = covariance(0, 0);
  const double b = 0.5 * (covariance(0, 1) + covariance(1, 0));
  const double c = covariance(1, 1);
  Ellipse ellipse;
  ellipse.Center = center;
  ellipse.Angle = FoldAxisAngle(0.5 * std::atan2(2.0 * b, a - c));
  const double halfDifference = std::hypot(0.5 * (a - c), b);
  const double largest = 0.5 * (a + c) + halfDifference;
  // The smallest eigenvalue from the determinant: (a+c)/2 - h cancels.
  const double smallest = largest > 0.0 ? AccurateDeterminant(a, b, c) / largest : 0.0;
  ellipse.Radii[0] = std::sqrt(std::max(largest, 0.0));
  ellipse.Radii[1] = std::sqrt(std::max(smallest, 0.0));
  return ellipse;
}

Eigen::Vector2d MajorAxis(const Ellipse& ellipse)
{
  return Eigen::Vector2d(std::cos(ellipse.Angle), std::sin(ellipse.Angle));
}

Eigen::Matrix2d RotateCovariance(const Eigen::Matrix2d& covariance, double angle)
{
  const Eigen::Matrix2d r = RotationMatrix(angle);
  return Symmetrized(r * covariance * r.transpose());
}

Eigen::Matrix2d ScaleCovariance(const Eigen::Matrix2d& covariance, const Eigen::Vector2d& factors)
{
  const Ellipse ellipse = EllipseFromCovariance(Eigen::Vector2d::Zero(), covariance);
  const Eigen::Vector2d radii = ellipse.Radii.cwiseProduct(factors.cwiseAbs());
  return CovarianceFromRadii(radii, ellipse.Angle);
}

std::pair<std::pair<Eigen::Vector2d, Eigen::Matrix2d>, std::pair<Eigen::Vector2d, Eigen::Matrix2d>>
SubdivideAlongMajorAxis(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance)
{
  // Moment matching: a 50/50 mixture of N(+-d a, r^2 along a) has variance
  // d^2 + r^2 along a. With the paper's halved radius r = r0/2 the offset
  // d = sqrt(3)/2 r0 keeps mean and covariance exactly.
  const Ellipse parent = EllipseFromCovariance(center, covariance);
  const double r0 = parent.Radii[0];
  const Eigen::Vector2d offset = (0.5 * std::sqrt(3.0) * r0) * MajorAxis(parent);
  const Eigen::Matrix2d childCovariance =
    CovarianceFromRadii(Eigen::Vector2d(0.5 * r0, parent.Radii[1]), parent.Angle);
  return { { center + offset, childCovariance }, { center - offset, childCovariance } };
}

bool WhiteningMatrix(const Ellipse& ellipse, Eigen::Matrix2d& whitening)
{
  whitening.setZero();
  const double r0 = ellipse.Radii[0];
  const double r1 = ellipse.Radii[1];
  if (!(r0 > 0.0 && r1 > 0.0 && std::isfinite(r0) && std::isfinite(r1) &&
        std::isfinite(ellipse.Angle)))
  {
    return false;
  }
  // Rows of W are the principal axes divided by their radii: W = diag(1/r) R^T.
  const Eigen::Matrix2d r = RotationMatrix(ellipse.Angle);
  whitening.row(0) = r.col(0).transpose() / r0;
  whitening.row(1) = r.col(1).transpose() / r1;
  return true;
}

bool WhiteningMatrix(const Eigen::Matrix2d& covariance, Eigen::Matrix2d& whitening)
{
  whitening.setZero();
  if (!covariance.allFinite())
  {
    return false;
  }
  const Ellipse ellipse = EllipseFromCovariance(Eigen::Vector2d::Zero(), covariance);
  const double tiny = std::numeric_limits<double>::min();
  if (!(ellipse.Radii[1] * ellipse.Radii[1] > tiny))
  {
    return false;
  }
  return WhiteningMatrix(ellipse, whitening);
}

} // namespace etf
