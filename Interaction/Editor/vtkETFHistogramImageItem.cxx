#include "vtkETFHistogramImageItem.h"

#include "vtkContext2D.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRect.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkETFHistogramImageItem);

vtkETFHistogramImageItem::vtkETFHistogramImageItem() = default;
vtkETFHistogramImageItem::~vtkETFHistogramImageItem() = default;

void vtkETFHistogramImageItem::SetHistogram(vtkImageData* histogram)
{
  if (this->Histogram != histogram)
  {
    this->Histogram = histogram;
    this->ColorImageTime = 0;
    this->Modified();
  }
}

vtkImageData* vtkETFHistogramImageItem::GetHistogram()
{
  return this->Histogram;
}

bool vtkETFHistogramImageItem::UpdateColorImage()
{
  if (!this->Histogram)
  {
    this->ColorImage = nullptr;
    this->Usable = false;
    return false;
  }
  const vtkMTimeType time = std::max(this->Histogram->GetMTime(), this->GetMTime());
  if (this->ColorImageTime >= time && this->ColorImageTime != 0)
  {
    return this->Usable;
  }
  this->ColorImageTime = time;
  this->Usable = false;
  this->ColorImage = nullptr;

  int dims[3];
  this->Histogram->GetDimensions(dims);
  double spacing[3];
  this->Histogram->GetSpacing(spacing);
  vtkDataArray* counts = this->Histogram->GetPointData()->GetScalars();
  if (!counts || dims[2] != 1 || dims[0] < 1 || dims[1] < 1 || !(spacing[0] > 0.0) ||
    !(spacing[1] > 0.0) || counts->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    vtkErrorMacro("The histogram must be a 2D image (n0 x n1 x 1) with positive spacing and "
                  "one count per point (the output port 0 of vtkGMMHistogramFilter)");
    return false;
  }
  double maximum = 0.0;
  for (vtkIdType i = 0; i < counts->GetNumberOfTuples(); ++i)
  {
    maximum = std::max(maximum, counts->GetComponent(i, 0));
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], 1);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(counts->GetNumberOfTuples());
  const double logMaximum = std::log1p(std::max(maximum, 1.0));
  // Ramp from a dark blue to near-white: the ETF colours (perceptual, of
  // every lightness) stay readable on most of it.
  const double low[3] = { 0.16, 0.20, 0.36 };
  const double high[3] = { 0.96, 0.95, 0.90 };
  for (vtkIdType i = 0; i < counts->GetNumberOfTuples(); ++i)
  {
    const double c = counts->GetComponent(i, 0);
    double rgb[3];
    if (!(c > 0.0))
    {
      std::copy(this->BackgroundColor, this->BackgroundColor + 3, rgb);
    }
    else
    {
      const double t = std::log1p(c) / logMaximum;
      for (int k = 0; k < 3; ++k)
      {
        rgb[k] = low[k] + t * (high[k] - low[k]);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      rgba->SetValue(4 * i + k, static_cast<unsigned char>(std::lround(255.0 * rgb[k])));
    }
    rgba->SetValue(4 * i + 3, 255);
  }
  image->GetPointData()->SetScalars(rgba);
  this->ColorImage = image;
  this->Usable = true;
  return true;
}

vtkImageData* vtkETFHistogramImageItem::GetColorImage()
{
  this->UpdateColorImage();
  return this->ColorImage;
}

bool vtkETFHistogramImageItem::GetFeatureBounds(double bounds[4])
{
  if (!this->UpdateColorImage())
  {
    return false;
  }
  int dims[3];
  double origin[3], spacing[3];
  this->Histogram->GetDimensions(dims);
  this->Histogram->GetOrigin(origin);
  this->Histogram->GetSpacing(spacing);
  for (int a = 0; a < 2; ++a)
  {
    bounds[2 * a] = origin[a] - 0.5 * spacing[a];
    bounds[2 * a + 1] = origin[a] + (dims[a] - 0.5) * spacing[a];
  }
  return true;
}

bool vtkETFHistogramImageItem::Paint(vtkContext2D* painter)
{
  double bounds[4];
  if (!this->GetVisible() || !this->GetFeatureBounds(bounds))
  {
    return true;
  }
  const vtkRectf where(static_cast<float>(bounds[0]), static_cast<float>(bounds[2]),
    static_cast<float>(bounds[1] - bounds[0]), static_cast<float>(bounds[3] - bounds[2]));
  painter->DrawImage(where, this->ColorImage);
  return true;
}

void vtkETFHistogramImageItem::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Histogram: " << this->Histogram.GetPointer() << "\n";
  os << indent << "BackgroundColor: " << this->BackgroundColor[0] << " " << this->BackgroundColor[1]
     << " " << this->BackgroundColor[2] << "\n";
}
