// Renders without any X server through vtkEGLHeadlessRenderWindow: a volume
// (vtkOpenGLGPUVolumeRayCastMapper, a uniform synthetic cube, a 1D transfer
// function) and an opaque polydata disc, in two viewports. Checks pixels
// read back against values computed here: the volume's centre colour from the
// closed-form emission-absorption of a uniform slab, the disc's from its
// flat colour, and the background in the corners. Fails if nothing is drawn.
//
// DISPLAY is removed first, so the test proves that no X connection is used.
// When EGL cannot be initialised on the machine (no EGL vendor, device or
// display) it returns VTK's skip code 125, which CTest reports as skipped,
// not passed (ETF_REQUIRE_EGL=1 turns that into a failure).

#include "vtkEGLHeadlessRenderWindow.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkCellArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "etfTestUtilities.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace
{
// The exit code of a skipped test in VTK's test drivers (SKIP_RETURN_CODE of
// vtketf_add_cxx_tests).
constexpr int SkipReturnCode = 125;

const int Width = 200;
const int Height = 100; // left half: volume, right half: sphere
const double Background[3] = { 0.1, 0.2, 0.3 };
const double SphereColor[3] = { 0.9, 0.6, 0.1 };
const double VolumeColor[3] = { 0.2, 0.9, 0.3 };
const double VolumeOpacity = 0.05; // per unit sample distance (one voxel)
const int VolumeSide = 32;         // voxels per side, unit spacing

/// A uniform cube of value 100: along the central ray the colour is then the
/// closed-form emission-absorption of a slab of constant opacity.
vtkSmartPointer<vtkImageData> makeUniformCube()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(VolumeSide, VolumeSide, VolumeSide);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* scalars = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    scalars[i] = 100;
  }
  return image;
}

vtkSmartPointer<vtkVolume> makeVolume(vtkImageData* image)
{
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.25);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, VolumeOpacity);
  opacity->AddPoint(255, VolumeOpacity);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, VolumeColor[0], VolumeColor[1], VolumeColor[2]);
  color->AddRGBPoint(255, VolumeColor[0], VolumeColor[1], VolumeColor[2]);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  return volume;
}

vtkSmartPointer<vtkActor> makeSphere()
{
  // A flat 64-gon disc of radius 1 (FiltersSources is not linked to tests).
  const int sides = 64;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polygons;
  polygons->InsertNextCell(sides);
  for (int i = 0; i < sides; ++i)
  {
    const double angle = 2.0 * 3.14159265358979 * i / sides;
    polygons->InsertCellPoint(points->InsertNextPoint(std::cos(angle), std::sin(angle), 0.0));
  }
  vtkNew<vtkPolyData> disc;
  disc->SetPoints(points);
  disc->SetPolys(polygons);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(disc);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // Flat colour: ambient only, so the expected pixel needs no lighting model.
  actor->GetProperty()->SetColor(SphereColor[0], SphereColor[1], SphereColor[2]);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  return actor;
}

vtkSmartPointer<vtkRenderer> makeRenderer(double xmin, double xmax)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(xmin, 0.0, xmax, 1.0);
  renderer->SetBackground(Background[0], Background[1], Background[2]);
  return renderer;
}

/// Over-compositing of a slab of thickness `length` (voxels) with the opacity
/// per unit distance `alpha`, on the background: what a perfect ray caster
/// would give at the centre of the view.
void expectedSlabPixel(double length, double out[3])
{
  const double transmittance = std::pow(1.0 - VolumeOpacity, length);
  for (int c = 0; c < 3; ++c)
  {
    out[c] = 255.0 * (VolumeColor[c] * (1.0 - transmittance) + Background[c] * transmittance);
  }
}

bool pixelNear(const unsigned char* rgb, const double expected[3], double tolerance)
{
  for (int c = 0; c < 3; ++c)
  {
    if (std::fabs(rgb[c] - expected[c]) > tolerance)
    {
      return false;
    }
  }
  return true;
}

void printPixel(const char* name, const unsigned char* rgb, const double expected[3])
{
  std::printf("%-16s got (%3d %3d %3d) expected (%5.1f %5.1f %5.1f)\n", name, rgb[0], rgb[1],
    rgb[2], expected[0], expected[1], expected[2]);
}
} // namespace

