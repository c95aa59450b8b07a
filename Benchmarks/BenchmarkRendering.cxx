// Rendering benchmark: error against the exact CPU reference versus frame
// time, for the mapper's ANALYTIC, NUMERICAL, POINT_SAMPLED and ADAPTIVE modes
// and for VTK's own TF_2D (the same ETFs rasterised into a 2D RGBA table),
// over sample distances 0.125 .. 2 voxels, on the Engine and the tooth (both
// shrunk by 2 to keep llvmpipe and the reference fast), on their smooth
// default ETFs and on a sharp-ETF scene (1 histogram bin along the value
// axis), images read back in float (an RGBA32F colour attachment of the
// window's render framebuffer); ADAPTIVE's threshold against error and time;
// frame time per method on the full Engine at 512 x 512 with the main job's
// default suggestions; plus frame times for k = 3..6 ETFs (analytic vs
// numerical), 16 / 32 / 64 visible ETFs on a synthetic 128^3 volume,
// empty-space skipping on vs off (also on the default suggestions of the full
// Engine and tooth), the frame right after an ETF edit vs an ordinary frame,
// and gradient shading (volume property ShadeOn) vs ShadeOff on the shrunk
// and the full-resolution Engine (the fitted engine_etfs.json set; issue 7's
// target: at most 1.3x), and the gradient magnitude computed per sample
// (ON_THE_FLY) vs uploaded per voxel (UPLOADED) in every mode against TF_2D,
// with each source's error against the reference of its own definition.
//
//   BenchmarkRendering -D <Data dir> [-o <output dir>] [-s <image size>] [-v <views>] [--quick]
//                      [--8bit] [--skipping-only] [--skipping-default-only]
//                      [--block-lists-only] [--gradient-source-only]
//                      [--function-count-only] [--many-functions-only] [--shading-only]
//                      [--error-only] [--sharp-only] [--modes-only]
//
// Prints tables and writes rendering_error_time.csv, rendering_error_time_sharp.csv,
// rendering_adaptive_threshold.csv, rendering_modes.csv, rendering_convergence.csv,
// rendering_k.csv, rendering_many_functions.csv, rendering_skipping.csv,
// rendering_skipping_default.csv, rendering_edit.csv, rendering_shading.csv,
// rendering_block_lists.csv, rendering_gradient_source.csv,
// rendering_gradient_source_error.csv (and
// one PNG per method and scene at 0.5 voxel) into the output directory;
// Benchmarks/plot_rendering.py draws the error-vs-time PNGs and the
// equal-RMSE speed-ups.
// Frame time: median over an orbit of views (azimuth steps of 360/views),
// each a Render() followed by WaitForCompletion(). Errors: RMSE and maximum
// over all pixels and RGBA channels at two of the views.
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkETFJSONReader.h"
#include "vtkEllipsoidalGaussianReferenceRenderer.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkImageShrink3D.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "etfImageComparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU seconds of this process, every thread (llvmpipe's rasteriser threads
// included): less sensitive than wall time to other jobs on a shared machine.
double CpuNow()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

struct Options
{
  std::string DataDirectory = ".";
  std::string OutputDirectory = ".";
  int ImageSize = 256;
  int Views = 8;
  bool Quick = false;
  bool SkippingOnly = false; // only the skipping rows (quick before/after checks)
  bool FunctionCountOnly = false; // only the k = 3..6 rows (the paper's Table 1)
  bool ManyFunctionsOnly = false; // only the 16 / 32 / 64 visible ETF rows
  bool ShadingOnly = false;       // only the ShadeOn vs ShadeOff rows
  bool SharpOnly = false;         // only the sharp-ETF error-vs-time rows and thresholds
  bool ModesOnly = false;         // only the full-Engine frame times per mode (512 x 512)
  bool ErrorOnly = false;         // only the smooth error-vs-time rows
  bool SkippingDefaultOnly = false; // only skipping on the default suggestions (full data)
  bool BlockListsOnly = false;      // only per-block ETF lists on/off (full data)
  bool GradientSourcesOnly = false; // only ON_THE_FLY vs UPLOADED |grad| (full data)
  bool Float = true;              // read images back from a float framebuffer
};

struct Errors
{
  double Rmse = 0.0;
  double Maximum = 0.0;
};

struct Dataset
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Functions;
  double Voxel = 1.0;
};

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// RMSE and maximum over all pixels and the four RGBA channels (the shared
// comparison of Testing/Support).
Errors Compare(vtkDataArray* gpu, vtkImageData* reference)
{
  const etf_test::ImageDifference d = etf_test::CompareWithImage(gpu, reference, 4);
  return Errors{ d.Rmse, d.Maximum };
}

Errors Compare(vtkImageData* a, vtkImageData* b)
{
  const etf_test::ImageDifference d = etf_test::CompareImages(a, b, 4);
  return Errors{ d.Rmse, d.Maximum };
}

vtkSmartPointer<vtkImageData> Load(const std::string& file, int shrinkFactor)
{
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update(); // whole extent: the gzip data cannot be read in pieces
  if (reader->GetOutput()->GetNumberOfPoints() < 2)
  {
    // Every figure would be of an empty scene: stop (-D names the Data folder).
    std::fprintf(stderr, "BenchmarkRendering: cannot read %s (give -D <the Data folder>)\n",
      file.c_str());
    std::exit(1);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (shrinkFactor > 1)
  {
    vtkNew<vtkImageShrink3D> shrink;
    shrink->SetInputData(reader->GetOutput());
    shrink->SetShrinkFactors(shrinkFactor, shrinkFactor, shrinkFactor);
    shrink->AveragingOn();
    shrink->Update();
    image->DeepCopy(shrink->GetOutput());
  }
  else
  {
    image->DeepCopy(reader->GetOutput());
  }
  return image;
}

// Automatic ETFs: greedy EM on the (value, |gradient|) histogram, k fixed.
// paper: the paper's fit (voxel counts, opacity = weight, every ETF shown);
// otherwise the library's defaults (log counts, background hidden by the
// rule of Documentation/suggestions.md, the one rule every caller uses).
vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> AutomaticFunctions(
  vtkImageData* image, int k, bool paper = false)
{
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->SetMaximumNumberOfComponents(k);
  filter->SetComponentCountCriterionToFixed();
  if (paper)
  {
    filter->SetBinWeightingToCounts();
    filter->SuggestOpacitiesOff();
  }
  filter->Update();
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  functions->DeepCopy(filter->GetTransferFunction());
  return functions;
}

// What the main job (Apps/etf-explore) renders: vtkGMMHistogramFilter with
// every default (at most 6 components, the likelihood-gain criterion,
// suggested opacities: background ETFs hidden).
vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> DefaultSuggestions(vtkImageData* image)
{
  vtkNew<vtkGMMHistogramFilter> filter;
  filter->SetInputData(image);
  filter->Update();
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  functions->DeepCopy(filter->GetTransferFunction());
  return functions;
}

vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> ToothFunctions()
{
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  const double dentin[2] = { 165, 6 }, enamel[2] = { 232, 10 }, boundary[2] = { 125, 35 };
  const double c1[3] = { 0.9, 0.65, 0.45 }, c2[3] = { 0.75, 0.85, 1.0 }, c3[3] = { 1.0, 0.25, 0.2 };
  functions->AddFunctionFromRadii(dentin, 12, 8, 0, 0.25, c1);
  functions->AddFunctionFromRadii(enamel, 10, 14, 10, 0.6, c2);
  functions->AddFunctionFromRadii(boundary, 30, 15, 25, 0.3, c3);
  return functions;
}

// VTK's TF_2D table for sample distance D (world units): VTK applies no
// opacity correction to a 2D table, so each texel holds the point-sampled
// opacity 1 - exp(-D tau(x)) and the extinction-weighted colour. Axes as the
// 9.1 shader reads them: x = value normalised over the data range (texel
// centres), y = |grad| * avgSpacing / (0.25 * range), clamped to [0, 1].
vtkSmartPointer<vtkImageData> RasteriseTransfer2D(vtkEllipsoidalGaussianTransferFunction* functions,
  vtkImageData* image, double sampleDistance, double unitDistance, int size)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  const double width = range[1] > range[0] ? range[1] - range[0] : 1.0;
  double spacing[3];
  image->GetSpacing(spacing);
  const double averageSpacing = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  auto table = vtkSmartPointer<vtkImageData>::New();
  table->SetDimensions(size, size, 1);
  table->AllocateScalars(VTK_FLOAT, 4);
  float* out = static_cast<float*>(table->GetScalarPointer());
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double x[2] = { range[0] + width * (i + 0.5) / size,
        0.25 * width * ((j + 0.5) / size) / averageSpacing };
      // EvaluateExtinction uses a unit distance of 1; rescale to U.
      const double tau = functions->EvaluateExtinction(x) / unitDistance;
      double color[3];
      functions->EvaluateColor(x, color);
      float* texel = out + 4 * (j * size + i);
      for (int c = 0; c < 3; ++c)
      {
        texel[c] = static_cast<float>(color[c]);
      }
      texel[3] = static_cast<float>(-std::expm1(-sampleDistance * tau));
    }
  }
  return table;
}

