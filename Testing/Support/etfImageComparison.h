// Test and benchmark helper: the one image comparison of the project. Two
// images of the same size (pixel arrays, bottom row first, as
// vtkRenderWindow::GetRGBAPixelData, vtkWindowToImageFilter and the reference
// renderer give them) are compared on their first `channels` components:
// RMSE over all pixels and those channels, the largest absolute difference,
// and the fraction of pixels with some channel off by more than a threshold.
// Values are compared as stored (0..255 for 8-bit images, 0..1 for float RGBA).
//
//   etf_test::ImageDifference d = etf_test::CompareImages(window, baseline, 3, 24.0);
//   ETF_CHECK(d.Valid && d.Rmse <= 2.0 && d.FractionOver <= 0.005);
#ifndef etfImageComparison_h
#define etfImageComparison_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf_test
{
struct ImageDifference
{
  bool Valid = false;        // same size, enough components
  double Rmse = 1e9;         // over all pixels and compared channels
  double Maximum = 1e9;      // largest absolute channel difference
  double FractionOver = 1.0; // pixels with a channel off by more than the threshold
};

/// Compares pixel arrays a and b of width x height pixels; with flip, b is
/// read mirrored top to bottom (a comparison that must fail).
inline ImageDifference ComparePixels(vtkDataArray* a, vtkDataArray* b, int width, int height,
  int channels, double threshold = std::numeric_limits<double>::infinity(), bool flip = false)
{
  ImageDifference d;
  const vtkIdType n = static_cast<vtkIdType>(width) * height;
  if (!a || !b || n <= 0 || a->GetNumberOfTuples() < n || b->GetNumberOfTuples() < n ||
    a->GetNumberOfComponents() < channels || b->GetNumberOfComponents() < channels)
  {
    return d;
  }
  double sum = 0.0, maximum = 0.0;
  vtkIdType over = 0;
  for (int y = 0; y < height; ++y)
  {
    const int yb = flip ? height - 1 - y : y;
    for (int x = 0; x < width; ++x)
    {
      const vtkIdType pa = static_cast<vtkIdType>(y) * width + x;
      const vtkIdType pb = static_cast<vtkIdType>(yb) * width + x;
      bool off = false;
      for (int c = 0; c < channels; ++c)
      {
        const double diff = a->GetComponent(pa, c) - b->GetComponent(pb, c);
        sum += diff * diff;
        maximum = std::max(maximum, std::fabs(diff));
        off = off || std::fabs(diff) > threshold;
      }
      over += off ? 1 : 0;
    }
  }
  d.Valid = true;
  d.Rmse = std::sqrt(sum / (static_cast<double>(channels) * n));
  d.Maximum = maximum;
  d.FractionOver = static_cast<double>(over) / n;
  return d;
}

/// Compares the point scalars of two 2D images of the same dimensions.
inline ImageDifference CompareImages(vtkImageData* a, vtkImageData* b, int channels,
  double threshold = std::numeric_limits<double>::infinity(), bool flip = false)
{
  if (!a || !b)
  {
    return ImageDifference();
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return ImageDifference();
  }
  return ComparePixels(a->GetPointData()->GetScalars(), b->GetPointData()->GetScalars(), da[0],
    da[1], channels, threshold, flip);
}

/// Compares a pixel array (e.g. the window's RGBA) with an image's scalars.
inline ImageDifference CompareWithImage(vtkDataArray* pixels, vtkImageData* image, int channels,
  double threshold = std::numeric_limits<double>::infinity())
{
  if (!image)
  {
    return ImageDifference();
  }
  int dims[3];
  image->GetDimensions(dims);
  return ComparePixels(pixels, image->GetPointData()->GetScalars(), dims[0], dims[1], channels,
    threshold);
}
} // namespace etf_test

#endif
