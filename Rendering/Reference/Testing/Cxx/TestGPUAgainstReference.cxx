// The GPU mapper, per integration mode, against the exact CPU reference.
//
// Scene: the tooth CT (Data/tooth_ct.nhdr) shrunk by 2 (52 x 47 x 81, kept
// small for llvmpipe), three fixed ETFs in (value, gradient magnitude) space
// (dentin, enamel, the pulp/dentin boundary), a perspective camera at an
// oblique view, 96 x 96 pixels, sample distance 0.5 voxel. The window's
// RGBA (premultiplied over black) is compared with the reference's RGBA:
// RMSE and the maximum over all pixels and channels are asserted per mode
// with the bounds in Bounds[] (measured, then a stated margin, see
// Documentation/reference-renderer.md).
//
// A geometry check comes first: VTK's own vtkGPUVolumeRayCastMapper with a
// 1D transfer function equal to a value-only ETF (single colour) is, at a
// small sample distance, the point-sampled form of the same integral, so it
// must match the reference too; this checks the camera rays, the box and the
// interpolation independently of our mapper.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkEllipsoidalGaussianReferenceRenderer.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageShrink3D.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "etfImageComparison.h"
#include "etfTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <string>

namespace
{
constexpr int ImageSize = 96;
constexpr double SampleDistance = 0.5; // voxels (spacing 2 after the shrink)

// RMSE and maximum over all pixels and the four RGBA channels.
etf_test::ImageDifference CompareWithReference(vtkFloatArray* gpu, vtkImageData* reference)
{
  return etf_test::CompareWithImage(gpu, reference, 4);
}

vtkSmartPointer<vtkFloatArray> ReadWindow(vtkRenderWindow* window)
{
  auto pixels = vtkSmartPointer<vtkFloatArray>::New();
  window->GetRGBAPixelData(0, 0, ImageSize - 1, ImageSize - 1, 0, pixels);
  return pixels;
}

double Mean(vtkImageData* image, int component)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double s = 0.0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    s += a->GetComponent(p, component);
  }
  return s / a->GetNumberOfTuples();
}

void AddToothFunctions(vtkEllipsoidalGaussianTransferFunction* functions)
{
  const double dentin[2] = { 165, 6 }, enamel[2] = { 232, 10 }, boundary[2] = { 125, 35 };
  const double c1[3] = { 0.9, 0.65, 0.45 }, c2[3] = { 0.75, 0.85, 1.0 }, c3[3] = { 1.0, 0.25, 0.2 };
  functions->AddFunctionFromRadii(dentin, 12, 8, 0, 0.25, c1);
  functions->AddFunctionFromRadii(enamel, 10, 14, 10, 0.6, c2);
  functions->AddFunctionFromRadii(boundary, 30, 15, 25, 0.3, c3);
}
} // namespace

