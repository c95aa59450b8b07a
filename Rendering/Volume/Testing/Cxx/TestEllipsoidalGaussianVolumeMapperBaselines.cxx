// Baseline images of the Engine and the Tooth with automatic ETFs (fitted once
// by vtkGMMHistogramFilter, 8 components, air/background ones hidden, peak
// opacity 0.3; stored in Testing/Data/*_etfs.json), in each integration mode.
// The comparison is tight: RMSE <= 2 grey levels and at most 0.5% of the
// pixels off by more than 24 levels; a vertically flipped baseline must fail.
// ETF_UPDATE_BASELINES=1 writes the baselines instead. Run under xvfb-run.
#include "vtkETFJSONReader.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>

namespace
{
constexpr int Size = 256;
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok)
  {
    ++Failures;
  }
}

std::string Argument(int argc, char* argv[], const char* flag, const char* fallback)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == flag)
    {
      return argv[i + 1];
    }
  }
  return fallback;
}

bool FileExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

struct Difference
{
  double Rmse = 1e9;
  double FractionOver = 1.0; // pixels with a channel off by > 24 levels
};

// Per-channel RMSE over RGB (0..255) and the fraction of bad pixels; flip
// compares against the baseline mirrored top to bottom.
Difference Compare(vtkImageData* image, vtkImageData* baseline, bool flip)
{
  Difference d;
  int a[3], b[3];
  image->GetDimensions(a);
  baseline->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || image->GetNumberOfScalarComponents() < 3 ||
    baseline->GetNumberOfScalarComponents() < 3)
  {
    return d;
  }
  const int ca = image->GetNumberOfScalarComponents();
  const int cb = baseline->GetNumberOfScalarComponents();
  auto* pa = static_cast<unsigned char*>(image->GetScalarPointer());
  auto* pb = static_cast<unsigned char*>(baseline->GetScalarPointer());
  double sum = 0.0;
  long bad = 0;
  for (int y = 0; y < a[1]; ++y)
  {
    const int yb = flip ? a[1] - 1 - y : y;
    for (int x = 0; x < a[0]; ++x)
    {
      bool off = false;
      for (int c = 0; c < 3; ++c)
      {
        const double diff = double(pa[(y * a[0] + x) * ca + c]) - pb[(yb * a[0] + x) * cb + c];
        sum += diff * diff;
        off = off || std::fabs(diff) > 24.0;
      }
      bad += off ? 1 : 0;
    }
  }
  d.Rmse = std::sqrt(sum / (3.0 * a[0] * a[1]));
  d.FractionOver = double(bad) / (a[0] * a[1]);
  return d;
}

void RenderDataset(const std::string& dataDir, const std::string& baselineDir,
  const std::string& name, const std::string& volumeFile, const std::string& etfFile, bool update)
{
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((dataDir + "/" + volumeFile).c_str());
  reader->Update();
  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  vtkNew<vtkETFJSONReader> jsonReader;
  jsonReader->SetFileName(etfFile.c_str());
  const bool loaded = jsonReader->ReadInto(functions);
  Check(loaded && functions->GetNumberOfFunctions() > 0, name + ": ETFs loaded from " + etfFile);
  if (!loaded)
  {
    return;
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->SetTransferFunction(functions);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(1.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkImageData> analyticImage;
  const char* modes[3] = { "analytic", "numerical", "pointsampled" };
  for (int mode = 0; mode < 3; ++mode)
  {
    mapper->SetIntegrationMode(mode);
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    if (mode == 0)
    {
      analyticImage->DeepCopy(grab->GetOutput());
    }
    const std::string file = baselineDir + "/ETFMapper_" + name + "_" + modes[mode] + ".png";
    if (update || !FileExists(file))
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(file.c_str());
      writer->SetInputData(grab->GetOutput());
      writer->Write();
      std::printf("wrote baseline %s\n", file.c_str());
      if (!update)
      {
        Check(false, name + " " + modes[mode] + ": baseline was missing (now written)");
      }
      continue;
    }
    vtkNew<vtkPNGReader> png;
    png->SetFileName(file.c_str());
    png->Update();
    const Difference same = Compare(grab->GetOutput(), png->GetOutput(), false);
    const Difference flipped = Compare(grab->GetOutput(), png->GetOutput(), true);
    char text[300];
    std::snprintf(text, sizeof(text),
      "%s %s: RMSE %.3f <= 2 levels, %.4f%% pixels off by > 24 (<= 0.5%%)", name.c_str(),
      modes[mode], same.Rmse, 100.0 * same.FractionOver);
    Check(same.Rmse <= 2.0 && same.FractionOver <= 0.005, text);
    std::snprintf(text, sizeof(text), "%s %s: the flipped baseline fails (RMSE %.2f > 2)",
      name.c_str(), modes[mode], flipped.Rmse);
    Check(flipped.Rmse > 2.0, text);
  }

  // Empty-space skipping on real data: the image without it is the same.
  int counts[3];
  mapper->GetBlockCounts(counts);
  const int active = mapper->GetNumberOfActiveBlocks();
  mapper->SetIntegrationModeToAnalytic();
  mapper->EmptySpaceSkippingOff();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  const Difference skipping = Compare(grab->GetOutput(), analyticImage, false);
  char text[300];
  std::snprintf(text, sizeof(text),
    "%s: skipping off vs on RMSE %.3f <= 0.5 levels, %d of %d blocks active", name.c_str(),
    skipping.Rmse, active, counts[0] * counts[1] * counts[2]);
  Check(skipping.Rmse <= 0.5 && skipping.FractionOver == 0.0 &&
      active < counts[0] * counts[1] * counts[2],
    text);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string dataDir = Argument(argc, argv, "-D", "Data");
  const std::string baselineDir =
    Argument(argc, argv, "-V", "Testing/Data/Baseline");
  const std::string etfDir = baselineDir + "/..";
  const char* env = std::getenv("ETF_UPDATE_BASELINES");
  const bool update = env && std::string(env) == "1";
  RenderDataset(dataDir, baselineDir, "engine", "engine_ct.nhdr", etfDir + "/engine_etfs.json", update);
  RenderDataset(dataDir, baselineDir, "tooth", "tooth_ct.nhdr", etfDir + "/tooth_etfs.json", update);
  std::printf("%d failure(s)\n", Failures);
  return Failures == 0 ? 0 : 1;
}
