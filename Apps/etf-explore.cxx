// etf-explore: the main job. Reads a volume, builds the (value, gradient
// magnitude) histogram, fits the mixture by greedy EM, prints the components
// and writes <prefix>-histogram.png (the histogram with each ETF's one- and
// two-sigma ellipses in its colour), <prefix>-etf.json (the ETF set) and
// <prefix>-render.png (the volume rendered with the ETFs, beside the
// histogram). With a display it then opens an interactive window; without
// one it renders through EGL, with no X server.
#include "etfHistogramPlot.h"

#ifdef VTKETF_HAVE_HEADLESS
#include "vtkEGLHeadlessRenderWindow.h"
#endif

#include "vtkCamera.h"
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

// ETFs of the background (air in CT, or the medium around a specimen): those
// whose mean value lies within a tenth of the value range of the histogram's
// mode, the most frequent (value, gradient magnitude), whatever their gradient
// (the noise around air has gradients too). Drawn at their mixture weight they
// fill the volume's box with fog, so the main job hides them (an undoable
// edit) unless asked not to.
void HideBackground(vtkEllipsoidalGaussianTransferFunction* functions, vtkImageData* histogram)
{
  vtkDataArray* counts = histogram->GetPointData()->GetScalars();
  vtkIdType modeBin = 0;
  for (vtkIdType b = 1; b < counts->GetNumberOfTuples(); ++b)
  {
    modeBin = counts->GetComponent(b, 0) > counts->GetComponent(modeBin, 0) ? b : modeBin;
  }
  double mode[3], bounds[6];
  histogram->GetPoint(modeBin, mode);
  histogram->GetBounds(bounds);
  const double tolerance = 0.1 * (bounds[1] - bounds[0]);
  for (int e = 0; e < functions->GetNumberOfFunctions(); ++e)
  {
    double center[2];
    functions->GetCenter(e, center);
    if (std::abs(center[0] - mode[0]) < tolerance)
    {
      functions->SetVisibility(e, false);
      std::cout << "hiding ETF " << e << " (background near the histogram's mode at value "
                << mode[0] << ")\n";
    }
  }
}

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// Renders the volume with the ETFs; returns the image (RGB), or null.
vtkSmartPointer<vtkImageData> RenderVolume(vtkAlgorithmOutput* volumePort,
  vtkEllipsoidalGaussianTransferFunction* functions, const Options& options, int size)
{
  vtkSmartPointer<vtkRenderWindow> window;
  const bool onScreen = HaveDisplay();
  if (onScreen)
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
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(renderer);

  vtkNew<vtkEllipsoidalGaussianVolumeMapper> mapper;
  mapper->SetInputConnection(volumePort);
  mapper->SetTransferFunction(functions);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(options.SampleDistance);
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
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  window->Render();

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

  if (onScreen && options.Window)
  {
    std::cout << "interactive window open: rotate with the mouse, press q to quit\n";
    vtkNew<vtkRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor->SetInteractorStyle(style);
    interactor->SetRenderWindow(window);
    interactor->Initialize();
    interactor->Start();
  }
  return image;
}

void PrintComponents(vtkTable* table)
{
  std::cout << "component      weight       mean0       mean1       cov00       cov01       cov11\n";
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    std::cout << std::setw(9) << row;
    for (const char* column : { "Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11" })
    {
      std::cout << std::setw(12) << std::setprecision(5)
                << table->GetValueByName(row, column).ToDouble();
    }
    std::cout << "\n";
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
  PrintComponents(components);

  auto plot = PlotHistogramWithEllipses(fitter->GetOutput(0), functions, options.PlotSize);
  const std::string plotName = options.OutputPrefix + "-histogram.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(plotName.c_str());
  writer->SetInputData(plot);
  writer->Write();
  const std::string jsonName = options.OutputPrefix + "-etf.json";
  vtkNew<vtkETFJSONWriter> jsonWriter;
  jsonWriter->SetFileName(jsonName.c_str());
  if (!jsonWriter->WriteSet(functions))
  {
    return 1;
  }
  std::cout << "wrote " << plotName << " and " << jsonName << "\n";
  if (!options.Render)
  {
    return 0;
  }

  if (!options.KeepBackground)
  {
    HideBackground(functions, fitter->GetOutput(0));
  }
  auto rendering = RenderVolume(reader->GetOutputPort(), functions, options, options.PlotSize);
  if (!rendering)
  {
    std::cerr << "etf-explore: rendering failed\n";
    return 1;
  }
  // The histogram again, now without the hidden ETFs, beside the rendering.
  plot = PlotHistogramWithEllipses(fitter->GetOutput(0), functions, options.PlotSize);
  vtkNew<vtkImageAppend> sideBySide;
  sideBySide->SetAppendAxis(0);
  sideBySide->AddInputData(rendering);
  sideBySide->AddInputData(plot);
  const std::string renderName = options.OutputPrefix + "-render.png";
  writer->SetFileName(renderName.c_str());
  writer->SetInputConnection(sideBySide->GetOutputPort());
  writer->Write();
  std::cout << "wrote " << renderName << "\n";
  return 0;
}
