// Per-block ETF lists (BlockFunctionListsOn): a sample evaluates only the
// ETFs its block's list holds. Asserts, 8-bit read-back (a channel may differ
// by the 1/256 skipping bound plus one rounding level: TOLERANCE below):
// - two spheres + a narrow ETF: lists on == skipping off within TOLERANCE,
//   and the lists really drop entries (fewer than 3 ETFs x active blocks);
// - every block's dropped ETFs: tau_j diag g_j summed over them at every
//   voxel feature the block's box covers (value and central-difference
//   gradient magnitude over its padded voxel range, computed here
//   independently of the mapper) stays at or below the per-block budget
//   (1/256) / (nx + ny + nz), and the lists do exclude something;
// - an edit moving ETF B onto sphere A's value, where A's blocks excluded it,
//   shows in the next frame (green over A, the same image as a fresh
//   lists-off render within TOLERANCE), with no shader build, no volume
//   upload and one block update; turning lists on/off rebuilds once each;
// - lists are built only while on: with skipping on and lists off, a render
//   and an ETF edit build none (0 list entries); turning lists on builds
//   them at the next render (one block update, entries > 0) and that image
//   is within TOLERANCE of skipping off;
// - a list texture that cannot upload (2 nx texels over the GL's
//   GL_MAX_3D_TEXTURE_SIZE, nx within it) gives one error per render, the
//   render draws nothing and binds no list texture (no etf_blockMasks
//   uniform); with a fitting input the next render draws again;
// - the full Engine (Data/engine_ct.nhdr) with vtkGMMHistogramFilter's default
//   suggestions and with a narrow ETF (1 histogram bin along the value axis):
//   lists on == skipping on without lists == skipping off within TOLERANCE
//   at 256 x 256 (leaps and lists charge one per-ray budget), and the lists
//   drop entries (fewer than the blocks with a non-empty list x ETFs).
#include "etfTestArguments.h"
#include "etfMapperTestScene.h"
#include "etfObliqueViewScene.h"
#include "etfTestUtilities.h"

#include "etfMessageObserver.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"
#include "vtk_glew.h" // For GL_MAX_3D_TEXTURE_SIZE

#include <cstdio>
#include <string>

namespace
{
const double Tolerance = 1.0 / 256.0 + 1.0 / 255.0 + 1e-6;

// Largest sum, over the voxels a block's feature box covers, of the dropped
// ETFs' tau_j diag g_j (the bound the lists must keep within the budget).
double WorstDroppedDepth(vtkImageData* image, vtkEllipsoidalGaussianVolumeMapper* mapper,
  vtkEllipsoidalGaussianTransferFunction* functions, int block, double unitDistance,
  int& droppedEntries)
{
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3];
  image->GetSpacing(spacing);
  const int b = mapper->GetBlockSize();
  const int* counts = mapper->GetBlockCounts();
  const int bi = block % counts[0], bj = (block / counts[0]) % counts[1],
            bk = block / (counts[0] * counts[1]);
  const int drawn = mapper->GetNumberOfRenderedFunctions();
  std::vector<int> dropped;
  for (int j = 0; j < drawn; ++j)
  {
    if (((mapper->GetBlockListWord(block, j / 32) >> (j % 32)) & 1u) == 0)
    {
      dropped.push_back(mapper->GetRenderedFunctionIndex(j));
    }
  }
  droppedEntries = static_cast<int>(dropped.size());
  if (dropped.empty())
  {
    return 0.0;
  }
  vtkDataArray* s = image->GetPointData()->GetScalars();
  auto at = [&](int i, int j, int k) {
    i = std::min(std::max(i, 0), dims[0] - 1);
    j = std::min(std::max(j, 0), dims[1] - 1);
    k = std::min(std::max(k, 0), dims[2] - 1);
    return s->GetComponent(i + dims[0] * (j + dims[1] * static_cast<vtkIdType>(k)), 0);
  };
  const double diagonal =
    b * std::sqrt(spacing[0] * spacing[0] + spacing[1] * spacing[1] + spacing[2] * spacing[2]);
  double worst = 0.0;
  for (int k = std::max(bk * b - 1, 0); k <= std::min((bk + 1) * b + 1, dims[2] - 1); ++k)
    for (int j = std::max(bj * b - 1, 0); j <= std::min((bj + 1) * b + 1, dims[1] - 1); ++j)
      for (int i = std::max(bi * b - 1, 0); i <= std::min((bi + 1) * b + 1, dims[0] - 1); ++i)
      {
        const double g[3] = { (at(i + 1, j, k) - at(i - 1, j, k)) / (2 * spacing[0]),
          (at(i, j + 1, k) - at(i, j - 1, k)) / (2 * spacing[1]),
          (at(i, j, k + 1) - at(i, j, k - 1)) / (2 * spacing[2]) };
        const double x[2] = { at(i, j, k), std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) };
        double depth = 0.0;
        for (int e : dropped)
        {
          double c[2], cov[3];
          functions->GetCenter(e, c);
          functions->GetCovariance(e, cov);
          const double det = cov[0] * cov[2] - cov[1] * cov[1];
          const double dx = x[0] - c[0], dy = x[1] - c[1];
          const double q = (cov[2] * dx * dx - 2 * cov[1] * dx * dy + cov[0] * dy * dy) / det;
          const double tau = -std::log(1.0 - functions->GetPeakOpacity(e)) / unitDistance;
          depth += tau * diagonal * std::exp(-0.5 * q);
        }
        worst = std::max(worst, depth);
      }
  return worst;
}

