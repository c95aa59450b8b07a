// GradientMagnitudeSource UPLOADED (issue 9, item 2): the mapper computes
// |grad| per voxel and uploads (value, |grad|) as a two-component texture.
// - At voxel centres the uploaded |grad| is the histogram's: a 32^3 volume
//   with spacing (0.8, 1.1, 1.3) binned by vtkETFFeatureHistogram in
//   VALUE_GRADIENT_MAGNITUDE and the uploaded image binned in TWO_FIELDS
//   (components 0 and 1) give the same counts in every bin; each voxel's
//   |grad| equals clamped central differences in world units computed here
//   in double (to float rounding).
// - Cost: an ETF edit computes and uploads nothing (no shader build); a
//   change of the scalars computes and uploads once; switching to
//   ON_THE_FLY renders the input's own scalars again (the image equals a
//   fresh ON_THE_FLY mapper's, bit for bit) and releases the image.
// - AUTOMATIC (the initial value) renders UPLOADED's image while the
//   (value, |grad|) image fits MaximumUploadedGradientMemory and ON_THE_FLY's
//   one byte below, bit for bit.
// - The images: UPLOADED differs from ON_THE_FLY (the feature differs
//   between voxel centres) and shading still applies (the deferred normal).
// - Non-finite voxels: a NaN/Inf column through sphere A is transparent,
//   every pixel finite, pixels 4+ voxels away unchanged within the skipping
//   bound, the count of non-finite values is that of the values.
// - Out of memory (the address space limited to 256 MB above what the test
//   holds, a 384^3 input whose magnitudes need 900 MB): one error for two
//   frames, no computation retried until the scalars are Modified() (then
//   one more error); a fitting input renders again; AUTOMATIC falls back to
//   ON_THE_FLY with one warning and draws.
// Accuracy against the CPU reference per definition:
// Rendering/Reference/Testing/Cxx/TestGPUAgainstReference.cxx.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkETFFeatureHistogram.h"
#include "vtkETFFeatureSpace.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

