#include "vtkEllipsoidalGaussianTransferFunction.h"

#include "vtkETFFeatureSpace.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include "EllipseAlgebra.h"
#include "GaussianMixture.h"
#include "PerceptualColors.h"

#include "vtk_jsoncpp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkEllipsoidalGaussianTransferFunction);

namespace
{
constexpr double Pi = 3.14159265358979323846;
const char* const FormatName = "vtketf-transfer-function";
constexpr int FormatVersion = 1;

double DegreesToRadians(double degrees)
{
  return degrees * (Pi / 180.0);
}

/// One ETF as stored: plain values, so a snapshot is a plain copy.
struct Function
{
  double Center[2] = { 0.0, 0.0 };
  double Covariance[3] = { 1.0, 0.0, 1.0 }; // (Sigma00, Sigma01, Sigma11)
  double PeakOpacity = 1.0;
  double Color[3] = { 1.0, 1.0, 1.0 };
  bool Visible = true;
  bool Locked = false;
  double Weight = 1.0;
};

bool operator==(const Function& a, const Function& b)
{
  return std::equal(a.Center, a.Center + 2, b.Center) &&
    std::equal(a.Covariance, a.Covariance + 3, b.Covariance) && a.PeakOpacity == b.PeakOpacity &&
    std::equal(a.Color, a.Color + 3, b.Color) && a.Visible == b.Visible && a.Locked == b.Locked &&
    a.Weight == b.Weight;
}

/// Everything an edit can change; the undo history stores whole states (k is small).
struct State
{
  std::vector<Function> Functions;
  std::vector<std::string> FeatureNames;

