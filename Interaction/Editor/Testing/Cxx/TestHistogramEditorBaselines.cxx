// Baseline images of the histogram editor on the Engine CT (800 x 600): the
// fitted set with nothing selected; one ETF selected (handles and readout),
// one hidden (dashed) and one locked (square centre); the help overlay. Each
// image is compared with its baseline (RMSE <= 2 levels, <= 0.5% pixels off
// by more than 24), the vertically flipped baseline must fail, and the three
// pictures must differ from each other (selection and help change pixels).
// ETF_UPDATE_BASELINES=1 rewrites the baselines.
#include "etfEditorTestScene.h"
#include "etfImageComparison.h"
#include "etfTestCheck.h"

#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <sys/stat.h>

namespace
{
constexpr double BadPixelLevels = 24.0;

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

void CheckBaseline(vtkImageData* image, const std::string& file, bool update)
{
  struct stat info;
  if (update || stat(file.c_str(), &info) != 0)
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(image);
    writer->Write();
    std::printf("wrote baseline %s\n", file.c_str());
    ETF_CHECK(update); // a missing baseline fails unless ETF_UPDATE_BASELINES=1
    return;
  }
  vtkNew<vtkPNGReader> png;
  png->SetFileName(file.c_str());
  png->Update();
  const etf_test::ImageDifference same =
    etf_test::CompareImages(image, png->GetOutput(), 3, BadPixelLevels);
  const etf_test::ImageDifference flipped =
    etf_test::CompareImages(image, png->GetOutput(), 3, BadPixelLevels, true);
  std::printf("%s: RMSE %.3f (<= 2), %.4f%% pixels off by > 24 (<= 0.5%%); flipped RMSE %.2f (> 2)\n",
    file.c_str(), same.Rmse, 100.0 * same.FractionOver, flipped.Rmse);
  ETF_CHECK(same.Valid && same.Rmse <= 2.0 && same.FractionOver <= 0.005);
  ETF_CHECK(flipped.Valid && flipped.Rmse > 2.0);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string baselines = etf_test::Argument(argc, argv, "-V", "Testing/Data/Baseline");
  const std::string output = etf_test::Argument(argc, argv, "-T", ".");
  const char* env = std::getenv("ETF_UPDATE_BASELINES");
  const bool update = env && std::string(env) == "1";
  etf_test::EditorScene scene(etf_test::Argument(argc, argv, "-D", "Data"));
  vtkEllipsoidalGaussianTransferFunction* set = scene.Set;
  std::printf("Engine: %d ETFs fitted\n", set->GetNumberOfFunctions());
  ETF_CHECK(set->GetNumberOfFunctions() >= 3);

  scene.View->Render();
  vtkSmartPointer<vtkImageData> plain = Grab(scene.View->GetRenderWindow());
  CheckBaseline(plain, baselines + "/ETFEditor_engine_fitted.png", update);

  // The most voxel-owning visible ETF selected by a click at its centre; the
  // last ETF locked, the first visible one other than it hidden.
  int selected = -1;
  double best = -1.0;
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    if (set->GetVisibility(j) && scene.Item->GetVoxelFraction(j) > best)
    {
      best = scene.Item->GetVoxelFraction(j);
      selected = j;
    }
  }
  double center[2];
  set->GetCenter(selected, center);
  int pixel[2];
  scene.ToPixel(center, pixel);
  scene.Mouse(vtkCommand::LeftButtonPressEvent, pixel[0], pixel[1]);
  scene.Mouse(vtkCommand::LeftButtonReleaseEvent, pixel[0], pixel[1]);
  ETF_CHECK(scene.Item->GetSelectedFunction() == selected);
  const int locked = set->GetNumberOfFunctions() - 1 == selected ? 0 : set->GetNumberOfFunctions() - 1;
  set->SetLocked(locked, true);
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    if (j != selected && j != locked && set->GetVisibility(j))
    {
      set->SetVisibility(j, false);
      break;
    }
  }
  scene.View->Render();
  vtkSmartPointer<vtkImageData> selection = Grab(scene.View->GetRenderWindow());
  CheckBaseline(selection, baselines + "/ETFEditor_engine_selected.png", update);

  scene.Key("h", 'h');
  ETF_CHECK(scene.Item->GetHelpVisible());
  scene.View->Render();
  vtkSmartPointer<vtkImageData> help = Grab(scene.View->GetRenderWindow());
  CheckBaseline(help, baselines + "/ETFEditor_engine_help.png", update);
  scene.Key("question", '?');
  ETF_CHECK(!scene.Item->GetHelpVisible());

  // The three states must look different.
  const etf_test::ImageDifference a = etf_test::CompareImages(plain, selection, 3, BadPixelLevels);
  const etf_test::ImageDifference b = etf_test::CompareImages(selection, help, 3, BadPixelLevels);
  std::printf("fitted vs selected: %.2f%% pixels differ; selected vs help: %.2f%%\n",
    100.0 * a.FractionOver, 100.0 * b.FractionOver);
  ETF_CHECK(a.FractionOver > 0.002 && b.FractionOver > 0.05);
  for (auto& [name, image] : { std::pair<const char*, vtkImageData*>{ "fitted", plain },
         { "selected", selection }, { "help", help } })
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((output + "/ETFEditor_engine_" + name + ".png").c_str());
    writer->SetInputData(image);
    writer->Write();
  }
  return ETF_TEST_RESULT();
}
