// etf-explore: the main job and the explorer. Reads a volume (any format
// vtkETFVolumeReader knows), builds the (value, gradient magnitude) histogram
// (or two fields of one array: --feature), fits the mixture by greedy EM (or
// starts from a saved set: --state), prints the components and writes
// <prefix>-histogram.png (the histogram with each ETF's one- and two-sigma
// ellipses in its colour), <prefix>-etf.json (the ETF set), <prefix>-render.png
// (the volume rendered with the ETFs, beside the histogram) and
// <prefix>-components.png. With a display it then opens the explorer window
// (3D view, histogram editor, preview strip: vtkETFExplorer). --replay LOG
// plays a vtkInteractorEventRecorder log into the explorer instead (off
// screen, or through EGL without X) and writes <prefix>-explorer.png and
// <prefix>-explorer-etf.json, the set after the replay.
#include "etfContactSheet.h"
#include "etfHistogramPlot.h"

#ifdef VTKETF_HAVE_HEADLESS
#include "vtkEGLHeadlessRenderWindow.h"
#endif

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkETFComponentPreviews.h"
#include "vtkETFExplorer.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFJSONReader.h"
#include "vtkETFPreviewStrip.h"
#include "vtkETFVolumeReader.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkImageAppend.h"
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
#include "vtkPNGWriter.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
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
  std::string State;     // --state: start from this saved set
  std::string Feature;   // --feature ARRAY[:C0:C1]: TWO_FIELDS of one array
  std::string Replay;    // --replay: an event log played into the explorer
  std::string Record;    // --record: the explorer's events written to this log
  int ExplorerSize[2] = { 1200, 750 };
};

void PrintUsage()
{
  std::cerr << "usage: etf-explore VOLUME [--output PREFIX] [--max-components K]\n"
               "                   [--components K] [--seed S] [--plot-size PIXELS]\n"
               "                   [--sample-distance VOXELS] [--keep-background]\n"
               "                   [--state SET.json] [--feature ARRAY[:C0:C1]]\n"
               "                   [--replay EVENTS.log] [--record EVENTS.log]\n"
               "                   [--explorer-size W H] [--no-render] [--no-window]\n"
               "VOLUME: "
            << vtkETFVolumeReader::GetSupportedExtensions() << "\n";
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
    else if (arg == "--state" && hasValue)
      options.State = argv[++i];
    else if (arg == "--feature" && hasValue)
      options.Feature = argv[++i];
    else if (arg == "--replay" && hasValue)
      options.Replay = argv[++i];
    else if (arg == "--record" && hasValue)
      options.Record = argv[++i];
    else if (arg == "--explorer-size" && i + 2 < argc)
    {
      options.ExplorerSize[0] = std::atoi(argv[++i]);
      options.ExplorerSize[1] = std::atoi(argv[++i]);
    }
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
    options.SampleDistance > 0.0 && options.ExplorerSize[0] >= 320 &&
    options.ExplorerSize[1] >= 240;
}

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// A window on screen when there is a display, else one without X (EGL);
// offScreen keeps it off screen under X too (a replay shows nothing).
vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height, bool offScreen = false)
{
  vtkSmartPointer<vtkRenderWindow> window;
  if (HaveDisplay())
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(offScreen ? 1 : 0);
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
  window->SetSize(width, height);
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
    : Window(MakeWindow(size, size))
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
// --feature ARRAY[:C0:C1]: the two features are components C0 and C1 (0 and
// 1 by default) of the point array ARRAY (TWO_FIELDS).
bool ApplyFeature(const std::string& feature, vtkGMMHistogramFilter* fitter)
{
  std::string name = feature;
  int components[2] = { 0, 1 };
  const std::size_t colon = feature.find(':');
  if (colon != std::string::npos)
  {
    name = feature.substr(0, colon);
    if (std::sscanf(feature.c_str() + colon + 1, "%d:%d", components, components + 1) != 2 ||
      components[0] < 0 || components[1] < 0)
    {
      std::cerr << "etf-explore: --feature " << feature << ": expected ARRAY:C0:C1\n";
      return false;
    }
  }
  vtkETFFeatureSpace* space = fitter->GetFeatureSpace();
  space->SetModeToTwoFields();
  for (int axis = 0; axis < 2; ++axis)
  {
    space->SetArrayName(axis, name.c_str());
    space->SetArrayComponent(axis, components[axis]);
  }
  return true;
}

// The explorer in window (on screen, off screen or EGL), set up and rendered once.
struct Explorer
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkETFExplorer> View;

  Explorer(vtkImageData* image, vtkEllipsoidalGaussianTransferFunction* functions,
    vtkGMMHistogramFilter* fitter, const Options& options, bool offScreen)
    : Window(MakeWindow(options.ExplorerSize[0], options.ExplorerSize[1], offScreen))
  {
    this->Window->SetWindowName("etf-explore: the explorer (h: help over the histogram)");
    this->View->SetInputData(image);
    this->View->SetTransferFunction(functions);
    this->View->SetMixtureFilter(fitter);
    this->View->SetSampleDistance(options.SampleDistance);
    this->View->SetRenderWindow(this->Window);
    this->View->ResetCamera();
  }
};

