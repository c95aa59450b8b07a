#include "vtkETFSetStorage.h"

#include "vtkDoubleArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

namespace
{
vtkSmartPointer<vtkETFFeatureSpace> CopyOf(vtkETFFeatureSpace* space)
{
  auto copy = vtkSmartPointer<vtkETFFeatureSpace>::New();
  copy->DeepCopy(space);
  return copy;
}
}

vtkETFSetStorage::vtkETFSetStorage(vtkObject* owner)
  : History(vtkSmartPointer<vtkETFEditHistory>::New())
  , Owner(owner)
{
}

std::shared_ptr<const vtkETFSetState> vtkETFSetStorage::Snapshot() const
{
  auto state = std::make_shared<vtkETFSetState>();
  state->Functions = this->Current;
  state->FeatureSpace = CopyOf(this->FeatureSpace);
  return state;
}

void vtkETFSetStorage::CopyFeatureSpace(vtkETFFeatureSpace* space)
{
  this->ChangingFeatureSpace = true;
  this->FeatureSpace->DeepCopy(space);
  this->ChangingFeatureSpace = false;
}

void vtkETFSetStorage::Commit(Functions candidate, vtkETFFeatureSpace* space, const char* label)
{
  const bool sameSpace = !space || space->IsEqual(this->FeatureSpace);
  if (sameSpace && candidate == this->Current)
  {
    return;
  }
  // The previous ETFs move into the snapshot: no copy of them is made.
  auto before = std::make_shared<vtkETFSetState>();
  before->Functions = std::move(this->Current);
  before->FeatureSpace = CopyOf(this->FeatureSpace);
  this->Current = std::move(candidate);
  if (!sameSpace)
  {
    this->CopyFeatureSpace(space);
  }
  this->History->Record(before, label);
  this->Owner->Modified();
}

void vtkETFSetStorage::Restore(const vtkETFSetState& state)
{
  this->Current = state.Functions;
  if (state.FeatureSpace)
  {
    this->CopyFeatureSpace(state.FeatureSpace);
  }
  this->Owner->Modified();
}

bool vtkETFSetStorage::Step(bool undo)
{
  if (this->History->GetStepDepth() > 0)
  {
    this->Error(std::string(undo ? "Undo" : "Redo") + ": an edit is open (BeginEdit without EndEdit)");
    return false;
  }
  const auto current = this->Snapshot();
  const auto state = undo ? this->History->Undo(current) : this->History->Redo(current);
  if (state)
  {
    this->Restore(*state);
  }
  return state != nullptr;
}

void vtkETFSetStorage::Reset()
{
  this->Current.clear();
  vtkNew<vtkETFFeatureSpace> initial;
  this->CopyFeatureSpace(initial);
  this->History->Clear();
}

bool vtkETFSetStorage::CheckIndex(int index, const char* method) const
{
  if (index >= 0 && index < static_cast<int>(this->Current.size()))
  {
    return true;
  }
  this->Error(std::string(method) + ": ETF index " + std::to_string(index) + " out of range [0, " +
    std::to_string(this->Current.size()) + ")");
  return false;
}

void vtkETFSetStorage::Error(const std::string& message) const
{
  vtkErrorWithObjectMacro(this->Owner, << message);
}

//------------------------------------------------------------------------------
void vtkETFSetStorage::FillTable(vtkTable* table) const
{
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
  for (const vtkETFFunctionState& f : this->Current)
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

void vtkETFSetStorage::Print(ostream& os, vtkIndent indent) const
{
  os << indent << "NumberOfFunctions: " << this->Current.size() << "\n";
  const vtkIndent next = indent.GetNextIndent();
  for (std::size_t j = 0; j < this->Current.size(); ++j)
  {
    const vtkETFFunctionState& f = this->Current[j];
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
  os << indent << "FeatureSpace: " << this->FeatureSpace->Describe() << "\n";
  os << indent << "EditHistory:\n";
  this->History->PrintSelf(os, next);
}
