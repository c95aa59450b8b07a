// etf-explore: the main job. Reads a volume, builds the (value, gradient
// magnitude) histogram, fits the mixture by greedy EM, prints the components
// and writes <prefix>-histogram.png (the histogram with each ETF's one- and
// two-sigma ellipses in its colour), <prefix>-etf.json (the ETF set) and
// <prefix>-render.png (the volume rendered with the ETFs, beside the
// histogram). With a display it then opens an interactive window; without
// one it renders through EGL, with no X server.
#include "etfContactSheet.h"
#include "etfHistogramPlot.h"

#ifdef VTKETF_HAVE_HEADLESS
#include "vtkEGLHeadlessRenderWindow.h"
#endif

#include "vtkCamera.h"
#include "vtkETFComponentPreviews.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkImageAppend.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "vtkETFJSONWriter.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPNGWriter.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string Input;
  std::string OutputPrefix = "etf";
  int MaximumComponents = 6;
  int FixedComponents = 0; // 0: the data chooses k
  int Seed = 1;
  int PlotSize = 512;
  bool Render = true;
  bool Window = true;
  bool KeepBackground = false;
  double SampleDistance = 0.5;
};

void PrintUsage()
{
  std::cerr << "usage: etf-explore VOLUME.nhdr [--output PREFIX] [--max-components K]\n"
               "                   [--components K] [--seed S] [--plot-size PIXELS]\n"
               "                   [--sample-distance VOXELS] [--keep-background]\n"
               "                   [--no-render] [--no-window]\n";
}

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--output" && hasValue)
      options.OutputPrefix = argv[++i];
    else if (arg == "--max-components" && hasValue)
      options.MaximumComponents = std::atoi(argv[++i]);
    else if (arg == "--components" && hasValue)
      options.FixedComponents = std::atoi(argv[++i]);
    else if (arg == "--seed" && hasValue)
      options.Seed = std::atoi(argv[++i]);
    else if (arg == "--plot-size" && hasValue)
      options.PlotSize = std::atoi(argv[++i]);
    else if (arg == "--sample-distance" && hasValue)
      options.SampleDistance = std::atof(argv[++i]);
    else if (arg == "--keep-background")
      options.KeepBackground = true;
    else if (arg == "--no-render")
      options.Render = false;
    else if (arg == "--no-window")
      options.Window = false;
    else if (!arg.empty() && arg[0] != '-' && options.Input.empty())
      options.Input = arg;
    else
      return false;
  }
  return !options.Input.empty() && options.MaximumComponents > 0 && options.PlotSize > 15 &&
    options.SampleDistance > 0.0;
}

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// A window on screen when there is a display, else one without X (EGL).
vtkSmartPointer<vtkRenderWindow> MakeWindow(int size)
{
  vtkSmartPointer<vtkRenderWindow> window;
  if (HaveDisplay())
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
  }
  else
  {
#ifdef VTKETF_HAVE_HEADLESS
    window = vtkSmartPointer<vtkEGLHeadlessRenderWindow>::New();
#else
    // This VTK renders off screen by itself (9.4 and later pick EGL at run time).
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
#endif
  }
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->SetWindowName("etf-explore");
  return window;
}

vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  // The frame was just rendered: read it back instead of rendering it again
  // (vtkWindowToImageFilter re-renders by default: 2.8 of the job's 6.9 s).
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

// The volume with its ETFs, in a window, ready to render.
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;

  Scene(vtkImageData* image, vtkEllipsoidalGaussianTransferFunction* functions,
    const Options& options, int size)
    : Window(MakeWindow(size))
  {
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Window->AddRenderer(this->Renderer);
    this->Mapper->SetInputData(image);
    this->Mapper->SetTransferFunction(functions);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(options.SampleDistance);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->SetScalarOpacityUnitDistance(1.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->ResetCamera();
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->Azimuth(30.0);
    camera->Elevation(20.0);
    this->Renderer->ResetCamera();
    camera->Zoom(1.3);
  }

  vtkSmartPointer<vtkImageData> Render()
  {
    this->Window->Render();
    return Grab(this->Window);
  }

  void Interact()
  {
    std::cout << "interactive window open: rotate with the mouse, press q to quit\n";
    vtkNew<vtkRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor->SetInteractorStyle(style);
    interactor->SetRenderWindow(this->Window);
    interactor->Initialize();
    interactor->Start();
  }
};

