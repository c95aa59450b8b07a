#include "vtkETFFeatureSpace.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkETFFeatureSpace);

vtkETFFeatureSpace::vtkETFFeatureSpace() = default;
vtkETFFeatureSpace::~vtkETFFeatureSpace() = default;

namespace
{
bool ValidAxis(int axis)
{
  return axis == 0 || axis == 1;
}
}

//------------------------------------------------------------------------------
const char* vtkETFFeatureSpace::GetModeAsString() const
{
  return this->Mode == TWO_FIELDS ? "TwoFields" : "ValueGradientMagnitude";
}

int vtkETFFeatureSpace::GetModeFromString(const char* name)
{
  if (name && !std::strcmp(name, "ValueGradientMagnitude"))
  {
    return VALUE_GRADIENT_MAGNITUDE;
  }
  if (name && !std::strcmp(name, "TwoFields"))
  {
    return TWO_FIELDS;
  }
  return -1;
}

//------------------------------------------------------------------------------
void vtkETFFeatureSpace::SetMode(int mode)
{
  if (mode != VALUE_GRADIENT_MAGNITUDE && mode != TWO_FIELDS)
  {
    vtkErrorMacro(<< "SetMode: " << mode << " is not VALUE_GRADIENT_MAGNITUDE (0) or TWO_FIELDS (1)");
    return;
  }
  if (this->Mode != mode)
  {
    this->Mode = mode;
    this->Modified();
  }
}

void vtkETFFeatureSpace::SetArrayName(int axis, const char* name)
{
  if (!ValidAxis(axis))
  {
    vtkErrorMacro(<< "SetArrayName: axis " << axis << " is not 0 or 1");
    return;
  }
  const std::string value = name ? name : "";
  if (this->ArrayNames[axis] != value)
  {
    this->ArrayNames[axis] = value;
    this->Modified();
  }
}

const char* vtkETFFeatureSpace::GetArrayName(int axis) const
{
  return ValidAxis(axis) ? this->ArrayNames[axis].c_str() : "";
}

void vtkETFFeatureSpace::SetArrayComponent(int axis, int component)
{
  if (!ValidAxis(axis) || component < -1)
  {
    vtkErrorMacro(<< "SetArrayComponent: axis " << axis << " / component " << component
                  << " invalid (axis 0 or 1, component >= -1)");
    return;
  }
  if (this->ArrayComponents[axis] != component)
  {
    this->ArrayComponents[axis] = component;
    this->Modified();
  }
}

int vtkETFFeatureSpace::GetArrayComponent(int axis) const
{
  return ValidAxis(axis) ? this->ArrayComponents[axis] : 0;
}

//------------------------------------------------------------------------------
void vtkETFFeatureSpace::SetAxisLabel(int axis, const char* label)
{
  if (!ValidAxis(axis))
  {
    vtkErrorMacro(<< "SetAxisLabel: axis " << axis << " is not 0 or 1");
    return;
  }
  const std::string value = label ? label : "";
  if (this->AxisLabels[axis] != value)
  {
    this->AxisLabels[axis] = value;
    this->Modified();
  }
}

const char* vtkETFFeatureSpace::GetExplicitAxisLabel(int axis) const
{
  return ValidAxis(axis) ? this->AxisLabels[axis].c_str() : "";
}

std::string vtkETFFeatureSpace::GetAxisLabel(int axis) const
{
  if (!ValidAxis(axis))
  {
    return std::string();
  }
  if (!this->AxisLabels[axis].empty())
  {
    return this->AxisLabels[axis];
  }
  auto field = [this](int a) {
    std::ostringstream text;
    text << (this->ArrayNames[a].empty() ? std::string("scalars") : this->ArrayNames[a]);
    if (this->ArrayComponents[a] < 0)
    {
      text << " magnitude";
    }
    else if (this->ArrayComponents[a] > 0 || this->Mode == TWO_FIELDS)
    {
      text << "[" << this->ArrayComponents[a] << "]";
    }
    return text.str();
  };
  if (this->Mode == VALUE_GRADIENT_MAGNITUDE)
  {
    return axis == 0 ? "value (" + field(0) + ")" : "gradient magnitude (per world unit)";
  }
  return field(axis);
}

//------------------------------------------------------------------------------
bool vtkETFFeatureSpace::IsCompatible(vtkETFFeatureSpace* other) const
{
  if (!other || other->Mode != this->Mode)
  {
    return false;
  }
  const int axes = this->Mode == TWO_FIELDS ? 2 : 1;
  for (int a = 0; a < axes; ++a)
  {
    const std::string& mine = this->ArrayNames[a];
    const std::string& theirs = other->ArrayNames[a];
    if (!mine.empty() && !theirs.empty() && mine != theirs)
    {
      return false;
    }
    if (this->ArrayComponents[a] != other->ArrayComponents[a])
    {
      return false;
    }
  }
  return true;
}

bool vtkETFFeatureSpace::IsEqual(vtkETFFeatureSpace* other) const
{
  if (!other || other->Mode != this->Mode)
  {
    return false;
  }
  for (int a = 0; a < 2; ++a)
  {
    if (this->ArrayNames[a] != other->ArrayNames[a] ||
      this->ArrayComponents[a] != other->ArrayComponents[a] ||
      this->AxisLabels[a] != other->AxisLabels[a])
    {
      return false;
    }
  }
  return true;
}

std::string vtkETFFeatureSpace::Describe() const
{
  std::ostringstream text;
  text << this->GetModeAsString() << ": " << this->GetAxisLabel(0) << " x "
       << this->GetAxisLabel(1);
  return text.str();
}

//------------------------------------------------------------------------------
void vtkETFFeatureSpace::DeepCopy(vtkETFFeatureSpace* other)
{
  if (!other)
  {
    vtkErrorMacro(<< "DeepCopy: null source");
    return;
  }
  if (this->IsEqual(other))
  {
    return;
  }
  this->Mode = other->Mode;
  for (int a = 0; a < 2; ++a)
  {
    this->ArrayNames[a] = other->ArrayNames[a];
    this->ArrayComponents[a] = other->ArrayComponents[a];
    this->AxisLabels[a] = other->AxisLabels[a];
  }
  this->Modified();
}

void vtkETFFeatureSpace::Reset()
{
  vtkNew<vtkETFFeatureSpace> initial;
  this->DeepCopy(initial);
}

//------------------------------------------------------------------------------
void vtkETFFeatureSpace::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  for (int a = 0; a < 2; ++a)
  {
    os << indent << "Axis " << a << ": array \"" << this->ArrayNames[a] << "\" component "
       << this->ArrayComponents[a] << " label \"" << this->GetAxisLabel(a) << "\"\n";
  }
}
