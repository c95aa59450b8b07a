// Edits, undo/redo, MTime, evaluation and bad input of vtkEllipsoidalGaussianTransferFunction.
// Expected numbers are computed here from the textbook formulas (Eigen for the
// linear algebra), not taken from the class.
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkETFEditHistory.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFSetState.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include "GaussianMixture.h"
#include "PerceptualColors.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using ETF = vtkEllipsoidalGaussianTransferFunction;
constexpr double Pi = 3.14159265358979323846;
/// R diag(a^2, b^2) R^T for the major axis at angle theta (radians).
Eigen::Matrix2d ReferenceCovariance(double a, double b, double theta)
{
  Eigen::Matrix2d r;
  r << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return r * Eigen::Vector2d(a * a, b * b).asDiagonal() * r.transpose();
}

Eigen::Matrix2d CovarianceOf(ETF* tf, int j)
{
  double s[3];
  tf->GetCovariance(j, s);
  Eigen::Matrix2d m;
  m << s[0], s[1], s[1], s[2];
  return m;
}

double MaxAbsDifference(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b)
{
  return (a - b).cwiseAbs().maxCoeff();
}

/// The extinction of one ETF at x, from the header's formula.
double ReferenceExtinction(double alpha, const Eigen::Vector2d& mu, const Eigen::Matrix2d& sigma,
  const Eigen::Vector2d& x)
{
  const Eigen::Vector2d d = x - mu;
  return -std::log(1.0 - alpha) * std::exp(-0.5 * d.dot(sigma.inverse() * d));
}

const double Red[3] = { 1.0, 0.0, 0.0 };
const double Blue[3] = { 0.0, 0.0, 1.0 };

void TestAddFromRadii()
{
  vtkNew<ETF> tf;
  const double center[2] = { 10.0, -4.0 };
  const int index = tf->AddFunctionFromRadii(center, 3.0, 1.0, 30.0, 0.5, Red);
  // AddFunctionFromRadii returns index 0
  ETF_CHECK(index == 0 && tf->GetNumberOfFunctions() == 1);
  const Eigen::Matrix2d expected = ReferenceCovariance(3.0, 1.0, Pi / 6.0);
  // covariance from radii (3, 1) at 30 degrees
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), expected), 0.0, 1e-12);
  double radii[2];
  tf->GetRadii(0, radii);
  // major radius
  ETF_CHECK_NEAR(radii[0], 3.0, 1e-12);
  // minor radius
  ETF_CHECK_NEAR(radii[1], 1.0, 1e-12);
  // angle in degrees
  ETF_CHECK_NEAR(tf->GetAngle(0), 30.0, 1e-10);
  double c[2];
  tf->GetCenter(0, c);
  // center stored exactly
  ETF_CHECK(c[0] == 10.0 && c[1] == -4.0);

  // W^T W = Sigma^-1 for the renderer's whitening.
  double w[4];
  tf->GetWhitening(0, w);
  Eigen::Matrix2d wm;
  wm << w[0], w[1], w[2], w[3];
  // whitening W^T W = Sigma^-1
  ETF_CHECK_NEAR(MaxAbsDifference(wm.transpose() * wm, expected.inverse()), 0.0, 1e-12);
}

void TestTranslate()
{
  vtkNew<ETF> tf;
  const double center[2] = { 0.1, 0.7 };
  tf->AddFunctionFromRadii(center, 2.0, 0.5, 10.0, 0.5, Red);
  const Eigen::Matrix2d before = CovarianceOf(tf, 0);
  const double dx = 0.21, dy = -0.15;
  tf->Translate(0, dx, dy);
  double c[2];
  tf->GetCenter(0, c);
  // Translate moves the center exactly
  ETF_CHECK(c[0] == 0.1 + dx && c[1] == 0.7 + dy);
  // Translate keeps the covariance
  ETF_CHECK(CovarianceOf(tf, 0) == before);
  tf->SetCenter(0, -3.0, 8.5);
  tf->GetCenter(0, c);
  // SetCenter
  ETF_CHECK(c[0] == -3.0 && c[1] == 8.5);
}

