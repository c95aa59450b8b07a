#include "vtkEllipsoidalGaussianReferenceRenderer.h"

#include "FeatureHistogram.h"       // etf::ValueGradientSource, etf::MakeSlabPartition
#include "GradientMagnitudeField.h" // etf::ComputeGradientMagnitudes: the histogram's |grad|
#include "ReferenceIntegrator.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkETFFeatureSpace.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkEllipsoidalGaussianReferenceRenderer);

namespace
{
// The feature field at voxel centres, interpolated trilinearly. In
// VALUE_GRADIENT_MAGNITUDE it holds (value, gx, gy, gz) with the gradient by
// central differences on clamped indices: trilinear interpolation of that
// field equals the render model's central differences of the interpolated
// field at p +- spacing with clamped positions (both are linear in each cell,
// and they agree at the voxel centres), so one interpolation gives the exact
// feature. With voxel magnitudes (INTERPOLATED_VOXEL_MAGNITUDE) it holds
// (value, |g|) with |g| from the histogram's own code,
// etf::ComputeGradientMagnitudes of Core/GradientMagnitudeField.h (what the
// mapper's UPLOADED image holds: NaN where the value or a neighbour is not
// finite), so the interpolated |g| is the trilinear interpolation of the
// voxel magnitudes. In TWO_FIELDS it holds the two axes' values. Each axis reads
// component c of its array (the tuple magnitude for c = -1), as the set's
// vtkETFFeatureSpace names them; the two arrays may differ.
class VoxelFeatureField : public etf::FeatureSampler
{
public:
  bool Build(
    vtkImageData* image, vtkETFFeatureSpace* space, bool voxelMagnitudes, std::string& error)
  {
    const bool twoFields = space->GetMode() == vtkETFFeatureSpace::TWO_FIELDS;
    vtkDataArray* arrays[2] = { nullptr, nullptr };
    int components[2] = { 0, 0 };
    const vtkIdType count = image->GetNumberOfPoints();
    for (int axis = 0; axis < (twoFields ? 2 : 1); ++axis)
    {
      const std::string name = space->GetArrayName(axis);
      arrays[axis] = name.empty() ? image->GetPointData()->GetScalars()
                                  : image->GetPointData()->GetArray(name.c_str());
      components[axis] = space->GetArrayComponent(axis);
      std::ostringstream why;
      why << "the feature space (" << space->Describe() << ") reads "
          << (name.empty() ? std::string("the active point scalars") : "point array '" + name + "'")
          << " on axis " << axis;
      if (!arrays[axis] || arrays[axis]->GetNumberOfTuples() != count)
      {
        error = why.str() + ", which the input does not have";
        return false;
      }
      if (components[axis] < -1 || components[axis] >= arrays[axis]->GetNumberOfComponents())
      {
        why << ": component " << components[axis] << " does not exist ("
            << arrays[axis]->GetNumberOfComponents() << " component(s))";
        error = why.str();
        return false;
      }
    }
    image->GetDimensions(this->Dimensions);
    image->GetOrigin(this->Origin);
    image->GetSpacing(this->Spacing);
    this->Gradient = !twoFields && !voxelMagnitudes;
    this->Stride = this->Gradient ? 4 : 2;
    this->Field.assign(static_cast<std::size_t>(count) * this->Stride, 0.0);
    auto value = [&](int axis, vtkIdType i) {
      return components[axis] >= 0 ? arrays[axis]->GetComponent(i, components[axis])
                                   : vtkMath::Norm(arrays[axis]->GetTuple(i),
                                       arrays[axis]->GetNumberOfComponents());
    };
    for (vtkIdType i = 0; i < count; ++i)
    {
      this->Field[i * this->Stride] = value(0, i);
      if (twoFields)
      {
        this->Field[i * this->Stride + 1] = value(1, i);
      }
    }
    if (this->Gradient)
    {
      this->ComputeCentralDifferences();
    }
    else if (!twoFields)
    {
      // INTERPOLATED_VOXEL_MAGNITUDE: the values are component 0 of 2.
      const etf::ValueGradientSource<double> source(
        this->Field.data(), 2, 0, this->Dimensions, this->Spacing);
      const etf::SlabPartition slabs = etf::MakeSlabPartition(this->Dimensions[2],
        static_cast<std::int64_t>(this->Dimensions[0]) * this->Dimensions[1]);
      etf::GradientMagnitudeField magnitudes;
      etf::ComputeGradientMagnitudes(
        source, slabs, magnitudes, [](int first, int last, auto&& body) { body(first, last); });
      for (vtkIdType i = 0; i < count; ++i)
      {
        this->Field[2 * i + 1] = magnitudes.Magnitudes[i];
      }
    }
    return true;
  }