namespace
{
using etf_test::PixelAt;
using etf_test::Scene;

double Smooth(int i, int j, int k)
{
  return 128.0 + 60.0 * std::sin(0.3 * i) * std::cos(0.25 * j) + 2.0 * k - 31.0;
}

std::vector<double> Counts(vtkETFFeatureHistogram* histogram)
{
  histogram->Update();
  vtkDataArray* counts = histogram->GetOutput()->GetPointData()->GetArray("Count");
  std::vector<double> out;
  for (vtkIdType b = 0; counts && b < counts->GetNumberOfTuples(); ++b)
  {
    out.push_back(counts->GetComponent(b, 0));
  }
  return out;
}

void TestVoxelCentres()
{
  auto image = etf_test::MakeVolume(&Smooth);
  image->SetSpacing(0.8, 1.1, 1.3);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  scene.Mapper->SetGradientMagnitudeSourceToUploaded();
  scene.Render();
  vtkImageData* uploaded = scene.Mapper->GetUploadedGradientImage();
  ETF_CHECK(uploaded != nullptr);
  if (!uploaded)
  {
    return;
  }
  vtkDataArray* pair = uploaded->GetPointData()->GetScalars();
  ETF_CHECK(pair && pair->GetNumberOfComponents() == 2 && pair->GetDataType() == VTK_FLOAT &&
    pair->GetNumberOfTuples() == 32 * 32 * 32);
  double sp[3];
  uploaded->GetSpacing(sp);
  ETF_CHECK(sp[0] == 0.8 && sp[1] == 1.1 && sp[2] == 1.3);

  // Per voxel against a double computation of the definition.
  vtkDataArray* values = image->GetPointData()->GetScalars();
  auto at = [&](int i, int j, int k) {
    auto clamp = [](int v) { return std::min(std::max(v, 0), 31); };
    return values->GetComponent(clamp(i) + 32 * (clamp(j) + 32 * clamp(k)), 0);
  };
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
      {
        const double gx = (at(i + 1, j, k) - at(i - 1, j, k)) / (2.0 * 0.8);
        const double gy = (at(i, j + 1, k) - at(i, j - 1, k)) / (2.0 * 1.1);
        const double gz = (at(i, j, k + 1) - at(i, j, k - 1)) / (2.0 * 1.3);
        const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
        const vtkIdType id = i + 32 * (j + 32 * k);
        worst = std::max(worst, std::fabs(pair->GetComponent(id, 1) - g) / std::max(1.0, g));
        worst = std::max(worst, std::fabs(pair->GetComponent(id, 0) - at(i, j, k)));
        largest = std::max(largest, g);
      }
  std::printf("voxel |grad| against double central differences: max relative error %.2e "
              "(largest |grad| %.2f)\n",
    worst, largest);
  ETF_CHECK(worst <= 1e-6 && largest > 10.0);

  // The histogram's bins: the input's (value, |grad|) and the uploaded pair.
  vtkNew<vtkETFFeatureHistogram> fromInput;
  fromInput->SetInputData(image);
  vtkNew<vtkImageData> pairImage;
  pairImage->CopyStructure(uploaded);
  vtkNew<vtkFloatArray> pairCopy; // a copy: the mapper's array keeps its name
  pairCopy->DeepCopy(pair);
  pairCopy->SetName("pair");
  pairImage->GetPointData()->SetScalars(pairCopy);
  vtkNew<vtkETFFeatureHistogram> fromUpload;
  fromUpload->SetInputData(pairImage);
  fromUpload->GetFeatureSpace()->SetModeToTwoFields();
  for (int axis = 0; axis < 2; ++axis)
  {
    fromUpload->GetFeatureSpace()->SetArrayName(axis, "pair");
    fromUpload->GetFeatureSpace()->SetArrayComponent(axis, axis);
  }
  for (vtkETFFeatureHistogram* h : { fromInput.Get(), fromUpload.Get() })
  {
    h->SetNumberOfBins(97, 89);
    h->SetRange(0, 0.0, 256.0);
    h->SetRange(1, 0.0, 1.01 * largest);
  }
  const std::vector<double> a = Counts(fromInput), b = Counts(fromUpload);
  double differing = a.size() == b.size() && !a.empty() ? 0.0 : 1e9, total = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
  {
    differing += std::fabs(a[i] - b[i]);
    total += a[i];
  }
  std::printf("histogram of the input vs of the uploaded pair: %zu bins, %.0f voxels, %.0f "
              "counts differ\n",
    a.size(), total, differing);
  ETF_CHECK(differing == 0.0 && total == 32.0 * 32.0 * 32.0);
}

void TestCostsAndImages()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  scene.Mapper->SetGradientMagnitudeSourceToOnTheFly();
  const std::vector<float> onTheFly = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfGradientComputations() == 0);
  const int uploadsBefore = scene.Mapper->GetNumberOfVolumeUploads();
  const int buildsBefore = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Mapper->SetGradientMagnitudeSourceToUploaded();
  const std::vector<float> uploaded = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == buildsBefore + 1); // the switch: one build
  ETF_CHECK(scene.Mapper->GetNumberOfGradientComputations() == 1);
  ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploadsBefore + 1);
  const double difference = etf_test::MaxDifference(onTheFly, uploaded);
  std::printf("UPLOADED vs ON_THE_FLY: max difference %.4f, peak alpha %.3f / %.3f\n",
    difference, etf_test::MaxAlpha(uploaded), etf_test::MaxAlpha(onTheFly));
  ETF_CHECK(difference > 1e-3 && etf_test::MaxAlpha(uploaded) > 0.5 &&
    etf_test::AllFinite(uploaded));

  // Frames and ETF edits: nothing computed, uploaded or built.
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  const int uploads = scene.Mapper->GetNumberOfVolumeUploads();
  scene.Render();
  scene.Functions->SetPeakOpacity(0, 0.6);
  const std::vector<float> edited = scene.Render();
  scene.Functions->SetCenter(1, 110.0, 5.0);
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfGradientComputations() == 1);
  ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploads);
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
  ETF_CHECK(etf_test::MaxDifference(edited, uploaded) > 1e-3); // the edit is drawn

  // A change of the scalars: one computation, one upload.
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetComponent(15 + 32 * (15 + 32 * 15), 0, 180);
  scalars->Modified();
  scene.Render();
  scene.Render();
  std::printf("after a scalar edit: %d computation(s), %d upload(s) since UPLOADED\n",
    scene.Mapper->GetNumberOfGradientComputations(),
    scene.Mapper->GetNumberOfVolumeUploads() - uploads);
  ETF_CHECK(scene.Mapper->GetNumberOfGradientComputations() == 2);
  ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploads + 1);

  // Shading applies with the deferred normal.
  scene.Property->ShadeOn();
  const std::vector<float> shaded = scene.Render();
  scene.Property->ShadeOff();
  const std::vector<float> unshaded = scene.Render();
  std::printf("UPLOADED shaded vs unshaded: max difference %.4f\n",
    etf_test::MaxDifference(shaded, unshaded));
  ETF_CHECK(etf_test::MaxDifference(shaded, unshaded) > 0.05 && etf_test::AllFinite(shaded));

  // Back to ON_THE_FLY: the input's scalars again, the image released.
  scene.Mapper->SetGradientMagnitudeSourceToOnTheFly();
  const std::vector<float> back = scene.Render();
  ETF_CHECK(scene.Mapper->GetUploadedGradientImage() == nullptr);
  Scene fresh(image, 0.5);
  fresh.Mapper->SetGradientMagnitudeSourceToOnTheFly();
  fresh.AddSphereFunctions();
  fresh.Functions->SetPeakOpacity(0, 0.6);
  fresh.Functions->SetCenter(1, 110.0, 5.0);
  const std::vector<float> freshImage = fresh.Render();
  std::printf("ON_THE_FLY after UPLOADED vs a fresh mapper: max difference %.2e\n",
    etf_test::MaxDifference(back, freshImage));
  ETF_CHECK(etf_test::MaxDifference(back, freshImage) == 0.0);
}

