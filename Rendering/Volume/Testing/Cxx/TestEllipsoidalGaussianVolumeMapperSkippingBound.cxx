// Empty-space skipping keeps the image within its bound (1/256 of optical
// depth per ray, so at most 1/256 per channel; read back in float, as
// Benchmarks/BenchmarkRendering does, so no 8-bit rounding level is added)
// on the full Engine (Data/engine_ct.nhdr) with:
// - one narrow ETF only (the first visible default suggestion of
//   vtkGMMHistogramFilter with a 1-bin value standard deviation, peak opacity
//   0.95): while a leap moved the sample position by many steps at once
//   (rounding differently from VTK's one-step additions, which llvmpipe's
//   8-bit texel weights turn into different fetches), skipping changed this
//   view by up to 0.141 (ANALYTIC) and 0.412 (POINT_SAMPLED);
// - the default suggestions' visible ETFs, where the per-ray budget lets
//   rays leap the air (fewer active blocks than blocks, and an image that
//   differs, within the bound).
// Both with ANALYTIC and POINT_SAMPLED (their leaps remove different samples).
// Where no block can be leapt (a wide ETF over the air), the shader is built
// without skipping: the image is the unskipped one.
#include "etfTestArguments.h"
#include "etfMapperTestScene.h"
#include "etfObliqueViewScene.h"
#include "etfTestUtilities.h"

#include "vtkCamera.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkEllipsoidalGaussianVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace
{
// The bound, with room for float rounding in the shader's budget sums.
const double Tolerance = 1.0 / 256.0 + 1e-5;

// Replace the render framebuffer's RGBA8 colour attachment by an RGBA32F
// texture (see UseFloatFramebuffer in Benchmarks/BenchmarkRendering.cxx): the
// read-back then holds the shader's float colours.
vtkSmartPointer<vtkTextureObject> UseFloatFramebuffer(vtkRenderWindow* renderWindow)
{
  renderWindow->Render(); // the window's framebuffers exist after a render
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderWindow);
  vtkOpenGLFramebufferObject* framebuffer = window ? window->GetRenderFramebuffer() : nullptr;
  if (!framebuffer)
  {
    return nullptr;
  }
  const int* size = renderWindow->GetSize();
  auto color = vtkSmartPointer<vtkTextureObject>::New();
  color->SetContext(window);
  color->SetInternalFormat(GL_RGBA32F);
  color->SetFormat(GL_RGBA);
  color->SetDataType(GL_FLOAT);
  color->Create2D(size[0], size[1], 4, VTK_FLOAT, false);
  window->GetState()->PushFramebufferBindings();
  framebuffer->Bind();
  framebuffer->AddColorAttachment(0, color);
  window->GetState()->PopFramebufferBindings();
  return color;
}