void TestRotate()
{
  vtkNew<ETF> tf;
  const double center[2] = { 1.0, 2.0 };
  tf->AddFunctionFromRadii(center, 3.0, 1.0, 20.0, 0.5, Red);
  const Eigen::Matrix2d original = CovarianceOf(tf, 0);
  const double scale = original.cwiseAbs().maxCoeff();

  tf->Rotate(0, 360.0);
  // rotation by 360 degrees is the identity
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), original) / scale, 0.0, 1e-12);
  for (int i = 0; i < 10; ++i)
  {
    tf->Rotate(0, 36.0);
  }
  // ten rotations by 36 degrees are the identity
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), original) / scale, 0.0, 1e-12);

  // A quarter turn: R Sigma R^T with R = [0 -1; 1 0] is (s11, -s01, s00).
  tf->SetCovariance(0, std::vector<double>{ original(0, 0), original(0, 1), original(1, 1) }.data());
  tf->Rotate(0, 90.0);
  Eigen::Matrix2d quarter;
  quarter << original(1, 1), -original(0, 1), -original(0, 1), original(0, 0);
  // rotation by 90 degrees swaps the axes
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), quarter) / scale, 0.0, 1e-12);
  // angle after a 90 degree turn (in (-90, 90])
  ETF_CHECK_NEAR(tf->GetAngle(0), 110.0 - 180.0, 1e-9);
  double c[2];
  tf->GetCenter(0, c);
  // rotation is about the center
  ETF_CHECK(c[0] == 1.0 && c[1] == 2.0);
}

void TestScale()
{
  vtkNew<ETF> tf;
  const double center[2] = { 0.0, 0.0 };
  tf->AddFunctionFromRadii(center, 3.0, 1.0, 30.0, 0.5, Red);
  const Eigen::Matrix2d original = CovarianceOf(tf, 0);
  tf->Scale(0, 2.0, 3.0);
  // scaling radii (3, 1) by (2, 3)
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), ReferenceCovariance(6.0, 3.0, Pi / 6.0)), 0.0, 1e-12);
  tf->Scale(0, 0.5, 1.0 / 3.0);
  // scaling then the inverse scaling is the identity
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), original), 0.0, 1e-12);
  tf->Scale(0, 0.38, 0.38);
  // uniform scaling multiplies Sigma by s^2
  ETF_CHECK_NEAR(MaxAbsDifference(CovarianceOf(tf, 0), original * (0.38 * 0.38)), 0.0, 1e-12);
}

