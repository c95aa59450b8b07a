// The ADAPTIVE rule's midpoint evaluation and its error bound, against an
// independent long double reference (composite Gauss-Legendre of the
// integrand itself): the bound L^2 exp(-C/2) / 24 must hold on every segment,
// be nearly attained where it is tight, and the rule's error must stay below
// threshold^2 exp(-C/2) / 24 (and be the closed form's above the threshold).
#include "etfTestCheck.h"
#include "AdaptiveSegmentIntegral.h"
#include "SegmentIntegral.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
using etf_test::Check;
using Long = long double;

// Integral over s in [0, 1] of exp(-|a + s (b - a)|^2 / 2): 5-point
// Gauss-Legendre on 64 panels in long double (a panel spans at most 1/8 of
// a whitened unit here: the rule's error is far below 1e-15).
Long Reference(const std::vector<double>& a, const std::vector<double>& b)
{
  static const Long x[5] = { 0.0L, 0.538469310105683091036314420700208805L,
    -0.538469310105683091036314420700208805L, 0.906179845938663992797626878299392965L,
    -0.906179845938663992797626878299392965L };
  static const Long w[5] = { 0.568888888888888888888888888888888889L,
    0.478628670499366468041291514835638192L, 0.478628670499366468041291514835638192L,
    0.236926885056189087514264040719917363L, 0.236926885056189087514264040719917363L };
  const int panels = 64;
  Long sum = 0;
  for (int p = 0; p < panels; ++p)
  {
    const Long mid = (p + 0.5L) / panels, half = 0.5L / panels;
    for (int i = 0; i < 5; ++i)
    {
      const Long s = mid + half * x[i];
      Long q = 0;
      for (std::size_t k = 0; k < a.size(); ++k)
      {
        const Long z = a[k] + s * (b[k] - a[k]);
        q += z * z;
      }
      sum += w[i] * half * std::exp(-q / 2);
    }
  }
  return sum;
}

double Length(const std::vector<double>& a, const std::vector<double>& b)
{
  double l2 = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    l2 += (b[k] - a[k]) * (b[k] - a[k]);
  }
  return std::sqrt(l2);
}
} // namespace

