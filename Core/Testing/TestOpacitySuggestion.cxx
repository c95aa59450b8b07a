// The automatic background / opacity rule (Core/OpacitySuggestion.h) against
// its definition: the test ray's opacity never exceeds the budget, an ETF on
// the mode is background, a far one gets the material extinction, one in
// between gets exactly its share, and the mixture weights play no part.
#include "etfTestCheck.h"

#include "OpacitySuggestion.h"

#include <cmath>
#include <random>

using etf_test::Check;

namespace
{
etf::GaussianComponent Component(double weight, double x, double y, double sx, double sy, double rho)
{
  etf::GaussianComponent c;
  c.Weight = weight;
  c.Mean = Eigen::Vector2d(x, y);
  Eigen::Matrix2d s;
  s << sx * sx, rho * sx * sy, rho * sx * sy, sy * sy;
  c.Covariance = s;
  return c;
}

void TestClosedForm()
{
  const double mode[2] = { 0.0, 0.0 };
  const double L = 50.0;
  etf::OpacitySuggestionSettings settings;
  const double h = 0.8;
  const double tauMax = -std::log(1.0 - settings.MaterialOpacity) / (settings.MaterialThickness * h);
  etf::GaussianMixture m;
  m.Add(Component(0.6, 0.0, 0.0, 1.0, 1.0, 0.0));    // air, on the mode
  m.Add(Component(0.1, 100.0, 10.0, 5.0, 3.0, 0.2)); // a material far away
  m.Add(Component(0.3, 6.0, 0.0, 2.0, 2.0, 0.0));    // 3 sigma from the mode
  const etf::OpacitySuggestion s = etf::SuggestOpacities(m, mode, L, h, 1.0, settings);
  Check(s.Background.size() == 3, "one decision per component");
  if (s.Background.size() != 3)
  {
    return;
  }
  Check(s.Background[0] && s.PeakOpacity[0] == 0.0, "the component on the mode is background");
  Check(!s.Background[1], "the far material is visible");
  Check(std::abs(s.PeakOpacity[1] - (1.0 - std::exp(-tauMax))) < 1e-12,
    "the far material gets the material extinction", s.PeakOpacity[1]);
  // Two visible ETFs share the budget; the 3-sigma one is limited by its share.
  const double g = std::exp(-0.5 * 9.0);
  const double share = -std::log(1.0 - settings.BackgroundOpacity) / 2.0;
  const double expectedTau = std::min(tauMax, share / (g * L));
  Check(!s.Background[2], "the 3-sigma component is still visible");
  Check(std::abs(s.PeakOpacity[2] - (1.0 - std::exp(-expectedTau))) < 1e-12,
    "the 3-sigma component gets exactly its share", s.PeakOpacity[2]);
  Check(std::abs(s.FalloffAtMode[2] - g) < 1e-15, "falloff at the mode", s.FalloffAtMode[2]);
  Check(s.BackgroundRayOpacity <= settings.BackgroundOpacity + 1e-12, "budget kept",
    s.BackgroundRayOpacity);

  // Opacity unit distance: same extinction, opacity of a segment u long.
  const etf::OpacitySuggestion half = etf::SuggestOpacities(m, mode, L, h, 0.5, settings);
  Check(std::abs(half.PeakOpacity[1] - (1.0 - std::exp(-0.5 * tauMax))) < 1e-12,
    "unit distance scales the peak opacity", half.PeakOpacity[1]);
}

void TestRandomMixtures()
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    etf::GaussianMixture m, reweighted;
    const int k = 1 + trial % 12;
    for (int j = 0; j < k; ++j)
    {
      const etf::GaussianComponent c = Component(u(rng), 300.0 * u(rng) - 50.0, 100.0 * u(rng),
        0.5 + 40.0 * u(rng), 0.5 + 20.0 * u(rng), 1.8 * u(rng) - 0.9);
      m.Add(c);
      etf::GaussianComponent d = c;
      d.Weight = u(rng); // more or less air around the object
      reweighted.Add(d);
    }
    const double mode[2] = { 40.0 * u(rng), 5.0 * u(rng) };
    const double L = 10.0 + 500.0 * u(rng);
    const etf::OpacitySuggestion s = etf::SuggestOpacities(m, mode, L, 1.0, 1.0);
    const etf::OpacitySuggestion r = etf::SuggestOpacities(reweighted, mode, L, 1.0, 1.0);
    worst = std::max(worst, s.BackgroundRayOpacity);
    bool same = s.PeakOpacity == r.PeakOpacity && s.Background == r.Background;
    if (!same)
    {
      Check(false, "weights changed the suggestion", trial);
      return;
    }
    for (int j = 0; j < k; ++j)
    {
      if (!(s.PeakOpacity[j] >= 0.0 && s.PeakOpacity[j] < 1.0) ||
        (s.Background[j] != (s.PeakOpacity[j] == 0.0)))
      {
        Check(false, "opacities in [0, 1), zero exactly for background", trial);
        return;
      }
    }
  }
  Check(worst <= 0.05 + 1e-12, "test-ray opacity never above 5% in 2000 random mixtures", worst);
}

void TestInvalidInput()
{
  etf::GaussianMixture m;
  m.Add(Component(1.0, 0.0, 0.0, 1.0, 1.0, 0.0));
  const double mode[2] = { 0.0, 0.0 };
  const double bad[2] = { NAN, 0.0 };
  Check(etf::SuggestOpacities(m, mode, 0.0, 1.0, 1.0).PeakOpacity.empty(), "zero extent: empty");
  Check(etf::SuggestOpacities(m, mode, 1.0, 1.0, -1.0).PeakOpacity.empty(), "negative unit distance: empty");
  Check(etf::SuggestOpacities(m, mode, 1.0, 0.0, 1.0).PeakOpacity.empty(), "zero voxel size: empty");
  Check(etf::SuggestOpacities(m, bad, 1.0, 1.0, 1.0).PeakOpacity.empty(), "NaN mode: empty");
  etf::GaussianMixture singular;
  singular.Add(Component(1.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  const etf::OpacitySuggestion s = etf::SuggestOpacities(singular, mode, 1.0, 1.0, 1.0);
  Check(s.PeakOpacity.size() == 1 && std::isfinite(s.PeakOpacity[0]), "singular covariance: finite");
}
} // namespace

int main()
{
  TestClosedForm();
  TestRandomMixtures();
  TestInvalidInput();
  return ETF_TEST_RESULT();
}