class Bench
{
public:
  explicit Bench(const Options& options)
    : Opt(options)
  {
    this->Renderer->SetBackground(0, 0, 0);
    this->Window->SetSize(options.ImageSize, options.ImageSize);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Reference->SetVolumeProperty(this->Property);
    this->Reference->SetVolume(this->Volume);
    this->Reference->SetImageSize(options.ImageSize, options.ImageSize);
  }

  void Use(const Dataset& d)
  {
    this->Current = &d;
    this->Property->SetScalarOpacityUnitDistance(d.Voxel);
    this->Reference->SetInputData(d.Image);
    this->Mapper->SetInputData(d.Image);
    this->Mapper->SetTransferFunction(d.Functions);
    this->Stock->SetInputData(d.Image);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Stock->SetAutoAdjustSampleDistances(0);
    this->Volume->SetMapper(this->Mapper);
    this->ShowStock(false);
    this->Renderer->ResetCamera();
    this->Home->DeepCopy(this->Renderer->GetActiveCamera());
  }

  void View(int index)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->DeepCopy(this->Home);
    camera->Azimuth(360.0 * index / this->Opt.Views);
    camera->Elevation(20.0);
    camera->OrthogonalizeViewUp();
    this->Renderer->ResetCameraClippingRange();
  }

  void ShowStock(bool stock)
  {
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(stock ? this->StockVolume.Get() : this->Volume.Get());
  }

  double TimedRender()
  {
    const double start = Now();
    this->Window->Render();
    this->Window->WaitForCompletion();
    return Now() - start;
  }

  // Float read-back. VTK 9.1's window draws into its render framebuffer,
  // whose colour attachment is RGBA8, so GetRGBAPixelData returns multiples
  // of 1/255 whatever its float array. A vtkFramebufferPass with a float
  // colour texture does not help: the GPU ray caster draws nothing there on
  // llvmpipe (its depth blit from the pass's framebuffer fails, so every ray
  // terminates at once). What works: after the window has built its
  // framebuffers, replace the render framebuffer's colour attachment by an
  // RGBA32F texture of the window's size. Everything draws into it as usual,
  // GetRGBAPixelData reads the float values back (glReadPixels of a float
  // attachment), the window blits it to its 8-bit display buffer, and a
  // window resize resizes the attachment. Off puts the window's own back.
  void UseFloatFramebuffer(bool on)
  {
    if (on == this->FloatReadback)
    {
      return;
    }
    this->Window->Render(); // the window's framebuffers exist after a render
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
    vtkOpenGLFramebufferObject* framebuffer = window ? window->GetRenderFramebuffer() : nullptr;
    if (!framebuffer)
    {
      std::fprintf(stderr, "float read-back: no OpenGL render framebuffer\n");
      std::exit(1);
    }
    if (!this->ByteColor)
    {
      this->ByteColor = framebuffer->GetColorAttachmentAsTextureObject(0);
    }
    const int* size = this->Window->GetSize();
    if (on)
    {
      this->FloatColor = vtkSmartPointer<vtkTextureObject>::New();
      this->FloatColor->SetContext(window);
      this->FloatColor->SetInternalFormat(GL_RGBA32F);
      this->FloatColor->SetFormat(GL_RGBA);
      this->FloatColor->SetDataType(GL_FLOAT);
      this->FloatColor->Create2D(size[0], size[1], 4, VTK_FLOAT, false);
    }
    window->GetState()->PushFramebufferBindings();
    framebuffer->Bind();
    framebuffer->AddColorAttachment(0, on ? this->FloatColor.Get() : this->ByteColor.Get());
    window->GetState()->PopFramebufferBindings();
    if (!on)
    {
      this->ByteColor->Resize(size[0], size[1]);
    }
    this->FloatReadback = on;
  }

  vtkSmartPointer<vtkFloatArray> Pixels()
  {
    auto pixels = vtkSmartPointer<vtkFloatArray>::New();
    const int n = this->Opt.ImageSize;
    this->Window->GetRGBAPixelData(0, 0, n - 1, n - 1, 0, pixels);
    return pixels;
  }

  // The reference for one view (the camera must be set up and rendered once).
  vtkSmartPointer<vtkImageData> ReferenceImage(vtkEllipsoidalGaussianTransferFunction* functions,
    double maximumStep = 0.25, double tolerance = 1e-6)
  {
    this->Reference->SetCamera(this->Renderer->GetActiveCamera());
    this->Reference->SetTransferFunction(functions);
    this->Reference->SetMaximumStep(maximumStep);
    this->Reference->SetTolerance(tolerance);
    this->Reference->Render();
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(this->Reference->GetOutput());
    return copy;
  }

  const Options& Opt;
  const Dataset* Current = nullptr;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolume> StockVolume;
  vtkNew<vtkEllipsoidalGaussianVolumeMapper> Mapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> Stock;
  vtkNew<vtkEllipsoidalGaussianReferenceRenderer> Reference;
  vtkNew<vtkCamera> Home;
  vtkSmartPointer<vtkTextureObject> FloatColor; // RGBA32F colour of the render framebuffer
  vtkSmartPointer<vtkTextureObject> ByteColor;  // the window's own RGBA8 colour
  bool FloatReadback = false;
};

const char* MethodName(int method)
{
  switch (method)
  {
    case 0:
      return "Analytic";
    case 1:
      return "Numerical";
    case 2:
      return "PointSampled";
    case 3:
      return "Adaptive";
    default:
      return "TF_2D";
  }
}

// The mapper's modes, then VTK's TF_2D (the same ETFs rasterised).
const int TF2DMethod = 4;

// Convergence of the reference itself: each setting against the finest.
void ReferenceConvergence(Bench& bench, const Dataset& d, std::ofstream& csv)
{
  bench.Use(d);
  bench.View(1);
  bench.Window->Render();
  struct Setting
  {
    double MaximumStep;
    double Tolerance;
  };
  std::vector<Setting> settings = { { 1.0, 1e-5 }, { 0.5, 1e-6 }, { 0.25, 1e-6 }, { 0.125, 1e-7 },
    { 0.0625, 1e-8 } };
  settings.pop_back(); // 1/16 voxel costs minutes on 2 cores; 1/8 is the finest kept
  const std::size_t finest = settings.size() - 1;
  // A 96 x 96 image: the finest setting costs minutes at full size.
  const int convergenceSize = std::min(96, bench.Opt.ImageSize);
  bench.Reference->SetImageSize(convergenceSize, convergenceSize);
  std::vector<vtkSmartPointer<vtkImageData>> images;
  std::vector<double> times;
  std::vector<long long> steps;
  for (const Setting& s : settings)
  {
    const double start = Now();
    images.push_back(bench.ReferenceImage(d.Functions, s.MaximumStep, s.Tolerance));
    times.push_back(Now() - start);
    steps.push_back(bench.Reference->GetLastSubSteps());
  }
  bench.Reference->SetImageSize(bench.Opt.ImageSize, bench.Opt.ImageSize);
  std::printf("\nReference convergence on %s (%d x %d), against max step %.4g voxel:\n",
    d.Name.c_str(), convergenceSize, convergenceSize, settings[finest].MaximumStep);
  std::printf("  %-10s %-9s %-12s %-12s %-12s %-9s\n", "max step", "tol", "RMSE", "max", "vs half",
    "time s");
  for (std::size_t i = 0; i + 1 < images.size(); ++i)
  {
    const Errors e = Compare(images[i], images.back());
    const Errors h = Compare(images[i], images[i + 1]);
    std::printf("  %-10.4g %-9.0e %-12.3e %-12.3e %-12.3e %-9.2f (%lld sub-steps)\n",
      settings[i].MaximumStep, settings[i].Tolerance, e.Rmse, e.Maximum, h.Maximum, times[i],
      steps[i]);
    csv.flush();
    csv << d.Name << "," << settings[i].MaximumStep << "," << settings[i].Tolerance << "," << e.Rmse
        << "," << e.Maximum << "," << h.Maximum << "," << times[i] << "\n";
  }
  std::printf("  %-10.4g %-9.0e %-12s %-12s %-12s %-9.2f (%lld sub-steps)\n",
    settings[finest].MaximumStep, settings[finest].Tolerance, "-", "-", "-", times[finest],
    steps[finest]);
}

