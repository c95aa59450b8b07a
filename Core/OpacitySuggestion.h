// Plain C++ (no VTK): the automatic first picture. Which fitted components are
// background (they start hidden), and which peak opacity each visible one
// gets, judged by what a user would see rather than by a value tolerance.
//
// The test ray: a ray through the volume's box along its smallest extent L
// (world units) whose features stay at the histogram's most common feature
// point m (the mode bin's centroid: air, or the tissue around the object).
// An ETF j with extinction tau_j per unit distance adds tau_j g_j(m) L to that
// ray's optical depth, g_j(m) = exp(-(m - mu_j)^T Sigma_j^-1 (m - mu_j) / 2).
//
// The rule (Documentation/suggestions.md):
//  - every visible ETF would like tau_max: the extinction that makes a slab
//    MaterialThickness voxels thick (voxel size h, world units) at the ETF's
//    centre MaterialOpacity opaque; it depends on the voxels, not on how much
//    air surrounds the object;
//  - the visible ETFs together may leave at most BackgroundOpacity on the test
//    ray: each gets an equal share of -ln(1 - BackgroundOpacity), so
//    tau_j = min(tau_max, share / (g_j(m) L));
//  - an ETF that would get less than MinimumVisibleFraction * tau_max cannot
//    show without fogging the background: it is background and starts hidden.
//    The brightest at the mode go first, one at a time, the shares growing
//    among the others, until every remaining ETF shows (the result does not
//    depend on the order of the components, nor on their weights).
// Peak opacities follow vtkVolumeProperty::ScalarOpacityUnitDistance u:
// alpha_j = 1 - exp(-tau_j u).
#ifndef etf_OpacitySuggestion_h
#define etf_OpacitySuggestion_h

#include "GaussianMixture.h"

#include <vector>

namespace etf
{

struct OpacitySuggestionSettings
{
  /// Opacity the visible ETFs together may leave on the test ray.
  double BackgroundOpacity = 0.05;
  /// A slab this many voxels thick, at an ETF's centre, gets MaterialOpacity.
  double MaterialThickness = 3.0;
  double MaterialOpacity = 0.5;
  /// Below this fraction of tau_max an ETF is judged background.
  double MinimumVisibleFraction = 0.05;
};

struct OpacitySuggestion
{
  /// Per component: the suggested peak opacity (0 for background ones).
  std::vector<double> PeakOpacity;
  /// Per component: judged background (start hidden).
  std::vector<bool> Background;
  /// Per component: g_j(m), the ETF's falloff at the mode.
  std::vector<double> FalloffAtMode;
  /// 1 - exp(-optical depth of the visible ETFs on the test ray).
  double BackgroundRayOpacity = 0.0;
};

/// The suggestion for a 2D mixture; mode is the most common feature point,
/// smallestExtent the box's smallest side and voxelSize the voxel spacing
/// (world units, both > 0), unitDistance the opacity unit distance (> 0).
/// Invalid input gives an empty suggestion.
OpacitySuggestion SuggestOpacities(const GaussianMixture& mixture, const double mode[2],
  double smallestExtent, double voxelSize, double unitDistance,
  const OpacitySuggestionSettings& settings = {});

/// tau_max of the rule: the extinction per unit distance a visible ETF gets
/// when the test ray leaves it room.
double MaterialExtinction(double voxelSize, const OpacitySuggestionSettings& settings = {});

/// Optical depth per unit distance of component j at x: its falloff times tau.
double FalloffAt(const GaussianComponent& component, const double x[2]);

} // namespace etf

#endif
