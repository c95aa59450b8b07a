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

  /** The radii (standard deviations, major first) and the major axis angle in radians. */
  void GetEllipse(double radii[2], double& angle) const;
  /** W with W^T W = Sigma^-1, row-major (W00, W01, W10, W11); false for an invalid covariance. */
  bool GetWhitening(double whitening[4]) const;
  /**
   * Set the covariance from radii (either order) and the angle of the first
   * (radians), decided on the radii: (larger / smaller)^2 must not exceed the
   * condition-number limit. Rounding the three entries moves the eigenvalues
   * of an ellipse within ~1e-4 of the limit to either side of it; then the
   * smaller radius is raised to 1.001 times the limit's, a change far below
   * what the entries resolve there, so that a shape accepted in one
   * orientation is accepted in all. With clampToLimit (edits that make no ETF
   * thinner: Rotate, uniform Scale) a ratio up to 1% over the limit is clamped
   * the same way rather than refused: the radii computed from an accepted
   * covariance carry that rounding. False (nothing changed) otherwise.
   */
  bool SetCovarianceFromRadii(double r0, double r1, double angle, bool clampToLimit = false);
  /**
   * Turn about the center by angle radians, through the radii (R Sigma R^T
   * would round a thin ellipse's minor variance anew): always succeeds for a
   * valid ETF and a finite angle.
   */
  bool Rotate(double angle);
  /** Multiply the major and minor radii by factors > 0; false when that is not valid. */
  bool Scale(double majorFactor, double minorFactor);
  /**
   * The two halves of a moment-preserving split along the major axis
   * (etf::SubdivideAlongMajorAxis), each with half the weight; false when
   * either would not be valid.
   */
  bool Subdivide(vtkETFFunctionState& first, vtkETFFunctionState& second) const;

  /**
   * -ln(1 - PeakOpacity), with the opacity clamped to 1 - 1e-6 so that an
   * opaque ETF has a finite extinction (about 13.8 per unit distance).
   */
  double GetPeakExtinction() const;
  /**
   * The extinction at x summed over the visible ETFs of functions and, when
   * color is not null, the extinction-weighted mean colour (black where
   * nothing contributes). A non-finite x lies in no ETF: 0 and black.
   */
  static double Evaluate(
    const std::vector<vtkETFFunctionState>& functions, const double x[2], double color[3]);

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
