// Plain C++ (no VTK): the exact ("truth") emission-absorption integration of
// ellipsoidal Gaussian transfer functions along one ray, in double precision.
//
// The model (Documentation/reference-renderer.md): extinction per unit length
//   tau(x) = sum_j tau_j exp(-|W_j (x - mu_j)|^2 / 2),
// emission density sum_j tau_j exp(..) c_j, black background, front to back:
//   C = int T(t) sum_j tau_j g_j(x(t)) c_j dt,  T(t) = exp(-int_0^t tau),
//   alpha = 1 - T(end).
// The ray is cut into adaptive sub-steps on which the features are taken as
// linear; each sub-step's optical depth is the exact unit-segment integral
// (Core/SegmentIntegral.h). A sub-step is halved until the one-piece and
// two-piece optical depths agree (so curved feature paths are resolved) or it
// reaches the minimum step. The colour of a sub-step is either the GPU's
// integral-weighted mean of the ETF colours (exact whenever one colour
// dominates or all colours agree, second order otherwise), or a Gauss-Legendre
// quadrature of the exact in-sub-step transmittance (high order).
#ifndef etf_ReferenceIntegrator_h
#define etf_ReferenceIntegrator_h

#include "GaussLegendre.h"

#include <algorithm>
#include <vector>

namespace etf
{

/// One visible ETF ready for integration.
struct ReferenceFunction
{
  double Center[2] = { 0.0, 0.0 };
  /// Row-major W with W^T W = Sigma^-1.
  double Whitening[4] = { 1.0, 0.0, 0.0, 1.0 };
  /// Extinction coefficient per unit length at the centre.
  double Extinction = 0.0;
  double Color[3] = { 1.0, 1.0, 1.0 };
};

/// tau = -ln(1 - min(a, 1 - 1e-6)) / unitDistance (render model); 0 for a <= 0.
double ExtinctionFromPeakOpacity(double peakOpacity, double unitDistance);

/// Gives the 2D features at a 3D point (the renderer's trilinear field).
class FeatureSampler
{
public:
  virtual ~FeatureSampler() = default;
  virtual void Evaluate(const double point[3], double features[2]) const = 0;
};

/// The result of one ray: premultiplied colour over black and opacity.
struct ReferenceRayResult
{
  double Color[3] = { 0.0, 0.0, 0.0 };
  double Opacity = 0.0;
  /// Number of accepted sub-steps (a cost measure).
  long SubSteps = 0;
};

class ReferenceIntegrator
{
public:
  void SetFunctions(const std::vector<ReferenceFunction>& functions) { this->Functions = functions; }
  const std::vector<ReferenceFunction>& GetFunctions() const { return this->Functions; }

  /// Largest sub-step (in the ray's parameter units, i.e. world length). Default 0.25.
  void SetMaximumStep(double step) { this->MaximumStep = step; }
  double GetMaximumStep() const { return this->MaximumStep; }
  /// Smallest sub-step the refinement goes down to. Default 1/256.
  void SetMinimumStep(double step) { this->MinimumStep = step; }
  double GetMinimumStep() const { return this->MinimumStep; }
  /// Refinement tolerance on a sub-step's optical depth (absolute). Default 1e-6.
  void SetTolerance(double tolerance) { this->Tolerance = tolerance; }
  double GetTolerance() const { return this->Tolerance; }
  /// Optional relative refinement tolerance (default 0, off): a sub-step is
  /// also accepted when the one- and two-piece depths agree to this fraction
  /// of its depth, which bounds the ray's relative optical-depth error.
  void SetRelativeTolerance(double tolerance) { this->RelativeTolerance = tolerance; }
  double GetRelativeTolerance() const { return this->RelativeTolerance; }
  /// Stop when the transmittance falls below this (0 disables). Default 1e-7:
  /// the colour then changes by less than 1e-7 per channel.
  void SetTerminationTransmittance(double t) { this->TerminationTransmittance = t; }
  double GetTerminationTransmittance() const { return this->TerminationTransmittance; }
  /// 0: integral-weighted mean colour per sub-step (fast; the GPU's formula
  /// taken at a tiny step). n in 2..16: n-point Gauss-Legendre quadrature of
  /// the colour integral with the exact transmittance inside the sub-step.
  void SetColorQuadratureNodes(int nodes)
  {
    this->ColorQuadratureNodes = std::min(std::max(nodes, 0), 16);
    this->ColorRule = GaussLegendreRule(this->ColorQuadratureNodes >= 2 ? this->ColorQuadratureNodes : 0);
  }
  int GetColorQuadratureNodes() const { return this->ColorQuadratureNodes; }

  /// Integrate along origin + t direction for t in [tBegin, tEnd]; the
  /// direction's length is the world length per unit t.
  ReferenceRayResult Integrate(const FeatureSampler& sampler, const double origin[3],
    const double direction[3], double tBegin, double tEnd) const;

  /// Optical depth sum_j tau_j length U_j of one segment with linear features.
  double SegmentOpticalDepth(const double frontFeatures[2], const double backFeatures[2],
    double length) const;

  /// Per-channel emitted colour of one segment with linear features entered
  /// with unit transmittance (premultiplied), and its opacity; returns the
  /// segment's optical depth.
  double SegmentColor(const double frontFeatures[2], const double backFeatures[2], double length,
    double color[3], double& opacity) const;

private:
  struct Sample
  {
    double T;
    double Features[2];
  };
  struct RayState
  {
    double Color[3];
    double Transmittance;
    double OpticalDepth;
    long SubSteps;
    const FeatureSampler* Sampler;
    const double* Origin;
    const double* Direction;
    double Speed;
  };

  void SampleAt(const RayState& state, double t, Sample& sample) const;
  void IntegrateInterval(RayState& state, const Sample& front, const Sample& back, int depth) const;
  void Composite(RayState& state, const double front[2], const double back[2], double length) const;
  double FunctionDepths(const double front[2], const double back[2], double length, double* depths) const;
  void CompositeDepths(RayState& state, const double* depths) const;

  std::vector<ReferenceFunction> Functions;
  double MaximumStep = 0.25;
  double MinimumStep = 1.0 / 256.0;
  double Tolerance = 1e-6;
  double RelativeTolerance = 0.0;
  double TerminationTransmittance = 1e-7;
  int ColorQuadratureNodes = 0;
  GaussLegendreRule ColorRule; // the rule for ColorQuadratureNodes, made once
};

} // namespace etf

#endif
