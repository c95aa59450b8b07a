#include "vtkEllipsoidalGaussianTransferFunction.h"

#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkETFEditHistory.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFSetState.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "EllipseAlgebra.h"
#include "GaussianMixture.h"
#include "PerceptualColors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkEllipsoidalGaussianTransferFunction);

namespace
{
using Function = vtkETFFunctionState;
using Functions = std::vector<Function>;
constexpr double Pi = 3.14159265358979323846;

double DegreesToRadians(double degrees)
{
  return degrees * (Pi / 180.0);
}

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

/// The covariance of radii (r0, r1) at angle (radians), decided on the radii:
/// (larger / smaller)^2 must not exceed the condition-number limit. Rounding
/// the three entries moves the eigenvalues of an ellipse within ~1e-4 of the
/// limit to either side of it; then the smaller radius is raised to 1.001 times
/// the limit's, a change far below what the entries resolve there, so that a
/// shape accepted in one orientation is accepted in all. With clampToLimit
/// (edits that make no ETF thinner: Rotate, uniform Scale), a ratio just over
/// the limit is clamped the same way rather than refused: the radii of an
/// accepted covariance carry that same rounding.
bool RadiiToCovariance(double r0, double r1, double angle, bool clampToLimit, double c[3])
{
  if (!(r0 > 0.0) || !(r1 > 0.0) || !std::isfinite(r0) || !std::isfinite(r1) ||
    !std::isfinite(angle))
  {
    return false;
  }
  const double limit = vtkETFFunctionState::GetMaximumConditionNumber();
  const double ratio = std::max(r0, r1) / std::min(r0, r1);
  if (!(ratio * ratio <= limit) && !(clampToLimit && ratio * ratio <= 1.01 * limit))
  {
    return false;
  }
  FromMatrix(etf::CovarianceFromRadii(Eigen::Vector2d(r0, r1), angle), c);
  if (vtkETFFunctionState::IsCovarianceValid(c))
  {
    return true;
  }
  const double smallest = 1.001 * std::max(r0, r1) / std::sqrt(limit);
  (r0 < r1 ? r0 : r1) = std::max(std::min(r0, r1), smallest);
  FromMatrix(etf::CovarianceFromRadii(Eigen::Vector2d(r0, r1), angle), c);
  return vtkETFFunctionState::IsCovarianceValid(c);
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
  if (std::isnan(peakOpacity))
  {
    error = "peak opacity is NaN";
    return false;
  }
  std::copy_n(center, 2, f.Center);
  std::copy_n(covariance, 3, f.Covariance);
  f.PeakOpacity = std::min(std::max(peakOpacity, 0.0), 1.0);
  std::copy_n(color, 3, f.Color);
  return f.IsValid(&error);
}

/// -ln(1 - alpha), with alpha clamped to 1 - 1e-6 so a peak opacity of 1 still
/// gives a finite extinction (about 13.8 per unit distance).
double PeakExtinction(double peakOpacity)
{
  const double alpha = std::min(std::max(peakOpacity, 0.0), 1.0 - 1e-6);
  return -std::log1p(-alpha);
}

vtkSmartPointer<vtkETFFeatureSpace> CopyOf(vtkETFFeatureSpace* space)
{
  auto copy = vtkSmartPointer<vtkETFFeatureSpace>::New();
  copy->DeepCopy(space);
  return copy;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkEllipsoidalGaussianTransferFunction::Internals
{
  using Self = vtkEllipsoidalGaussianTransferFunction;

  Functions Current;
  vtkNew<vtkETFFeatureSpace> FeatureSpace;
  vtkSmartPointer<vtkETFEditHistory> History = vtkSmartPointer<vtkETFEditHistory>::New();
  unsigned long FeatureSpaceObserver = 0;
  // Set while the set itself changes its feature space, so that the one
  // ModifiedEvent of the edit is the set's own.
  bool ChangingFeatureSpace = false;
  // Storage behind the pointer-returning getters (one per getter, so that
  // GetCenter and GetColor results do not overwrite each other).
  double CenterScratch[2] = { 0.0, 0.0 };
  double CovarianceScratch[3] = { 0.0, 0.0, 0.0 };
  double RadiiScratch[2] = { 0.0, 0.0 };
  double ColorScratch[3] = { 0.0, 0.0, 0.0 };
  double WhiteningScratch[4] = { 0.0, 0.0, 0.0, 0.0 };

  void CopyFeatureSpace(vtkETFFeatureSpace* space)
  {
    this->ChangingFeatureSpace = true;
    this->FeatureSpace->DeepCopy(space);
    this->ChangingFeatureSpace = false;
  }

  /// The one place where an edit changes the state: the previous state goes
  /// to the history, then one Modified. A candidate equal to the current
  /// state is a no-op (no history step, no event). space null: unchanged.
  void Commit(Self* self, Functions candidate, vtkETFFeatureSpace* space, const char* label)
  {
    const bool sameSpace = !space || space->IsEqual(this->FeatureSpace);
    if (sameSpace && candidate == this->Current)
    {
      return;
    }
    auto before = std::make_shared<vtkETFSetState>();
    before->Functions = std::move(this->Current);
    before->FeatureSpace = CopyOf(this->FeatureSpace);
    this->Current = std::move(candidate);
    if (!sameSpace)
    {
      this->CopyFeatureSpace(space);
    }
    this->History->Record(before, label);
    self->Modified();
  }

  void Restore(Self* self, const vtkETFSetState& state)
  {
    this->Current = state.Functions;
    if (state.FeatureSpace)
    {
      this->CopyFeatureSpace(state.FeatureSpace);
    }
    self->Modified();
  }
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
  // Changes made through GetFeatureSpace() are edits of the set too.
  this->Impl->FeatureSpaceObserver = this->Impl->FeatureSpace->AddObserver(
    vtkCommand::ModifiedEvent, this, &vtkEllipsoidalGaussianTransferFunction::FeatureSpaceModified);
}

vtkEllipsoidalGaussianTransferFunction::~vtkEllipsoidalGaussianTransferFunction()
{
  // Whoever still holds the feature space must not call back into a dead set.
  this->Impl->FeatureSpace->RemoveObserver(this->Impl->FeatureSpaceObserver);
}

void vtkEllipsoidalGaussianTransferFunction::FeatureSpaceModified(vtkObject*, unsigned long, void*)
{
  if (!this->Impl->ChangingFeatureSpace)
  {
    this->Modified();
  }
}

int vtkEllipsoidalGaussianTransferFunction::GetNumberOfFunctions() const
{
  return static_cast<int>(this->Impl->Current.size());
}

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
  Functions candidate = this->Impl->Current;
  candidate.push_back(f);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Add");
  return this->GetNumberOfFunctions() - 1;
}

int vtkEllipsoidalGaussianTransferFunction::AddFunctionFromRadii(const double center[2],
  double majorRadius, double minorRadius, double angleDegrees, double peakOpacity,
  const double color[3])
{
  double covariance[3];
  if (!RadiiToCovariance(
        majorRadius, minorRadius, DegreesToRadians(angleDegrees), false, covariance))
  {
    vtkErrorMacro(<< "AddFunctionFromRadii: radii (" << majorRadius << ", " << minorRadius
                  << ") must be positive and finite with a squared ratio of at most "
                  << vtkETFFunctionState::GetMaximumConditionNumber()
                  << " and representable squares; the angle must be finite");
    return -1;
  }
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
  f.Weight = weight;
  std::string error;
  if (!MakeFunction(mean, covariance, std::min(weight, 1.0), rgb.data(), f, error))
  {
    vtkErrorMacro(<< "AddFunctionFromComponent: " << error);
    return -1;
  }
  Functions candidate = this->Impl->Current;
  candidate.push_back(f);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Add component");
  return this->GetNumberOfFunctions() - 1;
}

void vtkEllipsoidalGaussianTransferFunction::RemoveFunction(int index)
{
  etfIndexCheck(index, return );
  Functions candidate = this->Impl->Current;
  candidate.erase(candidate.begin() + index);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Remove");
}

void vtkEllipsoidalGaussianTransferFunction::RemoveAllFunctions()
{
  this->Impl->Commit(this, Functions(), nullptr, "Remove all");
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::GetCenter(int index, double center[2]) const
{
  etfIndexCheck(index, center[0] = center[1] = 0.0; return );
  std::copy_n(this->Impl->Current[index].Center, 2, center);
}

double* vtkEllipsoidalGaussianTransferFunction::GetCenter(int index)
{
  this->GetCenter(index, this->Impl->CenterScratch);
  return this->Impl->CenterScratch;
}

void vtkEllipsoidalGaussianTransferFunction::GetCovariance(int index, double covariance[3]) const
{
  etfIndexCheck(index, std::fill_n(covariance, 3, 0.0); return );
  std::copy_n(this->Impl->Current[index].Covariance, 3, covariance);
}

double* vtkEllipsoidalGaussianTransferFunction::GetCovariance(int index)
{
  this->GetCovariance(index, this->Impl->CovarianceScratch);
  return this->Impl->CovarianceScratch;
}

void vtkEllipsoidalGaussianTransferFunction::GetRadii(int index, double radii[2]) const
{
  etfIndexCheck(index, radii[0] = radii[1] = 0.0; return );
  const Function& f = this->Impl->Current[index];
  const etf::Ellipse e =
    etf::EllipseFromCovariance(Eigen::Vector2d(f.Center[0], f.Center[1]), ToMatrix(f.Covariance));
  radii[0] = e.Radii[0];
  radii[1] = e.Radii[1];
}

double* vtkEllipsoidalGaussianTransferFunction::GetRadii(int index)
{
  this->GetRadii(index, this->Impl->RadiiScratch);
  return this->Impl->RadiiScratch;
}

double vtkEllipsoidalGaussianTransferFunction::GetAngle(int index) const
{
  etfIndexCheck(index, return 0.0);
  const Function& f = this->Impl->Current[index];
  const etf::Ellipse e =
    etf::EllipseFromCovariance(Eigen::Vector2d(f.Center[0], f.Center[1]), ToMatrix(f.Covariance));
  return e.Angle * (180.0 / Pi);
}

double vtkEllipsoidalGaussianTransferFunction::GetPeakOpacity(int index) const
{
  etfIndexCheck(index, return 0.0);
  return this->Impl->Current[index].PeakOpacity;
}

void vtkEllipsoidalGaussianTransferFunction::GetColor(int index, double color[3]) const
{
  etfIndexCheck(index, std::fill_n(color, 3, 0.0); return );
  std::copy_n(this->Impl->Current[index].Color, 3, color);
}

double* vtkEllipsoidalGaussianTransferFunction::GetColor(int index)
{
  this->GetColor(index, this->Impl->ColorScratch);
  return this->Impl->ColorScratch;
}

bool vtkEllipsoidalGaussianTransferFunction::GetVisibility(int index) const
{
  etfIndexCheck(index, return false);
  return this->Impl->Current[index].Visible;
}

bool vtkEllipsoidalGaussianTransferFunction::GetLocked(int index) const
{
  etfIndexCheck(index, return false);
  return this->Impl->Current[index].Locked;
}

double vtkEllipsoidalGaussianTransferFunction::GetWeight(int index) const
{
  etfIndexCheck(index, return 0.0);
  return this->Impl->Current[index].Weight;
}

void vtkEllipsoidalGaussianTransferFunction::GetWhitening(int index, double whitening[4]) const
{
  etfIndexCheck(index, std::fill_n(whitening, 4, 0.0); return );
  Eigen::Matrix2d w;
  if (!etf::WhiteningMatrix(ToMatrix(this->Impl->Current[index].Covariance), w))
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

double* vtkEllipsoidalGaussianTransferFunction::GetWhitening(int index)
{
  this->GetWhitening(index, this->Impl->WhiteningScratch);
  return this->Impl->WhiteningScratch;
}

void vtkEllipsoidalGaussianTransferFunction::GetFunctionTable(vtkTable* table) const
{
  if (!table)
  {
    vtkErrorMacro(<< "GetFunctionTable: null table");
    return;
  }
  auto column = [table](const char* name, int components) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    table->AddColumn(array);
    return array.GetPointer();
  };
  auto flag = [table](const char* name) {
    vtkNew<vtkUnsignedCharArray> array;
    array->SetName(name);
    table->AddColumn(array);
    return array.GetPointer();
  };
  table->Initialize();
  vtkDoubleArray* centers = column("Center", 2);
  vtkDoubleArray* covariances = column("Covariance", 3);
  vtkDoubleArray* colors = column("Color", 3);
  vtkDoubleArray* opacities = column("PeakOpacity", 1);
  vtkDoubleArray* weights = column("Weight", 1);
  vtkUnsignedCharArray* visible = flag("Visible");
  vtkUnsignedCharArray* locked = flag("Locked");
  for (const Function& f : this->Impl->Current)
  {
    centers->InsertNextTypedTuple(f.Center);
    covariances->InsertNextTypedTuple(f.Covariance);
    colors->InsertNextTypedTuple(f.Color);
    opacities->InsertNextValue(f.PeakOpacity);
    weights->InsertNextValue(f.Weight);
    visible->InsertNextValue(f.Visible ? 1 : 0);
    locked->InsertNextValue(f.Locked ? 1 : 0);
  }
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
  Functions candidate = this->Impl->Current;
  candidate[index].Center[0] = x;
  candidate[index].Center[1] = y;
  this->Impl->Commit(this, std::move(candidate), nullptr, "Move");
}

void vtkEllipsoidalGaussianTransferFunction::Translate(int index, double dx, double dy)
{
  etfIndexCheck(index, return );
  const Function& f = this->Impl->Current[index];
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
  if (!covariance || !vtkETFFunctionState::IsCovarianceValid(covariance))
  {
    vtkErrorMacro(<< "SetCovariance: covariance is missing, or not positive definite with a "
                     "condition number of at most "
                  << vtkETFFunctionState::GetMaximumConditionNumber());
    return;
  }
  Functions candidate = this->Impl->Current;
  std::copy_n(covariance, 3, candidate[index].Covariance);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Reshape");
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
  // Through the radii, so the shape (and with it the acceptance) is kept
  // exactly: R Sigma R^T would round a thin ellipse's minor variance anew.
  const etf::Ellipse e = etf::EllipseFromCovariance(
    Eigen::Vector2d::Zero(), ToMatrix(this->Impl->Current[index].Covariance));
  double covariance[3];
  if (!RadiiToCovariance(
        e.Radii[0], e.Radii[1], e.Angle + DegreesToRadians(angleDegrees), true, covariance))
  {
    vtkErrorMacro(<< "Rotate: the rotated covariance of ETF " << index << " is not valid");
    return;
  }
  Functions candidate = this->Impl->Current;
  std::copy_n(covariance, 3, candidate[index].Covariance);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Rotate");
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
  const etf::Ellipse e = etf::EllipseFromCovariance(
    Eigen::Vector2d::Zero(), ToMatrix(this->Impl->Current[index].Covariance));
  // A scaling that makes the ellipse no thinner is kept within the limit, as Rotate.
  double covariance[3];
  if (!RadiiToCovariance(e.Radii[0] * majorFactor, e.Radii[1] * minorFactor, e.Angle,
        minorFactor >= majorFactor, covariance))
  {
    vtkErrorMacro(<< "Scale: the scaled covariance would not be positive definite within the "
                     "condition-number limit");
    return;
  }
  Functions candidate = this->Impl->Current;
  std::copy_n(covariance, 3, candidate[index].Covariance);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Scale");
}

int vtkEllipsoidalGaussianTransferFunction::Subdivide(int index)
{
  etfIndexCheck(index, return -1);
  const Function& parent = this->Impl->Current[index];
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
  if (!first.IsValid() || !second.IsValid())
  {
    vtkErrorMacro(<< "Subdivide: ETF " << index << " is too thin to subdivide");
    return -1;
  }
  Functions candidate = this->Impl->Current;
  candidate[index] = first;
  candidate.insert(candidate.begin() + index + 1, second);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Subdivide");
  return index + 1;
}

void vtkEllipsoidalGaussianTransferFunction::SetColor(int index, double r, double g, double b)
{
  etfIndexCheck(index, return );
  Functions candidate = this->Impl->Current;
  Function& f = candidate[index];
  f.Color[0] = r;
  f.Color[1] = g;
  f.Color[2] = b;
  if (!f.IsValid())
  {
    vtkErrorMacro(<< "SetColor: components must lie in [0, 1], got " << r << ", " << g << ", " << b);
    return;
  }
  this->Impl->Commit(this, std::move(candidate), nullptr, "Recolour");
}

void vtkEllipsoidalGaussianTransferFunction::SetPeakOpacity(int index, double opacity)
{
  etfIndexCheck(index, return );
  if (std::isnan(opacity))
  {
    vtkErrorMacro(<< "SetPeakOpacity: opacity is NaN");
    return;
  }
  Functions candidate = this->Impl->Current;
  candidate[index].PeakOpacity = std::min(std::max(opacity, 0.0), 1.0);
  this->Impl->Commit(this, std::move(candidate), nullptr, "Opacity");
}

void vtkEllipsoidalGaussianTransferFunction::SetVisibility(int index, bool visible)
{
  etfIndexCheck(index, return );
  Functions candidate = this->Impl->Current;
  candidate[index].Visible = visible;
  this->Impl->Commit(this, std::move(candidate), nullptr, visible ? "Show" : "Hide");
}

void vtkEllipsoidalGaussianTransferFunction::SetLocked(int index, bool locked)
{
  etfIndexCheck(index, return );
  Functions candidate = this->Impl->Current;
  candidate[index].Locked = locked;
  this->Impl->Commit(this, std::move(candidate), nullptr, locked ? "Lock" : "Unlock");
}

void vtkEllipsoidalGaussianTransferFunction::AssignAutomaticColors(int m)
{
  const int k = this->GetNumberOfFunctions();
  if (m < 0 || (k > 0 && m > k))
  {
    vtkErrorMacro(<< "AssignAutomaticColors: m = " << m << " must lie in [0, " << k << "]");
    return;
  }
  Functions candidate = this->Impl->Current;
  for (int j = 0; j < k; ++j)
  {
    const std::array<double, 3> rgb = etf::AutomaticColor(j, k, m);
    std::copy(rgb.begin(), rgb.end(), candidate[j].Color);
  }
  this->Impl->Commit(this, std::move(candidate), nullptr, "Automatic colours");
}

void vtkEllipsoidalGaussianTransferFunction::CopyFunctions(
  vtkEllipsoidalGaussianTransferFunction* other)
{
  if (!other)
  {
    vtkErrorMacro(<< "CopyFunctions: null source");
    return;
  }
  this->Impl->Commit(this, other->Impl->Current, nullptr, "Copy");
}

//------------------------------------------------------------------------------
vtkETFEditHistory* vtkEllipsoidalGaussianTransferFunction::GetEditHistory()
{
  return this->Impl->History;
}

void vtkEllipsoidalGaussianTransferFunction::SetEditHistory(vtkETFEditHistory* history)
{
  if (!history)
  {
    vtkErrorMacro(<< "SetEditHistory: null history");
    return;
  }
  // The history is not part of the data: no Modified.
  this->Impl->History = history;
}

void vtkEllipsoidalGaussianTransferFunction::BeginEdit(const char* label)
{
  this->Impl->History->BeginStep(label ? label : "Edit");
}

void vtkEllipsoidalGaussianTransferFunction::EndEdit()
{
  if (!this->Impl->History->EndStep(this->GetState()))
  {
    vtkErrorMacro(<< "EndEdit: no BeginEdit to end");
  }
}

bool vtkEllipsoidalGaussianTransferFunction::Undo()
{
  if (this->Impl->History->GetStepDepth() > 0)
  {
    vtkErrorMacro(<< "Undo: an edit is open (BeginEdit without EndEdit)");
    return false;
  }
  const auto state = this->Impl->History->Undo(this->GetState());
  if (!state)
  {
    return false;
  }
  this->Impl->Restore(this, *state);
  return true;
}

bool vtkEllipsoidalGaussianTransferFunction::Redo()
{
  if (this->Impl->History->GetStepDepth() > 0)
  {
    vtkErrorMacro(<< "Redo: an edit is open (BeginEdit without EndEdit)");
    return false;
  }
  const auto state = this->Impl->History->Redo(this->GetState());
  if (!state)
  {
    return false;
  }
  this->Impl->Restore(this, *state);
  return true;
}

bool vtkEllipsoidalGaussianTransferFunction::CanUndo()
{
  return this->Impl->History->CanUndo();
}

bool vtkEllipsoidalGaussianTransferFunction::CanRedo()
{
  return this->Impl->History->CanRedo();
}

void vtkEllipsoidalGaussianTransferFunction::ClearHistory()
{
  // The ETFs do not change, so neither does the MTime.
  this->Impl->History->Clear();
}

int vtkEllipsoidalGaussianTransferFunction::GetNumberOfUndoSteps()
{
  return this->Impl->History->GetNumberOfUndoSteps();
}

std::shared_ptr<const vtkETFSetState> vtkEllipsoidalGaussianTransferFunction::GetState()
{
  auto state = std::make_shared<vtkETFSetState>();
  state->Functions = this->Impl->Current;
  state->FeatureSpace = CopyOf(this->Impl->FeatureSpace);
  return state;
}

bool vtkEllipsoidalGaussianTransferFunction::SetState(
  const vtkETFSetState& state, const char* label, std::string* error)
{
  for (std::size_t j = 0; j < state.Functions.size(); ++j)
  {
    std::string why;
    if (!state.Functions[j].IsValid(&why))
    {
      if (error)
      {
        *error = "function " + std::to_string(j) + ": " + why;
      }
      return false;
    }
  }
  this->Impl->Commit(this, state.Functions, state.FeatureSpace, label);
  return true;
}

//------------------------------------------------------------------------------
double vtkEllipsoidalGaussianTransferFunction::EvaluateExtinction(const double x[2]) const
{
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]))
  {
    return 0.0; // In no ETF (see the class comment).
  }
  double tau = 0.0;
  for (const Function& f : this->Impl->Current)
  {
    if (f.Visible)
    {
      tau += PeakExtinction(f.PeakOpacity) * f.Falloff(x);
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
  const bool finite = std::isfinite(x[0]) && std::isfinite(x[1]);
  for (const Function& f : this->Impl->Current)
  {
    if (!f.Visible || !finite)
    {
      continue;
    }
    const double tauJ = PeakExtinction(f.PeakOpacity) * f.Falloff(x);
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
void vtkEllipsoidalGaussianTransferFunction::Initialize()
{
  this->Superclass::Initialize();
  Internals& impl = *this->Impl;
  impl.Current.clear();
  vtkNew<vtkETFFeatureSpace> initial;
  impl.CopyFeatureSpace(initial);
  impl.History->Clear();
  this->Modified();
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
  const bool changed = impl.Current != other->Impl->Current ||
    !impl.FeatureSpace->IsEqual(other->Impl->FeatureSpace);
  impl.Current = other->Impl->Current;
  impl.CopyFeatureSpace(other->Impl->FeatureSpace);
  impl.History->Clear();
  if (changed)
  {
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
  this->Impl->Commit(this, this->Impl->Current, space, "Feature space");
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
  Functions candidate;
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
    f.Weight = component.Weight;
    f.PeakOpacity = std::isfinite(component.Weight) ? std::min(std::max(component.Weight, 0.0), 1.0)
                                                    : 0.0;
    f.Locked = component.Locked;
    const std::array<double, 3> rgb = etf::AutomaticColor(j, k, std::min(1, k));
    std::copy(rgb.begin(), rgb.end(), f.Color);
    std::string error;
    if (!f.IsValid(&error))
    {
      vtkErrorMacro(<< "SetFromMixture: component " << j << ": " << error);
      return;
    }
    candidate.push_back(f);
  }
  this->Impl->Commit(this, std::move(candidate), nullptr, "Fit");
}

etf::GaussianMixture vtkEllipsoidalGaussianTransferFunction::ToMixture() const
{
  etf::GaussianMixture mixture(2);
  for (const Function& f : this->Impl->Current)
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
  const Functions& functions = this->Impl->Current;
  os << indent << "NumberOfFunctions: " << functions.size() << "\n";
  const vtkIndent next = indent.GetNextIndent();
  for (std::size_t j = 0; j < functions.size(); ++j)
  {
    const Function& f = functions[j];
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
  os << indent << "FeatureSpace: " << this->Impl->FeatureSpace->Describe() << "\n";
  os << indent << "EditHistory:\n";
  this->Impl->History->PrintSelf(os, next);
}
