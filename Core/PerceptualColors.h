// Plain C++ (no VTK): the paper's automatic perceptual colours (Eq. 9).
#ifndef etf_PerceptualColors_h
#define etf_PerceptualColors_h

#include <array>

namespace etf
{

/// HSL (hue in degrees, saturation and lightness in [0,1]) to RGB in [0,1].
std::array<double, 3> HSLToRGB(double hue, double saturation, double lightness);

/// Colour of ETF j (0-based) of k: hue j*360/k, saturation 1, lightness
/// (j+1+m)/(k+1+m) (the paper's 1-based j), with m in [0,k] keeping it off black.
std::array<double, 3> AutomaticColor(int j, int k, int m);

} // namespace etf

#endif
