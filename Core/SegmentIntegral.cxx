#include "SegmentIntegral.h"

#include "GaussLegendre.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace etf
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// exp(x*x) with the rounding error of x*x folded back in: exp(hi + lo) = exp(hi)(1 + lo).
double ExpOfSquare(double x)
{
  const double hi = x * x;
  const double lo = std::fma(x, x, -hi);
  return std::exp(hi) * (1.0 + lo);
}

// Laplace's continued fraction erfc(x) = exp(-x^2)/sqrt(pi) / (x + (1/2)/(x + 1/(x + (3/2)/(x + ...)))),
// evaluated bottom-up; for x >= 10, 40 levels are far beyond double precision.
double ScaledErfcContinuedFraction(double x)
{
  double tail = x;
  for (int n = 40; n >= 1; --n)
  {
    tail = x + 0.5 * n / tail;
  }
  return 1.0 / (std::sqrt(Pi) * tail);
}

double ScaledErfcNonNegative(double x)
{
  if (x < 10.0)
  {
    return ExpOfSquare(x) * std::erfc(x);
  }
  if (x < 1e8)
  {
    return ScaledErfcContinuedFraction(x);
  }
  return 1.0 / (std::sqrt(Pi) * x); // the next term is relatively 1/(2x^2) < 1e-16
}

// Gauss-Legendre nodes and weights on [0,1] in the working precision.
template <typename Real, int N>
struct GaussLegendre
{
  std::array<Real, N> Nodes;
  std::array<Real, N> Weights;
  GaussLegendre()
  {
    const GaussLegendreRule rule(N);
    for (int i = 0; i < N; ++i)
    {
      this->Nodes[i] = static_cast<Real>(rule.Nodes[i]);
      this->Weights[i] = static_cast<Real>(rule.Weights[i]);
    }
  }
};

// What differs between the double implementation and its float (GLSL) model.
template <typename Real>
struct Precision;

template <>
struct Precision<double>
{
  static constexpr int QuadratureOrder = 16;
  static double Erfcx(double x) { return ScaledErfc(x); }
  static double Erf(double x) { return std::erf(x); }
};

template <>
struct Precision<float>
{
  static constexpr int QuadratureOrder = 8;
  static float Erfcx(float x) { return ScaledErfcFloat(x); }
  // erf(x) = 1 - exp(-x^2) erfcx(x): only used where |erf| sums, never cancels badly.
  static float Erf(float x)
  {
    const float a = std::fabs(x);
    const float value = 1.0f - std::exp(-a * a) * ScaledErfcFloat(a);
    return x < 0.0f ? -value : value;
  }
};

// Short segments (|d/ds of the exponent| <= 4 on [0,1]): the integrand
// exp(-q0/2) exp(-s (beta + alpha s / 2)) is entire and varies by at most e^4,
// so Gauss-Legendre is exact to round-off; the closed form would cancel here.
constexpr double ShortSegmentSlope = 4.0;

template <typename Real>
Real QuadratureOfShortSegment(Real halfQ0, Real alpha, Real beta)
{
  static const GaussLegendre<Real, Precision<Real>::QuadratureOrder> rule;
  Real sum = 0;
  for (int i = 0; i < Precision<Real>::QuadratureOrder; ++i)
  {
    const Real s = rule.Nodes[i];
    sum += rule.Weights[i] * std::exp(-s * (beta + Real(0.5) * alpha * s));
  }
  return std::exp(-halfQ0) * sum;
}

// a b - c d to within an ulp or two (Kahan's fma algorithm).
template <typename Real>
Real DifferenceOfProducts(Real a, Real b, Real c, Real d)
{
  const Real cd = c * d;
  const Real error = std::fma(-c, d, cd);
  return std::fma(a, b, -cd) + error;
}

template <typename Real>
Real Dot(const Real* a, const Real* b, int n)
{
  Real sum = 0;
  for (int i = 0; i < n; ++i)
  {
    sum += a[i] * b[i];
  }
  return sum;
}