void TestSubdivide()
{
  vtkNew<ETF> tf;
  const double center[2] = { 5.0, 1.0 };
  const double theta = 25.0 * Pi / 180.0;
  const double a = 4.0, b = 1.0;
  tf->AddFunctionFromRadii(center, a, b, 25.0, 0.6, Red);
  tf->SetColor(0, 0.2, 0.4, 0.6);
  tf->SetLocked(0, true);
  const double mixtureWeight = 0.3;
  {
    // Give the parent a mixture weight through the component path.
    vtkNew<ETF> other;
    const Eigen::Matrix2d s = ReferenceCovariance(a, b, theta);
    const double cov[3] = { s(0, 0), s(0, 1), s(1, 1) };
    other->AddFunctionFromComponent(mixtureWeight, center, cov);
    // component: peak opacity = weight
    ETF_CHECK(other->GetPeakOpacity(0) == mixtureWeight);
    // component: weight kept
    ETF_CHECK(other->GetWeight(0) == mixtureWeight);
    other->SetPeakOpacity(0, 0.6);
    other->SetColor(0, 0.2, 0.4, 0.6);
    other->SetLocked(0, true);
    tf->CopyFunctions(other);
  }
  const Eigen::Matrix2d parent = CovarianceOf(tf, 0);
  const int second = tf->Subdivide(0);
  // Subdivide gives two ETFs at 0 and 1
  ETF_CHECK(second == 1 && tf->GetNumberOfFunctions() == 2);
  if (tf->GetNumberOfFunctions() != 2)
  {
    return;
  }
  const Eigen::Vector2d major(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d minor(-std::sin(theta), std::cos(theta));
  Eigen::Vector2d c[2];
  for (int j = 0; j < 2; ++j)
  {
    double cj[2], rgb[3];
    tf->GetCenter(j, cj);
    c[j] = Eigen::Vector2d(cj[0], cj[1]);
    tf->GetColor(j, rgb);
    // child keeps the parent's colour
    ETF_CHECK(rgb[0] == 0.2 && rgb[1] == 0.4 && rgb[2] == 0.6);
    // child keeps the parent's peak opacity
    ETF_CHECK(tf->GetPeakOpacity(j) == 0.6);
    // child keeps visible and locked
    ETF_CHECK(tf->GetLocked(j) && tf->GetVisibility(j));
    // child takes half the weight
    ETF_CHECK_NEAR(tf->GetWeight(j), 0.5 * mixtureWeight, 1e-15);
    const Eigen::Matrix2d s = CovarianceOf(tf, j);
    // child keeps the minor variance
    ETF_CHECK_NEAR(minor.dot(s * minor), b * b, 1e-12);
    // child keeps the principal axes
    ETF_CHECK_NEAR(major.dot(s * minor), 0.0, 1e-12);
    // Documented split: major radius halved (the paper's "half radii").
    // child major radius = parent's / 2
    ETF_CHECK_NEAR(major.dot(s * major), 0.25 * a * a, 1e-12);
  }
  const Eigen::Vector2d mean = 0.5 * (c[0] + c[1]);
  // children are symmetric about the parent center
  ETF_CHECK_NEAR((mean - Eigen::Vector2d(center[0], center[1])).norm(), 0.0, 1e-12);
  const Eigen::Vector2d d = c[1] - c[0];
  // children lie on the major axis
  ETF_CHECK_NEAR(std::abs(d.dot(minor)), 0.0, 1e-12);
  // Moment preservation: offset +-(sqrt(3)/2) a, so |d| = sqrt(3) a, and the
  // equal-weight mixture covariance Sigma_child + d d^T / 4 equals the parent's.
  // children are sqrt(3) r0 apart
  ETF_CHECK_NEAR(d.norm(), std::sqrt(3.0) * a, 1e-12);
  const Eigen::Matrix2d moments = CovarianceOf(tf, 0) + 0.25 * d * d.transpose();
  // the two children keep the parent's covariance (moment matching)
  ETF_CHECK_NEAR(MaxAbsDifference(moments, parent), 0.0, 1e-12);
  std::cout << "subdivide: child separation " << d.norm() << " (sqrt(3) r0 = "
            << std::sqrt(3.0) * a << "), |mixture covariance - parent| = "
            << MaxAbsDifference(moments, parent) << "\n";
  // Subdivide undoes to the parent
  ETF_CHECK(tf->Undo() && tf->GetNumberOfFunctions() == 1 && CovarianceOf(tf, 0) == parent);
}

/// One random edit; returns false when it chose nothing applicable.
void RandomEdit(ETF* tf, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int k = tf->GetNumberOfFunctions();
  const int j = k > 0 ? static_cast<int>(rng() % k) : 0;
  const int op = k == 0 ? 0 : static_cast<int>(rng() % 14);
  const double center[2] = { u(rng) * 10.0, u(rng) * 10.0 };
  const double rgb[3] = { unit(rng), unit(rng), unit(rng) };
  switch (op)
  {
    case 0:
      tf->AddFunctionFromRadii(center, 1.0 + unit(rng), 0.2 + unit(rng), 180.0 * u(rng),
        unit(rng), rgb);
      break;
    case 1:
      if (k > 1)
      {
        tf->RemoveFunction(j);
      }
      break;
    case 2:
      tf->Translate(j, u(rng), u(rng));
      break;
    case 3:
      tf->SetCenter(j, center[0], center[1]);
      break;
    case 4:
      tf->Rotate(j, 90.0 * u(rng));
      break;
    case 5:
      tf->Scale(j, 0.8 + 0.4 * unit(rng), 0.8 + 0.4 * unit(rng));
      break;
    case 6:
      if (k < 12)
      {
        tf->Subdivide(j);
      }
      break;
    case 7:
      tf->SetColor(j, rgb[0], rgb[1], rgb[2]);
      break;
    case 8:
      tf->SetPeakOpacity(j, unit(rng));
      break;
    case 9:
      tf->SetVisibility(j, !tf->GetVisibility(j));
      break;
    case 10:
      tf->SetLocked(j, !tf->GetLocked(j));
      break;
    case 11:
      tf->AssignAutomaticColors(1);
      break;
    case 12:
    {
      vtkNew<ETF> other;
      other->AddFunctionFromRadii(center, 2.0, 1.0, 45.0 * u(rng), 0.5, rgb);
      other->AddFunctionFromRadii(rgb, 1.0, 0.5, 0.0, 0.25, rgb);
      if (rng() % 2)
      {
        tf->CopyFunctions(other);
      }
      else
      {
        // The path a JSON reader takes: a whole state as one edit.
        tf->SetState(*other->GetState(), "Replace");
      }
      break;
    }
    default:
    {
      const double s[3] = { 1.0 + unit(rng), 0.3 * u(rng), 1.0 + unit(rng) };
      tf->AddFunctionFromComponent(unit(rng), center, s);
    }
  }
}

void TestUndoRedo()
{
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  // fresh set has no history
  ETF_CHECK(!tf->CanUndo() && !tf->Undo() && !tf->Redo());

  std::mt19937 rng(20260214);
  std::vector<std::vector<double>> states{ Snapshot(tf) };
  int edits = 0;
  // The attempt cap keeps a set whose MTime never moves from looping forever.
  for (int attempt = 0; edits < 200 && attempt < 4000; ++attempt)
  {
    const vtkMTimeType before = tf->GetMTime();
    RandomEdit(tf, rng);
    if (tf->GetMTime() != before)
    {
      states.push_back(Snapshot(tf));
      ++edits;
    }
  }
  // 200 random edits bump the MTime
  ETF_CHECK(edits == 200);
  // random edits raise no error
  ETF_CHECK(errors->GetErrors() == 0);
  // one undo step per edit
  ETF_CHECK(tf->GetNumberOfUndoSteps() == 200);
  for (int i = edits - 1; i >= 0; --i)
  {
    const vtkMTimeType before = tf->GetMTime();
    if (!tf->Undo() || !BitwiseEqual(Snapshot(tf), states[i]) || tf->GetMTime() <= before)
    {
      std::cerr << "undo step " << i << " does not restore the state bitwise\n";
      ETF_CHECK(false);
      return;
    }
  }
  // undo back to the empty set
  ETF_CHECK(!tf->CanUndo() && tf->GetNumberOfFunctions() == 0);
  for (int i = 1; i <= edits; ++i)
  {
    if (!tf->Redo() || !BitwiseEqual(Snapshot(tf), states[i]))
    {
      std::cerr << "redo step " << i << " does not re-apply the state bitwise\n";
      ETF_CHECK(false);
      return;
    }
  }
  // redo exhausted
  ETF_CHECK(!tf->CanRedo());

  // A new edit clears the redo list.
  tf->Undo();
  tf->Undo();
  // redo available after undo
  ETF_CHECK(tf->CanRedo());
  tf->SetPeakOpacity(0, tf->GetPeakOpacity(0) == 0.125 ? 0.25 : 0.125);
  // a new edit clears redo
  ETF_CHECK(!tf->CanRedo());

  // Bounded history.
  tf->ClearHistory();
  // ClearHistory
  ETF_CHECK(!tf->CanUndo() && !tf->CanRedo());
  const int maximum = tf->GetEditHistory()->GetMaximumNumberOfSteps();
  ETF_CHECK(maximum == 256);
  for (int i = 0; i < maximum + 44; ++i)
  {
    tf->SetPeakOpacity(0, (i % 2) ? 0.25 : 0.75);
  }
  // history is bounded
  ETF_CHECK(tf->GetNumberOfUndoSteps() == maximum);
}

void TestMTime()
{
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  const double center[2] = { 0.0, 0.0 };
  vtkMTimeType last = tf->GetMTime();
  auto expectBump = [&](const std::string& what) {
    if (!(tf->GetMTime() > last))
    {
      std::cerr << "MTime does not increase on " << what << "\n";
      ETF_CHECK(false);
    }
    last = tf->GetMTime();
  };
  auto expectSame = [&](const std::string& what) {
    if (tf->GetMTime() != last)
    {
      std::cerr << "MTime changes on " << what << "\n";
      ETF_CHECK(false);
    }
  };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 0.0, 0.5, Red);
  expectBump("add");
  tf->Translate(0, 1.0, 0.0);
  expectBump("translate");
  tf->Rotate(0, 10.0);
  expectBump("rotate");
  tf->Scale(0, 1.5, 1.0);
  expectBump("scale");
  tf->SetColor(0, 0.0, 1.0, 0.0);
  expectBump("colour");
  tf->SetPeakOpacity(0, 0.9);
  expectBump("opacity");
  tf->SetVisibility(0, false);
  expectBump("visibility");
  tf->SetLocked(0, true);
  expectBump("locked");
  tf->Undo();
  expectBump("undo");
  tf->Redo();
  expectBump("redo");

  tf->Translate(0, 0.0, 0.0);
  expectSame("a zero translation");
  tf->SetVisibility(0, false);
  expectSame("setting the same visibility");
  tf->Scale(0, 1.0, 1.0);
  expectSame("unit scaling");
  // no-ops raise no error
  ETF_CHECK(errors->GetErrors() == 0);
  const int undoSteps = tf->GetNumberOfUndoSteps();
  tf->Translate(0, std::nan(""), 0.0);
  expectSame("a rejected translation");
  // a rejected edit reports one error and adds no history
  ETF_CHECK(errors->GetErrors() == 1 && tf->GetNumberOfUndoSteps() == undoSteps);
}

