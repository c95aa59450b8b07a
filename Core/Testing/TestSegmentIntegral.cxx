// Checks the segment integral and erfcx against independent long double
// references: adaptive Gauss-Legendre quadrature of the integrand itself, and
// glibc's erfcl times expl (with the asymptotic series beyond its range).
#include "etfTestCheck.h"
#include "EllipseAlgebra.h"
#include "SegmentIntegral.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
using etf_test::Check;
using Long = long double;


// ---- erfcx references -------------------------------------------------------
Long ReferenceErfcx(Long x)
{
  if (x < 100.0L)
  {
    return std::exp(x * x) * std::erfc(x); // long double overloads: erfcl, expl
  }
  // exp(x^2) erfc(x) ~ 1/(x sqrt(pi)) sum (-1)^n (2n-1)!! / (2x^2)^n; x >= 100: terms fall 1e4-fold.
  const Long y = 1.0L / (2.0L * x * x);
  Long term = 1.0L, sum = 1.0L;
  for (int n = 1; n < 8; ++n)
  {
    term *= -(2 * n - 1) * y;
    sum += term;
  }
  return sum / (x * std::sqrt(3.14159265358979323846264338327950288L));
}

void TestScaledErfc()
{
  double worst = 0.0, worstAt = 0.0;
  std::vector<double> xs;
  for (double x = -26.0; x <= 30.0; x += 0.0137)
    xs.push_back(x);
  for (double x = 30.0; x < 1e300; x *= 1.37)
    xs.push_back(x);
  for (double x : { 0.0, 1e-300, 1e-20, 1e-8, 0.4999, 0.5, 9.999999, 10.0, 10.000001, 99.99, 100.0, 1e8, 1.0000001e8 })
    xs.push_back(x);
  for (double x : xs)
  {
    const Long reference = ReferenceErfcx(x);
    const double relative = static_cast<double>(std::fabs((etf::ScaledErfc(x) - reference) / reference));
    if (relative > worst)
    {
      worst = relative;
      worstAt = x;
    }
  }
  std::printf("ScaledErfc: max relative error %.3g (at x = %.6g) over %zu points in [-26, 1e300]\n",
    worst, worstAt, xs.size());
  Check(worst < 1e-14, "ScaledErfc accuracy", worst);
  Check(std::isinf(etf::ScaledErfc(-30.0)) && etf::ScaledErfc(-30.0) > 0, "erfcx(-30) = +inf", 0);
  Check(etf::ScaledErfc(INFINITY) == 0.0, "erfcx(inf) = 0", 0);
  Check(std::isnan(etf::ScaledErfc(NAN)), "erfcx(NaN) = NaN", 0);

  // Float: x >= 0 (all the integral uses) to the fit's 1.2e-7 plus float round-off;
  // x < 0 also pays for float exp(x^2), whose argument alone is off by ~6e-8 x^2.
  double worstFloat = 0.0, worstNegative = 0.0;
  for (double x = -9.0; x <= 1e6; x = x < 50 ? x + 0.0113 : x * 1.5)
  {
    const float xf = static_cast<float>(x);
    const Long reference = ReferenceErfcx(xf);
    const double relative = static_cast<double>(std::fabs((etf::ScaledErfcFloat(xf) - reference) / reference));
    if (xf >= 0)
      worstFloat = std::max(worstFloat, relative);
    else
      worstNegative = std::max(worstNegative, relative / (1.0 + x * x));
  }
  std::printf("ScaledErfcFloat: max relative error %.3g over [0, 1e6], %.3g * (1 + x^2) over [-9, 0)\n",
    worstFloat, worstNegative);
  Check(worstFloat < 5e-7, "ScaledErfcFloat accuracy, x >= 0", worstFloat);
  Check(worstNegative < 5e-7, "ScaledErfcFloat accuracy, x < 0", worstNegative);
}

