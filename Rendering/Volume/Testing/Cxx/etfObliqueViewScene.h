// Shared scene of the mapper tests on whole data sets (the Engine, the
// tooth): the volume seen from 30 degrees round and 20 up, and the Engine CT
// with vtkGMMHistogramFilter's default suggestions and a copy with one
// suggestion narrowed to a histogram bin (the sharp case of skipping and lists).
#ifndef etfObliqueViewScene_h
#define etfObliqueViewScene_h

#include "etfMapperTestScene.h"

#include "vtkGMMHistogramFilter.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>
#include <vector>

namespace etf_test
{
/// A size x size window of its own on one ETF mapper (MapperVolume's
/// settings), seen from 30 degrees round and 20 up.
struct ObliqueView : MapperVolume
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  int Size;

  ObliqueView(int size, double sampleDistance)
    : MapperVolume(sampleDistance)
    , Size(size)
  {
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->AddVolume(this->Volume);
  }

  /// The camera reset to the mapper's input, then 30 degrees azimuth and 20
  /// elevation (call once the input is set).
  void Frame()
  {
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(30.0);
    this->Renderer->GetActiveCamera()->Elevation(20.0);
    this->Renderer->ResetCameraClippingRange();
  }

  /// Renders and reads the window back as RGBA floats (8-bit steps unless
  /// the render framebuffer has a float colour attachment).
  std::vector<float> Grab()
  {
    this->Window->Render();
    return ReadPixels(this->Window, this->Size);
  }
};

/// The Engine CT (dataDir/engine_ct.nhdr) and a copy of the default
/// suggestions vtkGMMHistogramFilter gives it.
struct EngineWithSuggestions
{
  vtkNew<vtkNrrdReader> Reader;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> Suggested;
  vtkImageData* Image = nullptr;

  /// False (with a message) when the file cannot be read.
  bool Load(const std::string& dataDir)
  {
    this->Reader->SetFileName((dataDir + "/engine_ct.nhdr").c_str());
    this->Reader->Update();
    this->Image = this->Reader->GetOutput();
    if (this->Image->GetNumberOfPoints() == 0)
    {
      std::printf("engine_ct.nhdr not readable in %s\n", dataDir.c_str());
      return false;
    }
    vtkNew<vtkGMMHistogramFilter> fit;
    fit->SetInputData(this->Image);
    fit->Update();
    this->Suggested->DeepCopy(fit->GetTransferFunction());
    return true;
  }
};

/// Gives the first visible ETF of set a standard deviation of one histogram
/// bin ((range[1] - range[0]) / 256) along the value axis, no correlation,
/// its gradient variance kept, peak opacity 0.95; hides every other ETF when
/// hideOthers. False when no ETF is visible.
inline bool NarrowFirstVisible(
  vtkEllipsoidalGaussianTransferFunction* set, const double range[2], bool hideOthers)
{
  bool narrowed = false;
  for (int j = 0; j < set->GetNumberOfFunctions(); ++j)
  {
    if (set->GetVisibility(j) && !narrowed)
    {
      double cov[3];
      set->GetCovariance(j, cov);
      const double bin = (range[1] - range[0]) / 256.0;
      const double sharp[3] = { bin * bin, 0.0, cov[2] };
      set->SetCovariance(j, sharp);
      set->SetPeakOpacity(j, 0.95);
      narrowed = true;
    }
    else if (hideOthers)
    {
      set->SetVisibility(j, false);
    }
  }
  return narrowed;
}
} // namespace etf_test

#endif
