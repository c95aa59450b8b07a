// Plain C++ (no VTK): THE definition of the (value, gradient magnitude)
// feature space shared by the histogram (vtkETFFeatureHistogram) and the
// renderer's shader. See Documentation/feature-space.md; any code that
// computes these features must give the same numbers.
//
// Gradient: central differences in WORLD units, indices clamped to the
// extent, always divided by 2h (not by the clamped distance):
//   g_x(i,j,k) = (v(min(i+1, nx-1), j, k) - v(max(i-1, 0), j, k)) * (0.5 / h_x)
// and likewise for y and z; |g| = sqrt(g_x^2 + g_y^2 + g_z^2). On a border
// voxel this is (v[i+1] - v[i]) / (2h): exactly what a GPU returns sampling a
// clamp-to-edge texture at +-1 voxel around a voxel centre. An axis of one
// voxel has zero derivative. The image direction matrix is ignored: a rotation
// does not change |g|.
//
// A voxel is valid only if its value and the (up to) six neighbours its
// gradient reads are all finite; invalid voxels are left out of the histogram.
#ifndef etf_FeatureSpace_h
#define etf_FeatureSpace_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

// The per-voxel visitors below are called once per voxel from the histogram's
// hot loops; they must be inlined into them, so that the loop state (counts,
// running minima, counters) stays in registers instead of being reloaded and
// stored through the visitor's captures at every voxel (measured: +46% more
// instructions when GCC kept ForEachVoxelInRow out of line).
#if defined(__GNUC__) || defined(__clang__)
#define ETF_FORCE_INLINE inline __attribute__((always_inline))
#else
#define ETF_FORCE_INLINE inline
#endif

