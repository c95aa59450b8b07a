// Edits, undo/redo, MTime, evaluation and bad input of vtkEllipsoidalGaussianTransferFunction.
// Expected numbers are computed here from the textbook formulas (Eigen for the
// linear algebra), not taken from the class.
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkCommand.h"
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
int Failures = 0;

void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    ++Failures;
    std::cerr << "FAILED: " << what << "\n";
  }
}

void CheckNear(double actual, double expected, double tolerance, const std::string& what)
{
  if (!(std::abs(actual - expected) <= tolerance))
  {
    ++Failures;
    std::cerr.precision(17);
    std::cerr << "FAILED: " << what << ": got " << actual << ", expected " << expected
              << " (tolerance " << tolerance << ")\n";
  }
}

/// Counts ErrorEvents; with it attached nothing is printed (so no "ERROR:" in the log).
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long event, void*) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Count;
    }
  }
  int Count = 0;
};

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
  Check(index == 0 && tf->GetNumberOfFunctions() == 1, "AddFunctionFromRadii returns index 0");
  const Eigen::Matrix2d expected = ReferenceCovariance(3.0, 1.0, Pi / 6.0);
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), expected), 0.0, 1e-12,
    "covariance from radii (3, 1) at 30 degrees");
  double radii[2];
  tf->GetRadii(0, radii);
  CheckNear(radii[0], 3.0, 1e-12, "major radius");
  CheckNear(radii[1], 1.0, 1e-12, "minor radius");
  CheckNear(tf->GetAngle(0), 30.0, 1e-10, "angle in degrees");
  double c[2];
  tf->GetCenter(0, c);
  Check(c[0] == 10.0 && c[1] == -4.0, "center stored exactly");

  // W^T W = Sigma^-1 for the renderer's whitening.
  double w[4];
  tf->GetWhitening(0, w);
  Eigen::Matrix2d wm;
  wm << w[0], w[1], w[2], w[3];
  CheckNear(MaxAbsDifference(wm.transpose() * wm, expected.inverse()), 0.0, 1e-12,
    "whitening W^T W = Sigma^-1");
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
  Check(c[0] == 0.1 + dx && c[1] == 0.7 + dy, "Translate moves the center exactly");
  Check(CovarianceOf(tf, 0) == before, "Translate keeps the covariance");
  tf->SetCenter(0, -3.0, 8.5);
  tf->GetCenter(0, c);
  Check(c[0] == -3.0 && c[1] == 8.5, "SetCenter");
}

void TestRotate()
{
  vtkNew<ETF> tf;
  const double center[2] = { 1.0, 2.0 };
  tf->AddFunctionFromRadii(center, 3.0, 1.0, 20.0, 0.5, Red);
  const Eigen::Matrix2d original = CovarianceOf(tf, 0);
  const double scale = original.cwiseAbs().maxCoeff();

  tf->Rotate(0, 360.0);
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), original) / scale, 0.0, 1e-12,
    "rotation by 360 degrees is the identity");
  for (int i = 0; i < 10; ++i)
  {
    tf->Rotate(0, 36.0);
  }
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), original) / scale, 0.0, 1e-12,
    "ten rotations by 36 degrees are the identity");

  // A quarter turn: R Sigma R^T with R = [0 -1; 1 0] is (s11, -s01, s00).
  tf->SetCovariance(0, std::vector<double>{ original(0, 0), original(0, 1), original(1, 1) }.data());
  tf->Rotate(0, 90.0);
  Eigen::Matrix2d quarter;
  quarter << original(1, 1), -original(0, 1), -original(0, 1), original(0, 0);
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), quarter) / scale, 0.0, 1e-12,
    "rotation by 90 degrees swaps the axes");
  CheckNear(tf->GetAngle(0), 110.0 - 180.0, 1e-9, "angle after a 90 degree turn (in (-90, 90])");
  double c[2];
  tf->GetCenter(0, c);
  Check(c[0] == 1.0 && c[1] == 2.0, "rotation is about the center");
}

