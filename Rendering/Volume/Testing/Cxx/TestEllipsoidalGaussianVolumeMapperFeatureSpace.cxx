// The mapper reads its features from the ETF set's vtkETFFeatureSpace (issue
// 6, point 4). Input: point array "ab" with two components, a = 100 (left
// half) / 200 (right half), b = 0 (bottom half) / 50 (top half), and a second
// array "other" (1 component).
// - TWO_FIELDS (a, b) lights the top-right quadrant for an ETF at (200, 50);
//   with the axes swapped, (b, a), an ETF at (50, 200) lights the same one;
// - VALUE_GRADIENT_MAGNITUDE on component 1 (b): an ETF at (50, 0) lights
//   the top half only;
// - each mismatch is an error on every render and draws nothing (before, the
//   mapper ignored the feature space and drew components 0 and 1): an array
//   the input does not have, an array that is not the rendered one, two
//   different arrays, a component beyond the array's, the magnitude (-1);
// - selecting the named array (SelectScalarArray) makes it render.
// Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkETFFeatureSpace.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
using etf_test::PixelAt;
using etf_test::Scene;

vtkSmartPointer<vtkImageData> MakeTwoArrays()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 32);
  vtkNew<vtkFloatArray> ab;
  ab->SetName("ab");
  ab->SetNumberOfComponents(2);
  ab->SetNumberOfTuples(32 * 32 * 32);
  vtkNew<vtkFloatArray> other;
  other->SetName("other");
  other->SetNumberOfTuples(32 * 32 * 32);
  vtkIdType id = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i, ++id)
      {
        ab->SetComponent(id, 0, i < 16 ? 100.0 : 200.0);
        ab->SetComponent(id, 1, j < 16 ? 0.0 : 50.0);
        other->SetValue(id, 7.0f);
      }
  image->GetPointData()->SetScalars(ab);
  image->GetPointData()->AddArray(other);
  return image;
}

struct Quadrants
{
  float TopRight, TopLeft, BottomRight, BottomLeft;
};

Quadrants Read(const std::vector<float>& rgba)
{
  return { rgba[PixelAt(26, 26) + 3], rgba[PixelAt(5, 26) + 3], rgba[PixelAt(26, 5) + 3],
    rgba[PixelAt(5, 5) + 3] };
}

void SetFunction(Scene& scene, double x, double y)
{
  scene.Functions->RemoveAllFunctions();
  const double center[2] = { x, y }, covariance[3] = { 25.0, 0.0, 25.0 };
  const double white[3] = { 1.0, 1.0, 1.0 };
  scene.Functions->AddFunction(center, covariance, 0.2, white);
}

void TestReadsTheFeatureSpace(Scene& scene)
{
  vtkETFFeatureSpace* space = scene.Functions->GetFeatureSpace();
  space->SetModeToTwoFields();
  SetFunction(scene, 200.0, 50.0);
  Quadrants q = Read(scene.Render());
  std::printf("two fields (a, b), ETF (200, 50): alpha TR %.3f TL %.4f BR %.4f BL %.4f\n",
    q.TopRight, q.TopLeft, q.BottomRight, q.BottomLeft);
  ETF_CHECK(q.TopRight > 0.9f && q.TopLeft < 1e-3f && q.BottomRight < 1e-3f && q.BottomLeft < 1e-3f);

  space->SetArrayComponent(0, 1);
  space->SetArrayComponent(1, 0);
  SetFunction(scene, 50.0, 200.0);
  q = Read(scene.Render());
  std::printf("two fields (b, a), ETF (50, 200): alpha TR %.3f TL %.4f BR %.4f\n", q.TopRight,
    q.TopLeft, q.BottomRight);
  ETF_CHECK(q.TopRight > 0.9f && q.TopLeft < 1e-3f && q.BottomRight < 1e-3f);

  space->SetModeToValueGradientMagnitude();
  space->SetArrayComponent(0, 1); // value = b, gradient of b
  SetFunction(scene, 50.0, 0.0);
  q = Read(scene.Render());
  std::printf("value-gradient of component 1, ETF (50, 0): alpha TR %.3f TL %.3f BR %.4f BL %.4f\n",
    q.TopRight, q.TopLeft, q.BottomRight, q.BottomLeft);
  ETF_CHECK(q.TopRight > 0.9f && q.TopLeft > 0.9f && q.BottomRight < 1e-3f && q.BottomLeft < 1e-3f);
  space->Reset();
}