  void Evaluate(const double point[3], double features[2]) const override
  {
    double p[3] = { point[0], point[1], point[2] };
    if (this->HasMatrix)
    {
      for (int r = 0; r < 3; ++r)
      {
        p[r] = this->WorldToData[r][0] * point[0] + this->WorldToData[r][1] * point[1] +
          this->WorldToData[r][2] * point[2] + this->WorldToData[r][3];
      }
    }
    double values[4];
    this->Interpolate(p, values);
    features[0] = values[0];
    features[1] = this->Gradient
      ? std::sqrt(values[1] * values[1] + values[2] * values[2] + values[3] * values[3])
      : values[1];
  }

  void SetWorldToData(const double m[4][4], bool hasMatrix)
  {
    this->HasMatrix = hasMatrix;
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        this->WorldToData[r][c] = m[r][c];
      }
    }
  }

private:
  std::size_t Index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(k) * this->Dimensions[1] + j) * this->Dimensions[0] + i;
  }

  void ComputeCentralDifferences()
  {
    const int* n = this->Dimensions;
    for (int k = 0; k < n[2]; ++k)
    {
      for (int j = 0; j < n[1]; ++j)
      {
        for (int i = 0; i < n[0]; ++i)
        {
          const int lo[3] = { std::max(i - 1, 0), std::max(j - 1, 0), std::max(k - 1, 0) };
          const int hi[3] = { std::min(i + 1, n[0] - 1), std::min(j + 1, n[1] - 1),
            std::min(k + 1, n[2] - 1) };
          double* out = &this->Field[this->Index(i, j, k) * 4];
          out[1] = (this->Field[this->Index(hi[0], j, k) * 4] -
                     this->Field[this->Index(lo[0], j, k) * 4]) / (2.0 * this->Spacing[0]);
          out[2] = (this->Field[this->Index(i, hi[1], k) * 4] -
                     this->Field[this->Index(i, lo[1], k) * 4]) / (2.0 * this->Spacing[1]);
          out[3] = (this->Field[this->Index(i, j, hi[2]) * 4] -
                     this->Field[this->Index(i, j, lo[2]) * 4]) / (2.0 * this->Spacing[2]);
        }
      }
    }
  }

  void Interpolate(const double p[3], double* values) const
  {
    int base[3];
    double w[3];
    for (int a = 0; a < 3; ++a)
    {
      const int n = this->Dimensions[a];
      double u = (p[a] - this->Origin[a]) / this->Spacing[a];
      u = std::min(std::max(u, 0.0), static_cast<double>(n - 1));
      int i = n > 1 ? std::min(static_cast<int>(u), n - 2) : 0;
      base[a] = i;
      w[a] = n > 1 ? u - i : 0.0;
    }
    const int step[3] = { this->Dimensions[0] > 1 ? 1 : 0, this->Dimensions[1] > 1 ? 1 : 0,
      this->Dimensions[2] > 1 ? 1 : 0 };
    for (int c = 0; c < this->Stride; ++c)
    {
      values[c] = 0.0;
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
      const double weight = (di ? w[0] : 1.0 - w[0]) * (dj ? w[1] : 1.0 - w[1]) *
        (dk ? w[2] : 1.0 - w[2]);
      if (weight == 0.0)
      {
        continue;
      }
      const double* v = &this->Field[this->Index(base[0] + di * step[0], base[1] + dj * step[1],
                                       base[2] + dk * step[2]) * this->Stride];
      for (int c = 0; c < this->Stride; ++c)
      {
        values[c] += weight * v[c];
      }
    }
  }

  int Dimensions[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  bool Gradient = true;
  int Stride = 4;
  std::vector<double> Field;
  bool HasMatrix = false;
  double WorldToData[4][4];
};

