// vtkPETFFeatureHistogram's owned extents and vtkPGMMHistogramFilter without
// MPI:
// - ComputeOwnedExtent of ghosted pieces: ghost planes out, the shared plane
//   to the upper piece (the lower one drops its upper plane), the whole
//   extent's last plane kept;
// - the pieces of a volume split along y (with a ghost layer each), binned
//   over their owned extents with the same bins, add up to the histogram of
//   the whole volume bit for bit (counts), every voxel counted once;
// - vtkPGMMHistogramFilter on one process (vtkDummyController) is
//   vtkGMMHistogramFilter: the same ETF set, settings forwarded to its
//   internal parallel histogram;
// - vtkPETFFeatureHistogram on one process bins the user's OwnedExtent as
//   vtkETFFeatureHistogram does and writes no setting while executing (same
//   MTime before and after; a second Update does not execute).
// The multi-process runs: Testing/MPI (mpiexec -n 2, -n 3) and the ParaView
// plugin's MPI tests.
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkDummyController.h"
#include "vtkETFFeatureHistogram.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPETFFeatureHistogram.h"
#include "vtkPGMMHistogramFilter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "etfTestCheck.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
const int Whole[6] = { 0, 15, 0, 23, 0, 11 };

double Field(int i, int j, int k)
{
  // Smooth, with structure in value and gradient (two blobs and a ramp).
  const double a = std::exp(-((i - 5.0) * (i - 5.0) + (j - 8.0) * (j - 8.0) + (k - 4.0) * (k - 4.0)) / 18.0);
  const double b = std::exp(-((i - 11.0) * (i - 11.0) + (j - 17.0) * (j - 17.0) + (k - 7.0) * (k - 7.0)) / 10.0);
  return 100.0 * a + 60.0 * b + 0.5 * j;
}

// The points of extent of the whole volume; with ghost flags outside owned.
vtkSmartPointer<vtkImageData> Piece(const int extent[6], const int nonGhost[6])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  vtkNew<vtkDoubleArray> values;
  values->SetName("density");
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        values->InsertNextValue(Field(i, j, k));
        const bool inside = i >= nonGhost[0] && i <= nonGhost[1] && j >= nonGhost[2] && j <= nonGhost[3] &&
          k >= nonGhost[4] && k <= nonGhost[5];
        ghosts->InsertNextValue(inside ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  image->GetPointData()->AddArray(ghosts);
  return image;
}

bool SameExtent(const int a[6], const int b[6])
{
  for (int i = 0; i < 6; ++i)
  {
    if (a[i] != b[i])
    {
      return false;
    }
  }
  return true;
}

void TestOwnedExtents()
{
  // Lower piece: non-ghost y 0..12 (the reader's piece), ghost plane y = 13.
  const int lowerExtent[6] = { 0, 15, 0, 13, 0, 11 }, lowerPiece[6] = { 0, 15, 0, 12, 0, 11 };
  // Upper piece: non-ghost y 12..23 (shares plane 12), ghost plane y = 11.
  const int upperExtent[6] = { 0, 15, 11, 23, 0, 11 }, upperPiece[6] = { 0, 15, 12, 23, 0, 11 };
  int owned[6];
  vtkPETFFeatureHistogram::ComputeOwnedExtent(Piece(lowerExtent, lowerPiece), Whole, owned);
  const int lowerOwned[6] = { 0, 15, 0, 11, 0, 11 };
  ETF_CHECK(SameExtent(owned, lowerOwned)); // the shared plane 12 is the upper piece's
  vtkPETFFeatureHistogram::ComputeOwnedExtent(Piece(upperExtent, upperPiece), Whole, owned);
  const int upperOwned[6] = { 0, 15, 12, 23, 0, 11 };
  ETF_CHECK(SameExtent(owned, upperOwned)); // keeps the whole extent's last plane
  // No ghost array: the whole extent of the piece, less a shared upper plane.
  auto plain = Piece(lowerPiece, lowerPiece);
  plain->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  vtkPETFFeatureHistogram::ComputeOwnedExtent(plain, Whole, owned);
  ETF_CHECK(SameExtent(owned, lowerOwned));
}

vtkSmartPointer<vtkDoubleArray> Counts(vtkImageData* input, const int* owned)
{
  vtkNew<vtkETFFeatureHistogram> h;
  h->SetInputData(input);
  h->SetNumberOfBins(32, 32);
  h->SetRange(0, 0.0, 130.0);
  h->SetRange(1, 0.0, 40.0);
  if (owned)
  {
    h->SetOwnedExtent(const_cast<int*>(owned));
    h->UseOwnedExtentOn();
  }
  h->Update();
  return vtkSmartPointer<vtkDoubleArray>(
    vtkDoubleArray::SafeDownCast(h->GetOutput()->GetPointData()->GetArray("Count")));
}