// A mismatch: an error naming what is wrong on each of two renders, nothing drawn.
void ExpectError(Scene& scene, etf_test::MessageObserver* messages, const char* what,
  const std::function<void(vtkETFFeatureSpace*)>& configure, const char* expected)
{
  vtkETFFeatureSpace* space = scene.Functions->GetFeatureSpace();
  space->Reset();
  space->SetModeToTwoFields();
  configure(space);
  SetFunction(scene, 200.0, 50.0);
  messages->Reset();
  scene.Render();
  const std::vector<float> rgba = scene.Render();
  std::printf("%s: %d error(s), max alpha %.3f: %s", what, messages->GetErrors(),
    etf_test::MaxAlpha(rgba), etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(messages->GetErrors() == 2 && messages->LastContains(expected));
  ETF_CHECK(etf_test::MaxAlpha(rgba) == 0.0f);
  space->Reset();
}

void TestMismatches(Scene& scene)
{
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  ExpectError(scene, messages, "array 'density' missing",
    [](vtkETFFeatureSpace* s) {
      s->SetArrayName(0, "density");
      s->SetArrayName(1, "density");
    },
    "which the input does not have");
  ExpectError(scene, messages, "component 2 of a 2-component array",
    [](vtkETFFeatureSpace* s) { s->SetArrayComponent(1, 2); }, "does not exist");
  ExpectError(scene, messages, "two different arrays",
    [](vtkETFFeatureSpace* s) {
      s->SetArrayName(0, "ab");
      s->SetArrayName(1, "other");
      s->SetArrayComponent(1, 0);
    },
    "reads two arrays");
  ExpectError(scene, messages, "not the rendered array",
    [](vtkETFFeatureSpace* s) {
      s->SetArrayName(0, "other");
      s->SetArrayName(1, "other");
    },
    "but the mapper renders 'ab'");
  ExpectError(scene, messages, "tuple magnitude",
    [](vtkETFFeatureSpace* s) { s->SetArrayComponent(0, -1); }, "magnitude");
  {
    vtkETFFeatureSpace* space = scene.Functions->GetFeatureSpace();
    space->SetModeToValueGradientMagnitude();
    space->SetArrayName(0, "other");
    messages->Reset();
    scene.Render();
    ETF_CHECK(messages->GetErrors() == 1 && messages->LastContains("but the mapper renders"));
  }

  // Rendering the named array: no error, something drawn (value 7 everywhere).
  scene.Mapper->SetScalarModeToUsePointFieldData();
  scene.Mapper->SelectScalarArray("other");
  SetFunction(scene, 7.0, 0.0);
  messages->Reset();
  const std::vector<float> rgba = scene.Render();
  std::printf("after SelectScalarArray(\"other\"): %d error(s), centre alpha %.3f\n",
    messages->GetErrors(), rgba[PixelAt(15.5, 15.5) + 3]);
  ETF_CHECK(messages->GetErrors() == 0 && messages->GetWarnings() == 0);
  ETF_CHECK(rgba[PixelAt(15.5, 15.5) + 3] > 0.9f);
}
} // namespace

int main(int, char*[])
{
  auto image = MakeTwoArrays();
  Scene scene(image, 0.5);
  TestReadsTheFeatureSpace(scene);
  TestMismatches(scene);
  return ETF_TEST_RESULT();
}
