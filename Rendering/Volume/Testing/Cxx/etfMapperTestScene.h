// Shared scene of the vtkEllipsoidalGaussianVolumeMapper tests: a 32^3 volume
// seen straight down -z with a parallel camera (pixel (x, y) looks at world
// (x, y)), one 200 x 200 window for every scene of a test program (opening
// many X connections in a row was seen to fail on a loaded Xvfb).
#ifndef etfMapperTestScene_h
#define etfMapperTestScene_h

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace etf_test
{
constexpr int SceneSize = 200;

/// A 32^3 volume of the given scalar type filled by f(i, j, k).
inline vtkSmartPointer<vtkImageData> MakeVolume(
  const std::function<double(int, int, int)>& f, int scalarType = VTK_UNSIGNED_CHAR)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 32);
  image->AllocateScalars(scalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
        scalars->SetComponent(id++, 0, f(i, j, k));
  return image;
}

/// Two spheres of radius 6: A (value 200) at x = 8, B (value 100) at x = 23.
inline double TwoSpheres(int i, int j, int k)
{
  auto inside = [&](double cx) {
    return (i - cx) * (i - cx) + (j - 15.5) * (j - 15.5) + (k - 15.5) * (k - 15.5) < 36.0;
  };
  return inside(8.0) ? 200 : (inside(23.0) ? 100 : 0);
}

inline vtkRenderWindow* SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetSize(SceneSize, SceneSize);
    window->SetMultiSamples(0);
  }
  return window;
}

/// The camera of every scene: parallel, looking down -z at the volume centre.
inline void LookDown(vtkRenderer* renderer, double centerX = 15.5, double scale = 18.0)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(centerX, 15.5, 15.5);
  camera->SetPosition(centerX, 15.5, 100.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(scale);
  renderer->ResetCameraClippingRange();
}

/// Window RGBA floats (size x size from the corner), bottom row first.
inline std::vector<float> ReadPixels(vtkRenderWindow* window, int size = SceneSize)
{
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, size - 1, size - 1, 0, pixels);
  return std::vector<float>(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * size * size);
}

/// The volume of every mapper test, wired: the mapper at a fixed sample
/// distance, linear interpolation, opacity unit distance 1.
struct MapperVolume
{
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> Mapper;

  explicit MapperVolume(double sampleDistance)
  {
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(sampleDistance);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->SetScalarOpacityUnitDistance(1.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
  }
};

struct Scene : MapperVolume
{
  vtkRenderWindow* Window = SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> Functions;

  Scene(vtkImageData* image, double sampleDistance)
    : MapperVolume(sampleDistance)
  {
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    this->Mapper->SetInputData(image);
    this->Mapper->SetTransferFunction(this->Functions);
    this->Renderer->AddVolume(this->Volume);
    LookDown(this->Renderer);
  }

  ~Scene() { this->Window->RemoveRenderer(this->Renderer); }

  /// Renders and returns RGBA floats, bottom row first.
  std::vector<float> Render()
  {
    this->Window->Render();
    return ReadPixels(this->Window);
  }

  /// The two sphere ETFs of TwoSpheres(): red on A, green on B.
  void AddSphereFunctions()
  {
    const double covariance[3] = { 25.0, 0.0, 25.0 };
    const double cA[2] = { 200.0, 0.0 }, cB[2] = { 100.0, 0.0 };
    const double red[3] = { 1.0, 0.0, 0.0 }, green[3] = { 0.0, 1.0, 0.0 };
    this->Functions->AddFunction(cA, covariance, 0.3, red);
    this->Functions->AddFunction(cB, covariance, 0.3, green);
  }
};

/// The RGBA offset of the pixel looking at world (x, y) (camera of LookDown).
inline int PixelAt(double x, double y, double centerX = 15.5, double scale = 18.0)
{
  const double pixelsPerUnit = SceneSize / (2.0 * scale);
  const int px = static_cast<int>(std::floor(SceneSize / 2.0 + (x - centerX) * pixelsPerUnit));
  const int py = static_cast<int>(std::floor(SceneSize / 2.0 + (y - 15.5) * pixelsPerUnit));
  return 4 * (py * SceneSize + px);
}

inline double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double m = a.size() == b.size() ? 0.0 : 1e9;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
  {
    m = std::max(m, std::fabs(static_cast<double>(a[i]) - b[i]));
  }
  return m;
}

/// Every channel finite and in [0, 1], premultiplied colour never above alpha.
inline bool AllFinite(const std::vector<float>& rgba)
{
  for (size_t i = 0; i < rgba.size(); i += 4)
  {
    for (int c = 0; c < 4; ++c)
    {
      if (!std::isfinite(rgba[i + c]) || rgba[i + c] < 0.0f || rgba[i + c] > 1.0f)
      {
        return false;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      if (rgba[i + c] > rgba[i + 3] + 1e-3f)
      {
        return false;
      }
    }
  }
  return true;
}

/// The text of a caught VTK message without its "ERROR: In file, line" /
/// "Warning: ..." header (which would match the tests' failure regex), for printing.
inline std::string MessageText(const std::string& message)
{
  const std::size_t start = message.find("): ");
  std::string text = start == std::string::npos ? message : message.substr(start + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text + "\n";
}

/// The largest alpha of an image.
inline float MaxAlpha(const std::vector<float>& rgba)
{
  float peak = 0.0f;
  for (size_t i = 3; i < rgba.size(); i += 4)
  {
    peak = std::max(peak, rgba[i]);
  }
  return peak;
}
} // namespace etf_test

#endif