// Slab intersection of p0 + t d with an axis-aligned box; false if missed.
bool IntersectBox(const double bounds[6], const double p0[3], const double d[3], double& tMin,
  double& tMax)
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a], hi = bounds[2 * a + 1];
    if (d[a] == 0.0)
    {
      if (p0[a] < lo || p0[a] > hi)
      {
        return false;
      }
      continue;
    }
    double t0 = (lo - p0[a]) / d[a];
    double t1 = (hi - p0[a]) / d[a];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
  }
  return tMax > tMin;
}

void TransformPoint(const vtkMatrix4x4* m, const double in[4], double out[3])
{
  double h[4];
  for (int r = 0; r < 4; ++r)
  {
    h[r] = m->GetElement(r, 0) * in[0] + m->GetElement(r, 1) * in[1] +
      m->GetElement(r, 2) * in[2] + m->GetElement(r, 3) * in[3];
  }
  for (int r = 0; r < 3; ++r)
  {
    out[r] = h[r] / h[3];
  }
}
} // namespace

struct vtkEllipsoidalGaussianReferenceRenderer::Internals
{
  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Functions;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkImageData> Output = vtkSmartPointer<vtkImageData>::New();
  VoxelFeatureField Field;
  vtkMTimeType FieldTime = 0;
  vtkMTimeType FieldSpaceTime = 0;
  vtkImageData* FieldInput = nullptr;
  vtkETFFeatureSpace* FieldSpace = nullptr;
  int FieldDefinition = -1;
  // The feature space without a transfer function (EvaluateFeatures).
  vtkNew<vtkETFFeatureSpace> DefaultSpace;

  vtkETFFeatureSpace* Space()
  {
    return this->Functions ? this->Functions->GetFeatureSpace() : this->DefaultSpace.Get();
  }

  // Builds the field when the input or the feature space changed.
  bool PrepareField(int definition, std::string& error)
  {
    vtkETFFeatureSpace* space = this->Space();
    if (this->FieldInput == this->Input && this->FieldSpace == space &&
      this->FieldDefinition == definition &&
      this->FieldTime >= this->Input->GetMTime() && this->FieldSpaceTime == space->GetMTime())
    {
      return true;
    }
    this->FieldInput = nullptr;
    if (!this->Field.Build(this->Input, space,
          definition ==
            vtkEllipsoidalGaussianReferenceRenderer::INTERPOLATED_VOXEL_MAGNITUDE,
          error))
    {
      return false;
    }
    this->FieldDefinition = definition;
    this->FieldInput = this->Input;
    this->FieldSpace = space;
    this->FieldTime = this->Input->GetMTime();
    this->FieldSpaceTime = space->GetMTime();
    return true;
  }
};

vtkEllipsoidalGaussianReferenceRenderer::vtkEllipsoidalGaussianReferenceRenderer()
  : Impl(new Internals)
{
}

vtkEllipsoidalGaussianReferenceRenderer::~vtkEllipsoidalGaussianReferenceRenderer()
{
  delete this->Impl;
}

void vtkEllipsoidalGaussianReferenceRenderer::SetInputData(vtkImageData* input)
{
  this->Impl->Input = input;
  this->Modified();
}
vtkImageData* vtkEllipsoidalGaussianReferenceRenderer::GetInput()
{
  return this->Impl->Input;
}
void vtkEllipsoidalGaussianReferenceRenderer::SetTransferFunction(
  vtkEllipsoidalGaussianTransferFunction* functions)
{
  this->Impl->Functions = functions;
  this->Modified();
}
vtkEllipsoidalGaussianTransferFunction* vtkEllipsoidalGaussianReferenceRenderer::GetTransferFunction()
{
  return this->Impl->Functions;
}
void vtkEllipsoidalGaussianReferenceRenderer::SetCamera(vtkCamera* camera)
{
  this->Impl->Camera = camera;
  this->Modified();
}
vtkCamera* vtkEllipsoidalGaussianReferenceRenderer::GetCamera()
{
  return this->Impl->Camera;
}
void vtkEllipsoidalGaussianReferenceRenderer::SetVolumeProperty(vtkVolumeProperty* property)
{
  this->Impl->Property = property;
  this->Modified();
}
vtkVolumeProperty* vtkEllipsoidalGaussianReferenceRenderer::GetVolumeProperty()
{
  return this->Impl->Property;
}
void vtkEllipsoidalGaussianReferenceRenderer::SetVolume(vtkVolume* volume)
{
  this->Impl->Volume = volume;
  this->Modified();
}
vtkVolume* vtkEllipsoidalGaussianReferenceRenderer::GetVolume()
{
  return this->Impl->Volume;
}
vtkImageData* vtkEllipsoidalGaussianReferenceRenderer::GetOutput()
{
  return this->Impl->Output;
}