std::string Format(const char* format, double a, double b)
{
  char text[96];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

// One labelled thumbnail per ETF: each rendered alone with the scene's camera.
std::vector<ContactSheetEntry> PreviewEntries(vtkImageData* image,
  vtkEllipsoidalGaussianTransferFunction* functions, vtkTable* components, Scene& scene,
  vtkETFComponentPreviews* previews, vtkRenderWindow* window)
{
  previews->SetInputData(image);
  previews->SetTransferFunction(functions);
  previews->SetCamera(scene.Renderer->GetActiveCamera());
  previews->SetVolumeProperty(scene.Property);
  previews->SetSampleDistance(scene.Mapper->GetSampleDistance());
  previews->SetRenderWindow(window);
  previews->SetSize(128, 128);
  previews->Update();
  std::vector<ContactSheetEntry> entries;
  vtkAbstractArray* owned = components->GetColumnByName("VoxelFraction");
  for (int j = 0; j < functions->GetNumberOfFunctions(); ++j)
  {
    ContactSheetEntry e;
    e.Thumbnail = previews->GetPreview(j);
    functions->GetColor(j, e.Color);
    e.Hidden = !functions->GetVisibility(j);
    double center[2], radii[2];
    functions->GetCenter(j, center);
    functions->GetRadii(j, radii);
    e.Lines.push_back("#" + std::to_string(j) + (e.Hidden ? "  hidden" : ""));
    e.Lines.push_back(Format("mean %.1f, %.1f", center[0], center[1]));
    e.Lines.push_back(Format("radii %.1f x %.1f", radii[0], radii[1]));
    e.Lines.push_back(Format("angle %.0f deg", functions->GetAngle(j), 0.0));
    const double fraction = owned ? components->GetValueByName(j, "VoxelFraction").ToDouble() : 0.0;
    e.Lines.push_back(Format("weight %.3f", functions->GetWeight(j), 0.0));
    e.Lines.push_back(Format("owns %.2f%% of voxels", 100.0 * fraction, 0.0));
    e.Lines.push_back(Format("peak opacity %.3f", functions->GetPeakOpacity(j), 0.0));
    entries.push_back(e);
  }
  return entries;
}

bool WritePNG(vtkImageData* image, const std::string& name)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(name.c_str());
  writer->SetInputData(image);
  writer->Write();
  std::cout << "wrote " << name << "\n";
  return writer->GetErrorCode() == 0;
}

void PrintComponents(vtkTable* table, vtkEllipsoidalGaussianTransferFunction* functions)
{
  std::cout << "component      weight       mean0       mean1       cov00       cov01       cov11"
               "   owns  opacity  shown\n";
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    std::cout << std::setw(9) << row;
    for (const char* column : { "Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11" })
    {
      std::cout << std::setw(12) << std::setprecision(5)
                << table->GetValueByName(row, column).ToDouble();
    }
    const int j = static_cast<int>(row);
    std::cout << std::setw(6) << std::setprecision(2) << std::fixed
              << 100.0 * table->GetValueByName(row, "VoxelFraction").ToDouble() << "%"
              << std::setw(9) << std::setprecision(4) << functions->GetPeakOpacity(j)
              << (functions->GetVisibility(j) ? "    yes" : "    no (background)") << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    PrintUsage();
    return 2;
  }

  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName(options.Input.c_str());

  vtkNew<vtkGMMHistogramFilter> fitter;
  fitter->SetInputConnection(reader->GetOutputPort());
  fitter->SetSeed(options.Seed);
  if (options.FixedComponents > 0)
  {
    fitter->SetComponentCountCriterionToFixed();
    fitter->SetMaximumNumberOfComponents(options.FixedComponents);
  }
  else
  {
    fitter->SetMaximumNumberOfComponents(options.MaximumComponents);
  }
  fitter->Update();

  vtkTable* components = vtkTable::SafeDownCast(fitter->GetOutputDataObject(1));
  vtkEllipsoidalGaussianTransferFunction* functions = fitter->GetTransferFunction();
  if (!components || components->GetNumberOfRows() == 0)
  {
    std::cerr << "etf-explore: no mixture could be fitted to " << options.Input << "\n";
    return 1;
  }
  std::cout << options.Input << ": " << components->GetNumberOfRows()
            << " components (value, gradient magnitude in world units)\n";
  PrintComponents(components, functions);
  std::cout << "test ray through the background: " << std::setprecision(3)
            << 100.0 * fitter->GetBackgroundRayOpacity() << "% opacity from the shown ETFs\n";

  const std::string jsonName = options.OutputPrefix + "-etf.json";
  vtkNew<vtkETFJSONWriter> jsonWriter;
  jsonWriter->SetFileName(jsonName.c_str());
  if (!jsonWriter->WriteSet(functions))
  {
    return 1;
  }
  std::cout << "wrote " << jsonName << "\n";
  if (options.KeepBackground)
  {
    for (int j = 0; j < functions->GetNumberOfFunctions(); ++j)
    {
      functions->SetVisibility(j, true);
    }
  }
  if (!WritePNG(PlotHistogramWithEllipses(fitter->GetOutput(0), functions, options.PlotSize),
        options.OutputPrefix + "-histogram.png"))
  {
    return 1;
  }
  if (!options.Render)
  {
    return 0;
  }

  vtkImageData* image = reader->GetOutput();
  Scene scene(image, functions, options, options.PlotSize);
  auto rendering = scene.Render();
  auto plot = PlotHistogramWithEllipses(fitter->GetOutput(0), functions, options.PlotSize);
  vtkNew<vtkImageAppend> sideBySide;
  sideBySide->SetAppendAxis(0);
  sideBySide->AddInputData(rendering);
  sideBySide->AddInputData(plot);
  sideBySide->Update();
  if (!WritePNG(sideBySide->GetOutput(), options.OutputPrefix + "-render.png"))
  {
    return 1;
  }

  // The paper's Fig. 1(a): every ETF alone, hidden ones too, on one sheet.
  vtkNew<vtkETFComponentPreviews> previews;
  auto previewWindow = MakeWindow(128);
  const std::vector<ContactSheetEntry> entries =
    PreviewEntries(image, functions, components, scene, previews, previewWindow);
  auto numbered = PlotHistogramWithEllipses(
    fitter->GetOutput(0), functions, options.PlotSize, /*numbered=*/true);
  if (!WritePNG(ComposeContactSheet(numbered, rendering, entries),
        options.OutputPrefix + "-components.png"))
  {
    return 1;
  }
  if (HaveDisplay() && options.Window)
  {
    scene.Interact();
  }
  return 0;
}
