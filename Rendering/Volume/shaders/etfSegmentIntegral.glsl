// The integral of one ellipsoidal Gaussian along a straight segment of whitened
// feature space, in single precision. Written in the common subset of GLSL and
// C++ so that a C++ test can include this very file and measure its error
// against double precision (ETF_F(x) is x in GLSL and x##f in C++).

// exp(x^2) erfc(x) exp(e) for x >= 0, by the Chebyshev-fitted form of
// Numerical Recipes (erfcc, after W. H. Press et al., 2nd ed. 6.2):
// erfc(x) = t exp(-x^2 + poly(t)), t = 1 / (1 + x / 2), relative error below
// 1.2e-7 for every x >= 0. Relative accuracy in the tails and the factor
// exp(e) folded into the same exp let the caller multiply by the Gaussian
// factors without overflow, underflow to garbage, or cancellation of erf ~ 1.
float etf_scaledErfcTimesExp(float x, float e)
{
  float t = ETF_F(1.0) / (ETF_F(1.0) + ETF_F(0.5) * x);
  float poly = ETF_F(-1.26551223) + t * (ETF_F(1.00002368) + t * (ETF_F(0.37409196) +
    t * (ETF_F(0.09678418) + t * (ETF_F(-0.18628806) + t * (ETF_F(0.27886807) +
    t * (ETF_F(-1.13520398) + t * (ETF_F(1.48851587) + t * (ETF_F(-0.82215223) +
    t * ETF_F(0.17087277)))))))));
  return t * exp(poly + e);
}

float etf_scaledErfc(float x)
{
  return etf_scaledErfcTimesExp(x, ETF_F(0.0));
}

// erf(x) for any x: the Taylor series below |x| = 0.5 (where 1 - erfc would
// cancel in float), else the approximation above with odd symmetry.
float etf_erf(float x)
{
  float ax = abs(x);
  if (ax < ETF_F(0.5))
  {
    float x2 = x * x;
    return ETF_F(1.1283791671) * x * (ETF_F(1.0) + x2 * (ETF_F(-0.333333333) + x2 *
      (ETF_F(0.1) + x2 * (ETF_F(-0.0238095238) + x2 * (ETF_F(0.00462962963) +
      x2 * ETF_F(-0.000757575758))))));
  }
  float e = ETF_F(1.0) - etf_scaledErfcTimesExp(ax, -ax * ax);
  return x < ETF_F(0.0) ? -e : e;
}

// Segments shorter than this (in whitened units) use 4-point Gauss-Legendre:
// its error is below 6e-8 there (the 8th derivative of the Gaussian along a
// unit segment is at most 105), while the erf difference divides by the length.
float etf_shortSegmentLength()
{
  return ETF_F(1.0);
}

float etf_gaussianAt(float a0, float a1, float d0, float d1, float s)
{
  float z0 = a0 + s * d0;
  float z1 = a1 + s * d1;
  return exp(ETF_F(-0.5) * (z0 * z0 + z1 * z1));
}

// 4-point Gauss-Legendre on [0, 1].
float etf_shortSegmentIntegral(float a0, float a1, float b0, float b1)
{
  float d0 = b0 - a0;
  float d1 = b1 - a1;
  float inner = ETF_F(0.3478548451) * (etf_gaussianAt(a0, a1, d0, d1, ETF_F(0.0694318442)) +
    etf_gaussianAt(a0, a1, d0, d1, ETF_F(0.9305681558)));
  float outer = ETF_F(0.6521451549) * (etf_gaussianAt(a0, a1, d0, d1, ETF_F(0.3300094782)) +
    etf_gaussianAt(a0, a1, d0, d1, ETF_F(0.6699905218)));
  return ETF_F(0.5) * (inner + outer);
}

