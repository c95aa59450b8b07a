// The GPU's erf and segment integral, measured in single precision against
// double precision. The shader file itself is compiled here as C++ (it is
// written in the common subset of GLSL and C++), so the numbers are those of
// the formula the mapper runs; only the GPU's own exp/division rounding differs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "AdaptiveSegmentIntegral.h"
#include "etfTestUtilities.h"

namespace glsl
{
using std::abs;
using std::exp;
using std::max;
using std::min;
using std::sqrt;
#define ETF_F(x) x##f
#include "../../shaders/etfSegmentIntegral.glsl"
#undef ETF_F
}

namespace
{
// value <= bound (NaN fails), printed either way.
void CheckBelow(const char* what, double value, double bound)
{
  std::printf("%s = %.3e (bound %.3e)\n", what, value, bound);
  ETF_CHECK(value <= bound);
}

// Independent reference: composite Gauss-Legendre (8 points, 256 panels) in double.
double ReferenceIntegral(const double a[2], const double b[2])
{
  static const double x[4] = { 0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
    0.9602898564975363 };
  static const double w[4] = { 0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
    0.1012285362903763 };
  const int panels = 256;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
  {
    const double mid = (p + 0.5) / panels, half = 0.5 / panels;
    for (int i = 0; i < 4; ++i)
    {
      for (int sign = -1; sign <= 1; sign += 2)
      {
        const double s = mid + sign * half * x[i];
        const double z0 = a[0] + s * (b[0] - a[0]), z1 = a[1] + s * (b[1] - a[1]);
        sum += w[i] * half * std::exp(-0.5 * (z0 * z0 + z1 * z1));
      }
    }
  }
  return sum;
}
} // namespace

