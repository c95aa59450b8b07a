#include "vtkEllipsoidalGaussianVolumeGradientImage.h"

#include "FeatureHistogram.h"       // etf::ValueGradientSource, etf::MakeSlabPartition
#include "GradientMagnitudeField.h" // etf::ComputeGradientMagnitudes: the histogram's |grad|

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <atomic>
#include <cmath>
#include <new>

namespace
{
// vtkSMPTools::For for the Core kernel (the parallelFor of Core/FeatureHistogram.h).
struct SMPFor
{
  template <typename Body>
  void operator()(int first, int last, Body&& body) const
  {
    vtkSMPTools::For(first, last, 1,
      [&](vtkIdType s0, vtkIdType s1) { body(static_cast<int>(s0), static_cast<int>(s1)); });
  }
};

// Voxel |grad| of component c of a T array, with the histogram's code.
template <typename T>
void ComputeMagnitudes(const T* data, int numberOfComponents, int component, const int dims[3],
  const double spacing[3], etf::GradientMagnitudeField& field)
{
  const etf::ValueGradientSource<T> source(data, numberOfComponents, component, dims, spacing);
  const etf::SlabPartition slabs =
    etf::MakeSlabPartition(dims[2], static_cast<std::int64_t>(dims[0]) * dims[1]);
  etf::ComputeGradientMagnitudes(source, slabs, field, SMPFor());
}
} // namespace

vtkEllipsoidalGaussianVolumeGradientImage::vtkEllipsoidalGaussianVolumeGradientImage() = default;
vtkEllipsoidalGaussianVolumeGradientImage::~vtkEllipsoidalGaussianVolumeGradientImage() = default;

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeGradientImage::Release()
{
  this->Image = nullptr;
  this->Array = nullptr;
  this->BuiltScalars = nullptr;
  this->BuiltComponent = -1;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeGradientImage::Update(
  vtkImageData* input, vtkDataArray* scalars, int component, std::string& error)
{
  if (this->Array && scalars == this->BuiltScalars &&
    scalars->GetMTime() == this->BuiltScalarsMTime && input->GetMTime() == this->BuiltInputMTime &&
    component == this->BuiltComponent)
  {
    return false;
  }
  this->Release();
  int dims[3];
  input->GetDimensions(dims);
  double spacing[3];
  input->GetSpacing(spacing);
  const vtkIdType n = input->GetNumberOfPoints();
  const int nc = scalars->GetNumberOfComponents();

  etf::GradientMagnitudeField field;
  vtkSmartPointer<vtkFloatArray> array;
  try
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(ComputeMagnitudes(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
        nc, component, dims, spacing, field));
      default:
        error = std::string("the rendered scalars' type (") + scalars->GetDataTypeAsString() +
          ") has no voxel gradient magnitude";
        return true;
    }
    array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetNumberOfComponents(2);
    array->SetNumberOfTuples(n);
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory for the voxel gradient magnitudes (" +
      std::to_string(16 * static_cast<long long>(n)) + " bytes while they are computed)";
    return true;
  }
  array->SetName(scalars->GetName() ? scalars->GetName() : "ETFValueGradientMagnitude");
  array->SetComponentName(0, "Value");
  array->SetComponentName(1, "GradientMagnitude");

  // (value, |grad|) as float, and the count of non-finite values.
  float* out = array->GetPointer(0);
  const double* magnitudes = field.Magnitudes.get();
  std::atomic<vtkIdType> nonFinite(0);
  vtkSMPTools::For(0, n, 65536, [&](vtkIdType first, vtkIdType last) {
    vtkIdType count = 0;
    for (vtkIdType i = first; i < last; ++i)
    {
      const double value = scalars->GetComponent(i, component);
      count += std::isfinite(value) ? 0 : 1;
      out[2 * i] = static_cast<float>(value);
      out[2 * i + 1] = static_cast<float>(magnitudes[i]);
    }
    nonFinite += count;
  });
  this->NonFiniteValues = nonFinite;

  this->Image = vtkSmartPointer<vtkImageData>::New();
  this->Image->CopyStructure(input);
  this->Image->GetPointData()->SetScalars(array);
  this->Array = array;
  this->BuiltScalars = scalars;
  this->BuiltScalarsMTime = scalars->GetMTime();
  this->BuiltInputMTime = input->GetMTime();
  this->BuiltComponent = component;
  ++this->Computations;
  return true;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeGradientImage::Substitute(
  vtkImageData* copy, vtkDataArray* rendered) const
{
  // The (value, |grad|) array carries the rendered array's name and replaces
  // it in the copy's point data (vtkFieldData::AddArray replaces an array of
  // the same name in place: same index, so selection by name or id finds it;
  // SetScalars when it was the active scalars). A new array differs from the
  // texture's loaded scalars, so the superclass uploads it; an unchanged one
  // is not uploaded again.
  vtkDataArray* gradient = this->Array;
  if (!gradient || !rendered || rendered == gradient)
  {
    return false;
  }
  if (rendered == copy->GetPointData()->GetScalars())
  {
    copy->GetPointData()->SetScalars(gradient);
  }
  else
  {
    copy->GetPointData()->AddArray(gradient);
  }
  return true;
}
