#include "OpacitySuggestion.h"

#include <algorithm>
#include <cmath>

namespace etf
{

double FalloffAt(const GaussianComponent& component, const double x[2])
{
  if (component.Mean.size() != 2 || component.Covariance.rows() != 2)
  {
    return 0.0;
  }
  const Eigen::Matrix2d covariance = component.Covariance;
  const Eigen::LLT<Eigen::Matrix2d> llt(covariance);
  if (llt.info() != Eigen::Success)
  {
    return 0.0;
  }
  const Eigen::Vector2d d(x[0] - component.Mean[0], x[1] - component.Mean[1]);
  // |L^-1 d|^2 = d^T Sigma^-1 d, without forming the inverse.
  const double squared = llt.matrixL().solve(d).squaredNorm();
  return std::isfinite(squared) ? std::exp(-0.5 * squared) : 0.0;
}

double MaterialExtinction(double voxelSize, const OpacitySuggestionSettings& settings)
{
  return -std::log(1.0 - settings.MaterialOpacity) / (settings.MaterialThickness * voxelSize);
}

OpacitySuggestion SuggestOpacities(const GaussianMixture& mixture, const double mode[2],
  double smallestExtent, double voxelSize, double unitDistance,
  const OpacitySuggestionSettings& settings)
{
  OpacitySuggestion result;
  const bool valid = mixture.GetDimension() == 2 && std::isfinite(mode[0]) &&
    std::isfinite(mode[1]) && smallestExtent > 0.0 && std::isfinite(smallestExtent) &&
    voxelSize > 0.0 && std::isfinite(voxelSize) &&
    unitDistance > 0.0 && std::isfinite(unitDistance) && settings.BackgroundOpacity > 0.0 &&
    settings.BackgroundOpacity < 1.0 && settings.MaterialThickness > 0.0 &&
    settings.MaterialOpacity > 0.0 && settings.MaterialOpacity < 1.0;
  if (!valid)
  {
    return result;
  }
  const std::size_t k = mixture.Size();
  result.PeakOpacity.assign(k, 0.0);
  result.Background.assign(k, false);
  result.FalloffAtMode.resize(k);
  for (std::size_t j = 0; j < k; ++j)
  {
    result.FalloffAtMode[j] = FalloffAt(mixture[j], mode);
  }

  const double L = smallestExtent;
  const double tauMax = MaterialExtinction(voxelSize, settings);
  const double budget = -std::log(1.0 - settings.BackgroundOpacity);
  // The ETFs that get the least extinction are those brightest at the mode,
  // so the background set is always a prefix of the components sorted by
  // falloff at the mode: take the shortest prefix that lets all the others show.
  std::vector<std::size_t> order(k);
  for (std::size_t j = 0; j < k; ++j)
  {
    order[j] = j;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return result.FalloffAtMode[a] > result.FalloffAtMode[b];
  });
  auto extinction = [&](std::size_t j, double share) {
    const double depthPerTau = result.FalloffAtMode[j] * L;
    return depthPerTau > 0.0 ? std::min(tauMax, share / depthPerTau) : tauMax;
  };
  std::size_t background = 0;
  while (background < k &&
    extinction(order[background], budget / static_cast<double>(k - background)) <
      settings.MinimumVisibleFraction * tauMax)
  {
    ++background;
  }
  std::vector<double> tau(k, 0.0);
  for (std::size_t rank = 0; rank < k; ++rank)
  {
    const std::size_t j = order[rank];
    result.Background[j] = rank < background;
    if (rank >= background)
    {
      tau[j] = extinction(j, budget / static_cast<double>(k - background));
    }
  }

  double depth = 0.0;
  for (std::size_t j = 0; j < k; ++j)
  {
    result.PeakOpacity[j] = 1.0 - std::exp(-tau[j] * unitDistance);
    depth += tau[j] * result.FalloffAtMode[j] * L;
  }
  result.BackgroundRayOpacity = 1.0 - std::exp(-depth);
  return result;
}

} // namespace etf
