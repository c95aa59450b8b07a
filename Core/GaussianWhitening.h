// Plain C++ (no VTK): the whitening of one Gaussian component by its Cholesky
// factor, the one log-density computation behind
// GaussianMixture::ComponentLogDensity and VoxelFractions.
#ifndef etf_GaussianWhitening_h
#define etf_GaussianWhitening_h

#include <Eigen/Dense>

namespace etf
{

/// A component N(mean, cov) factored once: cov = L L^T (Eigen's LLT, L lower
/// triangular). z = L^-1 (x - mean) by forward substitution (no explicit
/// inverse is formed), so |z|^2 = (x - mean)^T cov^-1 (x - mean), and
/// log N(x) = -(d log(2 pi) + log det cov + |z|^2) / 2 with
/// log det cov = 2 sum_i log L_ii.
class GaussianWhitening
{
public:
  /// Factors covariance. Not Valid() when the sizes of mean and covariance
  /// disagree, the covariance is not positive definite (Cholesky fails), or
  /// its log-determinant is not finite (infinite or NaN entries).
  GaussianWhitening(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance);

  bool Valid() const { return this->IsValid; }
  int Dimension() const { return static_cast<int>(this->Mean.size()); }
  /// log det(cov) / 2 = sum_i log L_ii (meaningful when Valid()).
  double HalfLogDeterminant() const { return this->HalfLogDet; }

  /// |L^-1 (x - mean)|^2 for the Dimension() coordinates at x (Valid() only).
  /// scratch is resized to Dimension() once and reused: no allocation per
  /// call when the caller keeps it.
  double SquaredDistance(const double* x, Eigen::VectorXd& scratch) const;
  /// log N(x | mean, cov); -inf when not Valid() or when x gives NaN.
  double LogDensity(const double* x, Eigen::VectorXd& scratch) const;
  /// LogDensity with its own scratch vector.
  double LogDensity(const double* x) const;

private:
  Eigen::VectorXd Mean;
  Eigen::MatrixXd Factor; // L, lower triangle (the upper is not read)
  double HalfLogDet = 0.0;
  bool IsValid = false;
};

} // namespace etf

#endif
