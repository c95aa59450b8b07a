// Plain C++ (no VTK): bound of one ETF over an axis-aligned box of feature
// space, for empty-space skipping. If a block of voxels has feature values in
// [lo, hi], no sample or segment of that block can see more than this value of
// the ETF (times its maximum opacity): the segment integral over [0,1] is at
// most the maximum of its integrand.
#ifndef etf_BoxBound_h
#define etf_BoxBound_h

#include <Eigen/Dense>

namespace etf
{

/// Smallest squared Mahalanobis distance |W (x - mu)|^2 over the box
/// lo <= x <= hi (2D, exact): 0 if mu is inside, else the minimum of the convex
/// quadratic over the four edges, each in closed form (the clamped vertex of a
/// parabola). Corners with lo > hi are swapped; NaN input gives NaN.
double MinimumSquaredDistanceToBox(const double center[2], const Eigen::Matrix2d& whitening,
  const double lo[2], const double hi[2]);

/// max over the box of exp(-|W (x - mu)|^2 / 2): exactly 1 if the centre is
/// inside, 0 where the box is too far for a double, never NaN for finite input.
double MaximumGaussianOverBox(const double center[2], const Eigen::Matrix2d& whitening,
  const double lo[2], const double hi[2]);

/// The same with W given row-major as w[4] = {W00, W01, W10, W11}.
double MaximumGaussianOverBox(const double center[2], const double whitening[4],
  const double lo[2], const double hi[2]);

} // namespace etf

#endif