namespace etf
{

/// The factors 0.5/h per axis, in the form the gradient multiplies by.
inline void CentralDifferenceFactors(const double spacing[3], double factors[3])
{
  for (int a = 0; a < 3; ++a)
  {
    factors[a] = 0.5 / spacing[a];
  }
}

/// One derivative, given the values at the clamped lower and upper neighbours.
inline double ClampedCentralDerivative(double lower, double upper, double factor)
{
  return (upper - lower) * factor;
}

/// The gradient (world units) at voxel (i,j,k) of a dims[0] x dims[1] x dims[2]
/// grid. valueAt(i,j,k) returns the voxel value as double. Returns false
/// (gradient undefined) when a value read is not finite.
template <typename ValueAt>
bool ClampedCentralGradient(const ValueAt& valueAt, const int dims[3], const double factors[3],
  int i, int j, int k, double gradient[3])
{
  const int index[3] = { i, j, k };
  bool finite = true;
  for (int a = 0; a < 3; ++a)
  {
    int lo[3] = { i, j, k };
    int hi[3] = { i, j, k };
    lo[a] = std::max(index[a] - 1, 0);
    hi[a] = std::min(index[a] + 1, dims[a] - 1);
    const double vLo = valueAt(lo[0], lo[1], lo[2]);
    const double vHi = valueAt(hi[0], hi[1], hi[2]);
    finite = finite && std::isfinite(vLo) && std::isfinite(vHi);
    gradient[a] = ClampedCentralDerivative(vLo, vHi, factors[a]);
  }
  return finite;
}

/// Gradient magnitude from the three derivatives.
inline double GradientMagnitude(double gx, double gy, double gz)
{
  return std::sqrt(gx * gx + gy * gy + gz * gz);
}

/// Fast path on a strided array: value and gradient magnitude of voxel
/// (i,j,k). strides[a] is the distance (in T elements, components included)
/// between neighbours along axis a; base points at component c of voxel
/// (0,0,0). Returns false when the voxel is invalid (a non-finite read).
/// Same arithmetic as ClampedCentralGradient, so results are bit-identical.
template <typename T>
bool ValueAndGradientMagnitude(const T* base, const std::int64_t strides[3], const int dims[3],
  const double factors[3], int i, int j, int k, double& value, double& gradientMagnitude)
{
  const int index[3] = { i, j, k };
  const T* voxel = base + i * strides[0] + j * strides[1] + k * strides[2];
  value = static_cast<double>(*voxel);
  bool finite = std::isfinite(value);
  double g[3];
  for (int a = 0; a < 3; ++a)
  {
    const std::int64_t down = index[a] > 0 ? strides[a] : 0;
    const std::int64_t up = index[a] + 1 < dims[a] ? strides[a] : 0;
    const double vLo = static_cast<double>(*(voxel - down));
    const double vHi = static_cast<double>(*(voxel + up));
    finite = finite && std::isfinite(vLo) && std::isfinite(vHi);
    g[a] = ClampedCentralDerivative(vLo, vHi, factors[a]);
  }
  gradientMagnitude = GradientMagnitude(g[0], g[1], g[2]);
  return finite;
}

/// Visits the voxels iBegin <= i < iEnd of row (j, k), in order:
/// visit(value, gradientMagnitude, valid). (j, k) and i index the whole grid
/// dims, which the gradient reads and clamps to, so a sub-range of a row (the
/// points a piece owns, next to its ghost layer) gets the same numbers as the
/// same voxels of the whole row. Same numbers as ValueAndGradientMagnitude,
/// with the clamping tests hoisted out of the interior of the row.
template <typename T, typename Visit>
ETF_FORCE_INLINE void ForEachVoxelInRow(const T* base, const std::int64_t strides[3], const int dims[3],
  const double factors[3], int j, int k, int iBegin, int iEnd, Visit&& visit)
{
  const int nx = dims[0];
  double v, g;
  const bool interiorRow = j > 0 && j + 1 < dims[1] && k > 0 && k + 1 < dims[2] && nx >= 3;
  if (!interiorRow)
  {
    for (int i = iBegin; i < iEnd; ++i)
    {
      const bool valid = ValueAndGradientMagnitude(base, strides, dims, factors, i, j, k, v, g);
      visit(v, g, valid);
    }
    return;
  }
  bool valid;
  if (iBegin == 0 && iEnd > 0)
  {
    valid = ValueAndGradientMagnitude(base, strides, dims, factors, 0, j, k, v, g);
    visit(v, g, valid);
  }
  const T* row = base + strides[1] * j + strides[2] * k;
  const std::int64_t sx = strides[0], sy = strides[1], sz = strides[2];
  const int interiorEnd = std::min(iEnd, nx - 1);
  for (int i = std::max(iBegin, 1); i < interiorEnd; ++i)
  {
    const T* q = row + i * sx;
    const double lo[3] = { static_cast<double>(q[-sx]), static_cast<double>(q[-sy]), static_cast<double>(q[-sz]) };
    const double hi[3] = { static_cast<double>(q[sx]), static_cast<double>(q[sy]), static_cast<double>(q[sz]) };
    v = static_cast<double>(*q);
    g = GradientMagnitude(ClampedCentralDerivative(lo[0], hi[0], factors[0]),
      ClampedCentralDerivative(lo[1], hi[1], factors[1]), ClampedCentralDerivative(lo[2], hi[2], factors[2]));
    valid = true;
    if (std::is_floating_point<T>::value)
    {
      for (int a = 0; a < 3; ++a)
      {
        valid = valid && std::isfinite(lo[a]) && std::isfinite(hi[a]);
      }
      valid = valid && std::isfinite(v);
    }
    visit(v, g, valid);
  }
  if (iEnd == nx && iBegin < nx)
  {
    valid = ValueAndGradientMagnitude(base, strides, dims, factors, nx - 1, j, k, v, g);
    visit(v, g, valid);
  }
}

/// Histogram bin of x on [minimum, maximum] with n equal bins: bin b holds
/// minimum + b w <= x < minimum + (b+1) w, w = (maximum - minimum) / n; x ==
/// maximum goes to the last bin. -1 when x is outside the range (NaN
/// included) or n < 1.
///
/// Defined for every input: the product is converted to int only once it is
/// known to lie in [0, n), so a range whose width overflowed (binsPerUnit 0,
/// and inf * 0 = NaN) or an infinite binsPerUnit never reaches a float-to-int
/// conversion out of range (undefined behaviour; on x86 it gave INT_MIN). The
/// histogram checks its axes with MakeHistogramAxis (FeatureHistogram.h) so
/// such ranges are reported as errors before any voxel is binned.
inline int BinIndex(double x, double minimum, double maximum, double binsPerUnit, int n)
{
  if (!(x >= minimum && x <= maximum) || n < 1)
  {
    return -1;
  }
  const double t = (x - minimum) * binsPerUnit;
  if (!(t >= 0.0))
  {
    return -1; // NaN: inf * 0 from a degenerate axis
  }
  return t < static_cast<double>(n) ? static_cast<int>(t) : n - 1;
}

} // namespace etf

#endif
