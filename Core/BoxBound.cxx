#include "BoxBound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf
{
namespace
{
// min over t in [0,1] of |a + t b|^2: the parabola's vertex, clamped to the edge.
double MinimumOverEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  const double bb = b.squaredNorm();
  const double t = bb > 0.0 ? -a.dot(b) / bb : 0.0;
  if (!(t > 0.0)) // also a NaN from inf/inf: an end is then at least as good
  {
    return a.squaredNorm();
  }
  if (t >= 1.0)
  {
    return (a + b).squaredNorm();
  }
  return (a + t * b).squaredNorm();
}
} // namespace

double MinimumSquaredDistanceToBox(const double center[2], const Eigen::Matrix2d& whitening,
  const double lo[2], const double hi[2])
{
  const Eigen::Vector2d low(std::min(lo[0], hi[0]), std::min(lo[1], hi[1]));
  const Eigen::Vector2d high(std::max(lo[0], hi[0]), std::max(lo[1], hi[1]));
  const Eigen::Vector2d mu(center[0], center[1]);
  if (!(low.allFinite() && high.allFinite() && mu.allFinite() && whitening.allFinite()))
  {
    if (std::isnan(center[0] + center[1] + lo[0] + lo[1] + hi[0] + hi[1] + whitening.sum()))
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return std::numeric_limits<double>::infinity();
  }
  if ((mu.array() >= low.array()).all() && (mu.array() <= high.array()).all())
  {
    return 0.0;
  }
  // A convex quadratic whose unconstrained minimum (mu) lies outside the box
  // takes its box minimum on the boundary: the four edges.
  const Eigen::Vector2d corners[4] = { low, Eigen::Vector2d(high[0], low[1]), high,
    Eigen::Vector2d(low[0], high[1]) };
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
  {
    const Eigen::Vector2d& from = corners[i];
    const Eigen::Vector2d& to = corners[(i + 1) % 4];
    best = std::min(best, MinimumOverEdge(whitening * (from - mu), whitening * (to - from)));
  }
  return best;
}

double MaximumGaussianOverBox(const double center[2], const Eigen::Matrix2d& whitening,
  const double lo[2], const double hi[2])
{
  return std::exp(-0.5 * MinimumSquaredDistanceToBox(center, whitening, lo, hi));
}

double MaximumGaussianOverBox(const double center[2], const double whitening[4],
  const double lo[2], const double hi[2])
{
  Eigen::Matrix2d w;
  w << whitening[0], whitening[1], whitening[2], whitening[3];
  return MaximumGaussianOverBox(center, w, lo, hi);
}

} // namespace etf