// ---- segment integral reference ----------------------------------------------
struct LongGaussLegendre
{
  static constexpr int N = 20;
  std::array<Long, N> Nodes, Weights; // on [-1, 1]
  LongGaussLegendre()
  {
    const Long pi = 3.14159265358979323846264338327950288L;
    for (int i = 0; i < N; ++i)
    {
      Long x = std::cos(pi * (i + 0.75L) / (N + 0.5L)), dp = 1;
      for (int it = 0; it < 60; ++it)
      {
        Long p0 = 1, p1 = x;
        for (int k = 2; k <= N; ++k)
        {
          const Long p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (x * p1 - p0) / (x * x - 1);
        x -= p1 / dp;
      }
      Nodes[i] = x;
      Weights[i] = 2 / ((1 - x * x) * dp * dp);
    }
  }
};

struct Segment
{
  std::vector<Long> Front, Delta;
  Long Integrand(Long s) const
  {
    Long q = 0;
    for (std::size_t i = 0; i < Front.size(); ++i)
    {
      const Long z = Front[i] + s * Delta[i];
      q += z * z;
    }
    return std::exp(-q / 2);
  }
};

const LongGaussLegendre& Rule()
{
  static const LongGaussLegendre rule;
  return rule;
}

Long Fixed(const Segment& seg, Long a, Long b)
{
  const LongGaussLegendre& r = Rule();
  Long sum = 0;
  for (int i = 0; i < LongGaussLegendre::N; ++i)
    sum += r.Weights[i] * seg.Integrand(a + (b - a) * (r.Nodes[i] + 1) / 2);
  return sum * (b - a) / 2;
}

// Relative round-off of the long double integrand itself: z = f + s d loses
// ~1e-19 M for coordinates of size M, and q = |z|^2 carries ~1e-19 q.
Long Noise = 1e-15L;

Long Adaptive(const Segment& seg, Long a, Long b, Long whole, Long tolerance, int depth)
{
  const Long m = (a + b) / 2;
  const Long left = Fixed(seg, a, m), right = Fixed(seg, m, b);
  // Stop at the requested tolerance or at round-off of this piece (GL20 on a
  // smooth piece converges in a few halvings; the depth cap is a safety net).
  const Long change = std::fabs(left + right - whole);
  // (Noise per piece is the floor that always converges.)
  if (depth > 20 || change <= tolerance || change <= Noise * std::fabs(left + right))
    return left + right;
  return Adaptive(seg, a, m, left, tolerance / 2, depth + 1) +
    Adaptive(seg, m, b, right, tolerance / 2, depth + 1);
}

// Breakpoints at the closest point s* and at s* +- 2^k / sqrt(alpha), so that a
// narrow peak (width 1/sqrt(alpha) in s) cannot slip between quadrature nodes.
Long ReferenceIntegral(const std::vector<double>& front, const std::vector<double>& back)
{
  Segment seg;
  Long alpha = 0, beta = 0;
  for (std::size_t i = 0; i < front.size(); ++i)
  {
    seg.Front.push_back(front[i]);
    seg.Delta.push_back(static_cast<Long>(back[i]) - front[i]);
    alpha += seg.Delta[i] * seg.Delta[i];
    beta += seg.Front[i] * seg.Delta[i];
  }
  Long largest = 1;
  for (std::size_t i = 0; i < front.size(); ++i)
    largest = std::max({ largest, std::fabs(static_cast<Long>(front[i])), std::fabs(static_cast<Long>(back[i])) });
  Noise = std::max(1e-15L, 1e-18L * largest * largest);
  std::vector<Long> cuts = { 0, 1 };
  if (alpha > 0)
  {
    const Long center = -beta / alpha, width = 1 / std::sqrt(alpha);
    cuts.push_back(center);
    for (int k = -4; k < 64; ++k)
    {
      cuts.push_back(center + std::ldexp(width, k));
      cuts.push_back(center - std::ldexp(width, k));
    }
  }
  std::vector<Long> inside;
  for (Long c : cuts)
    if (c >= 0 && c <= 1)
      inside.push_back(c);
  std::sort(inside.begin(), inside.end());
  inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
  Long estimate = 0;
  for (std::size_t i = 0; i + 1 < inside.size(); ++i)
    estimate += Fixed(seg, inside[i], inside[i + 1]);
  const Long tolerance = std::max(estimate * 1e-16L, 1e-4900L);
  Long total = 0;
  for (std::size_t i = 0; i + 1 < inside.size(); ++i)
  {
    const Long piece = Fixed(seg, inside[i], inside[i + 1]);
    total += Adaptive(seg, inside[i], inside[i + 1], piece, tolerance, 0);
  }
  return total;
}

struct Tally
{
  const char* Name;
  double WorstRelative = 0.0;
  double WorstAbsolute = 0.0;
  double WorstIllConditioned = 0.0; // relative error where the conditioning exceeds 1e5
  double LargestConditioning = 0.0;
  int Count = 0, Zeros = 0;
};

// Relative error below 1e-10 where the truth exceeds 1e-300, absolute below 1e-300 elsewhere.
void Compare(Tally& tally, const std::vector<double>& front, const std::vector<double>& back)
{
  const double value = etf::UnitSegmentGaussianIntegral(front.data(), back.data(), static_cast<int>(front.size()));
  const Long truth = ReferenceIntegral(front, back);
  ++tally.Count;
  if (!std::isfinite(value) || value < 0)
  {
    Check(false, tally.Name, value);
    return;
  }
  // The problem's own conditioning: double inputs of size M place the closest
  // point z* only to ~eps M, which moves exp(-|z*|^2/2) by ~eps M |z*|. Beyond
  // M = 1e4 the tolerance grows accordingly (no double algorithm does better).
  Long largest = 1, alpha = 0, beta = 0;
  for (std::size_t i = 0; i < front.size(); ++i)
  {
    largest = std::max({ largest, std::fabs(static_cast<Long>(front[i])), std::fabs(static_cast<Long>(back[i])) });
    alpha += (static_cast<Long>(back[i]) - front[i]) * (static_cast<Long>(back[i]) - front[i]);
    beta += static_cast<Long>(front[i]) * (static_cast<Long>(back[i]) - front[i]);
  }
  const Long s = alpha > 0 ? std::min(1.0L, std::max(0.0L, -beta / alpha)) : 0.0L;
  Long nearest = 0;
  for (std::size_t i = 0; i < front.size(); ++i)
  {
    const Long z = front[i] + s * (static_cast<Long>(back[i]) - front[i]);
    nearest += z * z;
  }
  const double conditioning = static_cast<double>(largest * (1 + std::sqrt(nearest)));
  const double allowed = 1e-10 + 1e-15 * std::max(0.0, conditioning - 1e5);
  if (truth > 1e-300L)
  {
    const double relative = static_cast<double>(std::fabs((value - truth) / truth));
    if (allowed == 1e-10)
      tally.WorstRelative = std::max(tally.WorstRelative, relative);
    else
    {
      tally.WorstIllConditioned = std::max(tally.WorstIllConditioned, relative);
      tally.LargestConditioning = std::max(tally.LargestConditioning, conditioning);
    }
    if (relative > allowed)
    {
      std::printf("  %s: value %.17g truth %.17Lg front (%g, %g) back (%g, %g)\n", tally.Name, value,
        truth, front[0], front.size() > 1 ? front[1] : 0.0, back[0], back.size() > 1 ? back[1] : 0.0);
    }
    Check(relative <= allowed, tally.Name, relative);
  }
  else
  {
    tally.Zeros += value == 0.0;
    const double absolute = std::fabs(value - static_cast<double>(truth));
    tally.WorstAbsolute = std::max(tally.WorstAbsolute, absolute);
    Check(absolute < 1e-300, tally.Name, absolute);
  }
}

// Segments parallel to x at height y: with x itself as the variable,
// integral_0^1 exp(-|z(s)|^2/2) ds = exp(-y^2/2) / (x1 - x0) integral_x0^x1 exp(-x^2/2) dx,
// which a long double quadrature evaluates without the cancellation in
// x0 + s (x1 - x0) that ruins a parametrised reference for |x| >> 1e10.
void CompareAxisAligned(Tally& tally, double x0, double x1, double y)
{
  const double front[2] = { x0, y }, back[2] = { x1, y };
  const double value = etf::UnitSegmentGaussianIntegral(front, back, 2);
  Segment line;
  line.Front = { 0 };
  line.Delta = { 1 };
  const Long lo = std::min<Long>(x0, x1), hi = std::max<Long>(x0, x1);
  std::vector<Long> cuts = { lo, hi, 0 };
  for (int k = -4; k < 8; ++k)
  {
    cuts.push_back(std::ldexp(1.0L, k));
    cuts.push_back(-std::ldexp(1.0L, k));
  }
  std::vector<Long> inside;
  for (Long c : cuts)
    if (c >= lo && c <= hi)
      inside.push_back(c);
  std::sort(inside.begin(), inside.end());
  inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
  Noise = 1e-15L;
  Long integral = 0;
  for (std::size_t i = 0; i + 1 < inside.size(); ++i)
  {
    // Beyond |x| = 60 the integrand is below exp(-1800): nothing a double can see.
    if (std::min(std::fabs(inside[i]), std::fabs(inside[i + 1])) > 60 && inside[i] * inside[i + 1] > 0)
      continue;
    const Long piece = Fixed(line, inside[i], inside[i + 1]);
    integral += Adaptive(line, inside[i], inside[i + 1], piece, 1e-4900L, 0);
  }
  const Long truth = std::exp(-static_cast<Long>(y) * y / 2) * integral / (hi - lo);
  ++tally.Count;
  if (truth > 1e-300L)
  {
    const double relative = static_cast<double>(std::fabs((value - truth) / truth));
    tally.WorstRelative = std::max(tally.WorstRelative, relative);
    Check(relative < 1e-10, tally.Name, relative);
  }
  else
  {
    tally.Zeros += value == 0.0;
    tally.WorstAbsolute = std::max(tally.WorstAbsolute, std::fabs(value - static_cast<double>(truth)));
    Check(std::fabs(value - static_cast<double>(truth)) < 1e-300, tally.Name, value);
  }
}

void Report(const Tally& t)
{
  std::printf("%-28s %5d cases: max rel %.3g, max abs (truth < 1e-300) %.3g, %d exact zeros, "
              "ill-conditioned (cond to %.2g) rel %.3g\n",
    t.Name, t.Count, t.WorstRelative, t.WorstAbsolute, t.Zeros, t.LargestConditioning, t.WorstIllConditioned);
}

std::vector<double> V(double x, double y)
{
  return { x, y };
}

void TestSegmentCases(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);