// The work in coordinates divided by an exact power of two, so that no square
// overflows however far the segment lies; squares are rescaled only at the end,
// where an overflow to +inf turns into an exact exp(-inf) = 0.
template <typename Real>
Real UnitSegmentIntegral(const Real* zFront, const Real* zBack, int dimension)
{
  constexpr int MaxDimension = 64;
  if (dimension < 1 || dimension > MaxDimension)
  {
    return 0;
  }
  Real largest = 0;
  for (int i = 0; i < dimension; ++i)
  {
    if (std::isnan(zFront[i]) || std::isnan(zBack[i]))
    {
      return std::numeric_limits<Real>::quiet_NaN();
    }
    largest = std::max({ largest, std::fabs(zFront[i]), std::fabs(zBack[i]) });
  }
  if (largest == 0)
  {
    return 1; // both ends at the centre
  }
  if (std::isinf(largest))
  {
    return 0;
  }
  const int exponent = std::ilogb(largest);
  const Real scale = std::ldexp(Real(1), exponent);   // S
  const Real square = std::ldexp(Real(1), 2 * exponent); // S^2, may be +inf or 0
  // Unscaled = S^2 * scaled, with 0 staying 0 when S^2 overflows (never inf * 0).
  const auto unscaled = [square](Real x) { return x == 0 ? Real(0) : x * square; };
  Real f[MaxDimension], b[MaxDimension], d[MaxDimension];
  for (int i = 0; i < dimension; ++i)
  {
    f[i] = std::ldexp(zFront[i], -exponent);
    b[i] = std::ldexp(zBack[i], -exponent);
    d[i] = b[i] - f[i];
  }
  // Scaled quantities (primed in the documentation); each unscaled one is S^2 times.
  const Real alphaScaled = Dot(d, d, dimension);
  const Real halfQ0 = Real(0.5) * unscaled(Dot(f, f, dimension));
  const Real halfQ1 = Real(0.5) * unscaled(Dot(b, b, dimension));
  if (alphaScaled == 0)
  {
    return std::exp(-halfQ0);
  }
  const Real frontDotScaled = Dot(f, d, dimension); // beta / S^2
  const Real backDotScaled = Dot(b, d, dimension);  // (alpha + beta) / S^2, without cancellation
  const Real alpha = unscaled(alphaScaled);
  const Real beta = unscaled(frontDotScaled);
  const Real betaBack = unscaled(backDotScaled);
  const Real slope = Real(ShortSegmentSlope);
  if (alpha <= slope && std::fabs(beta) <= slope && std::fabs(betaBack) <= slope)
  {
    return QuadratureOfShortSegment(halfQ0, alpha, beta);
  }
  // Erf arguments l = beta/sqrt(2 alpha), u = (alpha + beta)/sqrt(2 alpha), and
  // the prefactor sqrt(pi/(2 alpha)), all from scaled quantities times S.
  const Real rootTwoAlphaScaled = std::sqrt(Real(2) * alphaScaled);
  const Real lower = frontDotScaled / rootTwoAlphaScaled * scale;
  const Real upper = backDotScaled / rootTwoAlphaScaled * scale;
  const Real prefactor = std::sqrt(Real(Pi)) / rootTwoAlphaScaled / scale;
  if (lower >= 0)
  {
    // Moving away from the centre: exp(-C/2 - l^2) = exp(-q0/2), exp(-C/2 - u^2) = exp(-q1/2).
    return prefactor *
      (std::exp(-halfQ0) * Precision<Real>::Erfcx(lower) -
        std::exp(-halfQ1) * Precision<Real>::Erfcx(upper));
  }
  if (upper <= 0)
  {
    // Moving toward the centre: the mirror image.
    return prefactor *
      (std::exp(-halfQ1) * Precision<Real>::Erfcx(-upper) -
        std::exp(-halfQ0) * Precision<Real>::Erfcx(-lower));
  }
  // The closest point z* = zf + s* dz lies inside the segment; the erf values
  // add. C = |z*|^2 = (|zf|^2 |dz|^2 - (zf.dz)^2) / |dz|^2 by Lagrange's identity
  // is a sum of squared 2x2 minors (zf_i dz_j - zf_j dz_i)^2 / |dz|^2: neither
  // gamma - beta^2/alpha nor zf + s* dz, which both cancel for far endpoints.
  Real minors = 0;
  for (int i = 0; i < dimension; ++i)
  {
    for (int j = i + 1; j < dimension; ++j)
    {
      const Real minor = DifferenceOfProducts(f[i], d[j], f[j], d[i]);
      minors += minor * minor;
    }
  }
  const Real halfC = Real(0.5) * unscaled(minors / alphaScaled);
  return prefactor * std::exp(-halfC) *
    (Precision<Real>::Erf(upper) - Precision<Real>::Erf(lower));
}
} // namespace

double ScaledErfc(double x)
{
  if (std::isnan(x))
  {
    return x;
  }
  if (x >= 0.0)
  {
    return ScaledErfcNonNegative(x);
  }
  // erfc(x) = 2 - erfc(-x): exp(x^2) erfc(x) = 2 exp(x^2) - erfcx(-x), no cancellation for x < 0.
  if (x < -26.7)
  {
    return std::numeric_limits<double>::infinity();
  }
  return 2.0 * ExpOfSquare(x) - ScaledErfcNonNegative(-x);
}

float ScaledErfcFloat(float x)
{
  if (std::isnan(x))
  {
    return x;
  }
  const float a = std::fabs(x);
  // Numerical Recipes' erfcc without its exp(-x^2): a Chebyshev fit in t = 1/(1 + x/2).
  const float t = 1.0f / (1.0f + 0.5f * a);
  const float poly = -1.26551223f +
    t * (1.00002368f +
      t * (0.37409196f +
        t * (0.09678418f +
          t * (-0.18628806f +
            t * (0.27886807f +
              t * (-1.13520398f + t * (1.48851587f + t * (-0.82215223f + t * 0.17087277f))))))));
  const float positive = t * std::exp(poly);
  if (x >= 0.0f)
  {
    return positive;
  }
  return 2.0f * std::exp(a * a) - positive;
}

double UnitSegmentGaussianIntegral(const double* zFront, const double* zBack, int dimension)
{
  return UnitSegmentIntegral<double>(zFront, zBack, dimension);
}

float UnitSegmentGaussianIntegralFloat(const float* zFront, const float* zBack, int dimension)
{
  return UnitSegmentIntegral<float>(zFront, zBack, dimension);
}

} // namespace etf