// Plays the log into the explorer through an interactor that needs no
// display; returns false when the log cannot be read.
bool Replay(Explorer& explorer, const std::string& log)
{
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  explorer.View->SetupInteractor(interactor);
  interactor->Initialize();
  explorer.View->Render();
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->SetFileName(log.c_str());
  std::ifstream probe(log);
  if (!probe)
  {
    std::cerr << "etf-explore: cannot read the event log " << log << "\n";
    return false;
  }
  recorder->Play();
  explorer.View->Render(); // the still frame after the last event
  std::cout << "replayed " << log << ": " << explorer.View->GetNumberOfFrames() << " frames ("
            << explorer.View->GetNumberOfInteractiveFrames() << " while dragging), "
            << explorer.View->GetPreviewStrip()->GetPreviews()->GetNumberOfPreviewRenders()
            << " thumbnails rendered\n";
  return true;
}

void Interact(Explorer& explorer, const std::string& record)
{
  std::cout << "explorer open: drag the ETFs on the histogram, rotate the volume with the mouse, "
               "click a thumbnail to select; h over the histogram lists the keys; q quits\n";
  vtkNew<vtkRenderWindowInteractor> interactor;
  explorer.View->SetupInteractor(interactor);
  vtkNew<vtkInteractorEventRecorder> recorder;
  if (!record.empty())
  {
    recorder->SetInteractor(interactor);
    recorder->SetFileName(record.c_str());
    recorder->On();
    recorder->Record();
  }
  interactor->Initialize();
  explorer.View->Render();
  interactor->Start();
  if (!record.empty())
  {
    recorder->Stop();
    std::cout << "recorded the session's events into " << record << "\n";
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

  vtkNew<vtkETFVolumeReader> reader;
  reader->SetFileName(options.Input.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    return 1; // the reader said why
  }

  vtkNew<vtkGMMHistogramFilter> fitter;
  fitter->SetInputConnection(reader->GetOutputPort());
  fitter->SetSeed(options.Seed);
  if (!options.Feature.empty() && !ApplyFeature(options.Feature, fitter))
  {
    return 2;
  }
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
  // The explorer edits a copy: the editor refits through the filter, whose
  // own output must not be the set it edits.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  functions->DeepCopy(fitter->GetTransferFunction());
  if (!components || components->GetNumberOfRows() == 0)
  {
    std::cerr << "etf-explore: no mixture could be fitted to " << options.Input << "\n";
    return 1;
  }
  std::cout << options.Input << ": " << components->GetNumberOfRows() << " components ("
            << (options.Feature.empty() ? std::string("value, gradient magnitude in world units")
                                        : fitter->GetFeatureSpace()->Describe())
            << ")\n";
  PrintComponents(components, functions);
  std::cout << "test ray through the background: " << std::setprecision(3)
            << 100.0 * fitter->GetBackgroundRayOpacity() << "% opacity from the shown ETFs\n";
  if (!options.State.empty())
  {
    // A saved set replaces the fitted one (the histogram stays the fit's).
    vtkNew<vtkETFJSONReader> stateReader;
    stateReader->SetFileName(options.State.c_str());
    if (!stateReader->ReadInto(functions))
    {
      return 1;
    }
    functions->ClearHistory();
    std::cout << "started from " << options.State << ": " << functions->GetNumberOfFunctions()
              << " ETFs\n";
  }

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
  {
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
    auto previewWindow = MakeWindow(128, 128);
    const std::vector<ContactSheetEntry> entries =
      PreviewEntries(image, functions, components, scene, previews, previewWindow);
    auto numbered = PlotHistogramWithEllipses(
      fitter->GetOutput(0), functions, options.PlotSize, /*numbered=*/true);
    if (!WritePNG(ComposeContactSheet(numbered, rendering, entries),
          options.OutputPrefix + "-components.png"))
    {
      return 1;
    }
  }

  if (!options.Replay.empty())
  {
    Explorer explorer(image, functions, fitter, options, /*offScreen=*/true);
    if (!Replay(explorer, options.Replay))
    {
      return 1;
    }
    if (!WritePNG(Grab(explorer.Window), options.OutputPrefix + "-explorer.png"))
    {
      return 1;
    }
    jsonWriter->SetFileName((options.OutputPrefix + "-explorer-etf.json").c_str());
    if (!jsonWriter->WriteSet(functions))
    {
      return 1;
    }
    std::cout << "wrote " << options.OutputPrefix << "-explorer-etf.json\n";
  }
  else if (HaveDisplay() && options.Window)
  {
    Explorer explorer(image, functions, fitter, options, /*offScreen=*/false);
    Interact(explorer, options.Record);
  }
  return 0;
}