// AUTOMATIC, the initial value: UPLOADED while the (value, |grad|) image (8
// bytes a voxel) fits MaximumUploadedGradientMemory, ON_THE_FLY beyond; each
// resolution renders exactly what the explicit source renders.
void TestAutomatic()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  const vtkIdType voxels = image->GetNumberOfPoints();
  auto renderWith = [&](int source) {
    Scene explicitScene(image, 0.5);
    explicitScene.AddSphereFunctions();
    explicitScene.Mapper->SetGradientMagnitudeSource(source);
    return explicitScene.Render();
  };
  const std::vector<float> uploaded = renderWith(vtkEllipsoidalGaussianVolumeMapper::UPLOADED);
  const std::vector<float> onTheFly = renderWith(vtkEllipsoidalGaussianVolumeMapper::ON_THE_FLY);

  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  ETF_CHECK(scene.Mapper->GetGradientMagnitudeSource() ==
    vtkEllipsoidalGaussianVolumeMapper::AUTOMATIC); // the initial value
  ETF_CHECK(std::strcmp(scene.Mapper->GetGradientMagnitudeSourceAsString(), "Automatic") == 0);
  ETF_CHECK(scene.Mapper->GetMaximumUploadedGradientMemory() == (vtkIdType(1) << 30));
  ETF_CHECK(scene.Mapper->GetRenderedGradientMagnitudeSource() ==
    vtkEllipsoidalGaussianVolumeMapper::ON_THE_FLY); // before a render
  const std::vector<float> automaticSmall = scene.Render();
  ETF_CHECK(scene.Mapper->GetRenderedGradientMagnitudeSource() ==
    vtkEllipsoidalGaussianVolumeMapper::UPLOADED);
  ETF_CHECK(scene.Mapper->GetUploadedGradientImage() != nullptr);
  ETF_CHECK(etf_test::MaxDifference(automaticSmall, uploaded) == 0.0);

  // One byte under the image's size: ON_THE_FLY, the image released.
  scene.Mapper->SetMaximumUploadedGradientMemory(8 * voxels - 1);
  const std::vector<float> automaticLimited = scene.Render();
  ETF_CHECK(scene.Mapper->GetRenderedGradientMagnitudeSource() ==
    vtkEllipsoidalGaussianVolumeMapper::ON_THE_FLY);
  ETF_CHECK(scene.Mapper->GetUploadedGradientImage() == nullptr);
  ETF_CHECK(etf_test::MaxDifference(automaticLimited, onTheFly) == 0.0);

  // Exactly the image's size fits.
  scene.Mapper->SetMaximumUploadedGradientMemory(8 * voxels);
  const std::vector<float> automaticFits = scene.Render();
  ETF_CHECK(scene.Mapper->GetRenderedGradientMagnitudeSource() ==
    vtkEllipsoidalGaussianVolumeMapper::UPLOADED);
  ETF_CHECK(etf_test::MaxDifference(automaticFits, uploaded) == 0.0);
  std::printf("AUTOMATIC: UPLOADED up to %lld bytes for %lld voxels, ON_THE_FLY beyond\n",
    static_cast<long long>(8 * voxels), static_cast<long long>(voxels));
}