// Puts method (MethodName) on screen for d at the given sample distance in
// voxels; TF_2D rasterises the ETFs into a tableSize^2 table. Renders once
// (shader build, uploads) outside any timing.
void UseMethod(Bench& bench, const Dataset& d, int method, double distance, int tableSize)
{
  const double world = distance * d.Voxel;
  if (method != TF2DMethod)
  {
    bench.Mapper->SetTransferFunction(d.Functions);
    bench.Mapper->SetIntegrationMode(method);
    bench.Mapper->SetEmptySpaceSkipping(true);
    bench.Mapper->SetSampleDistance(world);
    bench.Volume->SetMapper(bench.Mapper);
    bench.Volume->SetProperty(bench.Property);
    bench.ShowStock(false);
  }
  else
  {
    vtkNew<vtkVolumeProperty> tf2d;
    tf2d->DeepCopy(bench.Property);
    tf2d->SetTransferFunction2D(RasteriseTransfer2D(d.Functions, d.Image, world, d.Voxel, tableSize));
    tf2d->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    bench.Stock->SetSampleDistance(world);
    // A volume of its own: our mapper's shader replacements live on the
    // vtkVolume's shader property and would be picked up by the stock mapper.
    bench.StockVolume->SetMapper(bench.Stock);
    bench.StockVolume->SetProperty(tf2d);
    bench.ShowStock(true);
  }
  bench.View(0);
  bench.Window->Render();
}

// References for the two error views of d.
std::vector<vtkSmartPointer<vtkImageData>> ErrorReferences(
  Bench& bench, const Dataset& d, const int errorViews[2])
{
  std::vector<vtkSmartPointer<vtkImageData>> references;
  for (int k = 0; k < 2; ++k)
  {
    bench.View(errorViews[k]);
    bench.Window->Render();
    references.push_back(bench.ReferenceImage(d.Functions));
  }
  return references;
}

// Median frame time over the orbit and the mean RMSE / worst maximum at the
// two error views, for whatever is on screen.
void TimeAndError(Bench& bench, const int errorViews[2],
  const std::vector<vtkSmartPointer<vtkImageData>>& references, double& frame, Errors& error)
{
  std::vector<double> times;
  Errors worst;
  double rmseSum = 0.0;
  for (int v = 0; v < bench.Opt.Views; ++v)
  {
    bench.View(v);
    times.push_back(bench.TimedRender());
    for (int k = 0; k < 2; ++k)
    {
      if (v == errorViews[k])
      {
        const Errors e = Compare(bench.Pixels(), references[k]);
        rmseSum += e.Rmse;
        worst.Maximum = std::max(worst.Maximum, e.Maximum);
      }
    }
  }
  frame = Median(times);
  error.Rmse = rmseSum / 2.0;
  error.Maximum = worst.Maximum;
}

// Error against the reference and frame time for every mapper mode and
// TF_2D over the sample distances.
void ErrorVersusTime(Bench& bench, const Dataset& d, const std::vector<double>& distances,
  std::ofstream& csv, int tableSize = 256)
{
  bench.Use(d);
  // ON_THE_FLY: the reference's default gradient definition, also TF_2D's
  // (each definition against its own reference: GradientSources).
  bench.Mapper->SetGradientMagnitudeSourceToOnTheFly();
  const int errorViews[2] = { 0, bench.Opt.Views / 2 + 1 };
  const auto references = ErrorReferences(bench, d, errorViews);
  std::printf("\n%s: error vs the reference (%s read-back) and median frame time over %d views "
              "(%d x %d)\n",
    d.Name.c_str(), bench.FloatReadback ? "float" : "8-bit", bench.Opt.Views, bench.Opt.ImageSize,
    bench.Opt.ImageSize);
  std::printf("  %-13s %-8s %-10s %-10s %-10s\n", "method", "dist", "frame s", "RMSE", "max");
  for (int method = 0; method <= TF2DMethod; ++method)
  {
    for (double distance : distances)
    {
      UseMethod(bench, d, method, distance, tableSize);
      double frame = 0.0;
      Errors e;
      TimeAndError(bench, errorViews, references, frame, e);
      std::printf("  %-13s %-8.3g %-10.4f %-10.6f %-10.5f\n", MethodName(method), distance, frame,
        e.Rmse, e.Maximum);
      if (distance == 0.5)
      {
        // One picture per method (view 0), to look at.
        bench.View(0);
        bench.Window->Render();
        vtkNew<vtkWindowToImageFilter> grab;
        grab->SetInput(bench.Window);
        grab->ShouldRerenderOff();
        vtkNew<vtkPNGWriter> png;
        png->SetInputConnection(grab->GetOutputPort());
        png->SetFileName((bench.Opt.OutputDirectory + "/" + d.Name + "_" + MethodName(method) +
          "_0.5.png").c_str());
        png->Write();
      }
      csv << d.Name << "," << MethodName(method) << "," << distance << "," << frame << "," << e.Rmse
          << "," << e.Maximum << "\n";
      csv.flush();
    }
  }
  bench.ShowStock(false);
  bench.Mapper->SetGradientMagnitudeSourceToAutomatic();
}

// ADAPTIVE's threshold (whitened segment length from which the closed form is
// used): error and frame time per threshold, next to ANALYTIC (the closed
// form everywhere) and POINT_SAMPLED.
void AdaptiveThresholds(Bench& bench, const Dataset& d, const std::vector<double>& distances,
  const std::vector<double>& thresholds, std::ofstream& csv)
{
  bench.Use(d);
  bench.Mapper->SetGradientMagnitudeSourceToOnTheFly(); // the reference's definition
  const int errorViews[2] = { 0, bench.Opt.Views / 2 + 1 };
  const auto references = ErrorReferences(bench, d, errorViews);
  std::printf("\n%s: ADAPTIVE threshold (whitened length) vs error and frame time\n",
    d.Name.c_str());
  std::printf("  %-8s %-10s %-10s %-10s %-10s\n", "dist", "threshold", "frame s", "RMSE", "max");
  for (double distance : distances)
  {
    for (double threshold : thresholds)
    {
      bench.Mapper->SetAdaptiveThreshold(threshold);
      UseMethod(bench, d, vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE, distance, 256);
      double frame = 0.0;
      Errors e;
      TimeAndError(bench, errorViews, references, frame, e);
      std::printf("  %-8.3g %-10.3g %-10.4f %-10.6f %-10.5f\n", distance, threshold, frame, e.Rmse,
        e.Maximum);
      csv << d.Name << "," << distance << "," << threshold << "," << frame << "," << e.Rmse << ","
          << e.Maximum << "\n";
      csv.flush();
    }
  }
  bench.Mapper->SetAdaptiveThreshold(1.0);
  bench.Mapper->SetGradientMagnitudeSourceToAutomatic();
}

// The sharp scene: every visible ETF of d replaced by one at the same centre,
// 1 histogram bin (range / 256) in standard deviation along the value axis
// (2 bins across at +-1 sigma, as a user gets after scaling an ETF down onto a
// thin boundary) and its own extent along the gradient axis, peak opacity 0.95.
Dataset SharpScene(const Dataset& d)
{
  Dataset sharp = d;
  sharp.Name = d.Name + "-sharp";
  double range[2];
  d.Image->GetPointData()->GetScalars()->GetRange(range, 0);
  const double bin = (range[1] - range[0]) / 256.0;
  sharp.Functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  for (int j = 0; j < d.Functions->GetNumberOfFunctions(); ++j)
  {
    if (!d.Functions->GetVisibility(j) || !(d.Functions->GetPeakOpacity(j) > 0.0))
    {
      continue;
    }
    double centre[2], covariance[3], color[3];
    d.Functions->GetCenter(j, centre);
    d.Functions->GetCovariance(j, covariance);
    d.Functions->GetColor(j, color);
    const double gradientRadius = std::sqrt(covariance[2]);
    // Major axis along the gradient axis (90 degrees), minor 1 bin of value.
    sharp.Functions->AddFunctionFromRadii(
      centre, std::max(gradientRadius, 1.5 * bin), bin, 90.0, 0.95, color);
  }
  return sharp;
}