void TestScale()
{
  vtkNew<ETF> tf;
  const double center[2] = { 0.0, 0.0 };
  tf->AddFunctionFromRadii(center, 3.0, 1.0, 30.0, 0.5, Red);
  const Eigen::Matrix2d original = CovarianceOf(tf, 0);
  tf->Scale(0, 2.0, 3.0);
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), ReferenceCovariance(6.0, 3.0, Pi / 6.0)), 0.0,
    1e-12, "scaling radii (3, 1) by (2, 3)");
  tf->Scale(0, 0.5, 1.0 / 3.0);
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), original), 0.0, 1e-12,
    "scaling then the inverse scaling is the identity");
  tf->Scale(0, 0.38, 0.38);
  CheckNear(MaxAbsDifference(CovarianceOf(tf, 0), original * (0.38 * 0.38)), 0.0, 1e-12,
    "uniform scaling multiplies Sigma by s^2");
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
    Check(other->GetPeakOpacity(0) == mixtureWeight, "component: peak opacity = weight");
    Check(other->GetWeight(0) == mixtureWeight, "component: weight kept");
    other->SetPeakOpacity(0, 0.6);
    other->SetColor(0, 0.2, 0.4, 0.6);
    other->SetLocked(0, true);
    tf->CopyFunctions(other);
  }
  const Eigen::Matrix2d parent = CovarianceOf(tf, 0);
  const int second = tf->Subdivide(0);
  Check(second == 1 && tf->GetNumberOfFunctions() == 2, "Subdivide gives two ETFs at 0 and 1");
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
    Check(rgb[0] == 0.2 && rgb[1] == 0.4 && rgb[2] == 0.6, "child keeps the parent's colour");
    Check(tf->GetPeakOpacity(j) == 0.6, "child keeps the parent's peak opacity");
    Check(tf->GetLocked(j) && tf->GetVisibility(j), "child keeps visible and locked");
    CheckNear(tf->GetWeight(j), 0.5 * mixtureWeight, 1e-15, "child takes half the weight");
    const Eigen::Matrix2d s = CovarianceOf(tf, j);
    CheckNear(minor.dot(s * minor), b * b, 1e-12, "child keeps the minor variance");
    CheckNear(major.dot(s * minor), 0.0, 1e-12, "child keeps the principal axes");
    // Documented split: major radius halved (the paper's "half radii").
    CheckNear(major.dot(s * major), 0.25 * a * a, 1e-12, "child major radius = parent's / 2");
  }
  const Eigen::Vector2d mean = 0.5 * (c[0] + c[1]);
  CheckNear((mean - Eigen::Vector2d(center[0], center[1])).norm(), 0.0, 1e-12,
    "children are symmetric about the parent center");
  const Eigen::Vector2d d = c[1] - c[0];
  CheckNear(std::abs(d.dot(minor)), 0.0, 1e-12, "children lie on the major axis");
  // Moment preservation: offset +-(sqrt(3)/2) a, so |d| = sqrt(3) a, and the
  // equal-weight mixture covariance Sigma_child + d d^T / 4 equals the parent's.
  CheckNear(d.norm(), std::sqrt(3.0) * a, 1e-12, "children are sqrt(3) r0 apart");
  const Eigen::Matrix2d moments = CovarianceOf(tf, 0) + 0.25 * d * d.transpose();
  CheckNear(MaxAbsDifference(moments, parent), 0.0, 1e-12,
    "the two children keep the parent's covariance (moment matching)");
  std::cout << "subdivide: child separation " << d.norm() << " (sqrt(3) r0 = "
            << std::sqrt(3.0) * a << "), |mixture covariance - parent| = "
            << MaxAbsDifference(moments, parent) << "\n";
  Check(tf->Undo() && tf->GetNumberOfFunctions() == 1 && CovarianceOf(tf, 0) == parent,
    "Subdivide undoes to the parent");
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
        tf->FromJSON(other->ToJSON());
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
  vtkNew<ErrorCounter> errors;
  tf->AddObserver(vtkCommand::ErrorEvent, errors);
  Check(!tf->CanUndo() && !tf->Undo() && !tf->Redo(), "fresh set has no history");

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
  Check(edits == 200, "200 random edits bump the MTime");
  Check(errors->Count == 0, "random edits raise no error");
  Check(tf->GetNumberOfUndoSteps() == 200, "one undo step per edit");
  for (int i = edits - 1; i >= 0; --i)
  {
    const vtkMTimeType before = tf->GetMTime();
    if (!tf->Undo() || !BitwiseEqual(Snapshot(tf), states[i]) || tf->GetMTime() <= before)
    {
      Check(false, "undo step " + std::to_string(i) + " restores the state bitwise");
      return;
    }
  }
  Check(!tf->CanUndo() && tf->GetNumberOfFunctions() == 0, "undo back to the empty set");
  for (int i = 1; i <= edits; ++i)
  {
    if (!tf->Redo() || !BitwiseEqual(Snapshot(tf), states[i]))
    {
      Check(false, "redo step " + std::to_string(i) + " re-applies the state bitwise");
      return;
    }
  }
  Check(!tf->CanRedo(), "redo exhausted");

  // A new edit clears the redo list.
  tf->Undo();
  tf->Undo();
  Check(tf->CanRedo(), "redo available after undo");
  tf->SetPeakOpacity(0, tf->GetPeakOpacity(0) == 0.125 ? 0.25 : 0.125);
  Check(!tf->CanRedo(), "a new edit clears redo");

  // Bounded history.
  tf->ClearHistory();
  Check(!tf->CanUndo() && !tf->CanRedo(), "ClearHistory");
  for (int i = 0; i < ETF::GetMaximumHistory() + 44; ++i)
  {
    tf->SetPeakOpacity(0, (i % 2) ? 0.25 : 0.75);
  }
  Check(tf->GetNumberOfUndoSteps() == ETF::GetMaximumHistory(), "history is bounded");
}

