// Inputs the mapper cannot render meaningfully (issue 8, item 9): none may be
// silent.
// - Non-finite voxels: a float copy of the two-sphere volume with a 2 x 2
//   column of NaN (and one +Inf) voxels through sphere A. One warning with
//   their number per input change (none per frame: the count comes from the
//   one pass over the values that builds the skipping blocks, once per input
//   MTime); rays through the column are transparent; pixels whose rays pass
//   4 or more voxels from a non-finite voxel are unchanged (bit for bit
//   without skipping; within the skipping bound with it).
// - Degenerate volumes (1 x 1 x 1, 1 x 8 x 1, 8 x 8 x 1): a warning on every
//   render saying why nothing is drawn.
// - ETFs float cannot represent (covariance 1e-150, centre 1e300): a warning
//   naming them, once per edit of the set; the other ETFs are still drawn.
// Before: no message in any of these cases. Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
using etf_test::PixelAt;
using etf_test::Scene;

// Voxels (i, j) in [7, 8] x [15, 16], every k: through sphere A's centre.
bool InColumn(int i, int j)
{
  return (i == 7 || i == 8) && (j == 15 || j == 16);
}

// Largest |a - b| over the pixels whose rays stay at least `margin` voxels
// (in x or y) from the column.
double MaxDifferenceAwayFromColumn(
  const std::vector<float>& a, const std::vector<float>& b, double margin)
{
  double worst = 0.0;
  for (int py = 0; py < etf_test::SceneSize; ++py)
  {
    for (int px = 0; px < etf_test::SceneSize; ++px)
    {
      const double x = 15.5 + (px + 0.5 - etf_test::SceneSize / 2.0) * 36.0 / etf_test::SceneSize;
      const double y = 15.5 + (py + 0.5 - etf_test::SceneSize / 2.0) * 36.0 / etf_test::SceneSize;
      const double dx = std::max({ 7.0 - x, x - 8.0, 0.0 });
      const double dy = std::max({ 15.0 - y, y - 16.0, 0.0 });
      if (std::max(dx, dy) < margin)
      {
        continue;
      }
      const int p = 4 * (py * etf_test::SceneSize + px);
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max(worst, std::fabs(static_cast<double>(a[p + c]) - b[p + c]));
      }
    }
  }
  return worst;
}

void TestNonFiniteVoxels()
{
  auto clean = etf_test::MakeVolume(&etf_test::TwoSpheres, VTK_FLOAT);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(clean);
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  vtkIdType planted = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
        if (InColumn(i, j))
        {
          values->SetValue(i + 32 * (j + 32 * k),
            k == 20 ? std::numeric_limits<float>::infinity() : std::numeric_limits<float>::quiet_NaN());
          ++planted;
        }

  Scene scene(clean, 0.5);
  scene.AddSphereFunctions();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  for (bool skipping : { false, true })
  {
    scene.Mapper->SetEmptySpaceSkipping(skipping);
    scene.Mapper->SetInputData(clean);
    const std::vector<float> reference = scene.Render();
    messages->Reset();
    const int scans = scene.Mapper->GetNumberOfInputScans();
    scene.Mapper->SetInputData(image);
    const std::vector<float> rgba = scene.Render();
    std::printf("skipping %s: %d warning(s): %s", skipping ? "on" : "off", messages->GetWarnings(),
      etf_test::MessageText(messages->GetLast()).c_str());
    ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("128 of 32768") &&
      messages->LastContains("transparent"));
    ETF_CHECK(scene.Mapper->GetNumberOfNonFiniteValues() == planted);
    // Frames and ETF edits: no new scan, no new warning.
    scene.Render();
    scene.Functions->SetPeakOpacity(1, 0.2);
    scene.Render();
    scene.Functions->Undo();
    const std::vector<float> again = scene.Render();
    ETF_CHECK(messages->GetWarnings() == 1);
    ETF_CHECK(scene.Mapper->GetNumberOfInputScans() == scans + 1);
    ETF_CHECK(etf_test::MaxDifference(rgba, again) == 0.0);

    const float column = rgba[PixelAt(7.5, 15.5) + 3];
    const double away = MaxDifferenceAwayFromColumn(rgba, reference, 4.0);
    std::printf("  alpha through the column %.4f (clean %.4f); pixels >= 4 voxels away: max "
                "difference %.2e\n",
      column, reference[PixelAt(7.5, 15.5) + 3], away);
    ETF_CHECK(column == 0.0f);
    ETF_CHECK(reference[PixelAt(7.5, 15.5) + 3] > 0.5f);
    ETF_CHECK(etf_test::AllFinite(rgba));
    if (skipping)
    {
      ETF_CHECK(away <= vtkEllipsoidalGaussianVolumeMapper::GetSkippingOpticalDepthBound());
    }
    else
    {
      ETF_CHECK(away == 0.0);
    }
    // A new input time: one more scan and the warning again.
    image->Modified();
    messages->Reset();
    scene.Render();
    ETF_CHECK(messages->GetWarnings() == 1);
    ETF_CHECK(scene.Mapper->GetNumberOfInputScans() == scans + 2);
  }
}