void MedianOrbitTimes(Bench& bench, double& wall, double& cpu);

// Frame time of every mode and TF_2D on one dataset at one image size (the
// issue's Must-show row: full Engine, 512 x 512, default visible ETFs), at
// sample distances 0.5 and 1 voxel, the mapper's default gradient source
// (AUTOMATIC): three rounds that alternate the methods,
// median wall and CPU time per frame over the orbit, the median of the rounds.
void FrameTimesPerMethod(Bench& bench, const Dataset& d, int imageSize, std::ofstream& csv)
{
  bench.Window->SetSize(imageSize, imageSize);
  bench.Use(d);
  const int rounds = 3;
  std::printf("\n%s, %d x %d: frame time per method (%d alternating rounds, median over %d "
              "views)\n",
    d.Name.c_str(), imageSize, imageSize, rounds, bench.Opt.Views);
  std::printf("  %-13s %-6s %-10s %-10s %-9s\n", "method", "dist", "wall s", "CPU s", "vs TF_2D");
  const int methods[] = { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC,
    vtkEllipsoidalGaussianVolumeMapper::NUMERICAL, vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED,
    vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE, TF2DMethod };
  for (double distance : { 0.5, 1.0 })
  {
    std::vector<std::vector<double>> walls(TF2DMethod + 1), cpus(TF2DMethod + 1);
    for (int r = 0; r < rounds; ++r)
    {
      for (int method : methods)
      {
        UseMethod(bench, d, method, distance, 256);
        double wall = 0.0, cpu = 0.0;
        MedianOrbitTimes(bench, wall, cpu);
        walls[method].push_back(wall);
        cpus[method].push_back(cpu);
      }
    }
    const double tf2d = Median(walls[TF2DMethod]);
    for (int method : methods)
    {
      const double wall = Median(walls[method]), cpu = Median(cpus[method]);
      std::printf("  %-13s %-6.3g %-10.4f %-10.4f %-9.3f\n", MethodName(method), distance, wall,
        cpu, tf2d > 0 ? wall / tf2d : 0.0);
      csv << d.Name << "," << imageSize << "," << MethodName(method) << "," << distance << ","
          << wall << "," << cpu << "," << (tf2d > 0 ? wall / tf2d : 0.0) << "\n";
      csv.flush();
    }
  }
  bench.ShowStock(false);
  bench.Window->SetSize(bench.Opt.ImageSize, bench.Opt.ImageSize);
}

// GradientMagnitudeSource (issue 9, item 2): ON_THE_FLY (six more fetches a
// sample) against UPLOADED (the voxel |grad| uploaded with the value) for
// every mode, and VTK's TF_2D, on the full-resolution data with the default
// suggestions. Error first, at the bench's image size (256) with float
// read-back, each source against the reference of its own definition (and
// the other's), view 0; then frame times at 512 x 512 into the window's own
// framebuffer, two rounds that alternate all nine methods, median over the
// orbit per round, the median of the rounds.
void GradientSources(Bench& bench, const std::vector<Dataset>& datasets, std::ofstream& errorCsv,
  std::ofstream& timeCsv)
{
  const int methods[] = { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC,
    vtkEllipsoidalGaussianVolumeMapper::NUMERICAL, vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED,
    vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE };
  const int sources[] = { vtkEllipsoidalGaussianVolumeMapper::ON_THE_FLY,
    vtkEllipsoidalGaussianVolumeMapper::UPLOADED };
  const char* sourceNames[] = { "OnTheFly", "Uploaded" };
  const std::vector<double> distances = { 0.5, 1.0 };
  // Every mode with each source, then TF_2D once: on screen, then body(method, source).
  auto useEachMethodAndSource = [&](const Dataset& d, double distance,
                                  const std::function<void(int, int)>& body) {
    for (int method = 0; method <= TF2DMethod; ++method)
    {
      for (int source : sources)
      {
        if (method == TF2DMethod && source != sources[0])
        {
          continue;
        }
        bench.Mapper->SetGradientMagnitudeSource(source);
        UseMethod(bench, d, method, distance, 256);
        body(method, source);
      }
    }
  };
  for (const Dataset& d : datasets)
  {
    bench.Use(d);
    bench.View(0);
    bench.Window->Render();
    // One-voxel intervals with relative refinement 1e-4, as the accuracy test
    // (RMSE 1e-6 from the strict reference there).
    bench.Reference->SetRelativeTolerance(1e-4);
    vtkSmartPointer<vtkImageData> references[2];
    for (int definition = 0; definition < 2; ++definition)
    {
      bench.Reference->SetGradientMagnitudeDefinition(definition);
      const double start = Now();
      references[definition] = bench.ReferenceImage(d.Functions, 1.0, 1e-6);
      std::printf("%s: reference (%s) %.1f s\n", d.Name.c_str(), sourceNames[definition],
        Now() - start);
    }
    bench.Reference->SetGradientMagnitudeDefinition(0);
    bench.Reference->SetRelativeTolerance(0.0);
    const Errors between = Compare(references[0], references[1]);
    std::printf("%s: the two definitions' references differ by RMSE %.5f, max %.5f\n",
      d.Name.c_str(), between.Rmse, between.Maximum);
    std::printf("  %-13s %-9s %-5s %-9s %-9s %-9s\n", "method", "source", "dist", "RMSE", "max",
      "RMSE(other)");
    for (double distance : distances)
    {
      useEachMethodAndSource(d, distance, [&](int method, int source) {
          bench.View(0);
          bench.Window->Render();
          vtkSmartPointer<vtkFloatArray> pixels = bench.Pixels();
          const Errors own = Compare(pixels, references[source]);
          const Errors other = Compare(pixels, references[1 - source]);
          const char* sourceName = method == TF2DMethod ? "-" : sourceNames[source];
          std::printf("  %-13s %-9s %-5.3g %-9.5f %-9.5f %-9.5f\n", MethodName(method), sourceName,
            distance, own.Rmse, own.Maximum, other.Rmse);
          errorCsv << d.Name << "," << MethodName(method) << "," << sourceName << "," << distance
                   << "," << own.Rmse << "," << own.Maximum << "," << other.Rmse << ","
                   << other.Maximum << "\n";
          errorCsv.flush();
      });
    }
    bench.ShowStock(false);
  }

  const int imageSize = 512, rounds = 2;
  const bool floatReadback = bench.FloatReadback;
  bench.UseFloatFramebuffer(false);
  bench.Window->SetSize(imageSize, imageSize);
  for (const Dataset& d : datasets)
  {
    bench.Use(d);
    std::printf("\n%s, %d x %d: frame time per method and gradient source (%d alternating "
                "rounds, median over %d views)\n",
      d.Name.c_str(), imageSize, imageSize, rounds, bench.Opt.Views);
    std::printf("  %-13s %-9s %-6s %-9s %-9s %-9s %-9s\n", "method", "source", "dist", "wall s",
      "CPU s", "vs TF_2D", "vs OnTheFly");
    for (double distance : distances)
    {
      // Index 2 method + source; TF_2D at 2 * TF2DMethod.
      std::vector<std::vector<double>> walls(2 * TF2DMethod + 1), cpus(2 * TF2DMethod + 1);
      for (int r = 0; r < rounds; ++r)
      {
        useEachMethodAndSource(d, distance, [&](int method, int source) {
            double wall = 0.0, cpu = 0.0;
            MedianOrbitTimes(bench, wall, cpu);
            walls[2 * method + source].push_back(wall);
            cpus[2 * method + source].push_back(cpu);
          });
      }
      const double tf2d = Median(walls[2 * TF2DMethod]);
      for (int method = 0; method <= TF2DMethod; ++method)
      {
        for (int source : sources)
        {
          if (method == TF2DMethod && source != sources[0])
          {
            continue;
          }
          const double wall = Median(walls[2 * method + source]);
          const double cpu = Median(cpus[2 * method + source]);
          const double onTheFly = Median(walls[2 * method]);
          const char* sourceName = method == TF2DMethod ? "-" : sourceNames[source];
          std::printf("  %-13s %-9s %-6.3g %-9.4f %-9.4f %-9.3f %-9.3f\n", MethodName(method),
            sourceName, distance, wall, cpu, wall / tf2d, wall / onTheFly);
          timeCsv << d.Name << "," << imageSize << "," << MethodName(method) << "," << sourceName
                  << "," << distance << "," << wall << "," << cpu << "," << wall / tf2d << ","
                  << wall / onTheFly << "\n";
          timeCsv.flush();
        }
      }
    }
  }
  bench.Mapper->SetGradientMagnitudeSourceToAutomatic(); // the initial value
  bench.ShowStock(false);
  bench.Window->SetSize(bench.Opt.ImageSize, bench.Opt.ImageSize);
  bench.UseFloatFramebuffer(floatReadback);
}

