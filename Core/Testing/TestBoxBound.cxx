// Checks the ETF maximum over a feature box against brute force: a dense grid
// over the box (interior and every edge) can never exceed the exact maximum,
// and must come within the grid's provable resolution of it.
#include "etfTestCheck.h"
#include "BoxBound.h"
#include "EllipseAlgebra.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace
{
using etf_test::Check;


double Q(const Eigen::Matrix2d& w, const Eigen::Vector2d& mu, double x, double y)
{
  return (w * (Eigen::Vector2d(x, y) - mu)).squaredNorm();
}

// Minimum of q over an n x n grid of the box plus a 20n-point walk of each edge.
double GridMinimum(const Eigen::Matrix2d& w, const Eigen::Vector2d& mu, const double lo[2],
  const double hi[2], int n, double& spacing)
{
  double best = INFINITY;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      best = std::min(best, Q(w, mu, lo[0] + (hi[0] - lo[0]) * i / n, lo[1] + (hi[1] - lo[1]) * j / n));
  const int m = 20 * n;
  for (int i = 0; i <= m; ++i)
  {
    const double tx = lo[0] + (hi[0] - lo[0]) * i / m, ty = lo[1] + (hi[1] - lo[1]) * i / m;
    best = std::min({ best, Q(w, mu, tx, lo[1]), Q(w, mu, tx, hi[1]), Q(w, mu, lo[0], ty), Q(w, mu, hi[0], ty) });
  }
  // The edges hold the minimum when mu is outside, the interior grid otherwise.
  const bool muInside = mu[0] >= lo[0] && mu[0] <= hi[0] && mu[1] >= lo[1] && mu[1] <= hi[1];
  spacing = std::max(hi[0] - lo[0], hi[1] - lo[1]) / (muInside ? n : m);
  return best;
}

void TestAgainstGrid(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0), ang(-3.14159, 3.14159);
  double worstGap = 0.0, worstExcess = 0.0;
  int inside = 0, cases = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    etf::Ellipse e;
    const double ratio = trial % 4 == 0 ? 1e-3 : std::exp(2 * u(rng));
    e.Radii = Eigen::Vector2d(0.3 * std::exp(u(rng)), 0.3 * std::exp(u(rng)) * ratio);
    e.Angle = ang(rng);
    Eigen::Matrix2d w;
    etf::WhiteningMatrix(e, w);
    Eigen::Vector2d mu(2 * u(rng), 2 * u(rng));
    double lo[2] = { u(rng), u(rng) }, hi[2] = { lo[0] + std::fabs(u(rng)), lo[1] + std::fabs(u(rng)) };
    if (trial % 3 == 0) // a third with the centre inside the box
      mu = Eigen::Vector2d(lo[0] + (hi[0] - lo[0]) * std::fabs(u(rng)), lo[1] + (hi[1] - lo[1]) * std::fabs(u(rng)));
    const double center[2] = { mu[0], mu[1] };
    const double exactQ = etf::MinimumSquaredDistanceToBox(center, w, lo, hi);
    const double exact = etf::MaximumGaussianOverBox(center, w, lo, hi);
    const double wArray[4] = { w(0, 0), w(0, 1), w(1, 0), w(1, 1) };
    Check(etf::MaximumGaussianOverBox(center, wArray, lo, hi) == exact, "array overload", exact);
    double h = 0.0;
    const double gridQ = GridMinimum(w, mu, lo, hi, 60, h);
    // Grid points are in the box: they can never beat the exact minimum.
    const double excess = (exactQ - gridQ) / (1.0 + gridQ);
    worstExcess = std::max(worstExcess, excess);
    Check(excess < 1e-12, "grid never below the exact minimum", excess);
    // Some grid point lies within h of the minimiser: q(x + d) - q(x) <= 2 |W z| |W d| + |W d|^2.
    const double wd = w.norm() * h;
    const double allowed = 2.0 * std::sqrt(gridQ) * wd + wd * wd + 1e-12 * (1 + gridQ);
    const double gap = gridQ - exactQ;
    worstGap = std::max(worstGap, gap / allowed);
    if (gap > allowed)
      std::printf("  mu (%g, %g) box [%g, %g]x[%g, %g] exactQ %.17g gridQ %.17g allowed %g\n", mu[0], mu[1],
        lo[0], hi[0], lo[1], hi[1], exactQ, gridQ, allowed);
    Check(gap <= allowed, "exact minimum within grid resolution", gap);
    const bool muInside = mu[0] >= lo[0] && mu[0] <= hi[0] && mu[1] >= lo[1] && mu[1] <= hi[1];
    inside += muInside;
    Check(!muInside || exact == 1.0, "centre inside gives exactly 1", exact);
    Check(muInside || exact < 1.0, "centre outside gives less than 1", exact);
    ++cases;
  }
  std::printf("box bound: %d cases (%d with the centre inside), grid excess %.3g, gap/resolution %.3g\n",
    cases, inside, worstExcess, worstGap);
}