void TestDegenerateVolumes()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  const int shapes[3][3] = { { 1, 1, 1 }, { 1, 8, 1 }, { 8, 8, 1 } };
  for (const auto& shape : shapes)
  {
    vtkNew<vtkImageData> thin;
    thin->SetDimensions(shape[0], shape[1], shape[2]);
    thin->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    thin->GetPointData()->GetScalars()->Fill(200.0);
    scene.Mapper->SetInputData(thin);
    messages->Reset();
    scene.Render();
    const std::vector<float> rgba = scene.Render();
    std::printf("%d x %d x %d: %d warning(s), max alpha %.3f: %s", shape[0], shape[1], shape[2],
      messages->GetWarnings(), etf_test::MaxAlpha(rgba), etf_test::MessageText(messages->GetLast()).c_str());
    ETF_CHECK(messages->GetWarnings() == 2 && messages->LastContains("at least 2 voxels"));
    ETF_CHECK(messages->GetErrors() == 0);
    ETF_CHECK(etf_test::MaxAlpha(rgba) == 0.0f);
  }
}

void TestUnrepresentableFunctions()
{
  auto image = etf_test::MakeVolume(&etf_test::TwoSpheres);
  Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  vtkNew<etf_test::MessageObserver> setMessages;
  setMessages->Observe(scene.Functions);
  const std::vector<float> reference = scene.Render();
  const double tiny[3] = { 1e-150, 0.0, 1e-150 }, white[3] = { 1, 1, 1 };
  const double nearData[2] = { 150.0, 0.0 }, far[2] = { 1e300, 0.0 }, unit[3] = { 1, 0, 1 };
  const int narrow = scene.Functions->AddFunction(nearData, tiny, 0.5, white);
  const int distant = scene.Functions->AddFunction(far, unit, 0.5, white);
  std::printf("set accepted covariance 1e-150 as ETF %d, centre 1e300 as ETF %d (%d set error(s))\n",
    narrow, distant, setMessages->GetErrors());
  ETF_CHECK(narrow == 2 && distant == 3);
  messages->Reset();
  std::vector<float> rgba = scene.Render();
  scene.Render();
  std::printf("%d warning(s): %s", messages->GetWarnings(), etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("ETF(s) 2-3") &&
    messages->LastContains("single precision"));
  ETF_CHECK(scene.Mapper->GetNumberOfRenderedFunctions() == 2);
  ETF_CHECK(etf_test::MaxDifference(rgba, reference) < 1e-6);
  // An edit: the warning again.
  scene.Functions->SetPeakOpacity(0, 0.25);
  scene.Render();
  ETF_CHECK(messages->GetWarnings() == 2);
  scene.Functions->RemoveFunction(3);
  scene.Functions->RemoveFunction(2);
  messages->Reset();
  scene.Render();
  ETF_CHECK(messages->GetWarnings() == 0);
}
} // namespace

int main(int, char*[])
{
  TestNonFiniteVoxels();
  TestDegenerateVolumes();
  TestUnrepresentableFunctions();
  return ETF_TEST_RESULT();
}