double MedianOrbit(Bench& bench)
{
  bench.View(0);
  bench.Window->Render();
  std::vector<double> times;
  for (int v = 0; v < bench.Opt.Views; ++v)
  {
    bench.View(v);
    times.push_back(bench.TimedRender());
  }
  return Median(times);
}

void FunctionCount(Bench& bench, const Dataset& d, std::ofstream& csv)
{
  bench.Use(d);
  bench.Mapper->SetSampleDistance(0.5 * d.Voxel);
  bench.Mapper->SetEmptySpaceSkipping(true);
  std::printf("\n%s: median frame time vs number of ETFs (sample distance 0.5 voxel)\n", d.Name.c_str());
  std::printf("  %-4s %-12s %-12s\n", "k", "analytic s", "numerical s");
  for (int k = 3; k <= 6; ++k)
  {
    // All k visible, air ones included: the paper's Table 1 measures the cost
    // of k ETFs, and hiding the air ones left only 1-2 to render.
    auto functions = AutomaticFunctions(d.Image, k, /*paper=*/true);
    bench.Mapper->SetTransferFunction(functions);
    double t[2];
    for (int mode = 0; mode < 2; ++mode)
    {
      bench.Mapper->SetIntegrationMode(mode);
      t[mode] = MedianOrbit(bench);
    }
    std::printf("  %-4d %-12.4f %-12.4f (%d ETFs rendered)\n", k, t[0], t[1],
      bench.Mapper->GetNumberOfRenderedFunctions());
    csv << d.Name << "," << k << "," << t[0] << "," << t[1] << "\n";
  }
}

// Frame time against the number of visible ETFs (16, 32, 64) on a synthetic
// 128^3 uint8 radial ramp (value 255 at the centre, falling 3 per voxel), with
// the ETFs spread along the value axis so that each one lights a shell; every
// visible ETF is drawn up to GetMaximumNumberOfFunctions(). Each frame is
// timed in wall-clock and in process CPU seconds (llvmpipe's threads
// included): on a shared machine the CPU time is the steadier measure of the
// work. The ramp is a sphere, so every view of the orbit costs the same; the
// fastest and the median of three rounds, which interleave the counts, are
// reported.
void ManyFunctions(Bench& bench, std::ofstream& csv)
{
  const int n = 128;
  Dataset d{ "ramp128", vtkSmartPointer<vtkImageData>::New(), nullptr, 1.0 };
  d.Image->SetDimensions(n, n, n);
  d.Image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxel = static_cast<unsigned char*>(d.Image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double c = 0.5 * (n - 1);
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        *voxel++ = static_cast<unsigned char>(std::max(0.0, 255.0 - 3.0 * r));
      }
    }
  }
  bench.Use(d);
  bench.Mapper->SetSampleDistance(0.5);
  bench.Mapper->SetEmptySpaceSkipping(true);
  const int counts[3] = { 16, 32, 64 };
  const int modes[2] = { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC,
    vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED };
  std::vector<vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>> sets;
  for (int count : counts)
  {
    sets.push_back(vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New());
    for (int j = 0; j < count; ++j)
    {
      const double center[2] = { 255.0 * (j + 0.5) / count, 3.0 };
      const double color[3] = { 0.5 + 0.5 * std::cos(j), 0.5 + 0.5 * std::sin(j), 0.6 };
      sets.back()->AddFunctionFromRadii(center, 128.0 / count, 1.0, 0.0, 0.02, color);
    }
  }
  std::vector<double> wall[3][2], cpu[3][2];
  int drawn[3] = { 0, 0, 0 };
  for (int round = 0; round < 3; ++round)
  {
    for (int c = 0; c < 3; ++c)
    {
      bench.Mapper->SetTransferFunction(sets[c]);
      for (int m = 0; m < 2; ++m)
      {
        bench.Mapper->SetIntegrationMode(modes[m]);
        bench.View(0);
        bench.Window->Render(); // shader build outside the timing
        for (int v = 0; v < bench.Opt.Views; ++v)
        {
          bench.View(v);
          const std::clock_t start = std::clock();
          wall[c][m].push_back(bench.TimedRender());
          cpu[c][m].push_back(static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
        }
      }
      drawn[c] = bench.Mapper->GetNumberOfRenderedFunctions();
    }
  }
  std::printf("\n%s: frame time vs visible ETFs (%d x %d, sample distance 0.5 voxel, uniform "
              "array of %d ETFs), fastest / median of %d frames, wall and CPU seconds\n",
    d.Name.c_str(), bench.Opt.ImageSize, bench.Opt.ImageSize,
    vtkEllipsoidalGaussianVolumeMapper::GetMaximumNumberOfFunctions(), 3 * bench.Opt.Views);
  std::printf("  %-5s %-6s %-17s %-17s %-17s %-17s\n", "ETFs", "drawn", "analytic wall",
    "analytic CPU", "point wall", "point CPU");
  for (int c = 0; c < 3; ++c)
  {
    csv << vtkEllipsoidalGaussianVolumeMapper::GetMaximumNumberOfFunctions() << "," << counts[c]
        << "," << drawn[c];
    std::printf("  %-5d %-6d", counts[c], drawn[c]);
    for (int m = 0; m < 2; ++m)
    {
      for (std::vector<double>* times : { &wall[c][m], &cpu[c][m] })
      {
        const double fastest = *std::min_element(times->begin(), times->end());
        const double median = Median(*times);
        std::printf(" %7.4f / %-7.4f", fastest, median);
        csv << "," << fastest << "," << median;
      }
    }
    std::printf("\n");
    csv << "\n";
  }
}

// Skipping off vs on: two alternating rounds (off, on, off, on) of the
// orbit's views, the median frame of each setting over both rounds; the
// largest pixel difference (float read-back unless --8bit) between the two
// in the first view, in [0, 1] and in 8-bit grey levels (the per-ray budget
// guarantees at most 1/256, i.e. below one level).
void Skipping(Bench& bench, const Dataset& d, std::ofstream& csv,
  int mode = vtkEllipsoidalGaussianVolumeMapper::ANALYTIC)
{
  bench.Use(d);
  bench.Mapper->SetTransferFunction(d.Functions);
  bench.Mapper->SetIntegrationMode(mode);
  bench.Mapper->SetSampleDistance(0.5 * d.Voxel);
  std::vector<double> times[2];
  vtkSmartPointer<vtkFloatArray> image[2];
  for (int round = 0; round < 2; ++round)
  {
    for (int on = 0; on < 2; ++on)
    {
      bench.Mapper->SetEmptySpaceSkipping(on != 0);
      bench.View(0);
      bench.Window->Render(); // the shader switch, not timed
      for (int v = 0; v < bench.Opt.Views; ++v)
      {
        bench.View(v);
        times[on].push_back(bench.TimedRender());
      }
      if (round == 0)
      {
        // The same view for both, to check that skipping keeps the image.
        bench.View(0);
        bench.Window->Render();
        image[on] = bench.Pixels();
      }
    }
  }
  const double t[2] = { Median(times[0]), Median(times[1]) };
  const int n = bench.Opt.ImageSize;
  const double difference = etf_test::ComparePixels(image[0], image[1], n, n, 4).Maximum;
  int counts[3];
  bench.Mapper->GetBlockCounts(counts);
  const int blocks = counts[0] * counts[1] * counts[2];
  const int active = bench.Mapper->GetNumberOfActiveBlocks();
  const int empty = bench.Mapper->GetNumberOfEmptyBlocks();
  std::printf("\n%s, %s: empty-space skipping off %.4f s, on %.4f s (speed-up %.2fx; of %d "
              "blocks %d active (bound over the diagonal > 1/256), %d empty (bound 0); max "
              "|on - off| %.5f = %.2f grey levels)\n",
    d.Name.c_str(), bench.Mapper->GetIntegrationModeAsString(), t[0], t[1],
    t[1] > 0 ? t[0] / t[1] : 0.0, blocks, active, empty, difference, 255.0 * difference);
  csv << d.Name << "," << bench.Mapper->GetIntegrationModeAsString() << "," << t[0] << ","
      << t[1] << "," << (t[1] > 0 ? t[0] / t[1] : 0.0) << "," << difference << ","
      << 255.0 * difference << "," << active << "," << empty << "," << blocks << "\n";
  csv.flush();
}