// Integral over s in [0,1] of exp(-|a + s (b - a)|^2 / 2), a and b the whitened
// segment endpoints. With d = b - a, L = |d|, u0 = a.d / (L sqrt2),
// u1 = b.d / (L sqrt2) = u0 + L / sqrt2 and the closest approach
// C = |a|^2 - 2 u0^2, the integral is
//   sqrt(pi/2) / L exp(-C/2) (erf(u1) - erf(u0)),
// evaluated as erfc differences with exp(-C/2 - u0^2) = exp(-|a|^2/2) and
// exp(-C/2 - u1^2) = exp(-|b|^2/2) folded into etf_scaledErfcTimesExp.
float etf_unitSegmentIntegralAnalytic(float a0, float a1, float b0, float b1)
{
  float d0 = b0 - a0;
  float d1 = b1 - a1;
  float len2 = d0 * d0 + d1 * d1;
  float aa = a0 * a0 + a1 * a1;
  float bb = b0 * b0 + b1 * b1;
  float shortLength = etf_shortSegmentLength();
  if (len2 < shortLength * shortLength)
  {
    return etf_shortSegmentIntegral(a0, a1, b0, b1);
  }
  float len = sqrt(len2);
  float u0 = (a0 * d0 + a1 * d1) / (len * ETF_F(1.41421356237));
  float u1 = (b0 * d0 + b1 * d1) / (len * ETF_F(1.41421356237));
  float k = ETF_F(1.25331413732) / len; // sqrt(pi/2) / L
  float result;
  if (u0 >= ETF_F(0.0))
  {
    result = k * (etf_scaledErfcTimesExp(u0, ETF_F(-0.5) * aa) -
      etf_scaledErfcTimesExp(u1, ETF_F(-0.5) * bb));
  }
  else if (u1 <= ETF_F(0.0))
  {
    result = k * (etf_scaledErfcTimesExp(-u1, ETF_F(-0.5) * bb) -
      etf_scaledErfcTimesExp(-u0, ETF_F(-0.5) * aa));
  }
  else
  {
    // Closest approach from the cross product: no cancellation of |a|^2 - 2 u0^2.
    float cross = a0 * d1 - a1 * d0;
    float closest = cross * cross / len2;
    result = k * (ETF_F(2.0) * exp(ETF_F(-0.5) * closest) -
      etf_scaledErfcTimesExp(u1, ETF_F(-0.5) * bb) - etf_scaledErfcTimesExp(-u0, ETF_F(-0.5) * aa));
  }
  return max(result, ETF_F(0.0));
}

// ADAPTIVE mode, long segments (whitened length L >= the adaptive threshold,
// at least 0.25): the closed form of etf_unitSegmentIntegralAnalytic without
// its Gauss-Legendre branch and with its three cases folded into selects, so
// that a SIMD rasteriser (llvmpipe runs every if-body masked) pays three exps,
// not the cases' sum. With E(x, e) = exp(x^2) erfc(x) exp(e), Ea = E(|u0|,
// -|a|^2/2), Eb = E(|u1|, -|b|^2/2) and G = exp(-C/2), the integral is
// sqrt(pi/2)/L times Ea - Eb (u0 >= 0), Eb - Ea (u1 <= 0), 2G - Ea - Eb
// (u0 < 0 < u1). The erfc difference loses about 1.2e-7 / L absolute to
// cancellation, 5e-7 at L = 0.25.
float etf_unitSegmentIntegralLong(float a0, float a1, float b0, float b1)
{
  float d0 = b0 - a0;
  float d1 = b1 - a1;
  float len2 = d0 * d0 + d1 * d1;
  float len = sqrt(len2);
  float u0 = (a0 * d0 + a1 * d1) / (len * ETF_F(1.41421356237));
  float u1 = (b0 * d0 + b1 * d1) / (len * ETF_F(1.41421356237));
  float ea = etf_scaledErfcTimesExp(abs(u0), ETF_F(-0.5) * (a0 * a0 + a1 * a1));
  float eb = etf_scaledErfcTimesExp(abs(u1), ETF_F(-0.5) * (b0 * b0 + b1 * b1));
  float cross = a0 * d1 - a1 * d0;
  float g = exp(ETF_F(-0.5) * cross * cross / len2);
  float signA = u0 >= ETF_F(0.0) ? ETF_F(1.0) : ETF_F(-1.0);
  float signB = u1 > ETF_F(0.0) ? ETF_F(-1.0) : ETF_F(1.0);
  float straddle = (u0 < ETF_F(0.0) && u1 > ETF_F(0.0)) ? ETF_F(2.0) : ETF_F(0.0);
  float result = ETF_F(1.25331413732) / len * (signA * ea + signB * eb + straddle * g);
  return max(result, ETF_F(0.0));
}

// ADAPTIVE mode, short segments: one evaluation at the midpoint of the
// whitened segment (the features are linear along it). The integrand along
// the segment is exp(-C/2) exp(-L^2 (s - s0)^2 / 2) (C the squared distance
// from the origin to the segment's line), whose second derivative is at most
// L^2 exp(-C/2): the midpoint rule is within L^2 exp(-C/2) / 24 of the exact
// integral (Core/AdaptiveSegmentIntegral.h, tested against double).
float etf_unitSegmentIntegralMidpoint(float a0, float a1, float b0, float b1)
{
  float m0 = ETF_F(0.5) * (a0 + b0);
  float m1 = ETF_F(0.5) * (a1 + b1);
  return exp(ETF_F(-0.5) * (m0 * m0 + m1 * m1));
}

// The squared distance from the origin to the segment [a, b]: a lower bound of
// every |z|^2 on the segment, used to cull ETFs that cannot contribute.
float etf_closestApproachSquared(float a0, float a1, float b0, float b1)
{
  float d0 = b0 - a0;
  float d1 = b1 - a1;
  float len2 = d0 * d0 + d1 * d1;
  float s = len2 > ETF_F(0.0) ? -(a0 * d0 + a1 * d1) / len2 : ETF_F(0.0);
  s = min(max(s, ETF_F(0.0)), ETF_F(1.0));
  float c0 = a0 + s * d0;
  float c1 = a1 + s * d1;
  return c0 * c0 + c1 * c1;
}
