#include "vtkEllipsoidalGaussianVolumeGradientSource.h"

#include "vtkEllipsoidalGaussianVolumeMapper.h" // For the GradientMagnitudeSources

#include "vtkDataArray.h"
#include "vtkImageData.h"

namespace
{
// The uploaded image's feature axes: (value, |grad|).
constexpr int UploadedComponents[2] = { 0, 1 };
} // namespace

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeGradientSource::Resolve(int source, vtkIdType maximumBytes,
  bool twoFields, vtkImageData* input, vtkDataArray* scalars, int component, std::string& warning,
  std::string& error)
{
  warning.clear();
  error.clear();
  // AUTOMATIC: UPLOADED while its image (two float32 a voxel) fits the limit.
  const double uploadedBytes = 8.0 * static_cast<double>(scalars->GetNumberOfTuples());
  this->Uploaded = !twoFields &&
    (source == vtkEllipsoidalGaussianVolumeMapper::UPLOADED ||
      (source == vtkEllipsoidalGaussianVolumeMapper::AUTOMATIC &&
        uploadedBytes <= static_cast<double>(maximumBytes)));
  if (!this->Uploaded)
  {
    this->Image.Release();
    return true;
  }
  // Once per input change; a failure leaves the reason in gradientError once.
  std::string gradientError;
  this->Image.Update(input, scalars, component, gradientError);
  if (this->Image.GetArray())
  {
    return true;
  }
  this->Uploaded = false;
  if (source == vtkEllipsoidalGaussianVolumeMapper::AUTOMATIC)
  {
    // AUTOMATIC renders what ON_THE_FLY renders instead of nothing. The
    // failure stays latched (no Release()): no retry until the input changes.
    if (!gradientError.empty()) // once per failure, not once per frame
    {
      warning = "AUTOMATIC gradient magnitude: " + gradientError +
        "; computing it per sample (ON_THE_FLY) instead.";
    }
    return true;
  }
  error = gradientError; // empty after the first report of this failure
  return false;
}

//------------------------------------------------------------------------------
vtkImageData* vtkEllipsoidalGaussianVolumeGradientSource::GetBoxInput(vtkImageData* input) const
{
  return this->Uploaded ? this->Image.GetImage() : input;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkEllipsoidalGaussianVolumeGradientSource::GetRenderedScalars(
  vtkDataArray* scalars) const
{
  return this->Uploaded ? this->Image.GetArray() : scalars;
}

//------------------------------------------------------------------------------
const int* vtkEllipsoidalGaussianVolumeGradientSource::GetComponents(const int* components) const
{
  return this->Uploaded ? UploadedComponents : components;
}
