#include "GaussianMixture.h"

#include "GaussianWhitening.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf
{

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
  if (c.Mean.size() != this->Dimension)
  {
    return -std::numeric_limits<double>::infinity();
  }
  return GaussianWhitening(c.Mean, c.Covariance).LogDensity(x);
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
  // Each component factored once (GaussianWhitening, as ComponentLogDensity):
  // log w_j - log det(cov_j) / 2; the constant -d log(2 pi) / 2 is the same
  // for all and left out.
  const double minusInf = -std::numeric_limits<double>::infinity();
  std::vector<double> offsets(k, minusInf);
  std::vector<GaussianWhitening> whitening;
  whitening.reserve(k);
  for (std::size_t j = 0; j < k; ++j)
  {
    const GaussianComponent& c = mixture[j];
    whitening.emplace_back(c.Mean, c.Covariance);
    if (c.Mean.size() != d || !whitening[j].Valid())
    {
      continue;
    }
    const double offset = std::log(std::max(c.Weight, 1e-300)) - whitening[j].HalfLogDeterminant();
    offsets[j] = std::isnan(offset) ? minusInf : offset;
  }
  Eigen::VectorXd z(d); // preallocated: no allocation per sample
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
      const double l = offsets[j] - 0.5 * whitening[j].SquaredDistance(x, z);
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
