// Baseline images of the Engine and the Tooth with automatic ETFs (fitted once
// by vtkGMMHistogramFilter, 8 components, air/background ones hidden, peak
// opacity 0.3; stored in Testing/Data/*_etfs.json), in each integration mode,
// and ANALYTIC with gradient shading (ShadeOn: ambient 0.3, diffuse 0.7,
// specular 0.3, power 20, the renderer's headlight), which must also differ
// from the unshaded image (RMSE > 2.5 levels, more than the baseline tolerance).
// The comparison is tight: RMSE <= 2 grey levels and at most 0.5% of the
// pixels off by more than 24 levels; a vertically flipped baseline must fail.
// ETF_UPDATE_BASELINES=1 writes the baselines instead. Run under xvfb-run.
#include "vtkETFJSONReader.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "etfTestArguments.h"
#include "etfImageComparison.h"
#include "etfObliqueViewScene.h"
#include "etfTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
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
constexpr double BadPixelLevels = 24.0; // a pixel is bad when a channel is off by more

bool FileExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

// The window's RGB image.
vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

// Compares image with the baseline file (written instead with update, or
// when missing: then the check fails).
void CheckBaseline(vtkImageData* image, const std::string& file, const std::string& label, bool update)
{
  if (update || !FileExists(file))
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(image);
    writer->Write();
    std::printf("wrote baseline %s\n", file.c_str());
    ETF_CHECK(update); // without ETF_UPDATE_BASELINES a missing baseline fails
    return;
  }
  vtkNew<vtkPNGReader> png;
  png->SetFileName(file.c_str());
  png->Update();
  const etf_test::ImageDifference same =
    etf_test::CompareImages(image, png->GetOutput(), 3, BadPixelLevels);
  const etf_test::ImageDifference flipped =
    etf_test::CompareImages(image, png->GetOutput(), 3, BadPixelLevels, true);
  std::printf("%s: RMSE %.3f <= 2 levels, %.4f%% pixels off by > 24 (<= 0.5%%); the flipped "
              "baseline fails (RMSE %.2f > 2)\n",
    label.c_str(), same.Rmse, 100.0 * same.FractionOver, flipped.Rmse);
  ETF_CHECK(same.Valid && same.Rmse <= 2.0 && same.FractionOver <= 0.005);
  ETF_CHECK(flipped.Valid && flipped.Rmse > 2.0);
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
  std::printf("%s: %d ETFs loaded from %s\n", name.c_str(), functions->GetNumberOfFunctions(),
    etfFile.c_str());
  ETF_CHECK(loaded && functions->GetNumberOfFunctions() > 0);
  if (!loaded)
  {
    return;
  }

  etf_test::ObliqueView view(Size, 1.0);
  vtkRenderWindow* window = view.Window;
  vtkEllipsoidalGaussianVolumeMapper* mapper = view.Mapper;
  vtkVolumeProperty* property = view.Property;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->SetTransferFunction(functions);
  view.Frame();

  vtkSmartPointer<vtkImageData> analyticImage;
  const char* modes[3] = { "analytic", "numerical", "pointsampled" };
  for (int mode = 0; mode < 3; ++mode)
  {
    mapper->SetIntegrationMode(mode);
    window->Render();
    auto image = Grab(window);
    if (mode == 0)
    {
      analyticImage = image;
    }
    CheckBaseline(image, baselineDir + "/ETFMapper_" + name + "_" + modes[mode] + ".png",
      name + " " + modes[mode], update);
  }

  // Empty-space skipping on real data: the image without it is the same.
  int counts[3];
  mapper->GetBlockCounts(counts);
  const int active = mapper->GetNumberOfActiveBlocks();
  mapper->SetIntegrationModeToAnalytic();
  mapper->EmptySpaceSkippingOff();
  window->Render();
  const etf_test::ImageDifference skipping =
    etf_test::CompareImages(Grab(window), analyticImage, 3, BadPixelLevels);
  std::printf("%s: skipping off vs on RMSE %.3f <= 0.5 levels, %d of %d blocks active\n",
    name.c_str(), skipping.Rmse, active, counts[0] * counts[1] * counts[2]);
  ETF_CHECK(skipping.Valid && skipping.Rmse <= 0.5 && skipping.FractionOver == 0.0);
  ETF_CHECK(active < counts[0] * counts[1] * counts[2]);

  // Gradient shading with the headlight.
  mapper->EmptySpaceSkippingOn();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(20.0);
  window->Render();
  auto shaded = Grab(window);
  const etf_test::ImageDifference shading = etf_test::CompareImages(shaded, analyticImage, 3);
  // More than the baseline tolerance (2 levels) by a margin: with the
  // uploaded |grad| (the default since the AUTOMATIC source) the tooth's
  // shading moves its image by 2.79 levels, the Engine's by 13.6.
  std::printf("%s: shaded vs unshaded RMSE %.2f > 2.5 levels\n", name.c_str(), shading.Rmse);
  ETF_CHECK(shading.Valid && shading.Rmse > 2.5);
  CheckBaseline(shaded, baselineDir + "/ETFMapper_" + name + "_shaded.png", name + " shaded", update);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string dataDir = etf_test::Argument(argc, argv, "-D", "Data");
  const std::string baselineDir =
    etf_test::Argument(argc, argv, "-V", "Testing/Data/Baseline");
  const std::string etfDir = baselineDir + "/..";
  const char* env = std::getenv("ETF_UPDATE_BASELINES");
  const bool update = env && std::string(env) == "1";
  RenderDataset(dataDir, baselineDir, "engine", "engine_ct.nhdr", etfDir + "/engine_etfs.json", update);
  RenderDataset(dataDir, baselineDir, "tooth", "tooth_ct.nhdr", etfDir + "/tooth_etfs.json", update);
  return ETF_TEST_RESULT();
}