void TestEvaluation()
{
  vtkNew<ETF> tf;
  const double center[2] = { 3.0, -1.0 };
  const double a = 0.4, major = 2.0, minor = 0.5, degrees = 35.0;
  const double theta = degrees * Pi / 180.0;
  tf->AddFunctionFromRadii(center, major, minor, degrees, a, Red);
  // opacity at the center = peak opacity
  ETF_CHECK_NEAR(tf->EvaluateOpacity(center), a, 1e-14);
  const double alongMajor[2] = { center[0] + major * std::cos(theta),
    center[1] + major * std::sin(theta) };
  const double alongMinor[2] = { center[0] - minor * std::sin(theta),
    center[1] + minor * std::cos(theta) };
  const double oneSigma = 1.0 - std::pow(1.0 - a, std::exp(-0.5));
  // opacity at 1 sigma (major)
  ETF_CHECK_NEAR(tf->EvaluateOpacity(alongMajor), oneSigma, 1e-14);
  // opacity at 1 sigma (minor)
  ETF_CHECK_NEAR(tf->EvaluateOpacity(alongMinor), oneSigma, 1e-14);
  // extinction at 1 sigma
  ETF_CHECK_NEAR(tf->EvaluateExtinction(alongMajor), -std::log(1.0 - a) * std::exp(-0.5), 1e-14);
  const double twoSigma[2] = { center[0] + 2.0 * major * std::cos(theta),
    center[1] + 2.0 * major * std::sin(theta) };
  // opacity at 2 sigma
  ETF_CHECK_NEAR(tf->EvaluateOpacity(twoSigma), 1.0 - std::pow(1.0 - a, std::exp(-2.0)), 1e-14);

  tf->SetVisibility(0, false);
  // an invisible ETF contributes nothing
  ETF_CHECK(tf->EvaluateOpacity(center) == 0.0);
  tf->SetVisibility(0, true);
  tf->SetPeakOpacity(0, 1.0);
  const double opaque = tf->EvaluateExtinction(center);
  // an opaque ETF has a finite extinction
  ETF_CHECK(std::isfinite(opaque));
  // opacity 1 is clamped to 1 - 1e-6
  ETF_CHECK_NEAR(opaque, -std::log(1e-6), 1e-9);

  // Two overlapping ETFs: extinction-weighted mean colour, summed extinction.
  vtkNew<ETF> two;
  const double c1[2] = { 0.0, 0.0 }, c2[2] = { 1.0, 0.5 };
  const double a1 = 0.3, a2 = 0.7;
  two->AddFunctionFromRadii(c1, 1.5, 0.7, 20.0, a1, Red);
  two->AddFunctionFromRadii(c2, 1.0, 0.8, -40.0, a2, Blue);
  const Eigen::Vector2d x(0.4, 0.1);
  const double tau1 = ReferenceExtinction(
    a1, Eigen::Vector2d(c1[0], c1[1]), ReferenceCovariance(1.5, 0.7, 20.0 * Pi / 180.0), x);
  const double tau2 = ReferenceExtinction(
    a2, Eigen::Vector2d(c2[0], c2[1]), ReferenceCovariance(1.0, 0.8, -40.0 * Pi / 180.0), x);
  double rgb[3];
  two->EvaluateColor(x.data(), rgb);
  // mixed colour, red
  ETF_CHECK_NEAR(rgb[0], tau1 / (tau1 + tau2), 1e-13);
  // mixed colour, green
  ETF_CHECK_NEAR(rgb[1], 0.0, 0.0);
  // mixed colour, blue
  ETF_CHECK_NEAR(rgb[2], tau2 / (tau1 + tau2), 1e-13);
  // opacity of two ETFs
  ETF_CHECK_NEAR(two->EvaluateOpacity(x.data()), 1.0 - std::exp(-(tau1 + tau2)), 1e-14);
  std::cout << "evaluation: tau1 " << tau1 << ", tau2 " << tau2 << ", red share " << rgb[0] << "\n";
}

