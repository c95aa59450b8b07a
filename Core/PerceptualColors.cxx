#include "PerceptualColors.h"

#include <algorithm>
#include <cmath>

namespace etf
{
namespace
{
double Clamp01(double x)
{
  return std::isnan(x) ? 0.0 : std::min(1.0, std::max(0.0, x));
}

// The standard HSL -> RGB: chroma C = (1 - |2l - 1|) s, each channel from the
// hue sector, shifted by the lightness offset l - C/2.
double HueChannel(double hue, double chroma)
{
  const double sector = hue / 60.0;
  const double x = chroma * (1.0 - std::fabs(std::fmod(sector, 2.0) - 1.0));
  if (sector < 1.0)
    return chroma;
  if (sector < 2.0)
    return x;
  if (sector < 4.0)
    return 0.0;
  if (sector < 5.0)
    return x;
  return chroma;
}
} // namespace

std::array<double, 3> HSLToRGB(double hue, double saturation, double lightness)
{
  const double s = Clamp01(saturation);
  const double l = Clamp01(lightness);
  double h = std::isfinite(hue) ? std::fmod(hue, 360.0) : 0.0;
  if (h < 0.0)
  {
    h += 360.0;
  }
  const double chroma = (1.0 - std::fabs(2.0 * l - 1.0)) * s;
  const double offset = l - 0.5 * chroma;
  // Red peaks at hue 0, green at 120, blue at 240: the same channel profile, shifted.
  std::array<double, 3> rgb;
  for (int channel = 0; channel < 3; ++channel)
  {
    double shifted = std::fmod(h - 120.0 * channel + 360.0, 360.0);
    rgb[channel] = Clamp01(HueChannel(shifted, chroma) + offset);
  }
  return rgb;
}

double AutomaticLightness(int j, int k, int m)
{
  k = std::max(k, 1);
  j = std::min(std::max(j, 0), k - 1);
  m = std::min(std::max(m, 0), k);
  const double paperFraction = static_cast<double>(j + 1 + m) / static_cast<double>(k + m);
  return MinimumLightness + (MaximumLightness - MinimumLightness) * paperFraction;
}

std::array<double, 3> AutomaticColor(int j, int k, int m)
{
  k = std::max(k, 1);
  j = std::min(std::max(j, 0), k - 1);
  const double hue = 360.0 * static_cast<double>(j) / static_cast<double>(k);
  return HSLToRGB(hue, 1.0, AutomaticLightness(j, k, m));
}

} // namespace etf
