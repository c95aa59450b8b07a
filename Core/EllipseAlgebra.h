// Plain C++ (no VTK): 2D ellipse <-> covariance algebra behind the ETF edits.
//
// Conventions. The paper's Eq. 13 decomposes Sigma^-1 = R diag(s0, s1) R^T and
// reads the radii as 1/sqrt(s): the MAJOR radius belongs to the SMALLEST
// eigenvalue of Sigma^-1, i.e. to the largest eigenvalue of Sigma. Here we
// work on Sigma directly: Sigma = R(angle) diag(r0^2, r1^2) R(angle)^T.
#ifndef etf_EllipseAlgebra_h
#define etf_EllipseAlgebra_h

#include <Eigen/Dense>

#include <utility>

namespace etf
{

/// An ellipse = one-sigma contour of a 2D Gaussian: Radii are the standard
/// deviations along the principal axes, Radii[0] >= Radii[1] (major first),
/// Angle the angle in radians from the x axis to the major axis, in (-pi/2, pi/2].
/// Equal radii (a circle) have Angle 0.
struct Ellipse
{
  Eigen::Vector2d Center = Eigen::Vector2d::Zero();
  Eigen::Vector2d Radii = Eigen::Vector2d::Ones();
  double Angle = 0.0;
};

/// Covariance R diag(r0^2, r1^2) R^T (radii need not be sorted here).
Eigen::Matrix2d CovarianceFromRadii(const Eigen::Vector2d& radii, double angle);
/// Principal radii (major first) and angle of a symmetric positive semi-definite
/// covariance (closed-form 2x2 eigen-decomposition; a negative eigenvalue, only
/// possible from round-off or bad input, gives radius 0).
Ellipse EllipseFromCovariance(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance);

/// Unit vector along the major axis of an ellipse.
Eigen::Vector2d MajorAxis(const Ellipse& ellipse);

/// Rotation of the covariance about the center by angle radians: R Sigma R^T.
Eigen::Matrix2d RotateCovariance(const Eigen::Matrix2d& covariance, double angle);
/// Scales the major radius by factors[0] and the minor radius by factors[1],
/// along the current principal axes (absolute values of the factors are used).
Eigen::Matrix2d ScaleCovariance(const Eigen::Matrix2d& covariance, const Eigen::Vector2d& factors);

/// Splits one Gaussian into two along its major axis (moment-preserving split):
/// children at center +- (sqrt(3)/2) r0 a, a the major axis, major radius r0/2
/// (the paper's "half radii"), minor radius unchanged. The equal-weight mixture
/// of the two children has exactly the parent's mean and covariance:
/// d^2 + r^2 = 3/4 r0^2 + 1/4 r0^2 = r0^2. Returns the two (center, covariance) pairs.
std::pair<std::pair<Eigen::Vector2d, Eigen::Matrix2d>, std::pair<Eigen::Vector2d, Eigen::Matrix2d>>
SubdivideAlongMajorAxis(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance);

/// Whitening matrix W with W^T W = Sigma^-1, W = diag(1/r) R^T; stable for nearly
/// singular covariances. Returns false (and W = 0) when the covariance is not
/// positive definite or not finite.
bool WhiteningMatrix(const Eigen::Matrix2d& covariance, Eigen::Matrix2d& whitening);
/// The same from an ellipse directly, exact even where Sigma itself cannot hold
/// the minor variance (radii ratio below ~1e-8 at a general angle).
bool WhiteningMatrix(const Ellipse& ellipse, Eigen::Matrix2d& whitening);

} // namespace etf

#endif