/// Issue 8 item 8: acceptance of a thin ETF must not depend on its orientation,
/// and a rotation of an accepted one must succeed.
void TestThinOrientation()
{
  const double limit = vtkETFFunctionState::GetMaximumConditionNumber();
  ETF_CHECK(limit == 1e12);
  const double center[2] = { 0.0, 0.0 };
  // Radius ratios on both sides of the limit (1e6), each 0.1% or more away
  // from it: rounding moves the condition number by ~1e-4 there.
  const double ratios[] = { 10.0, 1e3, 1e5, 0.9995e6, 1.0005e6, 1e7, 1e8 };
  const double angles[] = { 0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 170.0 };
  for (const double ratio : ratios)
  {
    const bool expected = ratio * ratio <= limit;
    const double major = 1e4, minor = major / ratio; // the (1e4, 1e-4) is ratio 1e8
    for (const double degrees : angles)
    {
      const int failures = etf_test::FailureCount();
      vtkNew<ETF> tf;
      vtkNew<etf_test::MessageObserver> errors;
      errors->Observe(tf);
      // Given as radii, and as the covariance computed here (Eigen, long-hand).
      const bool fromRadii = tf->AddFunctionFromRadii(center, major, minor, degrees, 0.5, Red) == 0;
      const Eigen::Matrix2d sigma = ReferenceCovariance(major, minor, degrees * Pi / 180.0);
      const double covariance[3] = { sigma(0, 0), sigma(0, 1), sigma(1, 1) };
      vtkNew<ETF> other;
      errors->Observe(other);
      const bool fromCovariance = other->AddFunction(center, covariance, 0.5, Red) == 0;
      ETF_CHECK(fromRadii == expected);
      ETF_CHECK(fromCovariance == expected);
      ETF_CHECK(errors->GetErrors() == (expected ? 0 : 2));
      if (expected && fromRadii && fromCovariance)
      {
        for (ETF* set : { tf.GetPointer(), other.GetPointer() })
        {
          const vtkMTimeType before = set->GetMTime();
          set->Rotate(0, 45.0);
          ETF_CHECK(set->GetMTime() > before);
          double radii[2];
          set->GetRadii(0, radii);
          ETF_CHECK_NEAR(radii[0] / major, 1.0, 1e-9);
          // The minor radius is known to ~(ratio^2 * 1e-16) of itself.
          ETF_CHECK_NEAR(radii[1] / minor, 1.0, std::max(1e-9, 2e-3 * ratio * ratio / limit));
        }
        ETF_CHECK(errors->GetErrors() == 0);
      }
      if (etf_test::FailureCount() != failures)
      {
        std::cerr << "  in case: radius ratio " << ratio << " at " << degrees << " degrees\n";
      }
    }
  }

  // An ETF right at the limit survives any number of rotations.
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  ETF_CHECK(tf->AddFunctionFromRadii(center, 1.0, 1.0 / std::sqrt(limit), 0.0, 0.5, Red) == 0);
  for (int step = 0; step < 360; ++step)
  {
    tf->Rotate(0, 1.0 + 0.37 * step);
  }
  tf->Scale(0, 3.0, 3.0);
  ETF_CHECK(errors->GetErrors() == 0);
  ETF_CHECK(tf->GetNumberOfUndoSteps() == tf->GetEditHistory()->GetMaximumNumberOfSteps());
  // The ETF (radii 1e4, 1e-4) is refused at 0 and at 45 degrees alike.
  ETF_CHECK(tf->AddFunctionFromRadii(center, 1e4, 1e-4, 0.0, 0.5, Red) == -1);
  ETF_CHECK(tf->AddFunctionFromRadii(center, 1e4, 1e-4, 45.0, 0.5, Red) == -1);
  ETF_CHECK(errors->GetErrors() == 2 && errors->LastContains("1e+12"));
  std::cout << "thin ETFs: acceptance is the same at every angle for radius ratios 10 .. 1e8\n";
}

