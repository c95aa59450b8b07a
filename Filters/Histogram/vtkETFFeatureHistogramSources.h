// Private to vtkETFFeatureHistogram.cxx: the feature sources of TWO_FIELDS
// and of an empty piece for the kernel (Core/FeatureHistogram.h), and the
// kept gradient magnitudes with what they were computed from.
#ifndef vtkETFFeatureHistogramSources_h
#define vtkETFFeatureHistogramSources_h

#include "vtkDataArray.h"
#include "vtkETFFeatureHistogram.h"

#include "FeatureHistogram.h"
#include "GradientMagnitudeField.h"

#include <algorithm>
#include <cmath>

namespace vtketf_histogram
{
// Any two arrays / components (or tuple magnitudes); datasets in this mode are
// small, so the virtual GetComponent is good enough.
struct TwoFieldSource
{
  vtkDataArray* Arrays[2];
  int Components[2];
  int GridDims[3];
  int Dims[3]; // of Owned
  etf::PointBox Owned;
  etf::PointFilter Filter;

  static double FeatureOf(vtkDataArray* array, int component, vtkIdType id)
  {
    if (component >= 0)
    {
      return array->GetComponent(id, component);
    }
    double sum = 0.0;
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      const double v = array->GetComponent(id, c);
      sum += v * v;
    }
    return std::sqrt(sum);
  }

  template <typename Visit>
  void VisitRow(int j, int k, Visit&& visit) const
  {
    etf::VisitBoxRow(this->Owned, this->GridDims, this->Filter, j, k,
      [this](int gj, int gk, int i0, int i1, auto&& v) {
        const vtkIdType row =
          static_cast<vtkIdType>(this->GridDims[0]) * (gj + static_cast<vtkIdType>(this->GridDims[1]) * gk);
        for (int i = i0; i < i1; ++i)
        {
          const double f0 = FeatureOf(this->Arrays[0], this->Components[0], row + i);
          const double f1 = FeatureOf(this->Arrays[1], this->Components[1], row + i);
          v(f0, f1, std::isfinite(f0) && std::isfinite(f1));
        }
      },
      visit);
  }
};

// A piece without points: its (empty) range and counts still go through
// the reduction hooks, so that every piece of a distributed run takes part.
struct EmptySource
{
  int Dims[3] = { 0, 0, 0 };
  template <typename Visit>
  void VisitRow(int, int, Visit&&) const
  {
  }
};

} // namespace vtketf_histogram

// The gradient magnitudes of the last execution (VALUE_GRADIENT_MAGNITUDE),
// and what they were computed from: an execution whose key is the same
// (only the bins or the ranges changed) bins them again without the gradient.
struct vtkETFFeatureHistogram::FeatureCache
{
  struct Key
  {
    const void* Data = nullptr;
    vtkMTimeType DataTime = 0;
    int DataType = -1, Components = 0, Component = 0;
    int GridDims[3] = { 0, 0, 0 };
    double Spacing[3] = { 0.0, 0.0, 0.0 };
    int OwnedBegin[3] = { 0, 0, 0 }, OwnedEnd[3] = { 0, 0, 0 };
    const void* Flags = nullptr;
    vtkMTimeType FlagsTime = 0;
    int Mask = 0;

    bool operator==(const Key& o) const
    {
      return this->Data == o.Data && this->DataTime == o.DataTime && this->DataType == o.DataType &&
        this->Components == o.Components && this->Component == o.Component &&
        std::equal(this->GridDims, this->GridDims + 3, o.GridDims) &&
        std::equal(this->Spacing, this->Spacing + 3, o.Spacing) &&
        std::equal(this->OwnedBegin, this->OwnedBegin + 3, o.OwnedBegin) &&
        std::equal(this->OwnedEnd, this->OwnedEnd + 3, o.OwnedEnd) && this->Flags == o.Flags &&
        this->FlagsTime == o.FlagsTime && this->Mask == o.Mask;
    }
  };
  Key Computed;
  bool Valid = false;
  etf::GradientMagnitudeField Field;

  void Release()
  {
    this->Valid = false;
    this->Field = etf::GradientMagnitudeField();
  }
};


#endif
