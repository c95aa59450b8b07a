#include "GaussianMixture.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf
{

namespace
{
constexpr double LogTwoPi = 1.8378770664093454835606594728112;
}

double WeightedSamples::TotalWeight() const
{
  double total = 0.0;
  for (double w : this->Weights)
  {
    total += w;
  }
  return total;
}

void WeightedSamples::Add(const double* point, double weight)
{
  this->Coordinates.insert(this->Coordinates.end(), point, point + this->Dimension);
  this->Weights.push_back(weight);
}

double GaussianMixture::ComponentLogDensity(std::size_t j, const double* x) const
{
  const GaussianComponent& c = this->Components[j];
  const int d = this->Dimension;
  if (c.Mean.size() != d || c.Covariance.rows() != d || c.Covariance.cols() != d)
  {
    return -std::numeric_limits<double>::infinity();
  }
  Eigen::LLT<Eigen::MatrixXd> llt(c.Covariance);
  if (llt.info() != Eigen::Success)
  {
    return -std::numeric_limits<double>::infinity();
  }
  const Eigen::VectorXd dx = Eigen::Map<const Eigen::VectorXd>(x, d) - c.Mean;
  const Eigen::VectorXd z = llt.matrixL().solve(dx);
  const double logDet = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  const double result = -0.5 * (d * LogTwoPi + logDet + z.squaredNorm());
  // A NaN here means a broken covariance (e.g. inf entries): treat as singular.
  return std::isnan(result) ? -std::numeric_limits<double>::infinity() : result;
}

double GaussianMixture::LogDensity(const double* x) const
{
  const double minusInf = -std::numeric_limits<double>::infinity();
  std::vector<double> terms(this->Components.size(), minusInf);
  double largest = minusInf;
  for (std::size_t j = 0; j < this->Components.size(); ++j)
  {
    const double w = this->Components[j].Weight;
    if (w > 0.0 && std::isfinite(w))
    {
      terms[j] = std::log(w) + this->ComponentLogDensity(j, x);
      largest = std::max(largest, terms[j]);
    }
  }
  if (largest == minusInf)
  {
    return minusInf;
  }
  double sum = 0.0;
  for (double t : terms)
  {
    sum += std::exp(t - largest); // exp(-inf) = 0
  }
  return largest + std::log(sum);
}

double GaussianMixture::MeanLogLikelihood(const WeightedSamples& samples) const
{
  double sum = 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < samples.Size(); ++i)
  {
    const double w = samples.Weights[i];
    if (w > 0.0)
    {
      sum += w * this->LogDensity(samples.Point(i));
      total += w;
    }
  }
  return total > 0.0 ? sum / total : -std::numeric_limits<double>::infinity();
}

int GaussianMixture::FreeParameterCount() const
{
  const int d = this->Dimension;
  const int perComponent = d + d * (d + 1) / 2; // mean + symmetric covariance
  int unlocked = 0;
  for (const GaussianComponent& c : this->Components)
  {
    unlocked += c.Locked ? 0 : 1;
  }
  if (unlocked == 0)
  {
    return 0;
  }
  // The unlocked weights share a fixed total, so one of them is determined.
  return unlocked * perComponent + (unlocked - 1);
}

std::vector<double> VoxelFractions(const GaussianMixture& mixture, const WeightedSamples& samples)
{
  const std::size_t k = mixture.Size();
  const int d = mixture.GetDimension();
  std::vector<double> owned(k, 0.0);
  const double total = samples.TotalWeight();
  if (k == 0 || !(total > 0.0) || samples.Dimension != d)
  {
    return owned;
  }
  // log w_j - log det(cov_j) / 2 and the whitening L_j^-1 (cov_j = L_j L_j^T)
  // of each component, once: the constant -d log(2 pi) / 2 is the same for
  // all and left out.
  const double minusInf = -std::numeric_limits<double>::infinity();
  std::vector<double> offsets(k, minusInf);
  std::vector<Eigen::MatrixXd> whitening(k);
  for (std::size_t j = 0; j < k; ++j)
  {
    const GaussianComponent& c = mixture[j];
    if (c.Mean.size() != d || c.Covariance.rows() != d || c.Covariance.cols() != d)
    {
      continue;
    }
    Eigen::LLT<Eigen::MatrixXd> llt(c.Covariance);
    if (llt.info() != Eigen::Success)
    {
      continue;
    }
    const Eigen::MatrixXd factor = llt.matrixL();
    whitening[j] = factor.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(d, d));
    const double halfLogDet = factor.diagonal().array().log().sum();
    const double offset = std::log(std::max(c.Weight, 1e-300)) - halfLogDet;
    offsets[j] = std::isnan(offset) ? minusInf : offset;
  }
  Eigen::VectorXd dx(d), z(d); // preallocated: no allocation per sample
  for (std::size_t i = 0; i < samples.Size(); ++i)
  {
    const double* x = samples.Point(i);
    std::size_t best = 0;
    double bestLog = minusInf;
    for (std::size_t j = 0; j < k; ++j)
    {
      if (offsets[j] == minusInf)
      {
        continue;
      }
      for (int a = 0; a < d; ++a)
      {
        dx[a] = x[a] - mixture[j].Mean[a];
      }
      z.noalias() = whitening[j] * dx;
      const double l = offsets[j] - 0.5 * z.squaredNorm();
      if (l > bestLog)
      {
        bestLog = l;
        best = j;
      }
    }
    owned[best] += samples.Weights[i];
  }
  for (double& f : owned)
  {
    f /= total;
  }
  return owned;
}

} // namespace etf