/// Issue 8 item 9: evaluation at a non-finite feature point is defined (0),
/// far points and tiny covariances give no NaN.
void TestNonFiniteEvaluation()
{
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  const double center[2] = { 1.0, 2.0 };
  tf->AddFunctionFromRadii(center, 2.0, 0.5, 30.0, 0.7, Red);
  tf->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.4, Blue);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double points[][2] = { { nan, 2.0 }, { 1.0, nan }, { nan, nan }, { inf, 2.0 },
    { 1.0, -inf }, { -inf, inf } };
  for (const auto& x : points)
  {
    double rgb[3] = { 9.0, 9.0, 9.0 };
    tf->EvaluateColor(x, rgb);
    ETF_CHECK(tf->EvaluateOpacity(x) == 0.0);
    ETF_CHECK(tf->EvaluateExtinction(x) == 0.0);
    ETF_CHECK(rgb[0] == 0.0 && rgb[1] == 0.0 && rgb[2] == 0.0);
  }
  // d = x - mu overflows to inf; the old (c2 dx^2 - 2 c1 dx dy + c0 dy^2) / det gave NaN.
  vtkNew<ETF> far;
  const double edge[2] = { -1e308, 1e308 };
  far->AddFunctionFromRadii(edge, 3.0, 1.0, 30.0, 0.5, Red);
  const double opposite[2] = { 1e308, -1e308 };
  ETF_CHECK(far->EvaluateOpacity(opposite) == 0.0);
  const double nearby[2] = { 1e300, 1e300 };
  ETF_CHECK(far->EvaluateOpacity(nearby) == 0.0);
  // A covariance of 1e-170 (det 1e-340 underflows: the old test refused it).
  vtkNew<ETF> tiny;
  errors->Observe(tiny);
  const double small[3] = { 4e-170, 1e-170, 1e-170 };
  const double origin[2] = { 0.0, 0.0 };
  ETF_CHECK(tiny->AddFunction(origin, small, 0.5, Red) == 0);
  ETF_CHECK_NEAR(tiny->EvaluateOpacity(origin), 0.5, 1e-15);
  // dx = 1e-85 along the first axis: Mahalanobis^2 = dx^2 Sigma11 / det
  // = 1e-170 * 1e-170 / 3e-340 = 1/3 (worked out by hand: 3e-340 is no double).
  const double x[2] = { 1e-85, 0.0 };
  const double expected = 1.0 - std::pow(0.5, std::exp(-0.5 / 3.0));
  ETF_CHECK_NEAR(tiny->EvaluateOpacity(x), expected, 1e-14);
  ETF_CHECK(errors->GetErrors() == 0);
}