void SyntheticScene()
{
  auto image = etf_test::MakeVolume(etf_test::TwoSpheres);
  etf_test::Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  // A narrow ETF on the spheres' rim values (a thin boundary).
  const double narrow[3] = { 1.0, 0.0, 400.0 };
  const double rim[2] = { 150.0, 50.0 }, blue[3] = { 0.0, 0.0, 1.0 };
  scene.Functions->AddFunction(rim, narrow, 0.9, blue);

  scene.Mapper->EmptySpaceSkippingOff();
  const std::vector<float> exact = scene.Render();
  scene.Mapper->EmptySpaceSkippingOn();
  scene.Mapper->BlockFunctionListsOn();
  const int buildsBefore = scene.Mapper->GetNumberOfShaderBuilds();
  const std::vector<float> listed = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == buildsBefore + 1);
  ETF_CHECK(etf_test::AllFinite(listed));
  const double difference = etf_test::MaxDifference(listed, exact);
  std::printf("spheres: lists on vs skipping off max %.5f (tolerance %.5f), alpha max %.3f\n",
    difference, Tolerance, etf_test::MaxAlpha(listed));
  ETF_CHECK(difference <= Tolerance);
  ETF_CHECK(etf_test::MaxAlpha(listed) > 0.5); // something is drawn

  const int active = scene.Mapper->GetNumberOfActiveBlocks();
  const vtkIdType entries = scene.Mapper->GetNumberOfBlockListEntries();
  std::printf("spheres: %d active blocks, %lld list entries of %d\n", active,
    static_cast<long long>(entries), active * 3);
  ETF_CHECK(entries < 3LL * active && entries >= active);

  // The dropped ETFs' bound, checked at the voxel features.
  const int* counts = scene.Mapper->GetBlockCounts();
  const double budget = vtkEllipsoidalGaussianVolumeMapper::GetSkippingOpticalDepthBound() /
    (counts[0] + counts[1] + counts[2]);
  double worst = 0.0;
  int droppedTotal = 0;
  for (int block = 0; block < counts[0] * counts[1] * counts[2]; ++block)
  {
    int dropped = 0;
    worst = std::max(worst,
      WorstDroppedDepth(image, scene.Mapper, scene.Functions, block, 1.0, dropped));
    if (scene.Mapper->GetBlockListWord(block, 0) | scene.Mapper->GetBlockListWord(block, 1))
    {
      droppedTotal += dropped; // an active block that dropped some ETFs (an inactive one drops all)
    }
  }
  std::printf("spheres: %d dropped entries, worst dropped depth %.3g <= budget %.3g\n",
    droppedTotal, worst, budget);
  ETF_CHECK(droppedTotal > 0);
  ETF_CHECK(worst <= budget);

}