void TestNonFiniteVoxels()
{
  auto clean = etf_test::MakeVolume(&etf_test::TwoSpheres, VTK_FLOAT);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(clean);
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  vtkIdType planted = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 15; j <= 16; ++j)
      for (int i = 7; i <= 8; ++i)
      {
        values->SetValue(i + 32 * (j + 32 * k),
          k == 20 ? std::numeric_limits<float>::infinity()
                  : std::numeric_limits<float>::quiet_NaN());
        ++planted;
      }
  Scene scene(clean, 0.5);
  scene.AddSphereFunctions();
  scene.Mapper->SetGradientMagnitudeSourceToUploaded();
  const std::vector<float> reference = scene.Render();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Mapper->SetInputData(image);
  const std::vector<float> rgba = scene.Render();
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("128 of 32768"));
  const float column = rgba[PixelAt(7.5, 15.5) + 3];
  // Pixels whose rays stay 4 or more voxels from the column.
  double away = 0.0;
  for (int py = 0; py < etf_test::SceneSize; ++py)
    for (int px = 0; px < etf_test::SceneSize; ++px)
    {
      const double x = 15.5 + (px + 0.5 - etf_test::SceneSize / 2.0) * 36.0 / etf_test::SceneSize;
      const double y = 15.5 + (py + 0.5 - etf_test::SceneSize / 2.0) * 36.0 / etf_test::SceneSize;
      if (std::max({ 7.0 - x, x - 8.0, 15.0 - y, y - 16.0 }) < 4.0)
      {
        continue;
      }
      const int p = 4 * (py * etf_test::SceneSize + px);
      for (int c = 0; c < 4; ++c)
      {
        away = std::max(away, std::fabs(static_cast<double>(rgba[p + c]) - reference[p + c]));
      }
    }
  std::printf("UPLOADED, NaN/Inf column: alpha %.4f (clean %.4f), %lld non-finite values, "
              "pixels >= 4 voxels away: max difference %.2e\n",
    column, reference[PixelAt(7.5, 15.5) + 3],
    static_cast<long long>(scene.Mapper->GetNumberOfNonFiniteValues()), away);
  ETF_CHECK(column == 0.0f && reference[PixelAt(7.5, 15.5) + 3] > 0.5f);
  ETF_CHECK(etf_test::AllFinite(rgba));
  ETF_CHECK(scene.Mapper->GetNumberOfNonFiniteValues() == planted);
  ETF_CHECK(away <= vtkEllipsoidalGaussianVolumeMapper::GetSkippingOpticalDepthBound());
}
// Bytes of address space this process holds (/proc/self/statm, in pages).
long long AddressSpaceBytes()
{
  std::ifstream statm("/proc/self/statm");
  long long pages = 0;
  statm >> pages;
  return pages * sysconf(_SC_PAGESIZE);
}