  Tally point{ "zero length" };
  for (double r : { 0.0, 0.3, 1.0, 5.0, 20.0, 37.0, 38.7, 50.0 })
    for (double a = 0; a < 6; a += 1.1)
      Compare(point, V(r * std::cos(a), r * std::sin(a)), V(r * std::cos(a), r * std::sin(a)));
  Report(point);

  Tally tiny{ "tiny dz (1e-12..1e-6)" };
  for (double length = 1e-12; length <= 1e-6; length *= 10)
    for (double r : { 0.0, 1e-9, 0.5, 2.0, 10.0, 30.0 })
      for (int k = 0; k < 6; ++k)
      {
        const double a = angle(rng), b = angle(rng);
        const std::vector<double> f = V(r * std::cos(a), r * std::sin(a));
        Compare(tiny, f, V(f[0] + length * std::cos(b), f[1] + length * std::sin(b)));
      }
  Report(tiny);

  Tally far{ "5..30 sigma, away/toward" };
  for (double distance = 5.0; distance <= 30.0; distance += 2.5)
    for (double length : { 0.01, 0.3, 1.0, 4.0, 20.0 })
      for (double offset : { 0.0, 0.7, 3.0 })
      {
        // Along the radial line beyond the centre: both erf arguments large, same sign.
        const std::vector<double> f = V(distance, offset), b = V(distance + length, offset);
        Compare(far, f, b); // moving away
        Compare(far, b, f); // moving toward
        Compare(far, V(-distance, offset), V(-distance - length, offset));
      }
  Report(far);