// The baseline test's fitted Engine ETFs (Rendering/Volume/Testing/Data/engine_etfs.json).
vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> FittedEngineFunctions(const Options& options)
{
  std::ifstream json(options.DataDirectory + "/../Rendering/Volume/Testing/Data/engine_etfs.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  vtkNew<vtkETFJSONReader> reader;
  reader->SetInputString(text);
  reader->ReadFromInputStringOn();
  return !text.empty() && reader->ReadInto(functions) ? functions : nullptr;
}

// Skipping on both datasets, and on the Engine with all 3 automatic ETFs
// visible (the air ones included).
void SkippingRows(Bench& bench, const std::vector<Dataset>& datasets, std::ofstream& csv)
{
  for (const Dataset& d : datasets)
  {
    Skipping(bench, d, csv);
  }
  Dataset withAir = datasets[0];
  withAir.Name = "engine-air-visible";
  withAir.Functions = AutomaticFunctions(withAir.Image, 3, /*paper=*/true);
  Skipping(bench, withAir, csv);
  // A set with blocks to skip: the baseline test's fitted Engine ETFs.
  Dataset fitted = datasets[0];
  fitted.Name = "engine-fitted-json";
  fitted.Functions = FittedEngineFunctions(bench.Opt);
  if (fitted.Functions)
  {
    Skipping(bench, fitted, csv);
  }
}

// Skipping on the main job's default suggestions (vtkGMMHistogramFilter's
// defaults, background ETFs hidden) on the full-resolution Engine and tooth,
// for ANALYTIC and ADAPTIVE (on/off alternate inside Skipping).
void SkippingDefaultSuggestions(Bench& bench, std::ofstream& csv)
{
  for (const char* name : { "engine", "tooth" })
  {
    Dataset d{ std::string(name) + "-full-default",
      Load(bench.Opt.DataDirectory + "/" + name + "_ct.nhdr", 1), nullptr, 1.0 };
    d.Functions = DefaultSuggestions(d.Image);
    int visible = 0;
    for (int j = 0; j < d.Functions->GetNumberOfFunctions(); ++j)
    {
      visible += d.Functions->GetVisibility(j) ? 1 : 0;
    }
    std::printf("\n%s: %d ETFs, %d visible\n", d.Name.c_str(), d.Functions->GetNumberOfFunctions(),
      visible);
    for (int mode :
      { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC, vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE })
    {
      Skipping(bench, d, csv, mode);
    }
  }
}

void EditCost(Bench& bench, const Dataset& d, std::ofstream& csv)
{
  bench.Use(d);
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  functions->DeepCopy(d.Functions);
  bench.Mapper->SetTransferFunction(functions);
  bench.Mapper->SetIntegrationMode(vtkEllipsoidalGaussianVolumeMapper::ANALYTIC);
  bench.Mapper->SetEmptySpaceSkipping(true);
  bench.Mapper->SetSampleDistance(0.5 * d.Voxel);
  bench.View(1);
  bench.Window->Render();
  std::vector<double> ordinary, edited;
  const int repetitions = bench.Opt.Quick ? 4 : 8;
  for (int r = 0; r < repetitions; ++r)
  {
    ordinary.push_back(bench.TimedRender());
    // An edit (move an ETF a little, alternately back and forth).
    const double step = (r % 2 ? -1.0 : 1.0) * 2.0;
    functions->Translate(0, step, 0.0);
    edited.push_back(bench.TimedRender());
  }
  const double a = Median(ordinary), b = Median(edited);
  std::printf("\n%s: ordinary frame %.4f s, frame right after an ETF edit %.4f s (ratio %.2f)\n",
    d.Name.c_str(), a, b, a > 0 ? b / a : 0.0);
  csv << d.Name << "," << a << "," << b << "\n";
}

void MedianOrbitTimes(Bench& bench, double& wall, double& cpu);

// Per-block ETF lists on/off (skipping on, the default mode), three rounds
// alternating the two states, median of the rounds' orbit medians, wall and
// CPU time; the image difference on view 0; the cost of an ETF edit (the
// block update: flags, lists and the lists' texture upload, timed by the
// mapper) and of the frame after it.
void BlockLists(Bench& bench, const Dataset& d, std::ofstream& csv)
{
  bench.Use(d);
  bench.Mapper->SetTransferFunction(d.Functions);
  bench.Mapper->SetIntegrationMode(vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE);
  bench.Mapper->SetEmptySpaceSkipping(true);
  bench.Mapper->SetSampleDistance(0.5 * d.Voxel);
  int dims[3];
  d.Image->GetDimensions(dims);
  std::vector<double> walls[2], cpus[2];
  vtkSmartPointer<vtkFloatArray> image[2];
  for (int round = 0; round < 3; ++round)
  {
    for (int on = 0; on < 2; ++on)
    {
      bench.Mapper->SetBlockFunctionLists(on != 0);
      double wall, cpu;
      MedianOrbitTimes(bench, wall, cpu);
      walls[on].push_back(wall);
      cpus[on].push_back(cpu);
      if (round == 0)
      {
        bench.View(0);
        bench.Window->Render();
        image[on] = bench.Pixels();
      }
    }
  }
  const int n = bench.Opt.ImageSize;
  const double difference = etf_test::ComparePixels(image[0], image[1], n, n, 4).Maximum;
  const int drawn = bench.Mapper->GetNumberOfRenderedFunctions();
  const int active = bench.Mapper->GetNumberOfActiveBlocks();
  const double entries = static_cast<double>(bench.Mapper->GetNumberOfBlockListEntries());
  const double perBlock = active > 0 ? entries / active : 0.0;

  // Edit cost with lists on: move ETF 0 back and forth.
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  functions->DeepCopy(d.Functions);
  bench.Mapper->SetTransferFunction(functions);
  bench.View(1);
  bench.Window->Render();
  int first = 0;
  while (first < functions->GetNumberOfFunctions() && !functions->GetVisibility(first))
  {
    ++first;
  }
  std::vector<double> updates, ordinary, edited;
  for (int r = 0; r < 4; ++r)
  {
    ordinary.push_back(bench.TimedRender());
    functions->Translate(first, (r % 2 ? -1.0 : 1.0) * 2.0, 0.0);
    edited.push_back(bench.TimedRender());
    updates.push_back(bench.Mapper->GetLastBlockUpdateSeconds());
  }
  bench.Mapper->SetTransferFunction(d.Functions);
  bench.Mapper->SetBlockFunctionLists(false);

  const double off = Median(walls[0]), on = Median(walls[1]);
  const double offCpu = Median(cpus[0]), onCpu = Median(cpus[1]);
  std::printf("\n%s (%d x %d x %d, %d x %d, ADAPTIVE, 0.5 voxel): %d ETFs drawn, %d active "
              "blocks, %.2f listed per active block\n"
              "  lists off %.4f s (cpu %.4f), on %.4f s (cpu %.4f): speed-up %.2fx wall, %.2fx "
              "cpu; max |on - off| %.5f\n"
              "  ETF edit: block update %.2f ms (median of 4), frame after the edit %.4f s vs "
              "%.4f s\n",
    d.Name.c_str(), dims[0], dims[1], dims[2], n, n, drawn, active, perBlock, off, offCpu, on,
    onCpu, on > 0 ? off / on : 0.0, onCpu > 0 ? offCpu / onCpu : 0.0, difference,
    1e3 * Median(updates), Median(edited), Median(ordinary));
  csv << d.Name << "," << dims[0] << "x" << dims[1] << "x" << dims[2] << "," << n << ","
      << drawn << "," << active << "," << perBlock << "," << off << "," << on << ","
      << (on > 0 ? off / on : 0.0) << "," << offCpu << "," << onCpu << ","
      << (onCpu > 0 ? offCpu / onCpu : 0.0) << "," << difference << "," << Median(updates)
      << "," << Median(ordinary) << "," << Median(edited) << "\n";
  csv.flush();
}

// The baseline test's fitted tooth ETFs (Rendering/Volume/Testing/Data/tooth_etfs.json).
vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> FittedToothFunctions(const Options& options)
{
  std::ifstream json(options.DataDirectory + "/../Rendering/Volume/Testing/Data/tooth_etfs.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  auto functions = vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction>::New();
  vtkNew<vtkETFJSONReader> reader;
  reader->SetInputString(text);
  reader->ReadFromInputStringOn();
  return !text.empty() && reader->ReadInto(functions) ? functions : nullptr;
}

// Lists on/off on the full Engine and tooth, with the default suggestions
// and with the 8-component fitted sets of the baseline test.
void BlockListRows(Bench& bench, std::ofstream& csv)
{
  for (const char* name : { "engine", "tooth" })
  {
    auto image = Load(bench.Opt.DataDirectory + "/" + name + "_ct.nhdr", 1);
    Dataset suggested{ std::string(name) + "-full-default", image, DefaultSuggestions(image), 1.0 };
    BlockLists(bench, suggested, csv);
    Dataset fitted{ std::string(name) + "-full-fitted-json", image,
      std::string(name) == "engine" ? FittedEngineFunctions(bench.Opt)
                                    : FittedToothFunctions(bench.Opt),
      1.0 };
    if (fitted.Functions)
    {
      BlockLists(bench, fitted, csv);
    }
  }
}

// Median wall and CPU time per frame over an orbit.
void MedianOrbitTimes(Bench& bench, double& wall, double& cpu)
{
  bench.View(0);
  bench.Window->Render();
  std::vector<double> walls, cpus;
  for (int v = 0; v < bench.Opt.Views; ++v)
  {
    bench.View(v);
    const double c0 = CpuNow();
    walls.push_back(bench.TimedRender());
    cpus.push_back(CpuNow() - c0);
  }
  wall = Median(walls);
  cpu = Median(cpus);
}

// Gradient shading: median frame time ShadeOff and ShadeOn (each state timed
// in three alternating rounds, the median of the rounds' medians, to spread
// the shared machine's load), wall and CPU time, sample distance 0.5 voxel,
// skipping on, the headlight, ANALYTIC and POINT_SAMPLED.
void Shading(Bench& bench, const Dataset& d, std::ofstream& csv)
{
  bench.Use(d);
  bench.Mapper->SetTransferFunction(d.Functions);
  bench.Mapper->SetEmptySpaceSkipping(true);
  bench.Mapper->SetSampleDistance(0.5 * d.Voxel);
  int dims[3];
  d.Image->GetDimensions(dims);
  std::printf("\n%s (%d x %d x %d, %d x %d): median frame time, ShadeOff vs ShadeOn\n",
    d.Name.c_str(), dims[0], dims[1], dims[2], bench.Opt.ImageSize, bench.Opt.ImageSize);
  std::printf("  %-13s %-10s %-10s %-8s %-10s %-10s %-8s\n", "mode", "off s", "on s", "on/off",
    "off cpu s", "on cpu s", "on/off");
  for (int mode : { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC,
         vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED })
  {
    bench.Mapper->SetIntegrationMode(mode);
    std::vector<double> walls[2], cpus[2];
    for (int round = 0; round < 3; ++round)
    {
      for (int on = 0; on < 2; ++on)
      {
        bench.Property->SetShade(on);
        double wall, cpu;
        MedianOrbitTimes(bench, wall, cpu);
        walls[on].push_back(wall);
        cpus[on].push_back(cpu);
      }
    }
    const double off = Median(walls[0]), on = Median(walls[1]);
    const double offCpu = Median(cpus[0]), onCpu = Median(cpus[1]);
    std::printf("  %-13s %-10.4f %-10.4f %-8.3f %-10.4f %-10.4f %-8.3f\n", MethodName(mode), off,
      on, off > 0 ? on / off : 0.0, offCpu, onCpu, offCpu > 0 ? onCpu / offCpu : 0.0);
    csv << d.Name << "," << dims[0] << "x" << dims[1] << "x" << dims[2] << ","
        << bench.Opt.ImageSize << "," << MethodName(mode) << "," << off << "," << on << ","
        << (off > 0 ? on / off : 0.0) << "," << offCpu << "," << onCpu << ","
        << (offCpu > 0 ? onCpu / offCpu : 0.0) << "\n";
    csv.flush();
  }
  bench.Property->ShadeOff();
}

void ShadingRows(Bench& bench, const std::vector<Dataset>& datasets, std::ofstream& csv)
{
  Shading(bench, datasets[0], csv);
  Dataset full{ "engine-full-fitted-json", Load(bench.Opt.DataDirectory + "/engine_ct.nhdr", 1),
    FittedEngineFunctions(bench.Opt), 1.0 };
  if (full.Functions)
  {
    Shading(bench, full, csv);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // progress shows when piped
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-D" && i + 1 < argc)
    {
      options.DataDirectory = argv[++i];
    }
    else if (arg == "-o" && i + 1 < argc)
    {
      options.OutputDirectory = argv[++i];
    }
    else if (arg == "-s" && i + 1 < argc)
    {
      options.ImageSize = std::max(16, std::atoi(argv[++i]));
    }
    else if (arg == "-v" && i + 1 < argc)
    {
      options.Views = std::max(2, std::atoi(argv[++i]));
    }
    else if (arg == "--skipping-only")
    {
      options.SkippingOnly = true;
    }
    else if (arg == "--function-count-only")
    {
      options.FunctionCountOnly = true;
    }
    else if (arg == "--many-functions-only")
    {
      options.ManyFunctionsOnly = true;
    }
    else if (arg == "--shading-only")
    {
      options.ShadingOnly = true;
    }
    else if (arg == "--sharp-only")
    {
      options.SharpOnly = true;
    }
    else if (arg == "--modes-only")
    {
      options.ModesOnly = true;
    }
    else if (arg == "--skipping-default-only")
    {
      options.SkippingDefaultOnly = true;
    }
    else if (arg == "--block-lists-only")
    {
      options.BlockListsOnly = true;
    }
    else if (arg == "--gradient-source-only")
    {
      options.GradientSourcesOnly = true;
    }
    else if (arg == "--error-only")
    {
      options.ErrorOnly = true;
    }
    else if (arg == "--8bit")
    {
      options.Float = false;
    }
    else if (arg == "--quick")
    {
      options.Quick = true;
    }
  }
  // The tables go to files there: a directory that cannot be made would lose
  // them silently (std::ofstream reports nothing).
  std::error_code madeError;
  std::filesystem::create_directories(options.OutputDirectory, madeError);
  if (madeError || !std::filesystem::is_directory(options.OutputDirectory))
  {
    std::fprintf(stderr, "BenchmarkRendering: cannot write into the output directory %s (%s)\n",
      options.OutputDirectory.c_str(), madeError.message().c_str());
    return 1;
  }
  std::vector<Dataset> datasets;
  {
    Dataset engine{ "engine", Load(options.DataDirectory + "/engine_ct.nhdr", 2), nullptr, 2.0 };
    // The library's default suggestion: the ETFs it judges background start
    // hidden (the paper's fit, every ETF shown, is measured for skipping too).
    engine.Functions = AutomaticFunctions(engine.Image, 3);
    datasets.push_back(engine);
    // Shrunk by 2 as well: the CPU reference dominates the run time.
    Dataset tooth{ "tooth", Load(options.DataDirectory + "/tooth_ct.nhdr", 2), ToothFunctions(), 2.0 };
    datasets.push_back(tooth);
  }
  std::vector<Dataset> sharp = { SharpScene(datasets[0]), SharpScene(datasets[1]) };
  std::vector<Dataset> listed = datasets;
  listed.insert(listed.end(), sharp.begin(), sharp.end());
  for (const Dataset& d : listed)
  {
    int dims[3];
    d.Image->GetDimensions(dims);
    std::printf("%s: %d x %d x %d, voxel %g, %d ETFs\n", d.Name.c_str(), dims[0], dims[1], dims[2],
      d.Voxel, d.Functions->GetNumberOfFunctions());
    for (int j = 0; j < d.Functions->GetNumberOfFunctions(); ++j)
    {
      double c[2], r[2];
      d.Functions->GetCenter(j, c);
      d.Functions->GetRadii(j, r);
      std::printf("  ETF %d: centre (%.2f, %.2f) radii (%.2f, %.2f) angle %.1f opacity %.3f%s\n", j,
        c[0], c[1], r[0], r[1], d.Functions->GetAngle(j), d.Functions->GetPeakOpacity(j),
        d.Functions->GetVisibility(j) ? "" : " (hidden)");
    }
  }

  Bench bench(options);
  bench.UseFloatFramebuffer(options.Float);
  const std::string out = options.OutputDirectory + "/";
  const std::string skippingHeader =
    "dataset,mode,skipping_off_s,skipping_on_s,speed_up,max_abs_difference,max_grey_levels,"
    "active_blocks,empty_blocks,blocks\n";
  if (options.SkippingOnly)
  {
    std::ofstream skipping(out + "rendering_skipping.csv");
    skipping << skippingHeader;
    SkippingRows(bench, datasets, skipping);
    return 0;
  }
  if (options.SkippingDefaultOnly)
  {
    std::ofstream skipping(out + "rendering_skipping_default.csv");
    skipping << skippingHeader;
    SkippingDefaultSuggestions(bench, skipping);
    return 0;
  }
  const std::string listsHeader =
    "dataset,dimensions,image_size,drawn_functions,active_blocks,listed_per_active_block,"
    "lists_off_wall_s,lists_on_wall_s,wall_speedup,lists_off_cpu_s,lists_on_cpu_s,cpu_speedup,"
    "max_abs_difference,edit_block_update_s,ordinary_frame_s,frame_after_edit_s\n";
  if (options.BlockListsOnly)
  {
    std::ofstream lists(out + "rendering_block_lists.csv");
    lists << listsHeader;
    BlockListRows(bench, lists);
    return 0;
  }
  const std::string shadingHeader =
    "dataset,dimensions,image_size,method,shade_off_frame_s,shade_on_frame_s,ratio,"
    "shade_off_cpu_s,shade_on_cpu_s,cpu_ratio\n";
  if (options.ShadingOnly)
  {
    std::ofstream shading(out + "rendering_shading.csv");
    shading << shadingHeader;
    ShadingRows(bench, datasets, shading);
    return 0;
  }
  const std::string countsHeader = "dataset,k,analytic_frame_s,numerical_frame_s\n";
  if (options.FunctionCountOnly)
  {
    std::ofstream counts(out + "rendering_k.csv");
    counts << countsHeader;
    FunctionCount(bench, datasets[0], counts);
    return 0;
  }
  const std::string manyHeader =
    "uniform_array_functions,visible_functions,drawn_functions,analytic_wall_fastest_s,"
    "analytic_wall_median_s,analytic_cpu_fastest_s,analytic_cpu_median_s,point_wall_fastest_s,"
    "point_wall_median_s,point_cpu_fastest_s,point_cpu_median_s\n";
  if (options.ManyFunctionsOnly)
  {
    std::ofstream many(out + "rendering_many_functions.csv");
    many << manyHeader;
    ManyFunctions(bench, many);
    return 0;
  }
  const std::vector<double> distances = options.Quick ? std::vector<double>{ 0.25, 0.5, 1.0, 2.0 }
                                                      : std::vector<double>{ 0.125, 0.25, 0.5, 1.0, 2.0 };
  const std::string errorHeader = "dataset,method,sample_distance_voxels,median_frame_s,rmse,max_error\n";
  const std::string thresholdHeader =
    "dataset,sample_distance_voxels,adaptive_threshold,median_frame_s,rmse,max_error\n";
  auto sharpRows = [&]() {
    // Sharp ETFs (1 bin standard deviation along the value axis); TF_2D gets
    // a 1024^2 table so that its table can resolve them at all.
    std::ofstream sharpErrors(out + "rendering_error_time_sharp.csv");
    sharpErrors << errorHeader;
    for (const Dataset& d : sharp)
    {
      ErrorVersusTime(bench, d, distances, sharpErrors, 1024);
    }
    std::ofstream thresholds(out + "rendering_adaptive_threshold.csv");
    thresholds << thresholdHeader;
    for (const Dataset& d : { sharp[0], datasets[0] })
    {
      AdaptiveThresholds(bench, d, { 0.5, 2.0 }, { 0.5, 1.0, 1.5, 2.0, 3.0, 8.0 }, thresholds);
    }
  };
  auto modeRows = [&]() {
    // The full-resolution Engine with the main job's default suggestions,
    // drawn into the window's own framebuffer, as an application does.
    Dataset engineFull{ "engine-full-default", Load(options.DataDirectory + "/engine_ct.nhdr", 1),
      nullptr, 1.0 };
    engineFull.Functions = DefaultSuggestions(engineFull.Image);
    std::ofstream modes(out + "rendering_modes.csv");
    modes << "dataset,image_size,method,sample_distance_voxels,wall_s,cpu_s,wall_vs_tf2d\n";
    bench.UseFloatFramebuffer(false);
    FrameTimesPerMethod(bench, engineFull, 512, modes);
    bench.UseFloatFramebuffer(options.Float);
  };
  auto gradientSourceRows = [&]() {
    // Full resolution (Engine 256 x 256 x 128, tooth), default suggestions.
    std::vector<Dataset> full;
    for (const char* name : { "engine", "tooth" })
    {
      Dataset d{ std::string(name) + "-full-default",
        Load(options.DataDirectory + "/" + name + "_ct.nhdr", 1), nullptr, 1.0 };
      d.Functions = DefaultSuggestions(d.Image);
      full.push_back(d);
    }
    std::ofstream errors(out + "rendering_gradient_source_error.csv");
    errors << "dataset,method,gradient_source,sample_distance_voxels,rmse,max_error,"
              "rmse_vs_other_definition,max_vs_other_definition\n";
    std::ofstream times(out + "rendering_gradient_source.csv");
    times << "dataset,image_size,method,gradient_source,sample_distance_voxels,wall_s,cpu_s,"
             "wall_vs_tf2d,wall_vs_on_the_fly\n";
    GradientSources(bench, full, errors, times);
  };
  if (options.GradientSourcesOnly)
  {
    gradientSourceRows();
    return 0;
  }
  auto smoothErrorRows = [&]() {
    std::ofstream errors(out + "rendering_error_time.csv");
    errors << errorHeader;
    // Engine and tooth both shrunk by 2 (128 x 128 x 64, 51 x 47 x 80).
    for (const Dataset& d : datasets)
    {
      ErrorVersusTime(bench, d, distances, errors);
    }
  };
  if (options.SharpOnly || options.ModesOnly || options.ErrorOnly)
  {
    if (options.ErrorOnly)
    {
      smoothErrorRows();
    }
    if (options.SharpOnly)
    {
      sharpRows();
    }
    if (options.ModesOnly)
    {
      modeRows();
    }
    return 0;
  }
  std::ofstream convergence(out + "rendering_convergence.csv");
  convergence << "dataset,max_step_voxels,tolerance,rmse_vs_finest,max_vs_finest,max_vs_half_step,time_s\n";
  ReferenceConvergence(bench, datasets[1], convergence);

  smoothErrorRows();
  sharpRows();
  modeRows();

  std::ofstream counts(out + "rendering_k.csv");
  counts << countsHeader;
  FunctionCount(bench, datasets[0], counts);

  std::ofstream skipping(out + "rendering_skipping.csv");
  skipping << skippingHeader;
  SkippingRows(bench, datasets, skipping);
  std::ofstream skippingDefault(out + "rendering_skipping_default.csv");
  skippingDefault << skippingHeader;
  SkippingDefaultSuggestions(bench, skippingDefault);

  std::ofstream many(out + "rendering_many_functions.csv");
  many << manyHeader;
  ManyFunctions(bench, many);

  std::ofstream edits(out + "rendering_edit.csv");
  edits << "dataset,ordinary_frame_s,frame_after_edit_s\n";
  for (const Dataset& d : datasets)
  {
    EditCost(bench, d, edits);
  }

  std::ofstream shading(out + "rendering_shading.csv");
  shading << shadingHeader;
  ShadingRows(bench, datasets, shading);

  std::ofstream lists(out + "rendering_block_lists.csv");
  lists << listsHeader;
  BlockListRows(bench, lists);
  gradientSourceRows();
  return 0;
}