void TestMTime()
{
  vtkNew<ETF> tf;
  vtkNew<ErrorCounter> errors;
  tf->AddObserver(vtkCommand::ErrorEvent, errors);
  const double center[2] = { 0.0, 0.0 };
  vtkMTimeType last = tf->GetMTime();
  auto expectBump = [&](const std::string& what) {
    Check(tf->GetMTime() > last, "MTime increases on " + what);
    last = tf->GetMTime();
  };
  auto expectSame = [&](const std::string& what) {
    Check(tf->GetMTime() == last, "MTime unchanged on " + what);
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
  Check(errors->Count == 0, "no-ops raise no error");
  const int undoSteps = tf->GetNumberOfUndoSteps();
  tf->Translate(0, std::nan(""), 0.0);
  expectSame("a rejected translation");
  Check(errors->Count == 1 && tf->GetNumberOfUndoSteps() == undoSteps,
    "a rejected edit reports one error and adds no history");
}

void TestEvaluation()
{
  vtkNew<ETF> tf;
  const double center[2] = { 3.0, -1.0 };
  const double a = 0.4, major = 2.0, minor = 0.5, degrees = 35.0;
  const double theta = degrees * Pi / 180.0;
  tf->AddFunctionFromRadii(center, major, minor, degrees, a, Red);
  CheckNear(tf->EvaluateOpacity(center), a, 1e-14, "opacity at the center = peak opacity");
  const double alongMajor[2] = { center[0] + major * std::cos(theta),
    center[1] + major * std::sin(theta) };
  const double alongMinor[2] = { center[0] - minor * std::sin(theta),
    center[1] + minor * std::cos(theta) };
  const double oneSigma = 1.0 - std::pow(1.0 - a, std::exp(-0.5));
  CheckNear(tf->EvaluateOpacity(alongMajor), oneSigma, 1e-14, "opacity at 1 sigma (major)");
  CheckNear(tf->EvaluateOpacity(alongMinor), oneSigma, 1e-14, "opacity at 1 sigma (minor)");
  CheckNear(tf->EvaluateExtinction(alongMajor), -std::log(1.0 - a) * std::exp(-0.5), 1e-14,
    "extinction at 1 sigma");
  const double twoSigma[2] = { center[0] + 2.0 * major * std::cos(theta),
    center[1] + 2.0 * major * std::sin(theta) };
  CheckNear(tf->EvaluateOpacity(twoSigma), 1.0 - std::pow(1.0 - a, std::exp(-2.0)), 1e-14,
    "opacity at 2 sigma");

  tf->SetVisibility(0, false);
  Check(tf->EvaluateOpacity(center) == 0.0, "an invisible ETF contributes nothing");
  tf->SetVisibility(0, true);
  tf->SetPeakOpacity(0, 1.0);
  const double opaque = tf->EvaluateExtinction(center);
  Check(std::isfinite(opaque), "an opaque ETF has a finite extinction");
  CheckNear(opaque, -std::log(1e-6), 1e-9, "opacity 1 is clamped to 1 - 1e-6");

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
  CheckNear(rgb[0], tau1 / (tau1 + tau2), 1e-13, "mixed colour, red");
  CheckNear(rgb[1], 0.0, 0.0, "mixed colour, green");
  CheckNear(rgb[2], tau2 / (tau1 + tau2), 1e-13, "mixed colour, blue");
  CheckNear(two->EvaluateOpacity(x.data()), 1.0 - std::exp(-(tau1 + tau2)), 1e-14,
    "opacity of two ETFs");
  std::cout << "evaluation: tau1 " << tau1 << ", tau2 " << tau2 << ", red share " << rgb[0] << "\n";
}

void TestBadInput()
{
  vtkNew<ETF> tf;
  vtkNew<ErrorCounter> errors;
  tf->AddObserver(vtkCommand::ErrorEvent, errors);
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
    const int before = errors->Count;
    c.Run();
    Check(errors->Count == before + 1, std::string(c.Name) + ": exactly one error");
    Check(BitwiseEqual(Snapshot(tf), reference), std::string(c.Name) + ": set unchanged");
    Check(tf->GetMTime() == mtime, std::string(c.Name) + ": MTime unchanged");
    Check(tf->GetNumberOfUndoSteps() == 1, std::string(c.Name) + ": no history entry");
  }

  // Getters out of range: an error and zeros.
  int before = errors->Count;
  double c[2] = { 7.0, 7.0 };
  tf->GetCenter(2, c);
  Check(errors->Count == before + 1 && c[0] == 0.0 && c[1] == 0.0, "GetCenter out of range");
  before = errors->Count;
  Check(tf->GetPeakOpacity(-1) == 0.0 && errors->Count == before + 1, "GetPeakOpacity out of range");

  // Opacity outside [0, 1] is clamped, not an error.
  before = errors->Count;
  tf->SetPeakOpacity(0, 1.5);
  Check(tf->GetPeakOpacity(0) == 1.0, "opacity 1.5 clamps to 1");
  tf->SetPeakOpacity(0, -0.2);
  Check(tf->GetPeakOpacity(0) == 0.0, "opacity -0.2 clamps to 0");
  Check(errors->Count == before, "clamping is not an error");
  Check(!tf->Redo(), "Redo with nothing to redo returns false");
  Check(errors->Count == before, "empty redo is not an error");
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
    Check(rgb[0] == expected[0] && rgb[1] == expected[1] && rgb[2] == expected[2],
      "AssignAutomaticColors uses the automatic colour of " + std::to_string(j));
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
  Check(tf->GetNumberOfFunctions() == 3, "SetFromMixture replaces all ETFs");
  for (int j = 0; j < 3 && tf->GetNumberOfFunctions() == 3; ++j)
  {
    Check(tf->GetPeakOpacity(j) == mixture[j].Weight, "mixture: opacity = weight");
    Check(tf->GetLocked(j) == (j == 1), "mixture: locked kept");
  }
  const etf::GaussianMixture back = tf->ToMixture();
  Check(back.GetDimension() == 2 && back.Size() == 3, "ToMixture size");
  for (std::size_t j = 0; j < back.Size() && j < 3; ++j)
  {
    Check(back[j].Weight == mixture[j].Weight && back[j].Mean == mixture[j].Mean &&
        back[j].Locked == mixture[j].Locked,
      "ToMixture weight, mean, locked");
    CheckNear(MaxAbsDifference(back[j].Covariance, mixture[j].Covariance), 0.0, 1e-15,
      "ToMixture covariance");
  }
  tf->Undo();
  Check(tf->GetNumberOfFunctions() == 4, "SetFromMixture is one undo step");
}

void TestPrintSelf()
{
  vtkNew<ETF> tf;
  const double center[2] = { 0.125, 0.5 };
  tf->AddFunctionFromRadii(center, 2.0, 1.0, 0.0, 0.75, Red);
  tf->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.25, Blue);
  tf->SetFeatureNames("value", "gradient magnitude");
  std::ostringstream os;
  tf->Print(os);
  const std::string text = os.str();
  for (const char* expected : { "Function 0", "Function 1", "Center: (0.125, 0.5)",
         "PeakOpacity: 0.75", "PeakOpacity: 0.25", "Color: (0, 0, 1)", "Locked: Off",
         "\"gradient magnitude\"", "NumberOfFunctions: 2" })
  {
    Check(text.find(expected) != std::string::npos, std::string("PrintSelf shows ") + expected);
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
  TestBadInput();
  TestColorsAndMixture();
  TestPrintSelf();
  if (Failures)
  {
    std::cerr << Failures << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed\n";
  return EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  return TestEllipsoidalGaussianTransferFunction(argc, argv);
}
