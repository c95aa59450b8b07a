/**
 * @file    vtkETFSetState.h
 * @brief   the plain values of an ETF set: what an undo step restores and what
 *          a reader hands to a set in one edit
 *
 * vtkETFFunctionState is one ETF as stored (plain doubles and flags, so a copy
 * is a snapshot). vtkETFSetState is a whole set: its ETFs and a copy of its
 * feature space. vtkETFEditHistory keeps immutable vtkETFSetState snapshots;
 * a replacement history (a ParaView undo stack adapter) receives and returns
 * the same snapshots. Not wrapped: Python sees the set's own accessors.
 *
 * The validation here is the one rule every path that stores an ETF applies
 * (the edits, the mixture, the JSON reader): a finite center, a covariance
 * that is positive definite with a condition number of at most
 * GetMaximumConditionNumber() (see IsCovarianceValid), a peak opacity and a
 * colour in [0, 1], a finite non-negative weight.
 */
#ifndef vtkETFSetState_h
#define vtkETFSetState_h

#include "vtkSmartPointer.h"                    // For the feature-space copy
#include "vtketfCommonTransferFunctionModule.h" // For export macro

#include <string> // For error messages
#include <vector> // For the ETFs

class vtkETFFeatureSpace;

/// One ETF as stored. Covariance is (Sigma00, Sigma01, Sigma11).
struct VTKETFCOMMONTRANSFERFUNCTION_EXPORT vtkETFFunctionState
{
  double Center[2] = { 0.0, 0.0 };
  double Covariance[3] = { 1.0, 0.0, 1.0 };
  double PeakOpacity = 1.0;
  double Color[3] = { 1.0, 1.0, 1.0 };
  bool Visible = true;
  bool Locked = false;
  double Weight = 1.0;

  /** Bitwise-meaningful equality of every stored value (no tolerance). */
  bool operator==(const vtkETFFunctionState& other) const;
  bool operator!=(const vtkETFFunctionState& other) const { return !(*this == other); }

  /**
   * True when this ETF may be stored; otherwise error says why (one phrase,
   * e.g. "covariance (1, 2, 1) is not positive definite").
   */
  bool IsValid(std::string* error = nullptr) const;

  /**
   * exp(-d^T Sigma^-1 d / 2) with d = x - Center, for a finite x: computed on
   * the covariance scaled to a largest diagonal entry of 1 and as a sum of two
   * squares, so no intermediate overflows to inf - inf (far points give 0,
   * never NaN) and a tiny covariance (1e-150) keeps its precision.
   */
  double Falloff(const double x[2]) const;

  /**
   * Positive definite with eigenvalues lambda_min / lambda_max >=
   * 1 / GetMaximumConditionNumber(), all entries finite. The eigenvalues are
   * those of the matrix itself (scaled, with an accurate determinant), so the
   * test does not depend on the ellipse's orientation: the old test
   * det > 1e-14 Sigma00 Sigma11 accepted radii (1e4, 1e-4) at 0 degrees and
   * rejected them at 45.
   */
  static bool IsCovarianceValid(const double covariance[3]);

  /**
   * 1e12: the largest lambda_max / lambda_min accepted, i.e. a radius ratio of
   * 1e6. Rounding the three entries of a covariance moves lambda_min by up to
   * about 1e-16 lambda_max, so at this limit the minor variance is still known
   * to about 1e-4 of itself whatever the orientation; beyond it Sigma^-1 (what
   * the renderer uses) would be mostly rounding noise.
   */
  static double GetMaximumConditionNumber() { return 1e12; }
};

/// A whole set: its ETFs and a copy of its feature space (never null in a
/// snapshot made by vtkEllipsoidalGaussianTransferFunction).
struct VTKETFCOMMONTRANSFERFUNCTION_EXPORT vtkETFSetState
{
  std::vector<vtkETFFunctionState> Functions;
  vtkSmartPointer<vtkETFFeatureSpace> FeatureSpace;

  /** Same ETFs (bitwise) and equal feature spaces (IsEqual; null equals null). */
  bool operator==(const vtkETFSetState& other) const;
  bool operator!=(const vtkETFSetState& other) const { return !(*this == other); }
};

#endif
// VTK-HeaderTest-Exclude: vtkETFSetState.h
