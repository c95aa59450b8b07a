// Plain C++ (no VTK): the integral of one ellipsoidal Gaussian along a
// straight segment of feature space (the paper's Eq. 11-12), stable everywhere.
#ifndef etf_SegmentIntegral_h
#define etf_SegmentIntegral_h

namespace etf
{

/// Scaled complementary error function exp(x^2) erfc(x), accurate for all x.
double ScaledErfc(double x);

/// Integral over s in [0,1] of exp(-|zFront + s (zBack - zFront)|^2 / 2), where
/// z are whitened feature coordinates z = W (x - mu), W^T W = Sigma^-1.
/// Multiply by the segment length and the extinction coefficient to get the
/// optical depth. Never NaN for finite input; underflows to exactly 0.
double UnitSegmentGaussianIntegral(const double* zFront, const double* zBack, int dimension);

} // namespace etf

#endif