  Tally huge{ "huge distances 1e3..1e150" };
  for (double distance = 1e3; distance <= 1e150; distance *= 10)
  {
    Compare(huge, V(distance, 0.5), V(distance * 1.5, -0.5));
    Compare(huge, V(distance, distance), V(distance, distance));
    // Passing the centre at 3 and 30 sigma: along x exactly, so that the
    // reference can integrate in x itself (see CompareAxisAligned).
    CompareAxisAligned(huge, -distance, 1.5 * distance, 3.0);
    CompareAxisAligned(huge, -distance, 1.5 * distance, 30.0);
    CompareAxisAligned(huge, 2.0 * distance, -0.5 * distance, 0.0);
    Compare(huge, V(distance, 1e-3), V(distance + 1e-9, 2e-3));
    const double value = etf::UnitSegmentGaussianIntegral(V(distance, 2).data(), V(distance * 3, 1).data(), 2);
    Check(value == 0.0, "far segment underflows to exactly 0", value);
  }
  // Beyond the square's range: S^2 overflows, still exact 0 or the right tiny value.
  const double big = 1e200;
  const double zeroValue = etf::UnitSegmentGaussianIntegral(V(big, big).data(), V(2 * big, -big).data(), 2);
  Check(zeroValue == 0.0, "1e200 away is exactly 0", zeroValue);
  const double through = etf::UnitSegmentGaussianIntegral(V(-big, 0).data(), V(big, 0).data(), 2);
  const double throughTruth = std::sqrt(2 * 3.14159265358979323846) / (2 * big);
  Check(std::fabs(through / throughTruth - 1) < 1e-14, "2e200 long segment through the centre", through);
  Report(huge);