int main()
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0), unit(-1.0, 1.0), length(0.0, 8.0);

  // 1. The bound holds on every segment (2D and 3D, lengths 0 .. 8); how much
  //    of it the worst segment uses.
  double worstRatio = 0.0; // error / bound
  double worstExcess = 0.0; // error - bound, should stay <= rounding
  int segments = 0;
  for (int dimension = 2; dimension <= 3; ++dimension)
  {
    for (int n = 0; n < 10000; ++n)
    {
      std::vector<double> a(dimension), b(dimension), d(dimension);
      double norm = 0.0;
      for (int k = 0; k < dimension; ++k)
      {
        a[k] = n % 4 == 0 ? 0.3 * coordinate(random) : coordinate(random);
        d[k] = unit(random);
        norm += d[k] * d[k];
      }
      const double l = n % 2 ? length(random) : 0.5 * length(random) * length(random) / 8.0;
      for (int k = 0; k < dimension; ++k)
      {
        b[k] = a[k] + l * d[k] / std::sqrt(norm);
      }
      const Long exact = Reference(a, b);
      const double error = static_cast<double>(
        std::fabs(etf::MidpointSegmentGaussianIntegral(a.data(), b.data(), dimension) - exact));
      const double bound = etf::MidpointSegmentErrorBound(a.data(), b.data(), dimension);
      worstExcess = std::max(worstExcess, error - bound);
      if (bound > 1e-12)
      {
        worstRatio = std::max(worstRatio, error / bound);
      }
      ++segments;
    }
  }
  std::printf("midpoint error / bound: max %.4f over %d segments; max (error - bound) %.3g\n",
    worstRatio, segments, worstExcess);
  Check(worstExcess <= 1e-15, "midpoint error <= L^2 exp(-C/2) / 24 on every segment", worstExcess);
  Check(worstRatio > 0.5, "the bound is attained to within 2x somewhere (not vacuous)", worstRatio);

  // 2. Where the bound is tight: a short segment centred on the ETF centre
  //    (f'' = -L^2 exp(-C/2) at the midpoint). Error/bound -> 1 as L -> 0.
  for (double l : { 0.05, 0.2, 0.5 })
  {
    const std::vector<double> a = { -0.5 * l, 1.0 }, b = { 0.5 * l, 1.0 };
    const double error = static_cast<double>(std::fabs(
      etf::MidpointSegmentGaussianIntegral(a.data(), b.data(), 2) - Reference(a, b)));
    const double ratio = error / etf::MidpointSegmentErrorBound(a.data(), b.data(), 2);
    std::printf("centred segment L = %.2f: error / bound = %.4f\n", l, ratio);
    Check(ratio > 0.98 && ratio <= 1.0, "centred segment: error / bound in (0.98, 1]", ratio);
  }

  // 3. The rule: below the threshold within threshold^2 exp(-C/2) / 24, above
  //    it the closed form (relative error ~1e-15).
  for (double threshold : { 0.5, 1.0, 2.0, 4.0 })
  {
    double worstBelow = 0.0, worstAbove = 0.0;
    int below = 0, above = 0;
    for (int n = 0; n < 5000; ++n)
    {
      std::vector<double> a = { coordinate(random), coordinate(random) };
      const double angle = 3.14159265358979 * unit(random);
      const double l = 2.0 * threshold * std::fabs(unit(random));
      std::vector<double> b = { a[0] + l * std::cos(angle), a[1] + l * std::sin(angle) };
      const Long exact = Reference(a, b);
      const double value = etf::AdaptiveSegmentGaussianIntegral(a.data(), b.data(), 2, threshold);
      const double error = static_cast<double>(std::fabs(value - exact));
      if (Length(a, b) >= threshold)
      {
        worstAbove = std::max(worstAbove, error / std::max(static_cast<double>(exact), 1e-300));
        ++above;
      }
      else
      {
        // bound with the threshold in place of L, exp(-C/2) from the same segment
        const double closest = etf::MidpointSegmentErrorBound(a.data(), b.data(), 2) * 24.0 /
          std::max(l * l, 1e-300);
        worstBelow = std::max(worstBelow, error - threshold * threshold / 24.0 * closest);
        ++below;
      }
    }
    std::printf("threshold %.2f: %d midpoint segments, max (error - threshold bound) %.3g; %d "
                "closed-form segments, max relative error %.3g\n",
      threshold, below, worstBelow, above, worstAbove);
    Check(worstBelow <= 1e-15, "adaptive error <= threshold^2 exp(-C/2) / 24", worstBelow);
    Check(worstAbove < 1e-12, "adaptive = closed form above the threshold", worstAbove);
    Check(below > 500 && above > 500, "both branches exercised", below);
  }

  // 4. The switch point: exactly at the threshold the closed form is used.
  const double a[2] = { 0.3, -0.2 }, b[2] = { 1.3, -0.2 };
  Check(etf::AdaptiveSegmentGaussianIntegral(a, b, 2, 1.0) ==
      etf::UnitSegmentGaussianIntegral(a, b, 2),
    "length == threshold uses the closed form");
  Check(etf::AdaptiveSegmentGaussianIntegral(a, b, 2, 1.0 + 1e-12) ==
      etf::MidpointSegmentGaussianIntegral(a, b, 2),
    "length just below the threshold uses the midpoint");
  // A zero-length segment: midpoint = the exact value exp(-|a|^2/2), bound 0.
  Check(etf::MidpointSegmentErrorBound(a, a, 2) == 0.0 &&
      std::fabs(etf::MidpointSegmentGaussianIntegral(a, a, 2) - std::exp(-0.5 * 0.13)) < 1e-16,
    "zero-length segment: exact, bound 0");
  return ETF_TEST_RESULT();
}