// Whether a read-back holds values other than multiples of 1/255.
bool HasFloatValues(const std::vector<float>& rgba)
{
  for (float v : rgba)
  {
    const float levels = 255.0f * v;
    if (std::abs(levels - std::round(levels)) > 1e-3f)
    {
      return true;
    }
  }
  return false;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string dataDir = etf_test::Argument(argc, argv, "-D", "Data");
  etf_test::EngineWithSuggestions engine;
  if (!engine.Load(dataDir))
  {
    return 1;
  }
  vtkEllipsoidalGaussianTransferFunction* suggested = engine.Suggested;

  // Only the first visible suggestion, narrowed to one histogram bin along
  // the value axis.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> narrow;
  narrow->DeepCopy(suggested);
  double range[2];
  engine.Image->GetScalarRange(range);
  ETF_CHECK(etf_test::NarrowFirstVisible(narrow, range, true));

  etf_test::ObliqueView view(256, 0.5);
  view.Mapper->SetInputData(engine.Image);
  view.Frame();
  vtkRenderWindow* window = view.Window;
  vtkEllipsoidalGaussianVolumeMapper* mapper = view.Mapper;
  mapper->SetTransferFunction(narrow);
  vtkSmartPointer<vtkTextureObject> floatColor = UseFloatFramebuffer(window);
  ETF_CHECK(floatColor != nullptr);
  auto grab = [&]() { return view.Grab(); };
  // The image with skipping off, then on, in mode.
  auto offThenOn = [&](int mode) {
    mapper->SetIntegrationMode(mode);
    mapper->EmptySpaceSkippingOff();
    std::vector<float> exact = grab();
    mapper->EmptySpaceSkippingOn();
    return std::make_pair(exact, grab());
  };
  for (vtkEllipsoidalGaussianTransferFunction* set : { narrow.Get(), suggested })
  {
    const char* name = set == narrow.Get() ? "one narrow ETF" : "default suggestions";
    mapper->SetTransferFunction(set);
    for (int mode :
      { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC, vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED })
    {
      const auto images = offThenOn(mode);
      const std::vector<float>& exact = images.first;
      const std::vector<float>& skipped = images.second;
      const int* counts = mapper->GetBlockCounts();
      const int total = counts[0] * counts[1] * counts[2];
      const int active = mapper->GetNumberOfActiveBlocks();
      const double difference = etf_test::MaxDifference(skipped, exact);
      std::printf("Engine, %s, %s: skipping on vs off max %.5f (tolerance %.5f), %d of %d blocks "
                  "active, alpha max %.3f\n",
        name, mapper->GetIntegrationModeAsString(), difference, Tolerance, active, total,
        etf_test::MaxAlpha(exact));
      ETF_CHECK(difference <= Tolerance);
      ETF_CHECK(etf_test::MaxAlpha(exact) > 0.05); // something is drawn
      ETF_CHECK(HasFloatValues(exact));             // the read-back is not 8-bit
      ETF_CHECK(active < total); // something can be skipped
      ETF_CHECK(mapper->GetRenderedEmptySpaceSkipping()); // and the shader skips
      if (set == suggested)
      {
        ETF_CHECK(difference > 0.0); // and the leaps removed something (within the bound)
      }
      else
      {
        // Blocks no drawn ETF reaches (kappa_b = 0) are always leapt: the
        // bound above holds with leaps, not between two unskipped renders.
        std::printf("Engine, %s: %d empty blocks\n", name, mapper->GetNumberOfEmptyBlocks());
        ETF_CHECK(mapper->GetNumberOfEmptyBlocks() > 0);
      }
    }
  }

  // Steps of 1.5 voxels: a leapt segment's start may then lie beyond the
  // voxel around the next block that its box covers, so the segment modes
  // leap one block per sample (no pending leap) on every ray whose step is
  // over one voxel along some axis; point sampling still leaps block after
  // block.
  mapper->SetTransferFunction(suggested);
  mapper->SetSampleDistance(1.5 * engine.Image->GetSpacing()[0]);
  for (int mode :
    { vtkEllipsoidalGaussianVolumeMapper::ANALYTIC, vtkEllipsoidalGaussianVolumeMapper::POINT_SAMPLED })
  {
    const auto images = offThenOn(mode);
    const std::vector<float>& exact = images.first;
    const double difference = etf_test::MaxDifference(images.second, exact);
    std::printf("Engine, default suggestions, %s, 1.5 voxel steps: skipping on vs off max %.5f\n",
      mapper->GetIntegrationModeAsString(), difference);
    ETF_CHECK(difference <= Tolerance);
    ETF_CHECK(difference > 0.0);
    ETF_CHECK(etf_test::MaxAlpha(exact) > 0.05);
  }
  mapper->SetSampleDistance(0.5);

  // A faint, wide ETF over the air (value 0, 100 values and |grad| 100 of
  // standard deviation) reaches every block: no block can be leapt whole, so
  // the shader is built without skipping (the same image as skipping off, to
  // the bit), and hiding that ETF brings skipping back with one shader build.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> foggy;
  foggy->DeepCopy(suggested);
  const double air[2] = { range[0], 0.0 }, wide[3] = { 1e4, 0.0, 1e4 }, grey[3] = { 1, 1, 1 };
  const int fog = foggy->AddFunction(air, wide, 0.05, grey);
  mapper->SetTransferFunction(foggy);
  const auto foggyImages = offThenOn(vtkEllipsoidalGaussianVolumeMapper::ADAPTIVE);
  const std::vector<float>& foggyExact = foggyImages.first;
  const std::vector<float>& foggySkipped = foggyImages.second;
  const int* counts = mapper->GetBlockCounts();
  std::printf("Engine, fog over the air: %d of %d blocks active, skipping rendered %d, on vs "
              "off max %.6f\n",
    mapper->GetNumberOfActiveBlocks(), counts[0] * counts[1] * counts[2],
    mapper->GetRenderedEmptySpaceSkipping() ? 1 : 0,
    etf_test::MaxDifference(foggySkipped, foggyExact));
  ETF_CHECK(mapper->GetEmptySpaceSkipping());
  ETF_CHECK(!mapper->GetRenderedEmptySpaceSkipping());
  ETF_CHECK(mapper->GetNumberOfActiveBlocks() == counts[0] * counts[1] * counts[2]);
  ETF_CHECK(foggySkipped == foggyExact);
  const int builds = mapper->GetNumberOfShaderBuilds();
  foggy->SetVisibility(fog, false);
  grab();
  ETF_CHECK(mapper->GetRenderedEmptySpaceSkipping());
  ETF_CHECK(mapper->GetNumberOfShaderBuilds() == builds + 1);
  grab(); // no edit: no build
  ETF_CHECK(mapper->GetNumberOfShaderBuilds() == builds + 1);

  window->RemoveRenderer(view.Renderer);
  floatColor->ReleaseGraphicsResources(window);
  return ETF_TEST_RESULT();
}
