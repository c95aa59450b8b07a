// The CPU reference reads its features from the ETF set's vtkETFFeatureSpace
// (issue 6, point 4; it had a feature mode of its own, VALUE_GRADIENT /
// TWO_COMPONENTS, that ignored the set). Input: point array "ab" (a = 100 for
// x < 16, else 200; b = 0 for y < 16, else 50) and "other" (7 everywhere).
// EvaluateFeatures at a top-right point gives, per feature space:
// (a, b) = (200, 50); (b, a) = (50, 200); (a of "ab", "other") = (200, 7);
// the magnitude of "ab" and b = (|(200, 50)|, 50); value-gradient of b = (50, 0).
// A missing array or component makes Render() fail with an error. No window.
#include "vtkCamera.h"
#include "vtkETFFeatureSpace.h"
#include "vtkEllipsoidalGaussianReferenceRenderer.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace
{
vtkSmartPointer<vtkImageData> MakeTwoArrays()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 8);
  vtkNew<vtkFloatArray> ab;
  ab->SetName("ab");
  ab->SetNumberOfComponents(2);
  ab->SetNumberOfTuples(32 * 32 * 8);
  vtkNew<vtkFloatArray> other;
  other->SetName("other");
  other->SetNumberOfTuples(32 * 32 * 8);
  vtkIdType id = 0;
  for (int k = 0; k < 8; ++k)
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

void ExpectFeatures(vtkEllipsoidalGaussianReferenceRenderer* reference, const char* what,
  double x0, double x1)
{
  const double point[3] = { 26.0, 26.0, 3.5 };
  double features[2] = { -1.0, -1.0 };
  const bool ok = reference->EvaluateFeatures(point, features);
  std::printf("%-34s features (%.4f, %.4f), expected (%.4f, %.4f)\n", what, features[0],
    features[1], x0, x1);
  ETF_CHECK(ok);
  ETF_CHECK_NEAR(features[0], x0, 1e-9);
  ETF_CHECK_NEAR(features[1], x1, 1e-9);
}
} // namespace

int main(int, char*[])
{
  auto image = MakeTwoArrays();
  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  const double center[2] = { 200, 50 }, covariance[3] = { 25, 0, 25 }, white[3] = { 1, 1, 1 };
  functions->AddFunction(center, covariance, 0.3, white);
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(15.5, 15.5, 3.5);
  camera->SetPosition(15.5, 15.5, 100.0);
  vtkNew<vtkEllipsoidalGaussianReferenceRenderer> reference;
  reference->SetInputData(image);
  reference->SetTransferFunction(functions);
  reference->SetCamera(camera);
  reference->SetImageSize(8, 8);
  vtkETFFeatureSpace* space = functions->GetFeatureSpace();

  space->SetModeToTwoFields();
  ExpectFeatures(reference, "two fields (a, b)", 200.0, 50.0);
  space->SetArrayComponent(0, 1);
  space->SetArrayComponent(1, 0);
  ExpectFeatures(reference, "two fields (b, a)", 50.0, 200.0);
  space->SetArrayComponent(0, 0);
  space->SetArrayName(0, "ab");
  space->SetArrayName(1, "other");
  ExpectFeatures(reference, "two arrays (ab[0], other[0])", 200.0, 7.0);
  space->SetArrayName(1, "ab");
  space->SetArrayComponent(0, -1);
  space->SetArrayComponent(1, 1);
  ExpectFeatures(reference, "magnitude of ab, b", std::sqrt(200.0 * 200.0 + 50.0 * 50.0), 50.0);
  space->Reset();
  space->SetArrayComponent(0, 1);
  ExpectFeatures(reference, "value-gradient of b", 50.0, 0.0);
  ETF_CHECK(reference->Render());

  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(reference);
  const std::pair<const char*, std::function<void()>> mismatches[] = {
    { "does not have", [&] { space->SetArrayName(0, "density"); } },
    { "does not exist", [&] { space->SetArrayComponent(0, 2); } },
  };
  for (const auto& mismatch : mismatches)
  {
    space->Reset();
    mismatch.second();
    messages->Reset();
    const bool rendered = reference->Render();
    std::printf("%s: Render() %s, %d error(s)\n", space->Describe().c_str(),
      rendered ? "succeeded" : "failed", messages->GetErrors());
    ETF_CHECK(!rendered && messages->GetErrors() == 1 && messages->LastContains(mismatch.first));
  }
  return ETF_TEST_RESULT();
}
