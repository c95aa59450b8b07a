#include "vtkEllipsoidalGaussianVolumeInput.h"

#include "vtkDataArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkType.h"
#include "vtkVolumeProperty.h"

#include <sstream>

namespace
{
std::string Quoted(vtkDataArray* array)
{
  const char* name = array ? array->GetName() : nullptr;
  return name && *name ? "'" + std::string(name) + "'" : std::string("(unnamed)");
}

// The array a feature axis names: an empty name is the active point scalars.
vtkDataArray* ArrayOfAxis(vtkImageData* input, vtkETFFeatureSpace* space, int axis)
{
  const std::string name = space->GetArrayName(axis);
  return name.empty() ? input->GetPointData()->GetScalars()
                      : input->GetPointData()->GetArray(name.c_str());
}
} // namespace

//------------------------------------------------------------------------------
float vtkEllipsoidalGaussianVolumeInput::GetTexelCorrection(int dataType)
{
  switch (dataType)
  {
    case VTK_UNSIGNED_CHAR:
      return 255.0f / 256.0f;
    case VTK_SIGNED_CHAR:
      return 127.0f / 128.0f;
    case VTK_UNSIGNED_SHORT:
      return 65535.0f / 65536.0f;
    case VTK_SHORT:
      return 32767.0f / 32768.0f;
    default:
      return 1.0f; // float, or converted to float (and scaled) by VTK on the CPU
  }
}

//------------------------------------------------------------------------------
vtkEllipsoidalGaussianVolumeInput::Result vtkEllipsoidalGaussianVolumeInput::Check(
  vtkImageData* input, vtkDataArray* scalars, int cellFlag, vtkETFFeatureSpace* space,
  vtkVolumeProperty* property, std::string& message)
{
  std::ostringstream why;
  if (!input)
  {
    message = "the input is not a vtkImageData: nothing is drawn";
    return INVALID;
  }
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    message = "the input has no point scalars to render (see SetScalarMode and "
              "SelectScalarArray): nothing is drawn";
    return INVALID;
  }
  if (cellFlag != 0)
  {
    message = "the rendered scalars are cell data: the ETF features are defined on points, "
              "nothing is drawn";
    return INVALID;
  }

  const bool twoFields = space->GetMode() == vtkETFFeatureSpace::TWO_FIELDS;
  const int axes = twoFields ? 2 : 1;
  const int components = scalars->GetNumberOfComponents();
  if (twoFields && ArrayOfAxis(input, space, 0) != ArrayOfAxis(input, space, 1) &&
    ArrayOfAxis(input, space, 0) && ArrayOfAxis(input, space, 1))
  {
    why << "the ETF set's feature space (" << space->Describe() << ") reads two arrays, "
        << Quoted(ArrayOfAxis(input, space, 0)) << " and " << Quoted(ArrayOfAxis(input, space, 1))
        << ": the GPU mapper reads both axes from components of the one array it renders "
           "(combine them with vtkImageAppendComponents); nothing is drawn";
    message = why.str();
    return INVALID;
  }
  for (int axis = 0; axis < axes; ++axis)
  {
    vtkDataArray* array = ArrayOfAxis(input, space, axis);
    const std::string name = space->GetArrayName(axis);
    const int component = space->GetArrayComponent(axis);
    why << "the ETF set's feature space (" << space->Describe() << ") reads component "
        << component << " of "
        << (name.empty() ? std::string("the active point scalars") : "point array '" + name + "'")
        << " on axis " << axis;
    if (!array)
    {
      why << ", which the input does not have; nothing is drawn";
    }
    else if (array != scalars)
    {
      why << ", but the mapper renders " << Quoted(scalars)
          << " (select the array with SelectScalarArray and SetScalarModeToUsePointFieldData); "
             "nothing is drawn";
    }
    else if (component < 0)
    {
      why << ": the tuple magnitude is not read by the GPU mapper (compute it as an array "
             "first); nothing is drawn";
    }
    else if (component >= components || component >= 4)
    {
      why << ", which does not exist: " << Quoted(scalars) << " has " << components
          << " component(s) (the GPU mapper reads the first four at most); nothing is drawn";
    }
    else
    {
      this->Components[axis] = component;
      why.str("");
      continue;
    }
    message = why.str();
    return INVALID;
  }
  if (components >= 3 && property && !property->GetIndependentComponents())
  {
    message = "3 or 4 dependent components (IndependentComponents off) carry no texture scale "
              "and bias in VTK's ray caster: turn IndependentComponents on; nothing is drawn";
    return INVALID;
  }
  this->TwoFields = twoFields;
  if (!twoFields)
  {
    this->Components[1] = this->Components[0];
  }

  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    why << "the input is " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " voxels: rays are cast through the box of voxel centres, which has no volume "
           "unless every axis has at least 2 voxels; nothing is drawn";
    message = why.str();
    return EMPTY;
  }
  return DRAWABLE;
}