  Tally thin{ "nearly singular (1e-8)" };
  for (int k = 0; k < 60; ++k)
  {
    // Feature-space segments through a covariance with radii ratio 1e-8,
    // whitened by W = diag(1/r) R^T as the renderer does.
    etf::Ellipse e;
    e.Radii = Eigen::Vector2d(1.0, 1e-8);
    e.Angle = angle(rng);
    Eigen::Matrix2d w;
    etf::WhiteningMatrix(e, w);
    const Eigen::Vector2d x0(u(rng), u(rng)), x1(u(rng), u(rng));
    Eigen::Vector2d z0 = w * x0, z1 = w * x1;
    Compare(thin, V(z0[0], z0[1]), V(z1[0], z1[1]));
    // A segment crossing the thin axis close to the centre: a narrow spike.
    const Eigen::Vector2d major(std::cos(e.Angle), std::sin(e.Angle));
    const Eigen::Vector2d minor(-major[1], major[0]);
    const Eigen::Vector2d p = 0.3 * u(rng) * major + 1e-9 * u(rng) * minor;
    z0 = w * (p - 0.5 * minor);
    z1 = w * (p + 0.5 * minor + 0.2 * major);
    Compare(thin, V(z0[0], z0[1]), V(z1[0], z1[1]));
  }
  Report(thin);

  Tally through_{ "long, through the centre" };
  for (double half : { 2.0, 5.0, 30.0, 1e3, 1e6, 1e10 })
    for (int k = 0; k < 5; ++k)
    {
      const double a = angle(rng), miss = 2.0 * u(rng), t = 0.9 * u(rng);
      const Eigen::Vector2d dir(std::cos(a), std::sin(a)), side(-dir[1], dir[0]);
      const Eigen::Vector2d f = miss * side - (1 + t) * half * dir, b = miss * side + (1 - t) * half * dir;
      Compare(through_, V(f[0], f[1]), V(b[0], b[1]));
    }
  Report(through_);