  bool operator==(const State& other) const
  {
    return this->Functions == other.Functions && this->FeatureNames == other.FeatureNames;
  }
};

Eigen::Matrix2d ToMatrix(const double c[3])
{
  Eigen::Matrix2d m;
  m << c[0], c[1], c[1], c[2];
  return m;
}

void FromMatrix(const Eigen::Matrix2d& m, double c[3])
{
  c[0] = m(0, 0);
  // Average the off-diagonal so the stored covariance is exactly symmetric.
  c[1] = 0.5 * (m(0, 1) + m(1, 0));
  c[2] = m(1, 1);
}

bool AllFinite(const double* values, int n)
{
  return std::all_of(values, values + n, [](double v) { return std::isfinite(v); });
}

/// Positive definite with some margin: a determinant that is zero to rounding
/// would make Sigma^-1 meaningless.
bool IsPositiveDefinite(const double c[3])
{
  if (!AllFinite(c, 3) || !(c[0] > 0.0) || !(c[2] > 0.0))
  {
    return false;
  }
  const double det = c[0] * c[2] - c[1] * c[1];
  return det > 1e-14 * c[0] * c[2];
}

bool IsUnitInterval(double v)
{
  return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}

/// Validates the inputs of an Add; the opacity is clamped to [0, 1].
bool MakeFunction(const double center[2], const double covariance[3], double peakOpacity,
  const double color[3], Function& f, std::string& error)
{
  if (!center || !covariance || !color)
  {
    error = "null argument";
    return false;
  }
  if (!AllFinite(center, 2))
  {
    error = "non-finite center";
    return false;
  }
  if (!IsPositiveDefinite(covariance))
  {
    std::ostringstream message;
    message << "covariance (" << covariance[0] << ", " << covariance[1] << ", " << covariance[2]
            << ") is not positive definite";
    error = message.str();
    return false;
  }
  if (std::isnan(peakOpacity))
  {
    error = "peak opacity is NaN";
    return false;
  }
  if (!std::all_of(color, color + 3, IsUnitInterval))
  {
    error = "colour components must lie in [0, 1]";
    return false;
  }
  std::copy_n(center, 2, f.Center);
  std::copy_n(covariance, 3, f.Covariance);
  f.PeakOpacity = std::min(std::max(peakOpacity, 0.0), 1.0);
  std::copy_n(color, 3, f.Color);
  return true;
}

/// exp(-d^T Sigma^-1 d / 2) with the explicit 2x2 inverse.
double GaussianFalloff(const Function& f, const double x[2])
{
  const double dx = x[0] - f.Center[0];
  const double dy = x[1] - f.Center[1];
  const double* c = f.Covariance;
  const double det = c[0] * c[2] - c[1] * c[1];
  const double mahalanobis2 = (c[2] * dx * dx - 2.0 * c[1] * dx * dy + c[0] * dy * dy) / det;
  return std::exp(-0.5 * mahalanobis2);
}

/// -ln(1 - alpha), with alpha clamped to 1 - 1e-6 so a peak opacity of 1 still
/// gives a finite extinction (about 13.8 per unit distance).
double PeakExtinction(double peakOpacity)
{
  const double alpha = std::min(std::max(peakOpacity, 0.0), 1.0 - 1e-6);
  return -std::log1p(-alpha);
}

// ---- JSON helpers ------------------------------------------------------------

bool ReadNumberArray(const Json::Value& value, int n, double* out, std::string& error,
  const std::string& what)
{
  if (!value.isArray() || static_cast<int>(value.size()) != n)
  {
    error = what + " must be an array of " + std::to_string(n) + " numbers";
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    const Json::Value& item = value[i];
    if (!item.isNumeric() || item.isBool())
    {
      error = what + " must contain numbers only";
      return false;
    }
    out[i] = item.asDouble();
    if (!std::isfinite(out[i]))
    {
      error = what + " contains a non-finite number";
      return false;
    }
  }
  return true;
}

bool ReadFunction(const Json::Value& object, Function& f, std::string& error)
{
  if (!object.isObject())
  {
    error = "each entry of \"functions\" must be an object";
    return false;
  }
  for (const char* key : { "center", "covariance", "peakOpacity", "color", "visible" })
  {
    if (!object.isMember(key))
    {
      error = std::string("missing field \"") + key + "\"";
      return false;
    }
  }
  if (!ReadNumberArray(object["center"], 2, f.Center, error, "\"center\"") ||
    !ReadNumberArray(object["covariance"], 3, f.Covariance, error, "\"covariance\"") ||
    !ReadNumberArray(object["color"], 3, f.Color, error, "\"color\""))
  {
    return false;
  }
  if (!IsPositiveDefinite(f.Covariance))
  {
    error = "\"covariance\" is not positive definite";
    return false;
  }
  if (!std::all_of(f.Color, f.Color + 3, IsUnitInterval))
  {
    error = "\"color\" components must lie in [0, 1]";
    return false;
  }
  double scalars[2] = { 0.0, 1.0 }; // peakOpacity, weight
  const Json::Value& opacity = object["peakOpacity"];
  if (!opacity.isNumeric() || opacity.isBool() || !IsUnitInterval(opacity.asDouble()))
  {
    error = "\"peakOpacity\" must be a number in [0, 1]";
    return false;
  }
  scalars[0] = opacity.asDouble();
  if (object.isMember("weight"))
  {
    const Json::Value& weight = object["weight"];
    if (!weight.isNumeric() || weight.isBool() || !std::isfinite(weight.asDouble()) ||
      weight.asDouble() < 0.0)
    {
      error = "\"weight\" must be a non-negative number";
      return false;
    }
    scalars[1] = weight.asDouble();
  }
  if (!object["visible"].isBool() || (object.isMember("locked") && !object["locked"].isBool()))
  {
    error = "\"visible\" and \"locked\" must be booleans";
    return false;
  }
  f.PeakOpacity = scalars[0];
  f.Weight = scalars[1];
  f.Visible = object["visible"].asBool();
  f.Locked = object.get("locked", false).asBool();
  return true;
}

bool ParseState(const std::string& text, State& state, std::string& error)
{
  Json::CharReaderBuilder builder;
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string parseErrors;
  if (!reader->parse(text.data(), text.data() + text.size(), &root, &parseErrors))
  {
    error = "invalid JSON: " + parseErrors;
    return false;
  }
  if (!root.isObject() || !root["format"].isString() || root["format"].asString() != FormatName)
  {
    error = std::string("not a \"") + FormatName + "\" document";
    return false;
  }
  if (!root["version"].isInt() || root["version"].asInt() != FormatVersion)
  {
    error = "unsupported version (this reader knows version " + std::to_string(FormatVersion) + ")";
    return false;
  }
  if (root.isMember("featureNames"))
  {
    const Json::Value& names = root["featureNames"];
    if (!names.isArray())
    {
      error = "\"featureNames\" must be an array of strings";
      return false;
    }
    for (const Json::Value& name : names)
    {
      if (!name.isString())
      {
        error = "\"featureNames\" must be an array of strings";
        return false;
      }
      state.FeatureNames.push_back(name.asString());
    }
  }
  const Json::Value& functions = root["functions"];
  if (!functions.isArray())
  {
    error = "\"functions\" must be an array";
    return false;
  }
  for (Json::ArrayIndex j = 0; j < functions.size(); ++j)
  {
    Function f;
    if (!ReadFunction(functions[j], f, error))
    {
      error = "function " + std::to_string(j) + ": " + error;
      return false;
    }
    state.Functions.push_back(f);
  }
  return true;
}

Json::Value NumberArray(const double* values, int n)
{
  Json::Value array(Json::arrayValue);
  for (int i = 0; i < n; ++i)
  {
    array.append(values[i]);
  }
  return array;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkEllipsoidalGaussianTransferFunction::Internals
{
  static constexpr std::size_t MaximumHistory = 256;

  State Current;
  std::deque<State> UndoStack;
  std::deque<State> RedoStack;
  vtkNew<vtkETFFeatureSpace> FeatureSpace;
};

// Errors from const accessors: vtkErrorMacro handles a const this.
#define etfIndexCheck(index, onFailure)                                                            \
  if ((index) < 0 || (index) >= this->GetNumberOfFunctions())                                      \
  {                                                                                                \
    vtkErrorMacro(<< "ETF index " << (index) << " out of range [0, "                               \
                  << this->GetNumberOfFunctions() << ")");                                         \
    onFailure;                                                                                     \
  }

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianTransferFunction::vtkEllipsoidalGaussianTransferFunction()
  : Impl(new Internals)
{
}

vtkEllipsoidalGaussianTransferFunction::~vtkEllipsoidalGaussianTransferFunction() = default;

//------------------------------------------------------------------------------
// The one place where state changes: snapshot, swap, Modified. A candidate
// equal to the current state is a no-op (no history entry, no Modified).
namespace
{
void CommitState(State& current, State candidate, std::deque<State>& undo, std::deque<State>& redo,
  std::size_t maximumHistory)
{
  undo.push_back(std::move(current));
  if (undo.size() > maximumHistory)
  {
    undo.pop_front();
  }
  redo.clear();
  current = std::move(candidate);
}
}

int vtkEllipsoidalGaussianTransferFunction::GetNumberOfFunctions() const
{
  return static_cast<int>(this->Impl->Current.Functions.size());
}

//------------------------------------------------------------------------------
// Every edit builds a candidate state and hands it to this commit.
#define etfCommit(candidate)                                                                       \
  do                                                                                               \
  {                                                                                                \
    if (!((candidate) == this->Impl->Current))                                                     \
    {                                                                                              \
      CommitState(this->Impl->Current, std::move(candidate), this->Impl->UndoStack,                \
        this->Impl->RedoStack, Internals::MaximumHistory);                                         \
      this->Modified();                                                                            \
    }                                                                                              \
  } while (false)

//------------------------------------------------------------------------------
int vtkEllipsoidalGaussianTransferFunction::AddFunction(
  const double center[2], const double covariance[3], double peakOpacity, const double color[3])
{
  Function f;
  std::string error;
  if (!MakeFunction(center, covariance, peakOpacity, color, f, error))
  {
    vtkErrorMacro(<< "AddFunction: " << error);
    return -1;
  }
  State candidate = this->Impl->Current;
  candidate.Functions.push_back(f);
  etfCommit(candidate);
  return this->GetNumberOfFunctions() - 1;
}

int vtkEllipsoidalGaussianTransferFunction::AddFunctionFromRadii(const double center[2],
  double majorRadius, double minorRadius, double angleDegrees, double peakOpacity,
  const double color[3])
{
  if (!std::isfinite(majorRadius) || !std::isfinite(minorRadius) || !std::isfinite(angleDegrees) ||
    majorRadius <= 0.0 || minorRadius <= 0.0)
  {
    vtkErrorMacro(<< "AddFunctionFromRadii: radii must be positive and finite, angle finite");
    return -1;
  }
  const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(
    Eigen::Vector2d(majorRadius, minorRadius), DegreesToRadians(angleDegrees));
  double covariance[3];
  FromMatrix(sigma, covariance);
  return this->AddFunction(center, covariance, peakOpacity, color);
}

int vtkEllipsoidalGaussianTransferFunction::AddFunctionFromComponent(
  double weight, const double mean[2], const double covariance[3])
{
  if (!std::isfinite(weight) || weight < 0.0)
  {
    vtkErrorMacro(<< "AddFunctionFromComponent: weight must be finite and non-negative");
    return -1;
  }
  // Only the new ETF is coloured; AssignAutomaticColors recolours all for the new k.
  const int k = this->GetNumberOfFunctions() + 1;
  const std::array<double, 3> rgb = etf::AutomaticColor(k - 1, k, 1);
  Function f;
  std::string error;
  if (!MakeFunction(mean, covariance, std::min(weight, 1.0), rgb.data(), f, error))
  {
    vtkErrorMacro(<< "AddFunctionFromComponent: " << error);
    return -1;
  }
  f.Weight = weight;
  State candidate = this->Impl->Current;
  candidate.Functions.push_back(f);
  etfCommit(candidate);
  return this->GetNumberOfFunctions() - 1;
}

void vtkEllipsoidalGaussianTransferFunction::RemoveFunction(int index)
{
  etfIndexCheck(index, return );
  State candidate = this->Impl->Current;
  candidate.Functions.erase(candidate.Functions.begin() + index);
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::RemoveAllFunctions()
{
  State candidate = this->Impl->Current;
  candidate.Functions.clear();
  etfCommit(candidate);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::GetCenter(int index, double center[2]) const
{
  etfIndexCheck(index, center[0] = center[1] = 0.0; return );
  std::copy_n(this->Impl->Current.Functions[index].Center, 2, center);
}

void vtkEllipsoidalGaussianTransferFunction::GetCovariance(int index, double covariance[3]) const
{
  etfIndexCheck(index, std::fill_n(covariance, 3, 0.0); return );
  std::copy_n(this->Impl->Current.Functions[index].Covariance, 3, covariance);
}

void vtkEllipsoidalGaussianTransferFunction::GetRadii(int index, double radii[2]) const
{
  etfIndexCheck(index, radii[0] = radii[1] = 0.0; return );
  const Function& f = this->Impl->Current.Functions[index];
  const etf::Ellipse e =
    etf::EllipseFromCovariance(Eigen::Vector2d(f.Center[0], f.Center[1]), ToMatrix(f.Covariance));
  radii[0] = e.Radii[0];
  radii[1] = e.Radii[1];
}

double vtkEllipsoidalGaussianTransferFunction::GetAngle(int index) const
{
  etfIndexCheck(index, return 0.0);
  const Function& f = this->Impl->Current.Functions[index];
  const etf::Ellipse e =
    etf::EllipseFromCovariance(Eigen::Vector2d(f.Center[0], f.Center[1]), ToMatrix(f.Covariance));
  return e.Angle * (180.0 / Pi);
}

double vtkEllipsoidalGaussianTransferFunction::GetPeakOpacity(int index) const
{
  etfIndexCheck(index, return 0.0);
  return this->Impl->Current.Functions[index].PeakOpacity;
}

void vtkEllipsoidalGaussianTransferFunction::GetColor(int index, double color[3]) const
{
  etfIndexCheck(index, std::fill_n(color, 3, 0.0); return );
  std::copy_n(this->Impl->Current.Functions[index].Color, 3, color);
}

bool vtkEllipsoidalGaussianTransferFunction::GetVisibility(int index) const
{
  etfIndexCheck(index, return false);
  return this->Impl->Current.Functions[index].Visible;
}

bool vtkEllipsoidalGaussianTransferFunction::GetLocked(int index) const
{
  etfIndexCheck(index, return false);
  return this->Impl->Current.Functions[index].Locked;
}

double vtkEllipsoidalGaussianTransferFunction::GetWeight(int index) const
{
  etfIndexCheck(index, return 0.0);
  return this->Impl->Current.Functions[index].Weight;
}

void vtkEllipsoidalGaussianTransferFunction::GetWhitening(int index, double whitening[4]) const
{
  etfIndexCheck(index, std::fill_n(whitening, 4, 0.0); return );
  Eigen::Matrix2d w;
  if (!etf::WhiteningMatrix(ToMatrix(this->Impl->Current.Functions[index].Covariance), w))
  {
    // Stored covariances are validated, so this means the algebra disagrees with
    // our positive definiteness test: report rather than hand out garbage.
    vtkErrorMacro(<< "GetWhitening: covariance of ETF " << index << " is not positive definite");
    std::fill_n(whitening, 4, 0.0);
    return;
  }
  whitening[0] = w(0, 0);
  whitening[1] = w(0, 1);
  whitening[2] = w(1, 0);
  whitening[3] = w(1, 1);
}

void vtkEllipsoidalGaussianTransferFunction::SetFeatureNames(const char* first, const char* second)
{
  State candidate = this->Impl->Current;
  candidate.FeatureNames.clear();
  if (first || second)
  {
    candidate.FeatureNames = { first ? first : "", second ? second : "" };
  }
  etfCommit(candidate);
}

const char* vtkEllipsoidalGaussianTransferFunction::GetFeatureName(int axis) const
{
  const std::vector<std::string>& names = this->Impl->Current.FeatureNames;
  if (axis < 0 || axis >= static_cast<int>(names.size()))
  {
    return nullptr;
  }
  return names[axis].c_str();
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::SetCenter(int index, double x, double y)
{
  etfIndexCheck(index, return );
  if (!std::isfinite(x) || !std::isfinite(y))
  {
    vtkErrorMacro(<< "SetCenter: non-finite center");
    return;
  }
  State candidate = this->Impl->Current;
  candidate.Functions[index].Center[0] = x;
  candidate.Functions[index].Center[1] = y;
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::Translate(int index, double dx, double dy)
{
  etfIndexCheck(index, return );
  const Function& f = this->Impl->Current.Functions[index];
  const double x = f.Center[0] + dx;
  const double y = f.Center[1] + dy;
  if (!std::isfinite(dx) || !std::isfinite(dy) || !std::isfinite(x) || !std::isfinite(y))
  {
    vtkErrorMacro(<< "Translate: non-finite offset");
    return;
  }
  this->SetCenter(index, x, y);
}

void vtkEllipsoidalGaussianTransferFunction::SetCovariance(int index, const double covariance[3])
{
  etfIndexCheck(index, return );
  if (!covariance || !IsPositiveDefinite(covariance))
  {
    vtkErrorMacro(<< "SetCovariance: covariance is missing or not positive definite");
    return;
  }
  State candidate = this->Impl->Current;
  std::copy_n(covariance, 3, candidate.Functions[index].Covariance);
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::Rotate(int index, double angleDegrees)
{
  etfIndexCheck(index, return );
  if (!std::isfinite(angleDegrees))
  {
    vtkErrorMacro(<< "Rotate: non-finite angle");
    return;
  }
  if (angleDegrees == 0.0)
  {
    return;
  }
  double covariance[3];
  FromMatrix(etf::RotateCovariance(ToMatrix(this->Impl->Current.Functions[index].Covariance),
               DegreesToRadians(angleDegrees)),
    covariance);
  this->SetCovariance(index, covariance);
}

void vtkEllipsoidalGaussianTransferFunction::Scale(int index, double majorFactor, double minorFactor)
{
  etfIndexCheck(index, return );
  if (!std::isfinite(majorFactor) || !std::isfinite(minorFactor) || majorFactor <= 0.0 ||
    minorFactor <= 0.0)
  {
    vtkErrorMacro(<< "Scale: factors must be positive and finite, got " << majorFactor << ", "
                  << minorFactor);
    return;
  }
  if (majorFactor == 1.0 && minorFactor == 1.0)
  {
    return;
  }
  double covariance[3];
  FromMatrix(etf::ScaleCovariance(ToMatrix(this->Impl->Current.Functions[index].Covariance),
               Eigen::Vector2d(majorFactor, minorFactor)),
    covariance);
  if (!IsPositiveDefinite(covariance))
  {
    vtkErrorMacro(<< "Scale: the scaled covariance would not be positive definite");
    return;
  }
  this->SetCovariance(index, covariance);
}

int vtkEllipsoidalGaussianTransferFunction::Subdivide(int index)
{
  etfIndexCheck(index, return -1);
  const Function& parent = this->Impl->Current.Functions[index];
  const auto children = etf::SubdivideAlongMajorAxis(
    Eigen::Vector2d(parent.Center[0], parent.Center[1]), ToMatrix(parent.Covariance));
  // Children inherit opacity, colour, visibility and locked; they share the weight.
  Function first = parent;
  Function second = parent;
  first.Weight = second.Weight = 0.5 * parent.Weight;
  first.Center[0] = children.first.first[0];
  first.Center[1] = children.first.first[1];
  FromMatrix(children.first.second, first.Covariance);
  second.Center[0] = children.second.first[0];
  second.Center[1] = children.second.first[1];
  FromMatrix(children.second.second, second.Covariance);
  if (!AllFinite(first.Center, 2) || !AllFinite(second.Center, 2) ||
    !IsPositiveDefinite(first.Covariance) || !IsPositiveDefinite(second.Covariance))
  {
    vtkErrorMacro(<< "Subdivide: ETF " << index << " is too thin to subdivide");
    return -1;
  }
  State candidate = this->Impl->Current;
  candidate.Functions[index] = first;
  candidate.Functions.insert(candidate.Functions.begin() + index + 1, second);
  etfCommit(candidate);
  return index + 1;
}

void vtkEllipsoidalGaussianTransferFunction::SetColor(int index, double r, double g, double b)
{
  etfIndexCheck(index, return );
  const double rgb[3] = { r, g, b };
  if (!std::all_of(rgb, rgb + 3, IsUnitInterval))
  {
    vtkErrorMacro(<< "SetColor: components must lie in [0, 1], got " << r << ", " << g << ", " << b);
    return;
  }
  State candidate = this->Impl->Current;
  std::copy_n(rgb, 3, candidate.Functions[index].Color);
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::SetPeakOpacity(int index, double opacity)
{
  etfIndexCheck(index, return );
  if (std::isnan(opacity))
  {
    vtkErrorMacro(<< "SetPeakOpacity: opacity is NaN");
    return;
  }
  State candidate = this->Impl->Current;
  candidate.Functions[index].PeakOpacity = std::min(std::max(opacity, 0.0), 1.0);
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::SetVisibility(int index, bool visible)
{
  etfIndexCheck(index, return );
  State candidate = this->Impl->Current;
  candidate.Functions[index].Visible = visible;
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::SetLocked(int index, bool locked)
{
  etfIndexCheck(index, return );
  State candidate = this->Impl->Current;
  candidate.Functions[index].Locked = locked;
  etfCommit(candidate);
}

void vtkEllipsoidalGaussianTransferFunction::AssignAutomaticColors(int m)
{
  const int k = this->GetNumberOfFunctions();
  if (m < 0 || (k > 0 && m > k))
  {
    vtkErrorMacro(<< "AssignAutomaticColors: m = " << m << " must lie in [0, " << k << "]");
    return;
  }
  State candidate = this->Impl->Current;
  for (int j = 0; j < k; ++j)
  {
    const std::array<double, 3> rgb = etf::AutomaticColor(j, k, m);
    std::copy(rgb.begin(), rgb.end(), candidate.Functions[j].Color);
  }
  etfCommit(candidate);
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianTransferFunction::Undo()
{
  Internals& impl = *this->Impl;
  if (impl.UndoStack.empty())
  {
    return false;
  }
  impl.RedoStack.push_back(std::move(impl.Current));
  impl.Current = std::move(impl.UndoStack.back());
  impl.UndoStack.pop_back();
  this->Modified();
  return true;
}

bool vtkEllipsoidalGaussianTransferFunction::Redo()
{
  Internals& impl = *this->Impl;
  if (impl.RedoStack.empty())
  {
    return false;
  }
  impl.UndoStack.push_back(std::move(impl.Current));
  impl.Current = std::move(impl.RedoStack.back());
  impl.RedoStack.pop_back();
  this->Modified();
  return true;
}

bool vtkEllipsoidalGaussianTransferFunction::CanUndo() const
{
  return !this->Impl->UndoStack.empty();
}

bool vtkEllipsoidalGaussianTransferFunction::CanRedo() const
{
  return !this->Impl->RedoStack.empty();
}

int vtkEllipsoidalGaussianTransferFunction::GetNumberOfUndoSteps() const
{
  return static_cast<int>(this->Impl->UndoStack.size());
}

int vtkEllipsoidalGaussianTransferFunction::GetMaximumHistory()
{
  return static_cast<int>(Internals::MaximumHistory);
}

void vtkEllipsoidalGaussianTransferFunction::ClearHistory()
{
  // The ETFs do not change, so neither does the MTime.
  this->Impl->UndoStack.clear();
  this->Impl->RedoStack.clear();
}

//------------------------------------------------------------------------------
double vtkEllipsoidalGaussianTransferFunction::EvaluateExtinction(const double x[2]) const
{
  double tau = 0.0;
  for (const Function& f : this->Impl->Current.Functions)
  {
    if (f.Visible)
    {
      tau += PeakExtinction(f.PeakOpacity) * GaussianFalloff(f, x);
    }
  }
  return tau;
}

double vtkEllipsoidalGaussianTransferFunction::EvaluateOpacity(const double x[2]) const
{
  return -std::expm1(-this->EvaluateExtinction(x));
}

void vtkEllipsoidalGaussianTransferFunction::EvaluateColor(const double x[2], double color[3]) const
{
  double tau = 0.0;
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (const Function& f : this->Impl->Current.Functions)
  {
    if (!f.Visible)
    {
      continue;
    }
    const double tauJ = PeakExtinction(f.PeakOpacity) * GaussianFalloff(f, x);
    tau += tauJ;
    for (int c = 0; c < 3; ++c)
    {
      sum[c] += tauJ * f.Color[c];
    }
  }
  // Where no ETF contributes (tau underflows to 0) the colour is black; it is
  // invisible there anyway.
  for (int c = 0; c < 3; ++c)
  {
    color[c] = tau > 0.0 ? sum[c] / tau : 0.0;
  }
}

//------------------------------------------------------------------------------
std::string vtkEllipsoidalGaussianTransferFunction::ToJSON() const
{
  Json::Value root(Json::objectValue);
  root["format"] = FormatName;
  root["version"] = FormatVersion;
  if (!this->Impl->Current.FeatureNames.empty())
  {
    Json::Value names(Json::arrayValue);
    for (const std::string& name : this->Impl->Current.FeatureNames)
    {
      names.append(name);
    }
    root["featureNames"] = names;
  }
  Json::Value functions(Json::arrayValue);
  for (const Function& f : this->Impl->Current.Functions)
  {
    Json::Value item(Json::objectValue);
    item["center"] = NumberArray(f.Center, 2);
    item["covariance"] = NumberArray(f.Covariance, 3);
    item["peakOpacity"] = f.PeakOpacity;
    item["color"] = NumberArray(f.Color, 3);
    item["visible"] = f.Visible;
    item["locked"] = f.Locked;
    item["weight"] = f.Weight;
    functions.append(item);
  }
  root["functions"] = functions;

  Json::StreamWriterBuilder builder;
  // 17 significant digits: every double reads back bit-identical.
  builder["precision"] = 17;
  builder["precisionType"] = "significant";
  builder["indentation"] = "  ";
  return Json::writeString(builder, root) + "\n";
}

bool vtkEllipsoidalGaussianTransferFunction::FromJSON(const std::string& text)
{
  // Parse fully into a temporary; the current set changes only on success.
  State candidate;
  std::string error;
  if (!ParseState(text, candidate, error))
  {
    vtkErrorMacro(<< "FromJSON: " << error);
    return false;
  }
  etfCommit(candidate);
  return true;
}

bool vtkEllipsoidalGaussianTransferFunction::Save(const char* fileName) const
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "Save: no file name");
    return false;
  }
  std::ofstream file(fileName, std::ios::binary);
  file << this->ToJSON();
  file.close();
  if (!file)
  {
    vtkErrorMacro(<< "Save: cannot write " << fileName);
    return false;
  }
  return true;
}

bool vtkEllipsoidalGaussianTransferFunction::Load(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "Load: no file name");
    return false;
  }
  std::ifstream file(fileName, std::ios::binary);
  if (!file)
  {
    vtkErrorMacro(<< "Load: cannot open " << fileName);
    return false;
  }
  std::ostringstream text;
  text << file.rdbuf();
  State candidate;
  std::string error;
  if (!ParseState(text.str(), candidate, error))
  {
    vtkErrorMacro(<< "Load: " << fileName << ": " << error);
    return false;
  }
  etfCommit(candidate);
  return true;
}

void vtkEllipsoidalGaussianTransferFunction::CopyFunctions(
  vtkEllipsoidalGaussianTransferFunction* other)
{
  if (!other)
  {
    vtkErrorMacro(<< "CopyFunctions: null source");
    return;
  }
  State candidate = other->Impl->Current;
  etfCommit(candidate);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::Initialize()
{
  this->Superclass::Initialize();
  Internals& impl = *this->Impl;
  if (!impl.Current.Functions.empty() || !impl.Current.FeatureNames.empty() ||
    !impl.UndoStack.empty() || !impl.RedoStack.empty())
  {
    impl.Current = State();
    impl.UndoStack.clear();
    impl.RedoStack.clear();
    this->Modified();
  }
}

void vtkEllipsoidalGaussianTransferFunction::ShallowCopy(vtkDataObject* source)
{
  // The state is plain values: a shallow copy is a deep one.
  this->DeepCopy(source);
}

void vtkEllipsoidalGaussianTransferFunction::DeepCopy(vtkDataObject* source)
{
  auto* other = vtkEllipsoidalGaussianTransferFunction::SafeDownCast(source);
  if (!other)
  {
    vtkErrorMacro(<< "DeepCopy: the source is not a vtkEllipsoidalGaussianTransferFunction");
    return;
  }
  this->Superclass::DeepCopy(source);
  if (other == this)
  {
    return;
  }
  Internals& impl = *this->Impl;
  impl.FeatureSpace->DeepCopy(other->Impl->FeatureSpace);
  if (!(impl.Current == other->Impl->Current) || !impl.UndoStack.empty() ||
    !impl.RedoStack.empty())
  {
    impl.Current = other->Impl->Current;
    impl.UndoStack.clear();
    impl.RedoStack.clear();
    this->Modified();
  }
}

vtkEllipsoidalGaussianTransferFunction* vtkEllipsoidalGaussianTransferFunction::GetData(
  vtkInformation* info)
{
  return info ? vtkEllipsoidalGaussianTransferFunction::SafeDownCast(info->Get(DATA_OBJECT()))
              : nullptr;
}

vtkEllipsoidalGaussianTransferFunction* vtkEllipsoidalGaussianTransferFunction::GetData(
  vtkInformationVector* v, int i)
{
  return vtkEllipsoidalGaussianTransferFunction::GetData(v->GetInformationObject(i));
}

vtkETFFeatureSpace* vtkEllipsoidalGaussianTransferFunction::GetFeatureSpace()
{
  return this->Impl->FeatureSpace;
}

void vtkEllipsoidalGaussianTransferFunction::SetFeatureSpace(vtkETFFeatureSpace* space)
{
  if (!space)
  {
    vtkErrorMacro(<< "SetFeatureSpace: null feature space");
    return;
  }
  this->Impl->FeatureSpace->DeepCopy(space);
}

vtkMTimeType vtkEllipsoidalGaussianTransferFunction::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Impl->FeatureSpace->GetMTime());
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::SetFromMixture(const etf::GaussianMixture& mixture)
{
  if (mixture.GetDimension() != 2)
  {
    vtkErrorMacro(<< "SetFromMixture: the mixture is " << mixture.GetDimension()
                  << "-dimensional; ETFs live in a 2D feature space");
    return;
  }
  State candidate = this->Impl->Current;
  candidate.Functions.clear();
  const int k = static_cast<int>(mixture.Size());
  for (int j = 0; j < k; ++j)
  {
    const etf::GaussianComponent& component = mixture[j];
    if (component.Mean.size() != 2 || component.Covariance.rows() != 2 ||
      component.Covariance.cols() != 2)
    {
      vtkErrorMacro(<< "SetFromMixture: component " << j << " is not 2D");
      return;
    }
    Function f;
    f.Center[0] = component.Mean[0];
    f.Center[1] = component.Mean[1];
    FromMatrix(component.Covariance, f.Covariance);
    if (!AllFinite(f.Center, 2) || !IsPositiveDefinite(f.Covariance) ||
      !std::isfinite(component.Weight) || component.Weight < 0.0)
    {
      vtkErrorMacro(<< "SetFromMixture: component " << j
                    << " has a non-finite mean or weight or a covariance that is not positive "
                       "definite");
      return;
    }
    f.Weight = component.Weight;
    f.PeakOpacity = std::min(component.Weight, 1.0);
    f.Locked = component.Locked;
    const std::array<double, 3> rgb = etf::AutomaticColor(j, k, std::min(1, k));
    std::copy(rgb.begin(), rgb.end(), f.Color);
    candidate.Functions.push_back(f);
  }
  etfCommit(candidate);
}

etf::GaussianMixture vtkEllipsoidalGaussianTransferFunction::ToMixture() const
{
  etf::GaussianMixture mixture(2);
  for (const Function& f : this->Impl->Current.Functions)
  {
    etf::GaussianComponent component;
    component.Weight = f.Weight;
    component.Mean = Eigen::Vector2d(f.Center[0], f.Center[1]);
    component.Covariance = ToMatrix(f.Covariance);
    component.Locked = f.Locked;
    mixture.Add(component);
  }
  return mixture;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const State& s = this->Impl->Current;
  os << indent << "FeatureNames:";
  for (const std::string& name : s.FeatureNames)
  {
    os << " \"" << name << "\"";
  }
  os << (s.FeatureNames.empty() ? " (none)\n" : "\n");
  os << indent << "NumberOfFunctions: " << s.Functions.size() << "\n";
  for (std::size_t j = 0; j < s.Functions.size(); ++j)
  {
    const Function& f = s.Functions[j];
    const vtkIndent next = indent.GetNextIndent();
    os << indent << "Function " << j << ":\n";
    os << next << "Center: (" << f.Center[0] << ", " << f.Center[1] << ")\n";
    os << next << "Covariance: (" << f.Covariance[0] << ", " << f.Covariance[1] << ", "
       << f.Covariance[2] << ")\n";
    os << next << "PeakOpacity: " << f.PeakOpacity << "\n";
    os << next << "Color: (" << f.Color[0] << ", " << f.Color[1] << ", " << f.Color[2] << ")\n";
    os << next << "Visible: " << (f.Visible ? "On" : "Off") << "\n";
    os << next << "Locked: " << (f.Locked ? "On" : "Off") << "\n";
    os << next << "Weight: " << f.Weight << "\n";
  }
  os << indent << "UndoSteps: " << this->Impl->UndoStack.size() << "\n";
  os << indent << "RedoSteps: " << this->Impl->RedoStack.size() << "\n";
  os << indent << "MaximumHistory: " << Internals::MaximumHistory << "\n";
  os << indent << "FeatureSpace: " << this->Impl->FeatureSpace->Describe() << "\n";
}