void TestPiecesAddUp()
{
  auto whole = Piece(Whole, Whole);
  auto reference = Counts(whole, nullptr);
  ETF_CHECK(reference && reference->GetNumberOfTuples() == 32 * 32);
  // Three pieces along y as an extent translator splits them: 0..8, 8..16, 16..23.
  const int splits[4] = { 0, 8, 16, 23 };
  std::vector<double> sum(32 * 32, 0.0);
  double total = 0.0;
  for (int p = 0; p < 3; ++p)
  {
    const int piece[6] = { 0, 15, splits[p], splits[p + 1], 0, 11 };
    const int ghosted[6] = { 0, 15, std::max(splits[p] - 1, Whole[2]), std::min(splits[p + 1] + 1, Whole[3]), 0, 11 };
    auto image = Piece(ghosted, piece);
    int owned[6];
    vtkPETFFeatureHistogram::ComputeOwnedExtent(image, Whole, owned);
    auto counts = Counts(image, owned);
    for (vtkIdType b = 0; b < counts->GetNumberOfTuples(); ++b)
    {
      sum[b] += counts->GetValue(b);
      total += counts->GetValue(b);
    }
  }
  bool same = true;
  double wholeTotal = 0.0;
  for (vtkIdType b = 0; b < reference->GetNumberOfTuples(); ++b)
  {
    same = same && sum[b] == reference->GetValue(b);
    wholeTotal += reference->GetValue(b);
  }
  ETF_CHECK(same);
  ETF_CHECK(total == 16.0 * 24.0 * 12.0);
  ETF_CHECK(wholeTotal == total);
}

void TestOneProcessIsSerial()
{
  auto whole = Piece(Whole, Whole);
  whole->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkDummyController> controller;
  vtkNew<vtkPGMMHistogramFilter> parallel;
  parallel->SetController(controller);
  vtkNew<vtkGMMHistogramFilter> serial;
  for (vtkGMMHistogramFilter* f : { static_cast<vtkGMMHistogramFilter*>(parallel), serial.Get() })
  {
    f->SetInputData(whole);
    f->SetNumberOfBins(48, 40);
    f->SetMaximumNumberOfComponents(3);
    f->SetComponentCountCriterionToFixed();
    f->Update();
  }
  vtkEllipsoidalGaussianTransferFunction* a = parallel->GetTransferFunction();
  vtkEllipsoidalGaussianTransferFunction* b = serial->GetTransferFunction();
  ETF_CHECK(parallel->GetNumberOfBins()[0] == 48 && parallel->GetNumberOfBins()[1] == 40);
  ETF_CHECK(a->GetNumberOfFunctions() == 3 && b->GetNumberOfFunctions() == 3);
  bool same = a->GetNumberOfFunctions() == b->GetNumberOfFunctions();
  for (int i = 0; same && i < a->GetNumberOfFunctions(); ++i)
  {
    for (int c = 0; c < 2; ++c)
    {
      same = same && a->GetCenter(i)[c] == b->GetCenter(i)[c];
    }
    for (int c = 0; c < 3; ++c)
    {
      same = same && a->GetCovariance(i)[c] == b->GetCovariance(i)[c];
    }
  }
  ETF_CHECK(same);
}
// One process: the user's OwnedExtent is used as given, and an execution
// writes no setting (the filter's MTime is the same before and after, so a
// second Update does not execute again).
void TestSettingsUntouched()
{
  auto whole = Piece(Whole, Whole);
  whole->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  const int owned[6] = { 2, 12, 3, 20, 1, 9 };
  vtkNew<vtkDummyController> controller;
  vtkNew<vtkPETFFeatureHistogram> parallel;
  parallel->SetController(controller);
  vtkNew<vtkETFFeatureHistogram> serial;
  for (vtkETFFeatureHistogram* h : { static_cast<vtkETFFeatureHistogram*>(parallel), serial.Get() })
  {
    h->SetInputData(whole);
    h->SetNumberOfBins(32, 24);
    h->SetOwnedExtent(const_cast<int*>(owned));
    h->UseOwnedExtentOn();
  }
  const vtkMTimeType before = parallel->GetMTime();
  parallel->Update();
  serial->Update();
  ETF_CHECK(parallel->GetMTime() == before && parallel->GetUseOwnedExtent());
  ETF_CHECK(SameExtent(parallel->GetOwnedExtent(), owned));
  vtkDataArray* a = parallel->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = serial->GetOutput()->GetPointData()->GetScalars();
  bool same = a && b && a->GetNumberOfTuples() == b->GetNumberOfTuples();
  double total = 0.0;
  for (vtkIdType t = 0; same && t < a->GetNumberOfTuples(); ++t)
  {
    same = a->GetComponent(t, 0) == b->GetComponent(t, 0);
    total += a->GetComponent(t, 0);
  }
  ETF_CHECK(same && total == 11.0 * 18.0 * 9.0);
  const vtkMTimeType generated = parallel->GetOutput()->GetUpdateTime();
  parallel->Update();
  ETF_CHECK(parallel->GetOutput()->GetUpdateTime() == generated);
}
} // namespace

int TestPETFFeatureHistogram(int, char*[])
{
  TestOwnedExtents();
  TestPiecesAddUp();
  TestOneProcessIsSerial();
  TestSettingsUntouched();
  return ETF_TEST_RESULT();
}

int main(int argc, char* argv[])
{
  return TestPETFFeatureHistogram(argc, argv);
}