// A ramp along x (value 8 i): each column of blocks has its own value range.
// ETF B (green, value 200) is excluded from the lists of the first column of
// blocks (values 0-72); moving it to value 24 must show in the next frame.
// Above the ramp (k >= 16) the value is 255, far from both ETFs before and
// after the move: its top layer of blocks stays leapable, so the shader skips
// (GetRenderedEmptySpaceSkipping()) and uses the lists throughout.
void RampEdit()
{
  auto image =
    etf_test::MakeVolume([](int i, int, int k) { return k < 16 ? 8.0 * i : 255.0; });
  etf_test::Scene scene(image, 0.5);
  const double covariance[3] = { 25.0, 0.0, 100.0 };
  const double cA[2] = { 60.0, 8.0 }, cB[2] = { 200.0, 8.0 };
  const double red[3] = { 1.0, 0.0, 0.0 }, green[3] = { 0.0, 1.0, 0.0 };
  scene.Functions->AddFunction(cA, covariance, 0.3, red);
  scene.Functions->AddFunction(cB, covariance, 0.3, green);
  scene.Mapper->BlockFunctionListsOn();
  const std::vector<float> before = scene.Render();
  const int* counts = scene.Mapper->GetBlockCounts();
  const int firstColumn = 0 + counts[0] * (1 + counts[1] * 0); // block (0, 1, 0)
  ETF_CHECK(scene.Mapper->GetBlockListWord(firstColumn, 0) == 1u); // A only
  const int pixel = etf_test::PixelAt(3.0, 15.5);                  // value 24
  ETF_CHECK(before[pixel + 1] < 0.01f);

  ETF_CHECK(scene.Mapper->GetRenderedEmptySpaceSkipping());
  const int uploads = scene.Mapper->GetNumberOfVolumeUploads();
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  const int blockUpdates = scene.Mapper->GetNumberOfBlockUpdates();
  scene.Functions->Translate(1, 24.0 - 200.0, 0.0);
  const std::vector<float> moved = scene.Render();
  ETF_CHECK(scene.Mapper->GetRenderedEmptySpaceSkipping());
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
  ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploads);
  ETF_CHECK(scene.Mapper->GetNumberOfBlockUpdates() == blockUpdates + 1);
  ETF_CHECK((scene.Mapper->GetBlockListWord(firstColumn, 0) & 2u) != 0);
  std::printf("edit: green at value 24 %.3f (was %.3f), last block update %.2g ms\n",
    moved[pixel + 1], before[pixel + 1], 1e3 * scene.Mapper->GetLastBlockUpdateSeconds());
  ETF_CHECK(moved[pixel + 1] > 0.1f);
  scene.Mapper->BlockFunctionListsOff();
  scene.Mapper->EmptySpaceSkippingOff();
  const std::vector<float> movedExact = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1);
  const double movedDifference = etf_test::MaxDifference(moved, movedExact);
  std::printf("edit: lists on vs skipping off after the move max %.5f\n", movedDifference);
  ETF_CHECK(movedDifference <= Tolerance);
}

// Lists off (the default): neither a render nor an ETF edit builds lists;
// turning them on builds them at the next render.
void ListsOnlyWhenOn()
{
  auto image = etf_test::MakeVolume(etf_test::TwoSpheres);
  etf_test::Scene scene(image, 0.5);
  scene.AddSphereFunctions();
  scene.Mapper->EmptySpaceSkippingOn();
  scene.Mapper->BlockFunctionListsOff();
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfActiveBlocks() > 0);
  ETF_CHECK(scene.Mapper->GetNumberOfBlockListEntries() == 0);
  const int blockUpdates = scene.Mapper->GetNumberOfBlockUpdates();
  scene.Functions->Translate(1, 2.0, 0.0);
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfBlockUpdates() == blockUpdates + 1);
  std::printf("lists off: %lld list entries after a render and an edit (0 expected)\n",
    static_cast<long long>(scene.Mapper->GetNumberOfBlockListEntries()));
  ETF_CHECK(scene.Mapper->GetNumberOfBlockListEntries() == 0);

  scene.Mapper->EmptySpaceSkippingOff();
  const std::vector<float> exact = scene.Render();
  scene.Mapper->EmptySpaceSkippingOn();
  scene.Mapper->BlockFunctionListsOn();
  const int updatesBeforeOn = scene.Mapper->GetNumberOfBlockUpdates();
  const std::vector<float> listed = scene.Render();
  const int active = scene.Mapper->GetNumberOfActiveBlocks();
  const vtkIdType entries = scene.Mapper->GetNumberOfBlockListEntries();
  const double difference = etf_test::MaxDifference(listed, exact);
  std::printf("lists turned on: %d block update(s), %lld list entries for %d active blocks, "
              "vs skipping off max %.5f\n",
    scene.Mapper->GetNumberOfBlockUpdates() - updatesBeforeOn, static_cast<long long>(entries),
    active, difference);
  ETF_CHECK(scene.Mapper->GetNumberOfBlockUpdates() == updatesBeforeOn + 1);
  ETF_CHECK(entries >= active && active > 0);
  ETF_CHECK(difference <= Tolerance);
  ETF_CHECK(etf_test::MaxAlpha(listed) > 0.5);
}