void TestBadInput()
{
  vtkNew<ETF> tf;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(tf);
  const double center[2] = { 1.0, 1.0 };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 15.0, 0.5, Red);
  const std::vector<double> reference = Snapshot(tf);
  const vtkMTimeType mtime = tf->GetMTime();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double notPD[3] = { 1.0, 2.0, 1.0 };
  const double negative[3] = { -1.0, 0.0, 1.0 };
  const double nanCov[3] = { 1.0, nan, 1.0 };
  const double nanCenter[2] = { nan, 0.0 };
  const double badColor[3] = { 0.5, 1.5, 0.0 };
  const double good[3] = { 1.0, 0.0, 1.0 };

  struct Case
  {
    const char* Name;
    std::function<void()> Run;
  };
  const std::vector<Case> cases = {
    { "Translate index 1", [&] { tf->Translate(1, 1.0, 1.0); } },
    { "Translate index -1", [&] { tf->Translate(-1, 1.0, 1.0); } },
    { "Translate NaN", [&] { tf->Translate(0, nan, 1.0); } },
    { "Translate inf", [&] { tf->Translate(0, inf, 1.0); } },
    { "SetCenter NaN", [&] { tf->SetCenter(0, 0.0, nan); } },
    { "SetCovariance not PD", [&] { tf->SetCovariance(0, notPD); } },
    { "SetCovariance negative", [&] { tf->SetCovariance(0, negative); } },
    { "SetCovariance NaN", [&] { tf->SetCovariance(0, nanCov); } },
    { "Rotate NaN", [&] { tf->Rotate(0, nan); } },
    { "Rotate index 5", [&] { tf->Rotate(5, 10.0); } },
    { "Scale zero", [&] { tf->Scale(0, 0.0, 1.0); } },
    { "Scale negative", [&] { tf->Scale(0, 1.0, -2.0); } },
    { "Scale NaN", [&] { tf->Scale(0, nan, 1.0); } },
    { "Subdivide index 3", [&] { tf->Subdivide(3); } },
    { "SetColor out of range", [&] { tf->SetColor(0, 0.5, 1.5, 0.0); } },
    { "SetColor NaN", [&] { tf->SetColor(0, nan, 0.5, 0.0); } },
    { "SetPeakOpacity NaN", [&] { tf->SetPeakOpacity(0, nan); } },
    { "SetVisibility index 1", [&] { tf->SetVisibility(1, false); } },
    { "SetLocked index 1", [&] { tf->SetLocked(1, true); } },
    { "RemoveFunction index 1", [&] { tf->RemoveFunction(1); } },
    { "AddFunction not PD", [&] { tf->AddFunction(center, notPD, 0.5, Red); } },
    { "AddFunction NaN center", [&] { tf->AddFunction(nanCenter, good, 0.5, Red); } },
    { "AddFunction NaN opacity", [&] { tf->AddFunction(center, good, nan, Red); } },
    { "AddFunction bad colour", [&] { tf->AddFunction(center, good, 0.5, badColor); } },
    { "AddFunctionFromRadii zero radius",
      [&] { tf->AddFunctionFromRadii(center, 0.0, 1.0, 0.0, 0.5, Red); } },
    { "AddFunctionFromRadii NaN angle",
      [&] { tf->AddFunctionFromRadii(center, 1.0, 1.0, nan, 0.5, Red); } },
    { "AddFunctionFromComponent negative weight",
      [&] { tf->AddFunctionFromComponent(-0.1, center, good); } },
    { "AddFunctionFromComponent not PD", [&] { tf->AddFunctionFromComponent(0.2, center, notPD); } },
    { "AssignAutomaticColors m too large", [&] { tf->AssignAutomaticColors(5); } },
    { "CopyFunctions null", [&] { tf->CopyFunctions(nullptr); } },
    { "SetFromMixture 3D", [&] {
       etf::GaussianMixture mixture(3);
       etf::GaussianComponent component;
       component.Mean = Eigen::Vector3d::Zero();
       component.Covariance = Eigen::Matrix3d::Identity();
       mixture.Add(component);
       tf->SetFromMixture(mixture);
     } },
    { "SetFromMixture singular", [&] {
       etf::GaussianMixture mixture(2);
       etf::GaussianComponent component;
       component.Mean = Eigen::Vector2d::Zero();
       component.Covariance = Eigen::Matrix2d::Zero();
       mixture.Add(component);
       tf->SetFromMixture(mixture);
     } },
  };
  for (const Case& c : cases)
  {
    const int before = errors->GetErrors();
    c.Run();
    const int failures = etf_test::FailureCount();
    // Exactly one error; set, MTime and history unchanged.
    ETF_CHECK(errors->GetErrors() == before + 1);
    ETF_CHECK(BitwiseEqual(Snapshot(tf), reference));
    ETF_CHECK(tf->GetMTime() == mtime);
    ETF_CHECK(tf->GetNumberOfUndoSteps() == 1);
    if (etf_test::FailureCount() != failures)
    {
      std::cerr << "  in case: " << c.Name << "\n";
    }
  }

  // Getters out of range: an error and zeros.
  int before = errors->GetErrors();
  double c[2] = { 7.0, 7.0 };
  tf->GetCenter(2, c);
  // GetCenter out of range
  ETF_CHECK(errors->GetErrors() == before + 1 && c[0] == 0.0 && c[1] == 0.0);
  before = errors->GetErrors();
  // GetPeakOpacity out of range
  ETF_CHECK(tf->GetPeakOpacity(-1) == 0.0 && errors->GetErrors() == before + 1);

  // Opacity outside [0, 1] is clamped, not an error.
  before = errors->GetErrors();
  tf->SetPeakOpacity(0, 1.5);
  // opacity 1.5 clamps to 1
  ETF_CHECK(tf->GetPeakOpacity(0) == 1.0);
  tf->SetPeakOpacity(0, -0.2);
  // opacity -0.2 clamps to 0
  ETF_CHECK(tf->GetPeakOpacity(0) == 0.0);
  // clamping is not an error
  ETF_CHECK(errors->GetErrors() == before);
  // Redo with nothing to redo returns false
  ETF_CHECK(!tf->Redo());
  // empty redo is not an error
  ETF_CHECK(errors->GetErrors() == before);
}

