#include "GaussianWhitening.h"

#include <cmath>
#include <limits>

namespace etf
{

namespace
{
constexpr double LogTwoPi = 1.8378770664093454835606594728112;
}

GaussianWhitening::GaussianWhitening(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance)
  : Mean(mean)
{
  const Eigen::Index d = mean.size();
  if (covariance.rows() != d || covariance.cols() != d)
  {
    return;
  }
  Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (llt.info() != Eigen::Success)
  {
    return;
  }
  this->Factor = llt.matrixL();
  this->HalfLogDet = this->Factor.diagonal().array().log().sum();
  // Inf or NaN entries can pass the factorization: such a covariance is
  // treated as singular (it would give a NaN or -inf density everywhere).
  this->IsValid = std::isfinite(this->HalfLogDet);
}

double GaussianWhitening::SquaredDistance(const double* x, Eigen::VectorXd& scratch) const
{
  const Eigen::Index d = this->Mean.size();
  scratch.resize(d); // a no-op when it has the size already
  for (Eigen::Index a = 0; a < d; ++a)
  {
    scratch[a] = x[a] - this->Mean[a];
  }
  this->Factor.triangularView<Eigen::Lower>().solveInPlace(scratch);
  return scratch.squaredNorm();
}

double GaussianWhitening::LogDensity(const double* x, Eigen::VectorXd& scratch) const
{
  if (!this->IsValid)
  {
    return -std::numeric_limits<double>::infinity();
  }
  const double q = this->SquaredDistance(x, scratch);
  const double result = -0.5 * (this->Dimension() * LogTwoPi + 2.0 * this->HalfLogDet + q);
  return std::isnan(result) ? -std::numeric_limits<double>::infinity() : result;
}

double GaussianWhitening::LogDensity(const double* x) const
{
  Eigen::VectorXd scratch(this->Mean.size());
  return this->LogDensity(x, scratch);
}

} // namespace etf
