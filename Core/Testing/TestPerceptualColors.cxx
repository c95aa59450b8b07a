// Checks HSL -> RGB against textbook values and an independent formula
// (the CSS Color 4 "f(n)" form), and the automatic colours' promises.
#include "etfTestCheck.h"
#include "PerceptualColors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
using etf_test::Check;


double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  double d = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    d = std::max(d, std::fabs(a[i] - b[i]));
  }
  return d;
}

// CSS Color 4: f(n) = l - a max(-1, min(k-3, 9-k, 1)), k = (n + h/30) mod 12, a = s min(l, 1-l).
std::array<double, 3> CssHslToRgb(double h, double s, double l)
{
  std::array<double, 3> rgb;
  const double a = s * std::min(l, 1.0 - l);
  const double n[3] = { 0.0, 8.0, 4.0 };
  for (int i = 0; i < 3; ++i)
  {
    const double k = std::fmod(n[i] + h / 30.0, 12.0);
    rgb[i] = l - a * std::max(-1.0, std::min({ k - 3.0, 9.0 - k, 1.0 }));
  }
  return rgb;
}

// Hexagonal (HSL) hue of an RGB colour in degrees: the inverse direction.
double HueOf(const std::array<double, 3>& c)
{
  const double maxC = std::max({ c[0], c[1], c[2] });
  const double chroma = maxC - std::min({ c[0], c[1], c[2] });
  double sector;
  if (maxC == c[0])
    sector = std::fmod((c[1] - c[2]) / chroma + 6.0, 6.0);
  else if (maxC == c[1])
    sector = (c[2] - c[0]) / chroma + 2.0;
  else
    sector = (c[0] - c[1]) / chroma + 4.0;
  return 60.0 * sector;
}

void TestKnownValues()
{
  struct Case
  {
    double h, s, l;
    std::array<double, 3> rgb;
  } cases[] = {
    { 0, 1, 0.5, { 1, 0, 0 } },          // red
    { 120, 1, 0.5, { 0, 1, 0 } },        // green
    { 240, 1, 0.5, { 0, 0, 1 } },        // blue
    { 60, 1, 0.5, { 1, 1, 0 } },         // yellow
    { 180, 1, 0.5, { 0, 1, 1 } },        // cyan
    { 300, 1, 0.5, { 1, 0, 1 } },        // magenta
    { 77, 0, 0.5, { 0.5, 0.5, 0.5 } },   // grey, any hue
    { 0, 1, 1, { 1, 1, 1 } },            // white
    { 200, 1, 0, { 0, 0, 0 } },          // black
    { 360, 1, 0.5, { 1, 0, 0 } },        // hue wraps
    { -120, 1, 0.5, { 0, 0, 1 } },       // negative hue wraps
    { 30, 1, 0.5, { 1, 0.5, 0 } },       // orange
    { 210, 0.5, 0.25, { 0.125, 0.25, 0.375 } },
    { 90, 0.5, 0.75, { 0.75, 0.875, 0.625 } },
  };
  for (const Case& c : cases)
  {
    const double d = Distance(etf::HSLToRGB(c.h, c.s, c.l), c.rgb);
    Check(d < 1e-12, "HSL known value", c.h + 1000 * c.l);
  }
  double worst = 0.0;
  for (double h = -30; h <= 720; h += 7.3)
    for (double s = 0; s <= 1.0; s += 0.25)
      for (double l = 0; l <= 1.0; l += 0.125)
        worst = std::max(worst, Distance(etf::HSLToRGB(h, s, l), CssHslToRgb(std::fmod(h + 720, 360), s, l)));
  std::printf("HSL vs CSS formula: max difference %.3g\n", worst);
  Check(worst < 1e-12, "HSL matches the CSS Color 4 formula", worst);
}

void TestAutomaticColors()
{
  int checked = 0;
  for (int k = 1; k <= 12; ++k)
  {
    for (int m = 0; m <= k; ++m)
    {
      double previousLightness = -1.0;
      for (int j = 0; j < k; ++j)
      {
        const std::array<double, 3> c = etf::AutomaticColor(j, k, m);
        const double maxC = std::max({ c[0], c[1], c[2] });
        const double minC = std::min({ c[0], c[1], c[2] });
        const double lightness = 0.5 * (maxC + minC);
        Check(lightness >= etf::MinimumLightness - 1e-12 && lightness <= etf::MaximumLightness + 1e-12,
          "lightness in range", lightness);
        Check(minC < 0.75 && maxC - minC >= 0.5 - 1e-12, "saturated, not white or grey", minC);
        Check(lightness > previousLightness, "lightness increases with j", lightness);
        previousLightness = lightness;
        Check(std::fabs(lightness - etf::AutomaticLightness(j, k, m)) < 1e-12,
          "colour has the documented lightness", lightness);
        // Hue j*360/k, recovered from RGB; all k hues distinct and evenly spaced.
        const double expectedHue = 360.0 * j / k;
        const double hueError = std::fabs(std::remainder(HueOf(c) - expectedHue, 360.0));
        Check(hueError < 1e-9, "hue j*360/k", HueOf(c));
        for (int i = 0; i < j; ++i)
        {
          const double separation =
            std::fabs(std::remainder(HueOf(etf::AutomaticColor(i, k, m)) - HueOf(c), 360.0));
          Check(separation > 360.0 / k - 1e-9, "distinct hues", separation);
        }
        ++checked;
      }
    }
  }
  // The paper's Eq. 9 with its 1-based j = k would give lightness (k+m)/(k+m) = 1: white.
  // Our last colour must stay at most MaximumLightness for every m.
  Check(etf::AutomaticLightness(4, 5, 5) <= etf::MaximumLightness + 1e-15, "last not white", 0);
  // Clamping of bad input: no crash, a valid colour.
  const std::array<double, 3> bad = etf::AutomaticColor(-3, 0, -1);
  Check(std::isfinite(bad[0]) && bad[0] >= 0 && bad[0] <= 1, "bad input clamped", bad[0]);
  std::printf("automatic colours: %d checked\n", checked);
}
} // namespace

int main()
{
  TestKnownValues();
  TestAutomaticColors();
  return ETF_TEST_RESULT();
}
