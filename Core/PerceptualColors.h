// Plain C++ (no VTK): the paper's automatic perceptual colours (Eq. 9), fixed.
//
// The paper assigns ETF j = 1..k the HSL colour h = j*360/k, s = 1,
// l = (j+m)/(k+m). Its last ETF (j = k) gets l = 1, which is pure white
// whatever its hue, and lightness near 1 (or near 0 for small j when m = 0)
// leaves almost no visible hue. We keep the paper's ordering (lightness grows
// with j, m shifts it up), but map its lightness fraction affinely from [0, 1]
// into [MinimumLightness, MaximumLightness] = [0.35, 0.75], where s = 1 colours
// stay saturated and readable on a dark background:
//   j 0-based, hue = j*360/k, s = 1,
//   l = 0.35 + 0.4 * (j+1+m)/(k+m)   (the paper's fraction with its j = our j+1).
// Hues j*360/k for j = 0..k-1 are the paper's hues (its j = k is hue 360 = 0).
#ifndef etf_PerceptualColors_h
#define etf_PerceptualColors_h

#include <array>

namespace etf
{

/// Lightness bounds of the automatic colours: never black, never white.
constexpr double MinimumLightness = 0.35;
constexpr double MaximumLightness = 0.75;

/// HSL (hue in degrees, any value, taken modulo 360; saturation and lightness
/// clamped to [0,1]) to RGB in [0,1].
std::array<double, 3> HSLToRGB(double hue, double saturation, double lightness);

/// Lightness of ETF j (0-based) of k, see above; in (MinimumLightness, MaximumLightness].
double AutomaticLightness(int j, int k, int m);

/// Colour of ETF j (0-based) of k: hue j*360/k, saturation 1, lightness
/// AutomaticLightness(j, k, m), m in [0,k] pushing the colours lighter.
/// Out-of-range input is clamped (k >= 1, j in [0,k-1], m in [0,k]).
std::array<double, 3> AutomaticColor(int j, int k, int m);

} // namespace etf

#endif