  Tally boundary{ "branch boundaries" };
  // Around |slope| = 4 where quadrature hands over to the closed form, and
  // where the closest point crosses an end (l = 0, u = 0).
  for (double beta : { -4.0001, -4.0, -3.9999, 0.0, 1e-12, 3.9999, 4.0, 4.0001 })
    for (double alpha : { 1e-8, 0.5, 3.9999, 4.0, 4.0001, 8.0 })
    {
      // zf = (beta/|dz|) dz^ + perpendicular offset, |dz|^2 = alpha.
      const double len = std::sqrt(alpha);
      const std::vector<double> f = V(beta / len, 1.3), b = V(beta / len + len, 1.3);
      Compare(boundary, f, b);
      Compare(boundary, b, f);
    }
  Report(boundary);

  Tally random{ "random" };
  std::lognormal_distribution<double> scale(0.0, 2.0);
  for (int k = 0; k < 3000; ++k)
  {
    const double s = scale(rng), l = scale(rng);
    const std::vector<double> f = V(s * u(rng), s * u(rng));
    Compare(random, f, V(f[0] + l * u(rng), f[1] + l * u(rng)));
  }
  for (int k = 0; k < 300; ++k) // 1 and 3 dimensions
  {
    const double s = scale(rng);
    Compare(random, { s * u(rng) }, { s * u(rng) });
    Compare(random, { s * u(rng), s * u(rng), s * u(rng) }, { s * u(rng), s * u(rng), s * u(rng) });
  }
  Report(random);

  // Bad input never crashes, infinities give 0, NaN stays NaN.
  Check(etf::UnitSegmentGaussianIntegral(V(INFINITY, 0).data(), V(0, 0).data(), 2) == 0.0, "inf input", 0);
  Check(std::isnan(etf::UnitSegmentGaussianIntegral(V(NAN, 0).data(), V(0, 0).data(), 2)), "NaN input", 0);
  Check(etf::UnitSegmentGaussianIntegral(V(0, 0).data(), V(0, 0).data(), 0) == 0.0, "dimension 0", 0);
  Check(etf::UnitSegmentGaussianIntegral(V(0, 0).data(), V(0, 0).data(), 2) == 1.0, "at the centre", 0);
}

// The float model of a GLSL port against the double implementation.
void TestFloatVariant(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::lognormal_distribution<double> scale(0.0, 1.5);
  double worst = 0.0, worstAbsolute = 0.0;
  int compared = 0;
  for (int k = 0; k < 20000; ++k)
  {
    const double s = scale(rng), l = k % 3 == 0 ? 1e-4 * scale(rng) : scale(rng);
    float f[2] = { static_cast<float>(s * u(rng)), static_cast<float>(s * u(rng)) };
    float b[2] = { static_cast<float>(f[0] + l * u(rng)), static_cast<float>(f[1] + l * u(rng)) };
    const double fd[2] = { f[0], f[1] }, bd[2] = { b[0], b[1] };
    const double truth = etf::UnitSegmentGaussianIntegral(fd, bd, 2);
    const float value = etf::UnitSegmentGaussianIntegralFloat(f, b, 2);
    Check(std::isfinite(value) && value >= 0.0f, "float variant finite", value);
    if (truth > 1e-30)
    {
      worst = std::max(worst, std::fabs(value - truth) / truth);
      ++compared;
    }
    else
    {
      worstAbsolute = std::max(worstAbsolute, std::fabs(value - truth));
    }
  }
  std::printf("float variant: max rel %.3g over %d cases > 1e-30, max abs below %.3g\n", worst, compared,
    worstAbsolute);
  Check(worst < 1e-5, "float variant relative accuracy", worst);
  Check(worstAbsolute < 1e-30, "float variant absolute accuracy", worstAbsolute);
  const float farF[2] = { 1e20f, 3.0f }, farB[2] = { 3e20f, 1.0f };
  Check(etf::UnitSegmentGaussianIntegralFloat(farF, farB, 2) == 0.0f, "float far is exactly 0", 0);
}
} // namespace

int main()
{
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  std::mt19937 rng(12345);
  TestScaledErfc();
  TestSegmentCases(rng);
  TestFloatVariant(rng);
  return ETF_TEST_RESULT();
}