void TestSpecialCases()
{
  const Eigen::Matrix2d identity = Eigen::Matrix2d::Identity();
  // Axis-aligned unit Gaussian, box [2,3]x[-1,1]: nearest point (2, 0), q = 4.
  const double c[2] = { 0, 0 }, lo[2] = { 2, -1 }, hi[2] = { 3, 1 };
  Check(std::fabs(etf::MaximumGaussianOverBox(c, identity, lo, hi) - std::exp(-2.0)) < 1e-16, "side", 0);
  // Corner nearest: box [1,2]x[1,2], q = 2.
  const double lo2[2] = { 1, 1 }, hi2[2] = { 2, 2 };
  Check(std::fabs(etf::MaximumGaussianOverBox(c, identity, lo2, hi2) - std::exp(-1.0)) < 1e-16, "corner", 0);
  // Swapped corners give the same answer; a point box is the plain Gaussian.
  Check(etf::MaximumGaussianOverBox(c, identity, hi2, lo2) == etf::MaximumGaussianOverBox(c, identity, lo2, hi2),
    "swapped corners", 0);
  const double p[2] = { 0.5, -0.25 };
  Check(std::fabs(etf::MaximumGaussianOverBox(c, identity, p, p) - std::exp(-0.5 * 0.3125)) < 1e-16, "point box", 0);
  // Far away: exactly 0, not NaN, also with huge whitening.
  const double farLo[2] = { 1e200, 1e200 }, farHi[2] = { 2e200, 3e200 };
  Check(etf::MaximumGaussianOverBox(c, identity, farLo, farHi) == 0.0, "far box is 0", 0);
  Check(etf::MaximumGaussianOverBox(c, 1e200 * identity, lo, hi) == 0.0, "huge whitening is 0", 0);
  const double bad[2] = { NAN, 0 };
  Check(std::isnan(etf::MaximumGaussianOverBox(bad, identity, lo, hi)), "NaN stays NaN", 0);
  // A thin ETF (radii 1, 1e-8) at 45 degrees: a box straddling its ridge sees ~1.
  etf::Ellipse thin;
  thin.Radii = Eigen::Vector2d(1.0, 1e-8);
  thin.Angle = 0.78539816339744831;
  Eigen::Matrix2d w;
  etf::WhiteningMatrix(thin, w);
  const double ridgeLo[2] = { 0.4, 0.4 }, ridgeHi[2] = { 0.6, 0.45 };
  const double ridge = etf::MaximumGaussianOverBox(c, w, ridgeLo, ridgeHi);
  // The ridge x = y enters the box at its corner (0.4, 0.4): q = 2 * 0.4^2.
  Check(std::fabs(ridge - std::exp(-0.4 * 0.4)) < 1e-9, "thin ridge", ridge);
}
} // namespace

int main()
{
  std::mt19937 rng(777);
  TestAgainstGrid(rng);
  TestSpecialCases();
  return ETF_TEST_RESULT();
}