// A failed list upload: one error a render, nothing bound, nothing drawn.
void ListUploadFailure()
{
  auto small = etf_test::MakeVolume(etf_test::TwoSpheres);
  etf_test::Scene scene(small, 0.5);
  scene.AddSphereFunctions();
  scene.Mapper->BlockFunctionListsOn();
  scene.Render();
  int maximum = 0;
  vtkOpenGLRenderWindow::SafeDownCast(scene.Window)
    ->GetState()
    ->vtkglGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maximum);
  // nx blocks of 8 voxels along x, one along y and z: the extinction
  // texture (nx wide) fits, the list texture (2 nx wide) does not.
  const int nx = maximum / 2 + 1;
  if (maximum <= 0 || nx > 32768)
  {
    std::printf("list upload failure: GL_MAX_3D_TEXTURE_SIZE %d, not tested\n", maximum);
    return;
  }
  vtkNew<vtkImageData> wide;
  wide->SetDimensions(8 * nx + 1, 9, 9);
  wide->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* values = static_cast<unsigned char*>(wide->GetScalarPointer());
  // Value 0, far from both ETFs: every block leapable, so the shader skips
  // and reads the lists (where no block can be leapt it would not).
  std::fill(values, values + wide->GetNumberOfPoints(), static_cast<unsigned char>(0));
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Mapper->SetInputData(wide);
  vtkUniforms* uniforms = scene.Volume->GetShaderProperty()->GetFragmentCustomUniforms();
  int unit = -1;
  int renders = scene.Mapper->GetNumberOfRenders();
  for (int frame = 1; frame <= 2; ++frame)
  {
    scene.Render();
    std::printf("list upload failure (%d x 1 x 1 blocks, GL 3D limit %d), frame %d: %d "
                "error(s): %s",
      nx, maximum, frame, messages->GetErrors(), etf_test::MessageText(messages->GetLast()).c_str());
    ETF_CHECK(messages->GetErrors() == frame);
    ETF_CHECK(messages->LastContains("the block ETF lists ("));
    ETF_CHECK(!uniforms->GetUniformi("etf_blockMasks", unit));
    ETF_CHECK(scene.Mapper->GetNumberOfRenders() == renders);
  }
  scene.Mapper->SetInputData(small);
  const std::vector<float> again = scene.Render();
  ETF_CHECK(messages->GetErrors() == 2);
  ETF_CHECK(scene.Mapper->GetNumberOfRenders() == renders + 1);
  ETF_CHECK(uniforms->GetUniformi("etf_blockMasks", unit));
  ETF_CHECK(etf_test::MaxAlpha(again) > 0.5);
}

