#include "etfHistogramPlot.h"

#include "etfContactSheet.h"

#include "vtkDataArray.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
struct PlotFrame
{
  double Origin[2];  // feature coordinates of the plot's lower-left corner
  double Extent[2];  // feature width and height of the plot
  int Size;

  bool ToPixel(double x, double y, int& i, int& j) const
  {
    i = static_cast<int>(std::floor((x - this->Origin[0]) / this->Extent[0] * this->Size));
    j = static_cast<int>(std::floor((y - this->Origin[1]) / this->Extent[1] * this->Size));
    return i >= 0 && j >= 0 && i < this->Size && j < this->Size;
  }
};

void FillLogHistogram(vtkImageData* histogram, const PlotFrame& frame, unsigned char* rgb)
{
  int dims[3];
  histogram->GetDimensions(dims);
  vtkDataArray* counts = histogram->GetPointData()->GetScalars();
  double maxLog = 0.0;
  for (vtkIdType b = 0; b < counts->GetNumberOfTuples(); ++b)
  {
    maxLog = std::max(maxLog, std::log1p(counts->GetComponent(b, 0)));
  }
  for (int j = 0; j < frame.Size; ++j)
  {
    const int bj = std::min(dims[1] - 1, j * dims[1] / frame.Size);
    for (int i = 0; i < frame.Size; ++i)
    {
      const int bi = std::min(dims[0] - 1, i * dims[0] / frame.Size);
      const double count = counts->GetComponent(bi + bj * static_cast<vtkIdType>(dims[0]), 0);
      const double level = maxLog > 0.0 ? std::log1p(count) / maxLog : 0.0;
      unsigned char* pixel = rgb + 3 * (i + j * frame.Size);
      pixel[0] = pixel[1] = pixel[2] = static_cast<unsigned char>(std::lround(230.0 * level));
    }
  }
}

void DrawEllipse(const PlotFrame& frame, const double center[2], const double radii[2],
  double angleDegrees, double sigmas, const double color[3], unsigned char* rgb)
{
  const double angle = angleDegrees * M_PI / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  const int steps = 4 * frame.Size;
  for (int n = 0; n < steps; ++n)
  {
    const double t = 2.0 * M_PI * n / steps;
    const double u = sigmas * radii[0] * std::cos(t), v = sigmas * radii[1] * std::sin(t);
    int i, j;
    if (frame.ToPixel(center[0] + c * u - s * v, center[1] + s * u + c * v, i, j))
    {
      unsigned char* pixel = rgb + 3 * (i + j * frame.Size);
      for (int k = 0; k < 3; ++k)
      {
        pixel[k] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(color[k], 0.0, 1.0)));
      }
    }
  }
}
} // namespace

vtkSmartPointer<vtkImageData> PlotHistogramWithEllipses(vtkImageData* histogram,
  vtkEllipsoidalGaussianTransferFunction* functions, int size, bool numbered)
{
  auto plot = vtkSmartPointer<vtkImageData>::New();
  plot->SetDimensions(size, size, 1);
  plot->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(plot->GetScalarPointer());
  std::fill(rgb, rgb + 3 * size * size, 0);
  if (!histogram || !histogram->GetPointData()->GetScalars())
  {
    return plot;
  }

  // Bin centres are the image's points; the plot covers whole bins.
  int dims[3];
  double origin[3], spacing[3];
  histogram->GetDimensions(dims);
  histogram->GetOrigin(origin);
  histogram->GetSpacing(spacing);
  PlotFrame frame{ { origin[0] - 0.5 * spacing[0], origin[1] - 0.5 * spacing[1] },
    { dims[0] * spacing[0], dims[1] * spacing[1] }, size };
  FillLogHistogram(histogram, frame, rgb);

  for (int e = 0; functions && e < functions->GetNumberOfFunctions(); ++e)
  {
    const bool visible = functions->GetVisibility(e);
    if (!visible && !numbered)
    {
      continue;
    }
    double center[2], radii[2], color[3];
    functions->GetCenter(e, center);
    functions->GetRadii(e, radii);
    functions->GetColor(e, color);
    for (double& c : color)
    {
      c *= visible ? 1.0 : 0.45;
    }
    const double angle = functions->GetAngle(e);
    DrawEllipse(frame, center, radii, angle, 1.0, color, rgb);
    DrawEllipse(frame, center, radii, angle, 2.0, color, rgb);
    int i, j;
    if (numbered && frame.ToPixel(center[0], center[1], i, j))
    {
      DrawText(plot, i - 3, j - 5, std::to_string(e), color, 13);
    }
  }
  return plot;
}