namespace
{
void SetWorldToData(vtkVolume* volume, VoxelFeatureField& field)
{
  double m[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
  bool hasMatrix = false;
  if (volume)
  {
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(volume->GetMatrix(), inverse);
    hasMatrix = !inverse->IsIdentity();
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        m[r][c] = inverse->GetElement(r, c);
      }
    }
  }
  field.SetWorldToData(m, hasMatrix);
}
} // namespace

bool vtkEllipsoidalGaussianReferenceRenderer::EvaluateFeatures(
  const double worldPoint[3], double features[2])
{
  std::string error;
  if (!this->Impl->Input || !this->Impl->PrepareField(this->GradientMagnitudeDefinition, error))
  {
    return false;
  }
  SetWorldToData(this->Impl->Volume, this->Impl->Field);
  this->Impl->Field.Evaluate(worldPoint, features);
  return true;
}

bool vtkEllipsoidalGaussianReferenceRenderer::Render()
{
  Internals& impl = *this->Impl;
  if (!impl.Input || !impl.Functions || !impl.Camera)
  {
    vtkErrorMacro("Render needs an input, a transfer function and a camera.");
    return false;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1)
  {
    vtkErrorMacro("Invalid image size " << this->ImageSize[0] << " x " << this->ImageSize[1]);
    return false;
  }
  int dims[3];
  impl.Input->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    vtkErrorMacro("Empty input volume.");
    return false;
  }
  std::string error;
  if (!impl.PrepareField(this->GradientMagnitudeDefinition, error))
  {
    vtkErrorMacro(<< "Cannot render: " << error << ".");
    return false;
  }
  SetWorldToData(impl.Volume, impl.Field);

  // The visible ETFs with their extinction per world unit.
  const double unitDistance =
    impl.Property ? impl.Property->GetScalarOpacityUnitDistance(0) : 1.0;
  std::vector<etf::ReferenceFunction> functions;
  for (int j = 0; j < impl.Functions->GetNumberOfFunctions(); ++j)
  {
    if (!impl.Functions->GetVisibility(j))
    {
      continue;
    }
    etf::ReferenceFunction f;
    impl.Functions->GetCenter(j, f.Center);
    impl.Functions->GetWhitening(j, f.Whitening);
    impl.Functions->GetColor(j, f.Color);
    f.Extinction = etf::ExtinctionFromPeakOpacity(impl.Functions->GetPeakOpacity(j), unitDistance);
    functions.push_back(f);
  }

  const int width = this->ImageSize[0];
  const int height = this->ImageSize[1];
  vtkNew<vtkDoubleArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  rgba->Fill(0.0);
  impl.Output->Initialize();
  impl.Output->SetDimensions(width, height, 1);
  impl.Output->GetPointData()->SetScalars(rgba);

  // World <-> NDC for this image's aspect; rays through the pixel centres.
  vtkNew<vtkMatrix4x4> ndcToWorld;
  ndcToWorld->DeepCopy(impl.Camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1.0, 1.0));
  ndcToWorld->Invert();
  vtkNew<vtkMatrix4x4> worldToData;
  if (impl.Volume)
  {
    vtkMatrix4x4::Invert(impl.Volume->GetMatrix(), worldToData);
  }
  double bounds[6];
  impl.Input->GetBounds(bounds);
  double spacing[3];
  impl.Input->GetSpacing(spacing);
  const double voxel = std::min({ std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2]) });

  etf::ReferenceIntegrator prototype;
  prototype.SetFunctions(functions);
  prototype.SetTolerance(this->Tolerance);
  prototype.SetRelativeTolerance(this->RelativeTolerance);
  prototype.SetTerminationTransmittance(this->TerminationTransmittance);
  prototype.SetColorQuadratureNodes(this->ColorQuadratureNodes);
  std::atomic<long long> subSteps(0);
  const VoxelFeatureField& field = impl.Field;
  double* out = rgba->GetPointer(0);
  const double maximumStep = this->MaximumStep;
  const double minimumStep = std::min(this->MinimumStep, this->MaximumStep);

  vtkSMPTools::For(0, height, [&](vtkIdType rowBegin, vtkIdType rowEnd) {
    etf::ReferenceIntegrator integrator(prototype);
    long long localSteps = 0;
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const double x = 2.0 * (i + 0.5) / width - 1.0;
        const double y = 2.0 * (j + 0.5) / height - 1.0;
        const double nearNDC[4] = { x, y, -1.0, 1.0 };
        const double farNDC[4] = { x, y, 1.0, 1.0 };
        double nearWorld[3], farWorld[3];
        TransformPoint(ndcToWorld, nearNDC, nearWorld);
        TransformPoint(ndcToWorld, farNDC, farWorld);
        double direction[3] = { farWorld[0] - nearWorld[0], farWorld[1] - nearWorld[1],
          farWorld[2] - nearWorld[2] };
        const double rayLength = std::sqrt(direction[0] * direction[0] +
          direction[1] * direction[1] + direction[2] * direction[2]);
        if (!(rayLength > 0.0) || !std::isfinite(rayLength))
        {
          continue;
        }
        for (double& d : direction)
        {
          d /= rayLength;
        }
        // The box test in data coordinates; t stays the world length.
        double dataOrigin[3], dataDirection[3];
        const double o4[4] = { nearWorld[0], nearWorld[1], nearWorld[2], 1.0 };
        TransformPoint(worldToData, o4, dataOrigin);
        for (int r = 0; r < 3; ++r)
        {
          dataDirection[r] = worldToData->GetElement(r, 0) * direction[0] +
            worldToData->GetElement(r, 1) * direction[1] +
            worldToData->GetElement(r, 2) * direction[2];
        }
        double tMin = 0.0, tMax = rayLength;
        if (!IntersectBox(bounds, dataOrigin, dataDirection, tMin, tMax))
        {
          continue;
        }
        // Steps are given in voxels of data space; convert to world length.
        const double dataPerWorld = std::sqrt(dataDirection[0] * dataDirection[0] +
          dataDirection[1] * dataDirection[1] + dataDirection[2] * dataDirection[2]);
        integrator.SetMaximumStep(maximumStep * voxel / dataPerWorld);
        integrator.SetMinimumStep(minimumStep * voxel / dataPerWorld);
        const etf::ReferenceRayResult r =
          integrator.Integrate(field, nearWorld, direction, tMin, tMax);
        double* pixel = out + 4 * (static_cast<std::size_t>(j) * width + i);
        pixel[0] = r.Color[0];
        pixel[1] = r.Color[1];
        pixel[2] = r.Color[2];
        pixel[3] = r.Opacity;
        localSteps += r.SubSteps;
      }
    }
    subSteps += localSteps;
  });
  this->LastSubSteps = subSteps;
  return true;
}

void vtkEllipsoidalGaussianReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Impl->Input.Get() << "\n";
  os << indent << "TransferFunction: " << this->Impl->Functions.Get() << "\n";
  os << indent << "Camera: " << this->Impl->Camera.Get() << "\n";
  os << indent << "VolumeProperty: " << this->Impl->Property.Get() << "\n";
  os << indent << "Volume: " << this->Impl->Volume.Get() << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "FeatureSpace: " << this->Impl->Space()->Describe() << "\n";
  os << indent << "MaximumStep: " << this->MaximumStep << " voxels\n";
  os << indent << "MinimumStep: " << this->MinimumStep << " voxels\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "TerminationTransmittance: " << this->TerminationTransmittance << "\n";
  os << indent << "ColorQuadratureNodes: " << this->ColorQuadratureNodes << "\n";
  os << indent << "GradientMagnitudeDefinition: "
     << (this->GradientMagnitudeDefinition == INTERPOLATED_VOXEL_MAGNITUDE
            ? "InterpolatedVoxelMagnitude"
            : "MagnitudeOfInterpolatedGradient")
     << "\n";
  os << indent << "LastSubSteps: " << this->LastSubSteps << "\n";
}