int TestEGLHeadlessRenderWindow(int, char*[])
{
  // No X: whatever this test draws must come through EGL.
  unsetenv("DISPLAY");

  if (!vtkEGLHeadlessRenderWindow::IsEGLUsable())
  {
    const char* require = std::getenv("ETF_REQUIRE_EGL");
    std::cout << "EGL is not usable on this machine (no EGL vendor, device or display): skipped\n";
    return (require && std::string(require) == "1") ? EXIT_FAILURE : SkipReturnCode;
  }

  vtkNew<vtkEGLHeadlessRenderWindow> window;
  window->SetSize(Width, Height);
  window->SetMultiSamples(0);
  auto volumeRenderer = makeRenderer(0.0, 0.5);
  auto sphereRenderer = makeRenderer(0.5, 1.0);
  window->AddRenderer(volumeRenderer);
  window->AddRenderer(sphereRenderer);

  auto cube = makeUniformCube();
  volumeRenderer->AddVolume(makeVolume(cube));
  sphereRenderer->AddActor(makeSphere());

  // Look straight down +z through the cube's centre, parallel projection, so
  // the central ray crosses exactly VolumeSide - 1 voxels of material.
  auto* camera = volumeRenderer->GetActiveCamera();
  const double c = 0.5 * (VolumeSide - 1);
  camera->SetFocalPoint(c, c, c);
  camera->SetPosition(c, c, c + 200.0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(VolumeSide); // cube fills about half the height
  volumeRenderer->ResetCameraClippingRange();
  sphereRenderer->ResetCamera();

  auto seconds = [&window]() {
    auto start = std::chrono::steady_clock::now();
    window->Render();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double firstFrame = seconds();
  const double secondFrame = seconds();
  std::printf("EGL: %s\n", window->GetEGLStatus());
  std::printf("first frame %.3f s, second frame %.3f s\n", firstFrame, secondFrame);
  ETF_CHECK(window->HasEGLContext()); // the window holds an EGL context
  ETF_CHECK(std::getenv("DISPLAY") == nullptr); // DISPLAY stays unset

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOn();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ETF_CHECK(dims[0] == Width && dims[1] == Height); // read-back image has the window's size
  if (dims[0] != Width || dims[1] != Height)
  {
    return EXIT_FAILURE;
  }
  auto pixel = [&](int x, int y) {
    return static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  };

  double background[3];
  for (int k = 0; k < 3; ++k)
  {
    background[k] = 255.0 * Background[k];
  }
  double sphere[3];
  for (int k = 0; k < 3; ++k)
  {
    sphere[k] = 255.0 * SphereColor[k];
  }
  double slab[3];
  expectedSlabPixel(VolumeSide - 1, slab);

  const unsigned char* volumeCentre = pixel(Width / 4, Height / 2);
  const unsigned char* sphereCentre = pixel(3 * Width / 4, Height / 2);
  printPixel("volume centre", volumeCentre, slab);
  printPixel("sphere centre", sphereCentre, sphere);
  printPixel("corner (0,0)", pixel(0, 0), background);
  printPixel("corner (W-1,H-1)", pixel(Width - 1, Height - 1), background);

  // 8-bit rounding and the ray caster's jittered, discrete sampling: a few
  // levels; drawing nothing would leave the background (off by > 60 levels).
  ETF_CHECK(pixelNear(volumeCentre, slab, 6.0)); // volume centre = closed-form slab colour
  ETF_CHECK(pixelNear(sphereCentre, sphere, 2.0)); // sphere centre = its flat colour
  ETF_CHECK(pixelNear(pixel(0, 0), background, 1.0)); // bottom-left corner is background
  ETF_CHECK(pixelNear(pixel(Width - 1, Height - 1), background, 1.0)); // top-right: background
  ETF_CHECK(pixelNear(pixel(Width / 4, 2), background, 1.0)); // below the cube is background

  // The same pixels through GetRGBAPixelData (the float path).
  float* rgba = window->GetRGBAPixelData(0, 0, Width - 1, Height - 1, 1);
  const float* centre = rgba + 4 * ((Height / 2) * Width + 3 * Width / 4);
  // GetRGBAPixelData sees the sphere.
  ETF_CHECK_NEAR(centre[0], SphereColor[0], 0.01);
  ETF_CHECK_NEAR(centre[1], SphereColor[1], 0.01);
  delete[] rgba;

  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestEGLHeadlessRenderWindow(argc, argv);
}
