#include "AdaptiveSegmentIntegral.h"

#include "SegmentIntegral.h"

#include <cmath>

namespace etf
{

double MidpointSegmentGaussianIntegral(const double* zFront, const double* zBack, int dimension)
{
  double squared = 0.0;
  for (int i = 0; i < dimension; ++i)
  {
    const double m = 0.5 * (zFront[i] + zBack[i]);
    squared += m * m;
  }
  return std::exp(-0.5 * squared);
}

double MidpointSegmentErrorBound(const double* zFront, const double* zBack, int dimension)
{
  double length2 = 0.0, front2 = 0.0, along = 0.0;
  for (int i = 0; i < dimension; ++i)
  {
    const double d = zBack[i] - zFront[i];
    length2 += d * d;
    front2 += zFront[i] * zFront[i];
    along += zFront[i] * d;
  }
  // C = |a|^2 - (a.d)^2 / |d|^2 >= 0 (clamped against rounding: a smaller C
  // only loosens the bound).
  const double closest = length2 > 0.0 ? std::fmax(front2 - along * along / length2, 0.0) : front2;
  return length2 / 24.0 * std::exp(-0.5 * closest);
}

double AdaptiveSegmentGaussianIntegral(
  const double* zFront, const double* zBack, int dimension, double threshold)
{
  double length2 = 0.0;
  for (int i = 0; i < dimension; ++i)
  {
    const double d = zBack[i] - zFront[i];
    length2 += d * d;
  }
  return length2 >= threshold * threshold
    ? UnitSegmentGaussianIntegral(zFront, zBack, dimension)
    : MidpointSegmentGaussianIntegral(zFront, zBack, dimension);
}

} // namespace etf
