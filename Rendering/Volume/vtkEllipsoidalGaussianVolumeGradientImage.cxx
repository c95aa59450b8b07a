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
#include <string>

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

// (value, |grad|) of component c of a T array into array (two floats a
// voxel, allocated here), |grad| with the histogram's code; returns the count
// of non-finite values. Throws std::bad_alloc when the magnitudes' storage
// (first) or the array cannot be allocated.
template <typename T>
vtkIdType ComputeFeatures(const T* data, int numberOfComponents, int component,
  const int dims[3], const double spacing[3], vtkIdType n, vtkFloatArray* array)
{
  const etf::ValueGradientSource<T> source(data, numberOfComponents, component, dims, spacing);
  const etf::SlabPartition slabs =
    etf::MakeSlabPartition(dims[2], static_cast<std::int64_t>(dims[0]) * dims[1]);
  etf::GradientMagnitudeField field;
  etf::ComputeGradientMagnitudes(source, slabs, field, SMPFor());
  // Our own allocation: a failure throws bad_alloc (reported once by the
  // caller), where vtkFloatArray's would print its own error as well.
  float* out = new float[2 * n];
  array->SetArray(out, 2 * n, 0, vtkAbstractArray::VTK_DATA_ARRAY_DELETE);
  const double* magnitudes = field.Magnitudes.get();
  const T* values = data + component;
  std::atomic<vtkIdType> nonFinite(0);
  vtkSMPTools::For(0, n, 65536, [&](vtkIdType first, vtkIdType last) {
    vtkIdType count = 0;
    for (vtkIdType i = first; i < last; ++i)
    {
      const double value = static_cast<double>(values[i * numberOfComponents]);
      count += std::isfinite(value) ? 0 : 1;
      out[2 * i] = static_cast<float>(value);
      out[2 * i + 1] = static_cast<float>(magnitudes[i]);
    }
    nonFinite += count;
  });
  return nonFinite;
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
  this->Failed = false;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeGradientImage::Update(
  vtkImageData* input, vtkDataArray* scalars, int component, std::string& error)
{
  error.clear();
  // The scalars are the input's point or cell data: their Modified() is in
  // the input's MTime (vtkDataSet::GetMTime includes its attributes'), so the
  // input's MTime and the array's pointer tell a change of either.
  const bool unchanged = scalars == this->BuiltScalars &&
    input->GetMTime() == this->BuiltInputMTime && component == this->BuiltComponent;
  if (unchanged && (this->Array || this->Failed))
  {
    return false; // built, or failed for this input (reported once)
  }
  this->Release();
  this->BuiltScalars = scalars;
  this->BuiltInputMTime = input->GetMTime();
  this->BuiltComponent = component;
  this->Failed = true; // until built
  int dims[3];
  input->GetDimensions(dims);
  double spacing[3];
  input->GetSpacing(spacing);
  const vtkIdType n = input->GetNumberOfPoints();
  const int nc = scalars->GetNumberOfComponents();

  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetNumberOfComponents(2);
  vtkIdType nonFinite = 0;
  try
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(nonFinite =
                         ComputeFeatures(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
                           nc, component, dims, spacing, n, array));
      default:
        error = std::string("the rendered scalars' type (") + scalars->GetDataTypeAsString() +
          ") has no voxel gradient magnitude";
        return true;
    }
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory for the voxel gradient magnitudes (" +
      std::to_string(16 * static_cast<long long>(n)) +
      " bytes while they are computed); not retried until the input or its scalars change";
    return true;
  }
  array->SetName(scalars->GetName() ? scalars->GetName() : "ETFValueGradientMagnitude");
  array->SetComponentName(0, "Value");
  array->SetComponentName(1, "GradientMagnitude");
  this->NonFiniteValues = nonFinite;

  this->Image = vtkSmartPointer<vtkImageData>::New();
  this->Image->CopyStructure(input);
  this->Image->GetPointData()->SetScalars(array);
  this->Array = array;
  this->Failed = false;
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