// The full Engine: lists on against skipping off, one oblique view.
void EngineScene(const std::string& dataDir)
{
  etf_test::EngineWithSuggestions engine;
  if (!engine.Load(dataDir))
  {
    ETF_CHECK(false);
    return;
  }
  vtkEllipsoidalGaussianTransferFunction* suggested = engine.Suggested;
  vtkImageData* image = engine.Image;

  // The narrow set: the suggestions with the first visible one given a
  // 1-bin standard deviation along the value axis and peak opacity 0.95.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> narrow;
  narrow->DeepCopy(suggested);
  double range[2];
  image->GetScalarRange(range);
  ETF_CHECK(etf_test::NarrowFirstVisible(narrow, range, false));

  etf_test::ObliqueView view(256, 0.5);
  vtkEllipsoidalGaussianVolumeMapper* mapper = view.Mapper;
  mapper->SetInputData(image);
  view.Frame();
  auto grab = [&]() { return view.Grab(); };
  for (vtkEllipsoidalGaussianTransferFunction* set : { suggested, narrow.Get() })
  {
    const char* name = set == suggested ? "default suggestions" : "narrow ETF";
    mapper->SetTransferFunction(set);
    mapper->EmptySpaceSkippingOff();
    mapper->BlockFunctionListsOff();
    const std::vector<float> exact = grab();
    mapper->EmptySpaceSkippingOn();
    const std::vector<float> skipped = grab();
    mapper->BlockFunctionListsOn();
    const std::vector<float> listed = grab();
    std::printf("Engine, %s: skipping without lists vs skipping off max %.5f\n",
      set == suggested ? "default suggestions" : "narrow ETF",
      etf_test::MaxDifference(skipped, exact));
    double squares = 0.0;
    for (size_t i = 0; i < exact.size(); ++i)
    {
      squares += (listed[i] - skipped[i]) * (listed[i] - skipped[i]);
    }
    const double difference = etf_test::MaxDifference(listed, skipped);
    const double fromExact = etf_test::MaxDifference(listed, exact);
    const int active = mapper->GetNumberOfActiveBlocks();
    std::printf("Engine, %s: %d ETFs drawn, %d active blocks, %lld list entries (of %lld), "
                "lists on vs off (skipping on) max %.5f RMSE %.6f; lists on vs skipping off "
                "max %.5f; alpha max %.3f\n",
      name, mapper->GetNumberOfRenderedFunctions(), active,
      static_cast<long long>(mapper->GetNumberOfBlockListEntries()),
      static_cast<long long>(active) * mapper->GetNumberOfRenderedFunctions(), difference,
      std::sqrt(squares / exact.size()), fromExact, etf_test::MaxAlpha(listed));
    ETF_CHECK(difference <= Tolerance);
    ETF_CHECK(etf_test::MaxAlpha(listed) > 0.05);
    // The lists drop something: fewer entries than the blocks with a
    // non-empty list times the drawn ETFs.
    const int* counts = mapper->GetBlockCounts();
    long long listedBlocks = 0;
    for (int block = 0; block < counts[0] * counts[1] * counts[2]; ++block)
    {
      listedBlocks += (mapper->GetBlockListWord(block, 0) | mapper->GetBlockListWord(block, 1)) ? 1 : 0;
    }
    std::printf("Engine, %s: %lld blocks with a non-empty list\n", name, listedBlocks);
    ETF_CHECK(mapper->GetNumberOfBlockListEntries() < listedBlocks * mapper->GetNumberOfRenderedFunctions());
    // The dropped ETFs' bound at every voxel feature of every block.
    const double budget = vtkEllipsoidalGaussianVolumeMapper::GetSkippingOpticalDepthBound() /
      (counts[0] + counts[1] + counts[2]);
    double worst = 0.0;
    long long droppedTotal = 0;
    for (int block = 0; block < counts[0] * counts[1] * counts[2]; ++block)
    {
      int dropped = 0;
      worst = std::max(worst, WorstDroppedDepth(image, mapper, set, block, 1.0, dropped));
      if (mapper->GetBlockListWord(block, 0) | mapper->GetBlockListWord(block, 1))
      {
        droppedTotal += dropped; // active blocks only: an inactive one drops every ETF
      }
    }
    std::printf("Engine, %s: %lld dropped entries, worst dropped depth at a voxel %.3g <= "
                "budget %.3g\n",
      name, droppedTotal, worst, budget);
    ETF_CHECK(droppedTotal > 0);
    ETF_CHECK(worst <= budget);
    ETF_CHECK(worst > 1e-3 * budget); // the check is not vacuous: the lists use the budget
    // Leaps and lists share one per-ray budget: the image with both is
    // within the bound of the one without any skipping.
    ETF_CHECK(fromExact <= Tolerance);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  SyntheticScene();
  RampEdit();
  ListsOnlyWhenOn();
  ListUploadFailure();
  EngineScene(etf_test::Argument(argc, argv, "-D", "Data"));
  return ETF_TEST_RESULT();
}