int main(int argc, char* argv[])
{
  std::string dataDirectory = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-D"))
    {
      dataDirectory = argv[i + 1];
    }
  }
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((dataDirectory + "/tooth_ct.nhdr").c_str());
  // The gzip-encoded file is read whole: the shrink would ask for a sub-extent.
  reader->Update();
  vtkNew<vtkImageShrink3D> shrink;
  shrink->SetInputData(reader->GetOutput());
  shrink->SetShrinkFactors(2, 2, 2);
  shrink->AveragingOn();
  shrink->Update();
  vtkImageData* image = shrink->GetOutput();
  double spacing[3];
  image->GetSpacing(spacing);
  int dims[3];
  image->GetDimensions(dims);
  std::printf("volume %d x %d x %d spacing %g\n", dims[0], dims[1], dims[2], spacing[0]);

  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  AddToothFunctions(functions);

  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(spacing[0]);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(ImageSize, ImageSize);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->AddVolume(volume);

  vtkNew<vtkEllipsoidalGaussianReferenceRenderer> reference;
  reference->SetInputData(image);
  reference->SetVolumeProperty(property);
  reference->SetVolume(volume);
  reference->SetImageSize(ImageSize, ImageSize);
  // One-voxel intervals with relative refinement 1e-4 keep the test fast;
  // against the strict default (1/4 voxel, absolute 1e-6) this changes the
  // image by RMSE 1e-6, max 3e-4 (ETF_REFERENCE_CONVERGENCE=1 prints it).
  reference->SetMaximumStep(1.0);
  reference->SetRelativeTolerance(1e-4);

  // 1. Geometry: VTK's stock mapper with a value-only, single-colour ETF.
  {
    vtkNew<vtkEllipsoidalGaussianTransferFunction> valueOnly;
    const double center[2] = { 165, 0 }, color[3] = { 1.0, 0.8, 0.6 };
    valueOnly->AddFunctionFromRadii(center, 15, 1e6, 0, 0.3, color);
    vtkNew<vtkGPUVolumeRayCastMapper> stock;
    stock->SetInputData(image);
    stock->SetAutoAdjustSampleDistances(0);
    stock->SetSampleDistance(0.125 * spacing[0]);
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkColorTransferFunction> colors;
    // VTK corrects a(v) to 1 - (1 - a)^(D / U): a = 1 - exp(-U tau g(v)) gives
    // exactly 1 - exp(-D tau g(v)), the point-sampled ETF.
    const double tau = -std::log(1.0 - 0.3) / spacing[0];
    for (int v = 0; v <= 255; ++v)
    {
      const double g = std::exp(-0.5 * (v - 165.0) * (v - 165.0) / (15.0 * 15.0));
      opacity->AddPoint(v, 1.0 - std::exp(-spacing[0] * tau * g));
    }
    colors->AddRGBPoint(0, color[0], color[1], color[2]);
    colors->AddRGBPoint(255, color[0], color[1], color[2]);
    vtkNew<vtkVolumeProperty> stockProperty;
    stockProperty->DeepCopy(property);
    stockProperty->SetScalarOpacity(opacity);
    stockProperty->SetColor(colors);
    volume->SetMapper(stock);
    volume->SetProperty(stockProperty);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Azimuth(35);
    renderer->GetActiveCamera()->Elevation(25);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
    window->Render();
    reference->SetCamera(renderer->GetActiveCamera());
    reference->SetTransferFunction(valueOnly);
    reference->Render();
    const etf_test::ImageDifference e =
      CompareWithReference(ReadWindow(window), reference->GetOutput());
    // Measured RMSE 0.0023, max 0.024-0.027 (1D TF table and 8-bit
    // framebuffer included); bounds 1.5x.
    std::printf("stock VTK 1D TF (geometry check): RMSE %.5f max %.5f (mean alpha %.4f)\n", e.Rmse,
      e.Maximum, Mean(reference->GetOutput(), 3));
    ETF_CHECK(e.Valid && e.Rmse <= 0.0035 && e.Maximum <= 0.04);
    volume->SetProperty(property);
  }

  // 2. Our mapper per integration mode.
  reference->SetTransferFunction(functions);
  if (std::getenv("ETF_REFERENCE_CONVERGENCE"))
  {
    // Optional: the strict reference, to state how far the fast one is.
    reference->SetRelativeTolerance(0.0);
    reference->SetMaximumStep(0.25);
    reference->Render();
    vtkNew<vtkImageData> strict;
    strict->DeepCopy(reference->GetOutput());
    reference->SetMaximumStep(1.0);
    reference->SetRelativeTolerance(1e-4);
    reference->Render();
    vtkNew<vtkFloatArray> fast;
    fast->DeepCopy(reference->GetOutput()->GetPointData()->GetScalars());
    const etf_test::ImageDifference d = CompareWithReference(fast, strict);
    std::printf("fast vs strict reference: RMSE %.3e max %.3e\n", d.Rmse, d.Maximum);
  }
  reference->Render();
  std::printf("reference mean alpha %.4f, sub-steps %lld\n", Mean(reference->GetOutput(), 3),
    reference->GetLastSubSteps());
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetTransferFunction(functions);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(SampleDistance * spacing[0]);
  // ON_THE_FLY, the reference's default definition (UPLOADED in 3.).
  mapper->SetGradientMagnitudeSourceToOnTheFly();
  volume->SetMapper(mapper);
  struct Bound
  {
    int Mode;
    const char* Name;
    double Rmse;
    double Maximum;
  };
  // Measured (llvmpipe, 96 x 96) since the mapper integrates the partial last
  // segment: analytic and numerical RMSE 0.00123, max 0.0227; point sampled
  // RMSE 0.00151, max 0.0515 (before: 0.0026 / 0.021 and 0.0027 / 0.051).
  // Bounds: 1.5x.
  const Bound bounds[] = {
    { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC, "analytic", 0.0019, 0.034 },
    { vtkEllipsoidalGaussianVolumeMapper::NUMERICAL, "numerical", 0.0019, 0.034 },
    { vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED, "point sampled", 0.0023, 0.077 },
    { vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE, "adaptive", 0.0019, 0.034 },
  };
  for (const Bound& b : bounds)
  {
    mapper->SetIntegrationMode(b.Mode);
    window->Render();
    const etf_test::ImageDifference e =
      CompareWithReference(ReadWindow(window), reference->GetOutput());
    std::printf("%-14s RMSE %.5f (bound %.4f)  max %.5f (bound %.3f)\n", b.Name, e.Rmse, b.Rmse,
      e.Maximum, b.Maximum);
    ETF_CHECK(e.Valid && e.Rmse <= b.Rmse && e.Maximum <= b.Maximum);
  }

  // 3. GradientMagnitudeSource UPLOADED (trilinear voxel |grad|) against the
  // reference of the same definition, with the same bounds; the two
  // definitions' references differ by about the GPU's error (measured RMSE
  // 0.0021, max 0.018), and each image must be closer to its own
  // definition's reference than to the other's.
  vtkNew<vtkImageData> onTheFlyReference;
  onTheFlyReference->DeepCopy(reference->GetOutput());
  reference->SetGradientMagnitudeDefinition(
    vtkEllipsoidalGaussianReferenceRenderer::INTERPOLATED_VOXEL_MAGNITUDE);
  reference->Render();
  vtkNew<vtkFloatArray> uploadedReference;
  uploadedReference->DeepCopy(reference->GetOutput()->GetPointData()->GetScalars());
  const etf_test::ImageDifference between =
    CompareWithReference(uploadedReference, onTheFlyReference);
  std::printf("reference, voxel |grad| vs |grad| of the interpolation: RMSE %.5f max %.5f\n",
    between.Rmse, between.Maximum);
  ETF_CHECK(between.Valid && between.Rmse > 0.0015);
  mapper->SetGradientMagnitudeSourceToUploaded();
  for (const Bound& b : bounds)
  {
    mapper->SetIntegrationMode(b.Mode);
    window->Render();
    vtkSmartPointer<vtkFloatArray> gpu = ReadWindow(window);
    const etf_test::ImageDifference e = CompareWithReference(gpu, reference->GetOutput());
    const etf_test::ImageDifference other = CompareWithReference(gpu, onTheFlyReference);
    std::printf("uploaded %-14s RMSE %.5f (bound %.4f)  max %.5f (bound %.3f); against the "
                "other definition RMSE %.5f max %.5f\n",
      b.Name, e.Rmse, b.Rmse, e.Maximum, b.Maximum, other.Rmse, other.Maximum);
    ETF_CHECK(e.Valid && e.Rmse <= b.Rmse && e.Maximum <= b.Maximum);
    ETF_CHECK(other.Valid && other.Rmse > e.Rmse);
  }
  return ETF_TEST_RESULT();
}
