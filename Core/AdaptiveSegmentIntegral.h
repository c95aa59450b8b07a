// Plain C++ (no VTK): the ADAPTIVE integration rule of the GPU mapper
// (Documentation/renderer.md, "ADAPTIVE"). Per ETF and ray segment, the
// closed-form integral (SegmentIntegral.h) is needed only where the ETF is
// narrow against the feature change across the segment, i.e. where the
// whitened segment is long; a short one is integrated by one evaluation at
// its midpoint, with the error bound below.
#ifndef etf_AdaptiveSegmentIntegral_h
#define etf_AdaptiveSegmentIntegral_h

namespace etf
{

/// exp(-|m|^2 / 2) at the midpoint m = (zFront + zBack) / 2 of the whitened
/// segment: the one-point (midpoint rule) approximation of
/// UnitSegmentGaussianIntegral.
double MidpointSegmentGaussianIntegral(const double* zFront, const double* zBack, int dimension);

/// A bound of |MidpointSegmentGaussianIntegral - UnitSegmentGaussianIntegral|:
/// L^2 exp(-C/2) / 24, L = |zBack - zFront|, C the squared distance from the
/// origin to the segment's line. Along the segment the integrand is
/// exp(-C/2) exp(-L^2 (s - s0)^2 / 2), whose second derivative in s is at most
/// L^2 exp(-C/2) in magnitude (at s = s0), and the midpoint rule on [0, 1]
/// errs by f''(xi) / 24.
double MidpointSegmentErrorBound(const double* zFront, const double* zBack, int dimension);

/// The rule: UnitSegmentGaussianIntegral where |zBack - zFront| >= threshold,
/// else MidpointSegmentGaussianIntegral. Its error is therefore at most
/// threshold^2 exp(-C/2) / 24 for every segment.
double AdaptiveSegmentGaussianIntegral(
  const double* zFront, const double* zBack, int dimension, double threshold);

} // namespace etf

#endif
