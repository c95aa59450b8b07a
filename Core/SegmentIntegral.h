// Plain C++ (no VTK): the integral of one ellipsoidal Gaussian along a
// straight segment of feature space (the paper's Eq. 11-12), stable everywhere.
// Derivation, branches and accuracy: Documentation/segment-integral.md.
#ifndef etf_SegmentIntegral_h
#define etf_SegmentIntegral_h

namespace etf
{

/// Scaled complementary error function exp(x^2) erfc(x), accurate for all x
/// (relative error ~1e-15). +inf for x < -26.6 where exp(x^2) overflows, NaN for NaN.
double ScaledErfc(double x);

/// Integral over s in [0,1] of exp(-|zFront + s (zBack - zFront)|^2 / 2), where
/// z are whitened feature coordinates z = W (x - mu), W^T W = Sigma^-1.
/// Multiply by the segment length and the extinction coefficient to get the
/// optical depth. Never NaN for finite input; underflows to exactly 0.
/// Infinite coordinates give 0, NaN gives NaN, dimension < 1 gives 0.
double UnitSegmentGaussianIntegral(const double* zFront, const double* zBack, int dimension);

/// Single precision model of a GLSL port: the same branches in float
/// arithmetic, with a closed-form erfcx approximation (Numerical Recipes'
/// erfcc: relative error < 1.2e-7 for x >= 0, no exp(-x^2) factor) and
/// 8-point Gauss-Legendre for short segments. Relative error ~1e-6 against
/// the double version where the value exceeds ~1e-30 (see the test).
float ScaledErfcFloat(float x);
float UnitSegmentGaussianIntegralFloat(const float* zFront, const float* zBack, int dimension);

} // namespace etf

#endif