int main()
{
  // 1. erf: A&S 7.1.26 evaluated in float.
  double erfError = 0.0, erfAt = 0.0;
  for (int i = 0; i <= 2000000; ++i)
  {
    const float x = -8.0f + 16.0f * static_cast<float>(i) / 2000000.0f;
    const double e = std::fabs(static_cast<double>(glsl::etf_erf(x)) - std::erf(static_cast<double>(x)));
    if (e > erfError)
    {
      erfError = e;
      erfAt = x;
    }
  }
  std::printf("max |erf error| at x = %.4f\n", erfAt);
  CheckBelow("max |etf_erf(x) - erf(x)| over [-8, 8] in float", erfError, 2.5e-7);

  // erfc(x) = scaledErfc(x) exp(-x^2), x >= 0: the form the segment integral uses.
  double erfcError = 0.0;
  for (int i = 0; i <= 1000000; ++i)
  {
    const float x = 8.0f * static_cast<float>(i) / 1000000.0f;
    const double e = std::fabs(static_cast<double>(glsl::etf_scaledErfcTimesExp(x, -x * x)) -
      std::erfc(static_cast<double>(x)));
    erfcError = std::max(erfcError, e);
  }
  CheckBelow("max |scaledErfcTimesExp(x, -x^2) - erfc(x)| over [0, 8] in float", erfcError, 4e-7);

  // 2. The unit segment integral on random segments (long, short, far, near).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-7.0, 7.0), small(-0.2, 0.2);
  double integralError = 0.0;
  bool finite = true, nonNegative = true;
  for (int n = 0; n < 30000; ++n)
  {
    double a[2] = { coordinate(random), coordinate(random) };
    double b[2];
    if (n % 3 == 0)
    {
      b[0] = a[0] + small(random);
      b[1] = a[1] + small(random);
    }
    else
    {
      b[0] = coordinate(random);
      b[1] = coordinate(random);
    }
    const float af[2] = { static_cast<float>(a[0]), static_cast<float>(a[1]) };
    const float bf[2] = { static_cast<float>(b[0]), static_cast<float>(b[1]) };
    const float value = glsl::etf_unitSegmentIntegralAnalytic(af[0], af[1], bf[0], bf[1]);
    finite = finite && std::isfinite(value);
    nonNegative = nonNegative && value >= 0.0f;
    // Compare with the exact integral of the float endpoints the GPU sees.
    const double ad[2] = { af[0], af[1] }, bd[2] = { bf[0], bf[1] };
    integralError = std::max(integralError, std::fabs(value - ReferenceIntegral(ad, bd)));
  }
  CheckBelow("max |unit segment integral error| (float vs double)", integralError, 1e-6);
  ETF_CHECK(finite && nonNegative); // all integrals finite and >= 0

  // 3. Degenerate and extreme input never gives NaN or Inf.
  const float cases[][4] = { { 0, 0, 0, 0 }, { 1e-20f, 0, 0, 0 }, { 1e6f, 1e6f, -1e6f, -1e6f },
    { 30, 0, 30, 1e-7f }, { -40, 3, 40, 3 }, { 0, 0, 1e-4f, 0 }, { 3e18f, 0, -3e18f, 0 } };
  bool extremeFinite = true;
  for (const auto& c : cases)
  {
    const float v = glsl::etf_unitSegmentIntegralAnalytic(c[0], c[1], c[2], c[3]);
    extremeFinite = extremeFinite && std::isfinite(v) && v >= 0.0f && v <= 1.0f + 1e-6f;
  }
  ETF_CHECK(extremeFinite); // extreme segments finite, in [0, 1]

  // 4. A segment through the centre: exact value sqrt(2 pi) (Phi(6) - Phi(-6)) / 12.
  const float through = glsl::etf_unitSegmentIntegralAnalytic(-6.0f, 0.0f, 6.0f, 0.0f);
  const double expected = std::sqrt(2.0 * M_PI) * std::erf(6.0 / std::sqrt(2.0)) / 12.0;
  CheckBelow("segment (-6,0)-(6,0) vs closed form", std::fabs(through - expected), 1e-6);

  // 5. ADAPTIVE: the branch-free closed form for segments of whitened length
  //    >= 0.25 (the smallest threshold the mapper accepts), and the midpoint
  //    evaluation within the Core bound L^2 exp(-C/2) / 24 (plus float rounding).
  double longError = 0.0, midpointExcess = 0.0;
  std::uniform_real_distribution<double> direction(-3.14159265, 3.14159265), lengths(0.25, 12.0),
    shortLengths(0.0, 4.0);
  for (int n = 0; n < 30000; ++n)
  {
    const double a[2] = { coordinate(random), coordinate(random) };
    const double angle = direction(random);
    const double l = lengths(random);
    const float af[2] = { static_cast<float>(a[0]), static_cast<float>(a[1]) };
    const float bf[2] = { static_cast<float>(a[0] + l * std::cos(angle)),
      static_cast<float>(a[1] + l * std::sin(angle)) };
    const double ad[2] = { af[0], af[1] }, bd[2] = { bf[0], bf[1] };
    const float value = glsl::etf_unitSegmentIntegralLong(af[0], af[1], bf[0], bf[1]);
    longError = std::max(longError, std::fabs(value - ReferenceIntegral(ad, bd)));

    const double ls = shortLengths(random);
    const float cf[2] = { static_cast<float>(a[0] + ls * std::cos(angle)),
      static_cast<float>(a[1] + ls * std::sin(angle)) };
    const double cd[2] = { cf[0], cf[1] };
    const float midpoint = glsl::etf_unitSegmentIntegralMidpoint(af[0], af[1], cf[0], cf[1]);
    midpointExcess = std::max(midpointExcess,
      std::fabs(midpoint - ReferenceIntegral(ad, cd)) - etf::MidpointSegmentErrorBound(ad, cd, 2));
  }
  CheckBelow("max |long-segment closed form error| (float, L in [0.25, 12])", longError, 1e-6);
  CheckBelow("max (|midpoint error| - L^2 exp(-C/2) / 24) (float, L in [0, 4])", midpointExcess,
    2e-7);
  // The three cases of the closed form (both ends on one side, the other, straddling).
  const float sides[][4] = { { 0.5f, 0.2f, 3.0f, 0.2f }, { -3.0f, 0.2f, -0.5f, 0.2f },
    { -2.0f, 0.2f, 2.0f, 0.2f }, { -1.0f, 0.0f, 0.0f, 0.0f } };
  double sideError = 0.0;
  for (const auto& c : sides)
  {
    const double ad[2] = { c[0], c[1] }, bd[2] = { c[2], c[3] };
    sideError = std::max(sideError,
      std::fabs(glsl::etf_unitSegmentIntegralLong(c[0], c[1], c[2], c[3]) -
        ReferenceIntegral(ad, bd)));
  }
  CheckBelow("long-segment closed form, each case", sideError, 5e-7);
  return ETF_TEST_RESULT();
}
