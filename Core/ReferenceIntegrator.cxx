#include "ReferenceIntegrator.h"

#include "SegmentIntegral.h"

#include <algorithm>
#include <cmath>

namespace etf
{

namespace
{
constexpr int MaximumRefinementDepth = 24;

void Whiten(const ReferenceFunction& f, const double x[2], double z[2])
{
  const double d0 = x[0] - f.Center[0];
  const double d1 = x[1] - f.Center[1];
  z[0] = f.Whitening[0] * d0 + f.Whitening[1] * d1;
  z[1] = f.Whitening[2] * d0 + f.Whitening[3] * d1;
}
// Squared whitened distance below which a segment's integral is evaluated;
// beyond it exp(-r^2/2) < 1e-26 and the contribution is taken as exactly 0.
constexpr double NegligibleSquaredDistance = 120.0;

// The unit-segment integral of one ETF, skipped (0) when the whole segment
// stays so far from the centre that it cannot matter (the cheap test keeps
// empty space fast).
double FunctionUnitIntegral(const ReferenceFunction& f, const double front[2], const double back[2])
{
  double zf[2], zb[2];
  Whiten(f, front, zf);
  Whiten(f, back, zb);
  const double d0 = zb[0] - zf[0];
  const double d1 = zb[1] - zf[1];
  const double dd = d0 * d0 + d1 * d1;
  double s = dd > 0.0 ? -(zf[0] * d0 + zf[1] * d1) / dd : 0.0;
  s = std::min(1.0, std::max(0.0, s));
  const double c0 = zf[0] + s * d0;
  const double c1 = zf[1] + s * d1;
  if (!(c0 * c0 + c1 * c1 < NegligibleSquaredDistance))
  {
    return 0.0;
  }
  return UnitSegmentGaussianIntegral(zf, zb, 2);
}
} // namespace

double ExtinctionFromPeakOpacity(double peakOpacity, double unitDistance)
{
  if (!(peakOpacity > 0.0) || !(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    return 0.0;
  }
  const double a = std::min(peakOpacity, 1.0 - 1e-6);
  return -std::log1p(-a) / unitDistance;
}

double ReferenceIntegrator::SegmentOpticalDepth(
  const double frontFeatures[2], const double backFeatures[2], double length) const
{
  double depth = 0.0;
  for (const ReferenceFunction& f : this->Functions)
  {
    if (f.Extinction <= 0.0)
    {
      continue;
    }
    depth += f.Extinction * length * FunctionUnitIntegral(f, frontFeatures, backFeatures);
  }
  return depth;
}

double ReferenceIntegrator::SegmentColor(const double frontFeatures[2],
  const double backFeatures[2], double length, double color[3], double& opacity) const
{
  color[0] = color[1] = color[2] = 0.0;
  opacity = 0.0;
  const std::size_t count = this->Functions.size();
  // Small sets (the usual case) stay on the stack: this runs per sub-step.
  constexpr std::size_t stackSize = 32;
  double stackBuffer[2 * stackSize];
  std::vector<double> heapBuffer;
  double* depths = stackBuffer;
  if (count > stackSize)
  {
    heapBuffer.resize(2 * count);
    depths = heapBuffer.data();
  }
  double* weights = depths + std::max(count, stackSize);
  double total = 0.0;
  for (std::size_t j = 0; j < count; ++j)
  {
    const ReferenceFunction& f = this->Functions[j];
    depths[j] = 0.0;
    if (f.Extinction <= 0.0)
    {
      continue;
    }
    depths[j] = f.Extinction * length * FunctionUnitIntegral(f, frontFeatures, backFeatures);
    total += depths[j];
  }
  if (!(total > 0.0))
  {
    return 0.0;
  }
  opacity = -std::expm1(-total);

  // Emission weights w_j with sum_j w_j = opacity exactly.
  std::copy(depths, depths + count, weights);
  const int nodes = this->ColorRule.Size();
  if (nodes >= 2 && count > 1)
  {
    const double* s = this->ColorRule.Nodes.data();
    const double* g = this->ColorRule.Weights.data();
    std::fill(weights, weights + count, 0.0);
    for (int q = 0; q < nodes; ++q)
    {
      double x[2];
      for (int c = 0; c < 2; ++c)
      {
        x[c] = frontFeatures[c] + s[q] * (backFeatures[c] - frontFeatures[c]);
      }
      // Exact optical depth from the sub-step's front to the node.
      const double depthToNode = this->SegmentOpticalDepth(frontFeatures, x, s[q] * length);
      const double transmittance = std::exp(-depthToNode);
      for (std::size_t j = 0; j < count; ++j)
      {
        const ReferenceFunction& f = this->Functions[j];
        if (f.Extinction <= 0.0)
        {
          continue;
        }
        double z[2];
        Whiten(f, x, z);
        weights[j] +=
          g[q] * transmittance * f.Extinction * length * std::exp(-0.5 * (z[0] * z[0] + z[1] * z[1]));
      }
    }
  }
  double weightSum = 0.0;
  for (std::size_t j = 0; j < count; ++j)
  {
    weightSum += weights[j];
  }
  if (!(weightSum > 0.0))
  {
    return total;
  }
  const double scale = opacity / weightSum;
  for (std::size_t j = 0; j < count; ++j)
  {
    for (int c = 0; c < 3; ++c)
    {
      color[c] += weights[j] * scale * this->Functions[j].Color[c];
    }
  }
  return total;
}

void ReferenceIntegrator::SampleAt(const RayState& state, double t, Sample& sample) const
{
  double p[3];
  for (int c = 0; c < 3; ++c)
  {
    p[c] = state.Origin[c] + t * state.Direction[c];
  }
  sample.T = t;
  state.Sampler->Evaluate(p, sample.Features);
}

void ReferenceIntegrator::Composite(
  RayState& state, const double front[2], const double back[2], double length) const
{
  double color[3], opacity;
  const double depth = this->SegmentColor(front, back, length, color, opacity);
  for (int c = 0; c < 3; ++c)
  {
    state.Color[c] += state.Transmittance * color[c];
  }
  // Track the optical depth, not a product of (1 - alpha): 1 - T stays exact
  // to relative precision even for opacities near 1e-6.
  state.OpticalDepth += depth;
  state.Transmittance = std::exp(-state.OpticalDepth);
  ++state.SubSteps;
}

void ReferenceIntegrator::IntegrateInterval(
  RayState& state, const Sample& front, const Sample& back, int depth) const
{
  const double length = (back.T - front.T) * state.Speed;
  if (length <= this->MinimumStep * (1.0 + 1e-12) || depth >= MaximumRefinementDepth)
  {
    this->Composite(state, front.Features, back.Features, length);
    return;
  }
  Sample middle;
  this->SampleAt(state, 0.5 * (front.T + back.T), middle);
  const double whole = this->SegmentOpticalDepth(front.Features, back.Features, length);
  // The halves' per-ETF depths are kept: the mean-colour composite reuses them.
  const std::size_t count = this->Functions.size();
  const bool keepDepths = this->ColorQuadratureNodes < 2 && count <= 32;
  double firstDepths[32], secondDepths[32];
  double halves;
  if (keepDepths)
  {
    halves = this->FunctionDepths(front.Features, middle.Features, 0.5 * length, firstDepths) +
      this->FunctionDepths(middle.Features, back.Features, 0.5 * length, secondDepths);
  }
  else
  {
    halves = this->SegmentOpticalDepth(front.Features, middle.Features, 0.5 * length) +
      this->SegmentOpticalDepth(middle.Features, back.Features, 0.5 * length);
  }
  // The allowed error per sub-step scales with its length, so the ray's total
  // optical-depth error stays near Tolerance * length / MaximumStep.
  const double allowed = std::max(
    this->Tolerance * length / this->MaximumStep, this->RelativeTolerance * std::fabs(halves));
  bool refine = std::fabs(whole - halves) > allowed;
  if (!refine && this->ColorQuadratureNodes >= 2 && this->Functions.size() > 1 &&
    halves > allowed)
  {
    // Colours mix inside the sub-step: also ask the colour to agree.
    double cw[3], aw, c1[3], a1, c2[3], a2;
    this->SegmentColor(front.Features, back.Features, length, cw, aw);
    this->SegmentColor(front.Features, middle.Features, 0.5 * length, c1, a1);
    this->SegmentColor(middle.Features, back.Features, 0.5 * length, c2, a2);
    for (int c = 0; c < 3; ++c)
    {
      refine = refine || std::fabs(cw[c] - (c1[c] + (1.0 - a1) * c2[c])) > allowed;
    }
  }
  if (refine)
  {
    this->IntegrateInterval(state, front, middle, depth + 1);
    if (state.Transmittance >= this->TerminationTransmittance)
    {
      this->IntegrateInterval(state, middle, back, depth + 1);
    }
    return;
  }
  if (keepDepths)
  {
    this->CompositeDepths(state, firstDepths);
    this->CompositeDepths(state, secondDepths);
    return;
  }
  this->Composite(state, front.Features, middle.Features, 0.5 * length);
  this->Composite(state, middle.Features, back.Features, 0.5 * length);
}

double ReferenceIntegrator::FunctionDepths(
  const double front[2], const double back[2], double length, double* depths) const
{
  double total = 0.0;
  for (std::size_t j = 0; j < this->Functions.size(); ++j)
  {
    const ReferenceFunction& f = this->Functions[j];
    depths[j] = f.Extinction > 0.0 ? f.Extinction * length * FunctionUnitIntegral(f, front, back) : 0.0;
    total += depths[j];
  }
  return total;
}

void ReferenceIntegrator::CompositeDepths(RayState& state, const double* depths) const
{
  // The mean-colour sub-step (the same as SegmentColor with no quadrature).
  double total = 0.0;
  double emitted[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t j = 0; j < this->Functions.size(); ++j)
  {
    total += depths[j];
    for (int c = 0; c < 3; ++c)
    {
      emitted[c] += depths[j] * this->Functions[j].Color[c];
    }
  }
  ++state.SubSteps;
  if (!(total > 0.0))
  {
    return;
  }
  const double opacity = -std::expm1(-total);
  for (int c = 0; c < 3; ++c)
  {
    state.Color[c] += state.Transmittance * opacity * emitted[c] / total;
  }
  state.OpticalDepth += total;
  state.Transmittance = std::exp(-state.OpticalDepth);
}

ReferenceRayResult ReferenceIntegrator::Integrate(const FeatureSampler& sampler,
  const double origin[3], const double direction[3], double tBegin, double tEnd) const
{
  ReferenceRayResult result;
  const double speed = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
    direction[2] * direction[2]);
  if (!(tEnd > tBegin) || !(speed > 0.0) || !std::isfinite(speed) || !std::isfinite(tEnd - tBegin) ||
    this->Functions.empty() || !(this->MaximumStep > 0.0))
  {
    return result;
  }
  RayState state{ { 0.0, 0.0, 0.0 }, 1.0, 0.0, 0, &sampler, origin, direction, speed };
  const double rayLength = (tEnd - tBegin) * speed;
  const long intervals = std::max(1L, static_cast<long>(std::ceil(rayLength / this->MaximumStep)));
  Sample front;
  this->SampleAt(state, tBegin, front);
  for (long i = 1; i <= intervals; ++i)
  {
    Sample back;
    const double t = i == intervals ? tEnd : tBegin + (tEnd - tBegin) * (double(i) / intervals);
    this->SampleAt(state, t, back);
    this->IntegrateInterval(state, front, back, 0);
    front = back;
    if (state.Transmittance < this->TerminationTransmittance)
    {
      break;
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    result.Color[c] = state.Color[c];
  }
  result.Opacity = -std::expm1(-state.OpticalDepth);
  result.SubSteps = state.SubSteps;
  return result;
}

} // namespace etf
