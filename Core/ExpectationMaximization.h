// Plain C++ (no VTK): weighted EM for full-covariance Gaussian mixtures.
#ifndef etf_ExpectationMaximization_h
#define etf_ExpectationMaximization_h

#include "GaussianMixture.h"

#include <Eigen/Dense>

#include <vector>

namespace etf
{

struct EMSettings
{
  int MaximumIterations = 200;
  /// Stop when the mean log-likelihood per unit weight improves by less than
  /// Tolerance * max(1, |mean log-likelihood|).
  double Tolerance = 1e-7;
  /// Added to every fitted covariance after each M-step, so a component can
  /// never collapse onto a single bin (see ExpectationMaximization.cxx for the
  /// choice, normally diag(h_i^2 / 12) for bin widths h_i). Empty: no floor.
  Eigen::MatrixXd CovarianceFloor;
  /// Worker threads for the E-step; 0: up to 2 (hardware concurrency). The
  /// result does not depend on the thread count (fixed blocks, fixed order).
  int Threads = 0;
};

struct EMReport
{
  /// M-steps done.
  int Iterations = 0;
  /// Mean log-likelihood per unit weight of the returned mixture.
  double MeanLogLikelihood = 0.0;
  bool Converged = false;
  /// False for rejected input (mixture untouched, Converged false,
  /// MeanLogLikelihood 0): dimension mismatch, empty mixture, NaN/inf or
  /// negative weights or coordinates, zero total weight, locked weights
  /// summing above 1, a floor of the wrong size, no usable component.
  bool InputValid = true;
  /// Mean log-likelihood before the first M-step and after each one.
  std::vector<double> History;
};

/// Runs EM from the given mixture until convergence. Locked components are not
/// changed at all (bit-identical); the unlocked weights share 1 - sum(locked).
/// Deterministic: no randomness.
EMReport FitExpectationMaximization(const WeightedSamples& samples, GaussianMixture& mixture,
  const EMSettings& settings);

/// The default covariance floor for a histogram with the given bin widths.
Eigen::MatrixXd BinCovarianceFloor(const Eigen::VectorXd& binWidths);

/// Building blocks shared by EM and greedy EM; not a stable API.
namespace detail
{

/// Samples in column (structure of arrays) layout, zero-weight points
/// dropped, so that the passes over points vectorise.
struct ColumnSamples
{
  int Dimension = 0;
  Eigen::ArrayXXd Coordinates; // N x d, column c = coordinate c of all points
  Eigen::ArrayXd Weights;
  double TotalWeight = 0.0;
  Eigen::Index Size() const { return this->Weights.size(); }
};

/// Converts; false (and an empty result) for NaN/inf/negative input or a
/// non-positive total weight.
bool MakeColumnSamples(const WeightedSamples& samples, ColumnSamples& columns);

/// Per-component quantities computed once per iteration: the inverse Cholesky
/// factor and log(weight) + log normaliser (-inf if unusable).
struct PreparedComponent
{
  Eigen::VectorXd Mean;
  Eigen::MatrixXd InverseFactor; // L^-1 with Covariance = L L^T
  double LogScale = 0.0;         // log w - 0.5 (d log 2 pi + log det)
};

/// False when no component has a finite LogScale.
bool PrepareComponents(const GaussianMixture& mixture, std::vector<PreparedComponent>& prepared);

/// Fills logDensities(0..count-1, j) = log w_j N(x_i | j) for the points
/// start..start+count-1. logDensities must have at least count rows.
void BlockLogDensities(const ColumnSamples& samples, Eigen::Index start, Eigen::Index count,
  const std::vector<PreparedComponent>& prepared, Eigen::ArrayXXd& logDensities);

/// EM on prepared columns (what FitExpectationMaximization calls).
EMReport FitColumns(const ColumnSamples& samples, GaussianMixture& mixture, const EMSettings& settings);

/// Points per block of the vectorised passes.
constexpr Eigen::Index BlockSize = 512;

} // namespace detail

} // namespace etf

#endif