void TestOutOfMemoryOnce()
{
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  std::printf("out of memory: not tested under a sanitizer (its allocator aborts)\n");
#else
  auto small = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(small, 0.5);
  scene.AddSphereFunctions();
  scene.Mapper->SetGradientMagnitudeSourceToUploaded();
  scene.Render(); // the GL is set up before the limit
  const int computations = scene.Mapper->GetNumberOfGradientComputations();
  vtkNew<vtkImageData> big;
  big->SetDimensions(384, 384, 384);
  big->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::memset(big->GetScalarPointer(), 0, static_cast<size_t>(big->GetNumberOfPoints()));
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Mapper->SetInputData(big);

  rlimit saved{};
  getrlimit(RLIMIT_AS, &saved);
  rlimit limited = saved;
  limited.rlim_cur = static_cast<rlim_t>(AddressSpaceBytes() + (256LL << 20));
  if (saved.rlim_cur != RLIM_INFINITY && saved.rlim_cur < limited.rlim_cur)
  {
    std::printf("out of memory: the address space is already limited, not tested\n");
    return;
  }
  ETF_CHECK(setrlimit(RLIMIT_AS, &limited) == 0);
  scene.Render();
  scene.Render();
  const int errorsTwoFrames = messages->GetErrors();
  const bool outOfMemory = messages->LastContains("out of memory");
  big->GetPointData()->GetScalars()->Modified();
  scene.Render();
  const int errorsAfterEdit = messages->GetErrors();
  setrlimit(RLIMIT_AS, &saved);
  std::printf("out of memory: %d error(s) in two frames, %d after a scalar edit: %s",
    errorsTwoFrames, errorsAfterEdit, etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(errorsTwoFrames == 1 && outOfMemory);
  ETF_CHECK(errorsAfterEdit == 2);
  ETF_CHECK(scene.Mapper->GetNumberOfGradientComputations() == computations);
  ETF_CHECK(scene.Mapper->GetUploadedGradientImage() == nullptr);

  scene.Mapper->SetInputData(small);
  const std::vector<float> again = scene.Render();
  ETF_CHECK(messages->GetErrors() == 2);
  ETF_CHECK(scene.Mapper->GetNumberOfGradientComputations() == computations + 1);
  ETF_CHECK(etf_test::MaxAlpha(again) > 0.5);

  // AUTOMATIC (the initial value) falls back to ON_THE_FLY: one warning for
  // two frames, no error, and the frames are drawn. 640 MB of headroom: too
  // little for the magnitudes (900 MB), enough for an ON_THE_FLY render.
  scene.Mapper->SetGradientMagnitudeSourceToAutomatic();
  scene.Mapper->SetInputData(big);
  const int rendersBefore = scene.Mapper->GetNumberOfRenders();
  limited.rlim_cur = static_cast<rlim_t>(AddressSpaceBytes() + (640LL << 20));
  ETF_CHECK(setrlimit(RLIMIT_AS, &limited) == 0);
  scene.Render();
  scene.Render();
  setrlimit(RLIMIT_AS, &saved);
  std::printf("AUTOMATIC out of memory: %d warning(s), %d error(s), %d render(s): %s",
    messages->GetWarnings(), messages->GetErrors(),
    scene.Mapper->GetNumberOfRenders() - rendersBefore,
    etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("ON_THE_FLY"));
  ETF_CHECK(messages->GetErrors() == 2);
  ETF_CHECK(scene.Mapper->GetRenderedGradientMagnitudeSource() ==
    vtkEllipsoidalGaussianVolumeMapper::ON_THE_FLY);
  ETF_CHECK(scene.Mapper->GetNumberOfRenders() == rendersBefore + 2);
#endif
}
} // namespace

int main()
{
  TestVoxelCentres();
  TestCostsAndImages();
  TestAutomatic();
  TestNonFiniteVoxels();
  TestOutOfMemoryOnce();
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(mapper);
  const int source = mapper->GetGradientMagnitudeSource();
  mapper->SetGradientMagnitudeSource(7);
  ETF_CHECK(messages->GetErrors() == 1 && mapper->GetGradientMagnitudeSource() == source);
  mapper->SetMaximumUploadedGradientMemory(-1);
  ETF_CHECK(messages->GetErrors() == 2 &&
    mapper->GetMaximumUploadedGradientMemory() == (vtkIdType(1) << 30));
  return ETF_TEST_RESULT();
}
