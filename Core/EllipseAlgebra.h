// Plain C++ (no VTK): 2D ellipse <-> covariance algebra behind the ETF edits.
#ifndef etf_EllipseAlgebra_h
#define etf_EllipseAlgebra_h

#include <Eigen/Dense>

#include <utility>

namespace etf
{

/// An ellipse = one-sigma contour of a 2D Gaussian: Radii are the standard
/// deviations along the principal axes, Radii[0] >= Radii[1] (major first),
/// Angle the angle in radians from the x axis to the major axis, in (-pi/2, pi/2].
struct Ellipse
{
  Eigen::Vector2d Center = Eigen::Vector2d::Zero();
  Eigen::Vector2d Radii = Eigen::Vector2d::Ones();
  double Angle = 0.0;
};

/// Covariance R diag(r0^2, r1^2) R^T.
Eigen::Matrix2d CovarianceFromRadii(const Eigen::Vector2d& radii, double angle);
/// Principal radii (major first) and angle of a symmetric positive definite covariance.
Ellipse EllipseFromCovariance(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance);

/// Rotation of the covariance about the center by angle radians: R Sigma R^T.
Eigen::Matrix2d RotateCovariance(const Eigen::Matrix2d& covariance, double angle);
/// Scales the major radius by factors[0] and the minor radius by factors[1].
Eigen::Matrix2d ScaleCovariance(const Eigen::Matrix2d& covariance, const Eigen::Vector2d& factors);

/// Splits one Gaussian into two along its major axis; see EllipseAlgebra.cxx
/// for what is preserved. Returns the two (center, covariance) pairs.
std::pair<std::pair<Eigen::Vector2d, Eigen::Matrix2d>, std::pair<Eigen::Vector2d, Eigen::Matrix2d>>
SubdivideAlongMajorAxis(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance);

/// Whitening matrix W with W^T W = Sigma^-1, W = diag(1/r) R^T; stable for nearly
/// singular covariances. Returns false when the covariance is not positive definite.
bool WhiteningMatrix(const Eigen::Matrix2d& covariance, Eigen::Matrix2d& whitening);

} // namespace etf

#endif
