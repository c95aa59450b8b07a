#include "vtkEllipsoidalGaussianTransferFunction.h"

#include "vtkCommand.h"
#include "vtkETFSetStorage.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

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

} // namespace

//------------------------------------------------------------------------------
// The storage and its one commit path live in vtkETFSetStorage; this class is
// the API: validation, messages, the data-object interface.
struct vtkEllipsoidalGaussianTransferFunction::Internals : public vtkETFSetStorage
{
  explicit Internals(vtkObject* owner)
    : vtkETFSetStorage(owner)
  {
  }
  unsigned long FeatureSpaceObserver = 0;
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
  : Impl(new Internals(this))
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
  this->Impl->Commit(std::move(candidate), nullptr, "Add");
  return this->GetNumberOfFunctions() - 1;
}

int vtkEllipsoidalGaussianTransferFunction::AddFunctionFromRadii(const double center[2],
  double majorRadius, double minorRadius, double angleDegrees, double peakOpacity,
  const double color[3])
{
  Function shape;
  if (!shape.SetCovarianceFromRadii(majorRadius, minorRadius, DegreesToRadians(angleDegrees)))
  {
    vtkErrorMacro(<< "AddFunctionFromRadii: radii (" << majorRadius << ", " << minorRadius
                  << ") must be positive and finite with a squared ratio of at most "
                  << vtkETFFunctionState::GetMaximumConditionNumber()
                  << " and representable squares; the angle must be finite");
    return -1;
  }
  return this->AddFunction(center, shape.Covariance, peakOpacity, color);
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
  this->Impl->Commit(std::move(candidate), nullptr, "Add component");
  return this->GetNumberOfFunctions() - 1;
}

void vtkEllipsoidalGaussianTransferFunction::RemoveFunction(int index)
{
  etfIndexCheck(index, return );
  Functions candidate = this->Impl->Current;
  candidate.erase(candidate.begin() + index);
  this->Impl->Commit(std::move(candidate), nullptr, "Remove");
}

