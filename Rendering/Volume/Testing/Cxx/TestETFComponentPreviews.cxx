// vtkETFComponentPreviews: each thumbnail shows its ETF alone (two blocks of
// different values, one ETF each: thumbnail 0 lights the left block only,
// thumbnail 1 the right one), hidden ETFs get a thumbnail too, and Update()
// re-renders only what changed (nothing, one edited ETF, all after a camera
// move). Missing inputs are an error, not a crash.
#include "etfMessageObserver.h"
#include "etfTestCheck.h"

#include "vtkCamera.h"
#include "vtkETFComponentPreviews.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"

using etf_test::Check;

namespace
{
constexpr int Size = 64;

// Mean brightness of the left or right half of an RGB thumbnail.
double HalfBrightness(vtkImageData* image, bool right)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = right ? Size / 2 : 0; i < (right ? Size : Size / 2); ++i, ++n)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum += rgb->GetValue(3 * (i + j * Size) + c);
      }
    }
  }
  return sum / (3.0 * n);
}
} // namespace

int main()
{
  // Two blocks in one volume: value 100 for x < 16, 200 for x >= 16, both
  // inside a thin border of 0.
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(32, 32, 32);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(volume->GetScalarPointer());
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
      {
        const bool inside = i > 2 && i < 29 && j > 2 && j < 29 && k > 2 && k < 29;
        *p++ = static_cast<unsigned char>(!inside ? 0 : (i < 16 ? 100 : 200));
      }

  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  const double c0[2] = { 100.0, 0.0 }, c1[2] = { 200.0, 0.0 }, red[3] = { 1, 0, 0 },
               green[3] = { 0, 1, 0 };
  functions->AddFunctionFromRadii(c0, 6.0, 4.0, 0.0, 0.2, red);
  functions->AddFunctionFromRadii(c1, 6.0, 4.0, 0.0, 0.2, green);
  functions->SetVisibility(1, false); // hidden: still previewed

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(15.5, 15.5, 120.0);
  camera->SetFocalPoint(15.5, 15.5, 15.5);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(20.0);

  vtkNew<vtkETFComponentPreviews> previews;
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(previews);
  Check(previews->Update() == -1 && messages->GetErrors() == 1, "no inputs: -1 and an error");
  previews->SetInputData(volume);
  previews->SetTransferFunction(functions);
  previews->SetCamera(camera);
  previews->SetRenderWindow(window);
  previews->SetSize(Size, Size);
  previews->SetSampleDistance(0.5);

  Check(previews->Update() == 2, "first update renders both thumbnails");
  Check(previews->GetNumberOfPreviews() == 2, "one thumbnail per ETF");
  vtkImageData* first = previews->GetPreview(0);
  vtkImageData* second = previews->GetPreview(1);
  Check(first && second, "both thumbnails exist");
  if (first && second)
  {
    const double l0 = HalfBrightness(first, false), r0 = HalfBrightness(first, true);
    const double l1 = HalfBrightness(second, false), r1 = HalfBrightness(second, true);
    std::printf("thumbnail 0: left %.1f right %.1f; thumbnail 1: left %.1f right %.1f\n", l0, r0,
      l1, r1);
    Check(l0 > 20.0 && r0 < 0.1 * l0, "ETF 0 alone lights the left block only", r0);
    Check(r1 > 20.0 && l1 < 0.1 * r1, "hidden ETF 1 is previewed: the right block only", l1);
  }
  Check(previews->Update() == 0, "nothing changed: nothing rendered");
  functions->Translate(1, 2.0, 0.0);
  Check(previews->Update() == 1, "one ETF edited: one thumbnail rendered");
  functions->SetVisibility(0, false);
  Check(previews->Update() == 0, "visibility does not change a thumbnail");
  camera->Azimuth(30.0);
  Check(previews->Update() == 2, "camera moved: every thumbnail rendered");
  Check(previews->GetPreview(5) == nullptr, "out of range: null");
  functions->RemoveFunction(0);
  Check(previews->Update() == 0 && previews->GetNumberOfPreviews() == 1,
    "removing an ETF drops its thumbnail");
  Check(previews->GetNumberOfPreviewRenders() == 5, "five thumbnails rendered in all",
    previews->GetNumberOfPreviewRenders());
  return ETF_TEST_RESULT();
}