void TestColorsAndMixture()
{
  vtkNew<ETF> tf;
  const double center[2] = { 0.0, 0.0 };
  for (int j = 0; j < 4; ++j)
  {
    tf->AddFunctionFromRadii(center, 1.0 + j, 1.0, 0.0, 0.5, Red);
  }
  tf->AssignAutomaticColors(1);
  for (int j = 0; j < 4; ++j)
  {
    const std::array<double, 3> expected = etf::AutomaticColor(j, 4, 1);
    double rgb[3];
    tf->GetColor(j, rgb);
    // AssignAutomaticColors uses the automatic colour of j.
    ETF_CHECK(rgb[0] == expected[0] && rgb[1] == expected[1] && rgb[2] == expected[2]);
  }

  etf::GaussianMixture mixture(2);
  for (int j = 0; j < 3; ++j)
  {
    etf::GaussianComponent component;
    component.Weight = 0.2 + 0.1 * j;
    component.Mean = Eigen::Vector2d(j, 2.0 * j);
    component.Covariance = ReferenceCovariance(1.0 + j, 0.5, 0.3 * j);
    component.Locked = (j == 1);
    mixture.Add(component);
  }
  tf->SetFromMixture(mixture);
  // SetFromMixture replaces all ETFs
  ETF_CHECK(tf->GetNumberOfFunctions() == 3);
  for (int j = 0; j < 3 && tf->GetNumberOfFunctions() == 3; ++j)
  {
    // mixture: opacity = weight
    ETF_CHECK(tf->GetPeakOpacity(j) == mixture[j].Weight);
    // mixture: locked kept
    ETF_CHECK(tf->GetLocked(j) == (j == 1));
  }
  const etf::GaussianMixture back = tf->ToMixture();
  // ToMixture size
  ETF_CHECK(back.GetDimension() == 2 && back.Size() == 3);
  for (std::size_t j = 0; j < back.Size() && j < 3; ++j)
  {
    // ToMixture weight, mean, locked
    ETF_CHECK(back[j].Weight == mixture[j].Weight && back[j].Mean == mixture[j].Mean && back[j].Locked == mixture[j].Locked);
    // ToMixture covariance
    ETF_CHECK_NEAR(MaxAbsDifference(back[j].Covariance, mixture[j].Covariance), 0.0, 1e-15);
  }
  tf->Undo();
  // SetFromMixture is one undo step
  ETF_CHECK(tf->GetNumberOfFunctions() == 4);
}

void TestPrintSelf()
{
  vtkNew<ETF> tf;
  const double center[2] = { 0.125, 0.5 };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 0.0, 0.75, Red);
  tf->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.25, Blue);
  tf->GetFeatureSpace()->SetAxisLabel(1, "gradient magnitude");
  std::ostringstream os;
  tf->Print(os);
  const std::string text = os.str();
  for (const char* expected : { "Function 0", "Function 1", "Center: (0.125, 0.5)",
         "PeakOpacity: 0.75", "PeakOpacity: 0.25", "Color: (0, 0, 1)", "Locked: Off",
         "x gradient magnitude", "NumberOfFunctions: 2", "UndoSteps: 2" })
  {
    if (text.find(expected) == std::string::npos)
    {
      std::cerr << "PrintSelf does not show " << expected << "\n";
      ETF_CHECK(false);
    }
  }
}
} // namespace

int TestEllipsoidalGaussianTransferFunction(int, char*[])
{
  TestAddFromRadii();
  TestTranslate();
  TestRotate();
  TestScale();
  TestSubdivide();
  TestUndoRedo();
  TestMTime();
  TestEvaluation();
  TestThinOrientation();
  TestNonFiniteEvaluation();
  TestBadInput();
  TestColorsAndMixture();
  TestPrintSelf();
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestEllipsoidalGaussianTransferFunction(argc, argv);
}