void vtkEllipsoidalGaussianTransferFunction::RemoveAllFunctions()
{
  this->Impl->Commit(Functions(), nullptr, "Remove all");
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::GetCenter(int index, double center[2]) const
{
  etfIndexCheck(index, center[0] = center[1] = 0.0; return );
  std::copy_n(this->Impl->Current[index].Center, 2, center);
}

void vtkEllipsoidalGaussianTransferFunction::GetCovariance(int index, double covariance[3]) const
{
  etfIndexCheck(index, std::fill_n(covariance, 3, 0.0); return );
  std::copy_n(this->Impl->Current[index].Covariance, 3, covariance);
}

void vtkEllipsoidalGaussianTransferFunction::GetRadii(int index, double radii[2]) const
{
  etfIndexCheck(index, radii[0] = radii[1] = 0.0; return );
  double angle;
  this->Impl->Current[index].GetEllipse(radii, angle);
}

double vtkEllipsoidalGaussianTransferFunction::GetAngle(int index) const
{
  etfIndexCheck(index, return 0.0);
  double radii[2], angle;
  this->Impl->Current[index].GetEllipse(radii, angle);
  return angle * (180.0 / Pi);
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
  if (!this->Impl->Current[index].GetWhitening(whitening))
  {
    // Stored covariances are validated, so this means the algebra disagrees with
    // our positive definiteness test: report rather than hand out garbage.
    vtkErrorMacro(<< "GetWhitening: covariance of ETF " << index << " is not positive definite");
  }
}

// The pointer-returning getters (tuples in Python) copy into per-getter storage.
#define etfPointerGetter(name, scratch)                                                            \
  double* vtkEllipsoidalGaussianTransferFunction::name(int index)                                  \
  {                                                                                                \
    this->name(index, this->Impl->scratch);                                                        \
    return this->Impl->scratch;                                                                    \
  }
etfPointerGetter(GetCenter, CenterScratch);
etfPointerGetter(GetCovariance, CovarianceScratch);
etfPointerGetter(GetRadii, RadiiScratch);
etfPointerGetter(GetColor, ColorScratch);
etfPointerGetter(GetWhitening, WhiteningScratch);

void vtkEllipsoidalGaussianTransferFunction::GetFunctionTable(vtkTable* table) const
{
  if (!table)
  {
    vtkErrorMacro(<< "GetFunctionTable: null table");
    return;
  }
  this->Impl->FillTable(table);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::SetCenter(int index, double x, double y)
{
  this->Impl->Change(index, "SetCenter", "Move", [&](Function& f) {
    f.Center[0] = x;
    f.Center[1] = y;
    return std::isfinite(x) && std::isfinite(y) ? "" : "non-finite center";
  });
}

void vtkEllipsoidalGaussianTransferFunction::Translate(int index, double dx, double dy)
{
  this->Impl->Change(index, "Translate", "Move", [&](Function& f) {
    f.Center[0] += dx;
    f.Center[1] += dy;
    const bool finite = std::isfinite(dx) && std::isfinite(dy) && std::isfinite(f.Center[0]) &&
      std::isfinite(f.Center[1]);
    return finite ? "" : "non-finite offset";
  });
}

void vtkEllipsoidalGaussianTransferFunction::SetCovariance(int index, const double covariance[3])
{
  this->Impl->Change(index, "SetCovariance", "Reshape", [&](Function& f) {
    if (!covariance || !vtkETFFunctionState::IsCovarianceValid(covariance))
    {
      return "covariance is missing, or not positive definite with a condition number of at "
             "most 1e12";
    }
    std::copy_n(covariance, 3, f.Covariance);
    return "";
  });
}

void vtkEllipsoidalGaussianTransferFunction::Rotate(int index, double angleDegrees)
{
  if (angleDegrees == 0.0)
  {
    return;
  }
  this->Impl->Change(index, "Rotate", "Rotate", [&](Function& f) {
    if (!std::isfinite(angleDegrees))
    {
      return "non-finite angle";
    }
    return f.Rotate(DegreesToRadians(angleDegrees)) ? "" : "the rotated covariance is not valid";
  });
}

void vtkEllipsoidalGaussianTransferFunction::Scale(int index, double majorFactor, double minorFactor)
{
  this->Impl->Change(index, "Scale", "Scale", [&](Function& f) {
    if (!std::isfinite(majorFactor) || !std::isfinite(minorFactor) || majorFactor <= 0.0 ||
      minorFactor <= 0.0)
    {
      return "factors must be positive and finite";
    }
    if (majorFactor == 1.0 && minorFactor == 1.0)
    {
      return ""; // the candidate equals the state: no step, no event
    }
    return f.Scale(majorFactor, minorFactor)
      ? ""
      : "the scaled covariance would not be positive definite within the condition-number limit";
  });
}

int vtkEllipsoidalGaussianTransferFunction::Subdivide(int index)
{
  etfIndexCheck(index, return -1);
  Function first, second;
  if (!this->Impl->Current[index].Subdivide(first, second))
  {
    vtkErrorMacro(<< "Subdivide: ETF " << index << " is too thin to subdivide");
    return -1;
  }
  Functions candidate = this->Impl->Current;
  candidate[index] = first;
  candidate.insert(candidate.begin() + index + 1, second);
  this->Impl->Commit(std::move(candidate), nullptr, "Subdivide");
  return index + 1;
}

void vtkEllipsoidalGaussianTransferFunction::SetColor(int index, double r, double g, double b)
{
  this->Impl->Change(index, "SetColor", "Recolour", [&](Function& f) {
    f.Color[0] = r;
    f.Color[1] = g;
    f.Color[2] = b;
    return f.IsValid() ? "" : "components must lie in [0, 1]";
  });
}

void vtkEllipsoidalGaussianTransferFunction::SetPeakOpacity(int index, double opacity)
{
  this->Impl->Change(index, "SetPeakOpacity", "Opacity", [&](Function& f) {
    f.PeakOpacity = std::min(std::max(opacity, 0.0), 1.0);
    return std::isnan(opacity) ? "opacity is NaN" : "";
  });
}

void vtkEllipsoidalGaussianTransferFunction::SetVisibility(int index, bool visible)
{
  this->Impl->Change(index, "SetVisibility", visible ? "Show" : "Hide", [&](Function& f) {
    f.Visible = visible;
    return "";
  });
}

void vtkEllipsoidalGaussianTransferFunction::SetLocked(int index, bool locked)
{
  this->Impl->Change(index, "SetLocked", locked ? "Lock" : "Unlock", [&](Function& f) {
    f.Locked = locked;
    return "";
  });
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
  this->Impl->Commit(std::move(candidate), nullptr, "Automatic colours");
}

void vtkEllipsoidalGaussianTransferFunction::CopyFunctions(
  vtkEllipsoidalGaussianTransferFunction* other)
{
  if (!other)
  {
    vtkErrorMacro(<< "CopyFunctions: null source");
    return;
  }
  this->Impl->Commit(other->Impl->Current, nullptr, "Copy");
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
  return this->Impl->Step(true);
}

bool vtkEllipsoidalGaussianTransferFunction::Redo()
{
  return this->Impl->Step(false);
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
  return this->Impl->Snapshot();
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
  this->Impl->Commit(state.Functions, state.FeatureSpace, label);
  return true;
}

//------------------------------------------------------------------------------
double vtkEllipsoidalGaussianTransferFunction::EvaluateExtinction(const double x[2]) const
{
  return vtkETFFunctionState::Evaluate(this->Impl->Current, x, nullptr);
}

double vtkEllipsoidalGaussianTransferFunction::EvaluateOpacity(const double x[2]) const
{
  return -std::expm1(-this->EvaluateExtinction(x));
}

void vtkEllipsoidalGaussianTransferFunction::EvaluateColor(const double x[2], double color[3]) const
{
  vtkETFFunctionState::Evaluate(this->Impl->Current, x, color);
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::Initialize()
{
  this->Superclass::Initialize();
  this->Impl->Reset();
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
  this->Impl->Commit(this->Impl->Current, space, "Feature space");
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
    const double center[2] = { component.Mean[0], component.Mean[1] };
    // Average the off-diagonal so the stored covariance is exactly symmetric.
    const double covariance[3] = { component.Covariance(0, 0),
      0.5 * (component.Covariance(0, 1) + component.Covariance(1, 0)), component.Covariance(1, 1) };
    const double weight = component.Weight;
    const std::array<double, 3> rgb = etf::AutomaticColor(j, k, std::min(1, k));
    Function f;
    f.Weight = weight;
    f.Locked = component.Locked;
    std::string error;
    if (!MakeFunction(center, covariance, std::isfinite(weight) ? weight : 0.0, rgb.data(), f, error))
    {
      vtkErrorMacro(<< "SetFromMixture: component " << j << ": " << error);
      return;
    }
    candidate.push_back(f);
  }
  this->Impl->Commit(std::move(candidate), nullptr, "Fit");
}

etf::GaussianMixture vtkEllipsoidalGaussianTransferFunction::ToMixture() const
{
  etf::GaussianMixture mixture(2);
  for (const Function& f : this->Impl->Current)
  {
    etf::GaussianComponent component;
    component.Weight = f.Weight;
    component.Mean = Eigen::Vector2d(f.Center[0], f.Center[1]);
    component.Covariance.resize(2, 2); // a MatrixXd: sized before the comma initializer
    component.Covariance << f.Covariance[0], f.Covariance[1], f.Covariance[1], f.Covariance[2];
    component.Locked = f.Locked;
    mixture.Add(component);
  }
  return mixture;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianTransferFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->Impl->Print(os, indent);
}
