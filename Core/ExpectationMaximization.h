// Plain C++ (no VTK): weighted EM for full-covariance Gaussian mixtures.
#ifndef etf_ExpectationMaximization_h
#define etf_ExpectationMaximization_h

#include "GaussianMixture.h"

#include <Eigen/Dense>

namespace etf
{

struct EMSettings
{
  int MaximumIterations = 200;
  /// Stop when the mean log-likelihood per unit weight improves by less.
  double Tolerance = 1e-7;
  /// Added to every fitted covariance after each M-step, so a component can
  /// never collapse onto a single bin (see ExpectationMaximization.cxx for the
  /// choice, normally diag(h_i^2 / 12) for bin widths h_i). Empty: no floor.
  Eigen::MatrixXd CovarianceFloor;
};

struct EMReport
{
  int Iterations = 0;
  double MeanLogLikelihood = 0.0;
  bool Converged = false;
};

/// Runs EM from the given mixture until convergence. Locked components are not
/// changed at all (bit-identical); the unlocked weights share 1 - sum(locked).
/// Deterministic: no randomness.
EMReport FitExpectationMaximization(const WeightedSamples& samples, GaussianMixture& mixture,
  const EMSettings& settings);

/// The default covariance floor for a histogram with the given bin widths.
Eigen::MatrixXd BinCovarianceFloor(const Eigen::VectorXd& binWidths);

} // namespace etf

#endif
