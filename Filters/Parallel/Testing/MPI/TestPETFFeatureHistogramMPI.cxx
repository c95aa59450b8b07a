// vtkPETFFeatureHistogram and vtkPGMMHistogramFilter under MPI (mpiexec -n 2
// and -n 3, vtkMPIController), each rank against the serial filters run on
// the whole volume on the same rank:
// - a plain VTK pipeline (an image source that produces sub-extents ->
//   vtkPGMMHistogramFilter, Update() on every rank) for three volumes whose
//   longest axis is x, y, z: each rank reads its own piece (split along that
//   axis only), the owned extents tile the volume (their points add up to the
//   volume's), the histogram counts are the serial ones bit for bit on every
//   rank, and the fitted ETF set equals the serial one within 1e-9 relative
//   (the ParaView MPI tests' tolerance: the centroids are sums added in
//   another order);
// - the same image given whole to every rank (SetInputData: the producer
//   ignores the piece request): counts still serial, not N-fold;
// - the same, with a vtkGhostType array that only blanks points
//   (HIDDENPOINT): still recognised as replicated, counts serial;
// - pieces made by hand with vtkGhostType layers and the last rank empty:
//   every rank, the empty one too, gets the serial counts (automatic and user
//   ranges) and, through vtkPGMMHistogramFilter, the serial ETF set;
// - an error on one rank (its piece lacks the feature array, or its ghost
//   array has the wrong type) is an error on every rank, with empty outputs,
//   no hang (SIGALRM aborts a hung run after 100 s; ctest's TIMEOUT too), for
//   the histogram and for the mixture filter; after the bad piece is fixed,
//   the next Update on every rank gives the serial result again (the mixture
//   filter: the serial ETF set);
// - a setting that decides the collective calls or the bins (NumberOfBins,
//   UseOwnedExtent, AutomaticRange) differs on one rank: one error naming it
//   on every rank, empty outputs, no hang; fixed, the next Update is serial;
// - one rank's mixture filter executes without input: every rank fails, no
//   hang; with the input back, the next Update fits the serial set.
#include "vtkCommunicator.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkETFFeatureHistogram.h"
#include "vtkETFFeatureSpace.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPETFFeatureHistogram.h"
#include "vtkPGMMHistogramFilter.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include "etfMessageObserver.h"
#include "etfTestCheck.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>
#include <vector>

namespace
{
vtkMultiProcessController* Controller = nullptr;
int Rank = 0, Ranks = 1;

void Hung(int)
{
  const char text[] = "FAILED: TestPETFFeatureHistogramMPI hung (no answer in 100 s): a rank waits in a collective\n";
  (void)!write(2, text, sizeof(text) - 1);
  _exit(3);
}

// The counts of a histogram output (empty when there is none).
std::vector<double> Counts(vtkImageData* histogram)
{
  std::vector<double> counts;
  vtkDataArray* array = histogram ? histogram->GetPointData()->GetArray("Count") : nullptr;
  for (vtkIdType t = 0; array && t < array->GetNumberOfTuples(); ++t)
  {
    counts.push_back(array->GetComponent(t, 0));
  }
  return counts;
}

double Total(const std::vector<double>& counts)
{
  double total = 0.0;
  for (double c : counts)
  {
    total += c;
  }
  return total;
}

bool Near(double a, double b, double relative)
{
  return std::abs(a - b) <= relative * std::max({ std::abs(a), std::abs(b), 1e-300 });
}

// Every number of two ETF sets within relative tolerance (same count).
bool SameSet(vtkEllipsoidalGaussianTransferFunction* a, vtkEllipsoidalGaussianTransferFunction* b, double relative)
{
  if (a->GetNumberOfFunctions() != b->GetNumberOfFunctions() || a->GetNumberOfFunctions() == 0)
  {
    return false;
  }
  for (int i = 0; i < a->GetNumberOfFunctions(); ++i)
  {
    bool same = Near(a->GetPeakOpacity(i), b->GetPeakOpacity(i), relative);
    for (int c = 0; c < 2; ++c)
    {
      same = same && Near(a->GetCenter(i)[c], b->GetCenter(i)[c], relative);
    }
    for (int c = 0; c < 3; ++c)
    {
      same = same && Near(a->GetCovariance(i)[c], b->GetCovariance(i)[c], relative);
    }
    if (!same)
    {
      return false;
    }
  }
  return true;
}

// Whether every rank's condition holds (the checks are made on every rank,
// the result reported by all).
bool OnEveryRank(bool local)
{
  int mine = local ? 1 : 0, all = 0;
  Controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

void ConfigureFit(vtkGMMHistogramFilter* f)
{
  f->SetNumberOfBins(64, 48);
  f->SetMaximumNumberOfComponents(4);
  f->SetComponentCountCriterionToFixed();
}

// A plain VTK pipeline: source -> vtkPGMMHistogramFilter, Update() on every
// rank; splitAxis is the longest axis of the whole extent.
void TestPipeline(const int whole[6], int splitAxis)
{
  vtkNew<vtkRTAnalyticSource> serialSource;
  serialSource->SetWholeExtent(whole[0], whole[1], whole[2], whole[3], whole[4], whole[5]);
  vtkNew<vtkGMMHistogramFilter> serial;
  serial->SetInputConnection(serialSource->GetOutputPort());
  ConfigureFit(serial);
  serial->Update();

  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(whole[0], whole[1], whole[2], whole[3], whole[4], whole[5]);
  vtkNew<vtkPGMMHistogramFilter> parallel;
  parallel->SetInputConnection(source->GetOutputPort());
  ConfigureFit(parallel);
  parallel->Update();

  // The piece this rank read: smaller than the whole along splitAxis only.
  vtkImageData* piece = source->GetOutput();
  int owned[6];
  vtkPETFFeatureHistogram::ComputeOwnedExtent(piece, whole, owned);
  bool splitAsExpected = piece->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) != nullptr;
  for (int a = 0; a < 3; ++a)
  {
    const bool full = owned[2 * a] == whole[2 * a] && owned[2 * a + 1] == whole[2 * a + 1];
    splitAsExpected = splitAsExpected && (a == splitAxis ? !full : full);
  }
  vtkTypeInt64 ownedPoints = 1, allOwned = 0;
  for (int a = 0; a < 3; ++a)
  {
    ownedPoints *= std::max(owned[2 * a + 1] - owned[2 * a] + 1, 0);
  }
  Controller->AllReduce(&ownedPoints, &allOwned, 1, vtkCommunicator::SUM_OP);
  const vtkTypeInt64 wholePoints = static_cast<vtkTypeInt64>(whole[1] - whole[0] + 1) * (whole[3] - whole[2] + 1) * (whole[5] - whole[4] + 1);

  const std::vector<double> reference = Counts(vtkImageData::SafeDownCast(serial->GetOutputDataObject(0)));
  const std::vector<double> counts = Counts(vtkImageData::SafeDownCast(parallel->GetOutputDataObject(0)));
  const bool sameCounts = !reference.empty() && counts == reference && Total(counts) == static_cast<double>(wholePoints);
  const bool sameFit = SameSet(parallel->GetTransferFunction(), serial->GetTransferFunction(), 1e-9);
  const bool smallerPiece = piece->GetNumberOfPoints() < wholePoints;
  std::cout << "rank " << Rank << " axis " << splitAxis << ": piece " << piece->GetNumberOfPoints() << " points, owned ["
            << owned[0] << "," << owned[1] << "]x[" << owned[2] << "," << owned[3] << "]x[" << owned[4] << ","
            << owned[5] << "], counts " << (sameCounts ? "serial" : "DIFFER") << ", fit " << (sameFit ? "serial" : "DIFFERS")
            << " (" << parallel->GetTransferFunction()->GetNumberOfFunctions() << " ETFs)\n";
  etf_test::Check(OnEveryRank(smallerPiece), "each rank reads a piece, not the whole volume");
  etf_test::Check(OnEveryRank(splitAsExpected), "the pieces are split along the longest axis only", splitAxis);
  etf_test::Check(allOwned == wholePoints, "the owned extents tile the volume", static_cast<double>(allOwned), static_cast<double>(wholePoints));
  etf_test::Check(OnEveryRank(sameCounts), "pipeline counts equal serial bit for bit on every rank");
  etf_test::Check(OnEveryRank(sameFit), "pipeline ETF set equals serial within 1e-9 on every rank");
}

// The points of extent with a "density" array; points outside nonGhost flagged DUPLICATEPOINT.
vtkSmartPointer<vtkImageData> Volume(const int extent[6], const int nonGhost[6], bool ghostArray)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  image->SetSpacing(1.0, 0.5, 2.0);
  vtkNew<vtkFloatArray> values;
  values->SetName("density");
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        const double a = std::exp(-((i - 6.0) * (i - 6.0) + (j - 9.0) * (j - 9.0) + (k - 5.0) * (k - 5.0)) / 20.0);
        const double b = std::exp(-((i - 14.0) * (i - 14.0) + (j - 4.0) * (j - 4.0) + (k - 9.0) * (k - 9.0)) / 8.0);
        values->InsertNextValue(static_cast<float>(100.0 * a + 50.0 * b + 0.3 * (i + j + k)));
        const bool inside = i >= nonGhost[0] && i <= nonGhost[1] && j >= nonGhost[2] && j <= nonGhost[3] &&
          k >= nonGhost[4] && k <= nonGhost[5];
        ghosts->InsertNextValue(inside ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  if (ghostArray)
  {
    image->GetPointData()->AddArray(ghosts);
  }
  return image;
}

const int Whole[6] = { 0, 19, 0, 15, 0, 13 };

// This rank's hand-made piece: the ranks but the last split x; the last is empty.
vtkSmartPointer<vtkImageData> HandPiece()
{
  const int holders = Ranks - 1;
  if (Rank == holders)
  {
    auto empty = vtkSmartPointer<vtkImageData>::New();
    empty->SetExtent(0, -1, 0, -1, 0, -1);
    empty->SetSpacing(1.0, 0.5, 2.0); // as a reader gives an empty piece: the volume's geometry
    return empty;
  }
  const int cells = Whole[1] - Whole[0];
  int piece[6] = { Whole[0] + cells * Rank / holders, Whole[0] + cells * (Rank + 1) / holders, Whole[2], Whole[3], Whole[4], Whole[5] };
  int ghosted[6];
  std::copy(piece, piece + 6, ghosted);
  ghosted[0] = std::max(piece[0] - 1, Whole[0]);
  ghosted[1] = std::min(piece[1] + 1, Whole[1]);
  return Volume(ghosted, piece, true);
}

// fit reads piece through producer, which tells the whole extent (with
// SetInputData the filter would take the piece's own extent for the
// volume's), array "density", the fit settings of ConfigureFit.
void FitHandPiece(vtkTrivialProducer* producer, vtkImageData* piece, vtkGMMHistogramFilter* fit)
{
  producer->SetOutput(piece);
  producer->SetWholeExtent(const_cast<int*>(Whole));
  fit->SetFeatureArray(0, "density", 0);
  fit->SetInputConnection(producer->GetOutputPort());
  ConfigureFit(fit);
}

std::vector<double> SerialCounts(bool fixedRange)
{
  vtkNew<vtkETFFeatureHistogram> serial;
  serial->SetInputData(Volume(Whole, Whole, false));
  serial->SetNumberOfBins(40, 30);
  if (fixedRange)
  {
    serial->SetRange(0, 0.0, 120.0);
  }
  serial->Update();
  return Counts(serial->GetOutput());
}

void TestReplicatedInput()
{
  vtkNew<vtkPETFFeatureHistogram> parallel;
  parallel->SetInputData(Volume(Whole, Whole, false)); // the whole volume on every rank
  parallel->SetNumberOfBins(40, 30);
  parallel->Update();
  const std::vector<double> counts = Counts(parallel->GetOutput());
  etf_test::Check(OnEveryRank(!counts.empty() && counts == SerialCounts(false)),
    "the whole volume on every rank: counts equal serial (not N-fold) on every rank");
}

// The whole volume on every rank with a vtkGhostType array that only blanks
// points (HIDDENPOINT, no DUPLICATEPOINT ghost layer): still the whole volume
// on every rank, binned once, the hidden points left out as in serial.
void TestReplicatedBlankedInput()
{
  vtkSmartPointer<vtkImageData> volume = Volume(Whole, Whole, false);
  vtkNew<vtkUnsignedCharArray> blanking;
  blanking->SetName(vtkDataSetAttributes::GhostArrayName());
  blanking->SetNumberOfTuples(volume->GetNumberOfPoints());
  vtkIdType hidden = 0;
  for (vtkIdType p = 0; p < volume->GetNumberOfPoints(); ++p)
  {
    const bool hide = p % 7 == 3;
    blanking->SetValue(p, hide ? vtkDataSetAttributes::HIDDENPOINT : 0);
    hidden += hide ? 1 : 0;
  }
  volume->GetPointData()->AddArray(blanking);
  vtkNew<vtkETFFeatureHistogram> serial;
  serial->SetInputData(volume);
  serial->SetNumberOfBins(40, 30);
  serial->Update();
  vtkNew<vtkPETFFeatureHistogram> parallel;
  parallel->SetInputData(volume);
  parallel->SetNumberOfBins(40, 30);
  parallel->Update();
  const std::vector<double> reference = Counts(serial->GetOutput());
  const std::vector<double> counts = Counts(parallel->GetOutput());
  etf_test::Check(Total(reference) == static_cast<double>(volume->GetNumberOfPoints() - hidden),
    "serial: the HIDDENPOINT points are left out", Total(reference), static_cast<double>(volume->GetNumberOfPoints() - hidden));
  etf_test::Check(OnEveryRank(!counts.empty() && counts == reference),
    "the whole volume with HIDDENPOINT blanking on every rank: counts equal serial (not N-fold) on every rank",
    Total(counts), Total(reference));
}

void TestHandPieces()
{
  for (bool fixedRange : { false, true })
  {
    vtkNew<vtkPETFFeatureHistogram> parallel;
    parallel->SetInputData(HandPiece());
    parallel->SetGlobalExtent(const_cast<int*>(Whole));
    parallel->SetNumberOfBins(40, 30);
    if (fixedRange)
    {
      parallel->SetRange(0, 0.0, 120.0);
    }
    parallel->Update();
    const std::vector<double> counts = Counts(parallel->GetOutput());
    etf_test::Check(OnEveryRank(!counts.empty() && counts == SerialCounts(fixedRange)),
      fixedRange ? "hand pieces, last rank empty, user range: serial counts on every rank"
                 : "hand pieces, last rank empty, automatic ranges: serial counts on every rank");
  }
}

// The mixture filter on the hand pieces (whole extent told by the producer):
// every rank, the empty one too, fits the serial set.
void TestHandPiecesFit()
{
  vtkNew<vtkGMMHistogramFilter> serial;
  serial->SetInputData(Volume(Whole, Whole, false));
  ConfigureFit(serial);
  serial->Update();
  vtkNew<vtkTrivialProducer> producer;
  vtkNew<vtkPGMMHistogramFilter> parallel;
  FitHandPiece(producer, HandPiece(), parallel);
  parallel->Update();
  const std::vector<double> counts = Counts(vtkImageData::SafeDownCast(parallel->GetOutputDataObject(0)));
  etf_test::Check(OnEveryRank(!counts.empty() && counts == Counts(vtkImageData::SafeDownCast(serial->GetOutputDataObject(0))) &&
                    SameSet(parallel->GetTransferFunction(), serial->GetTransferFunction(), 1e-9)),
    "the mixture filter on hand pieces, last rank empty: serial counts and ETF set on every rank");
}

// One rank's piece is bad: every rank reports an error and has empty outputs.
void TestErrorOnOneRank()
{
  const int bad = Ranks > 2 ? 1 : 0; // a rank that holds points
  for (int kind = 0; kind < 2; ++kind)
  {
    vtkSmartPointer<vtkImageData> piece = HandPiece();
    if (Rank == bad && kind == 0)
    {
      piece->GetPointData()->GetScalars()->SetName("other"); // no "density" here
    }
    if (Rank == bad && kind == 1)
    {
      vtkNew<vtkFloatArray> wrong;
      wrong->SetName(vtkDataSetAttributes::GhostArrayName());
      wrong->SetNumberOfTuples(piece->GetNumberOfPoints());
      wrong->Fill(0.0f);
      piece->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
      piece->GetPointData()->AddArray(wrong);
    }
    vtkNew<vtkPETFFeatureHistogram> parallel;
    parallel->GetFeatureSpace()->SetArrayName(0, "density");
    parallel->SetInputData(piece);
    parallel->SetGlobalExtent(const_cast<int*>(Whole));
    parallel->SetNumberOfBins(40, 30);
    vtkNew<etf_test::MessageObserver> messages, executive;
    messages->Observe(parallel);
    executive->Observe(parallel->GetExecutive());
    parallel->Update();
    const bool failed = messages->GetErrors() == 1 && executive->GetErrors() == 1 && parallel->GetOutput()->GetNumberOfPoints() == 0 &&
      parallel->GetSamplesOutput()->GetNumberOfRows() == 0;
    const bool told = Rank == bad ? messages->LastContains(kind == 0 ? "density" : "vtkGhostType")
                                  : messages->LastContains("another piece");
    std::cout << "rank " << Rank << " error case " << kind << ": " << messages->GetErrors() << " error(s), last: "
              << messages->GetLast().substr(messages->GetLast().find("): ") == std::string::npos ? 0 : messages->GetLast().find("): ") + 3);
    etf_test::Check(OnEveryRank(failed), "an error on one rank: one error and empty outputs on every rank", kind);
    etf_test::Check(OnEveryRank(told), "the bad rank names its problem, the others say another piece failed", kind);

    // The bad piece fixed: the next Update executes on every rank and is serial.
    if (Rank == bad)
    {
      parallel->SetInputData(HandPiece());
    }
    messages->Reset();
    parallel->Update();
    const std::vector<double> counts = Counts(parallel->GetOutput());
    etf_test::Check(OnEveryRank(messages->GetErrors() == 0 && !counts.empty() && counts == SerialCounts(false)),
      "after the fix, the next Update gives serial counts on every rank", kind);
  }

  // The mixture filter: the histogram's error on one rank fails the fit on
  // every rank, and after the fix the next Update fits the serial set on
  // every rank (the failed histogram and fit re-execute everywhere).
  vtkSmartPointer<vtkImageData> piece = HandPiece();
  if (Rank == bad)
  {
    piece->GetPointData()->GetScalars()->SetName("other");
  }
  vtkNew<vtkTrivialProducer> producer;
  vtkNew<vtkPGMMHistogramFilter> fit;
  FitHandPiece(producer, piece, fit);
  vtkNew<etf_test::MessageObserver> messages, executive;
  messages->Observe(fit);
  executive->Observe(fit->GetExecutive());
  fit->Update();
  etf_test::Check(OnEveryRank(messages->GetErrors() >= 1 && executive->GetErrors() == 1 &&
                    fit->GetTransferFunction()->GetNumberOfFunctions() == 0),
    "the mixture filter: an error on one rank is an error on every rank");
  if (Rank == bad)
  {
    producer->SetOutput(HandPiece());
  }
  messages->Reset();
  executive->Reset();
  fit->Update();
  vtkNew<vtkGMMHistogramFilter> serial;
  serial->SetInputData(Volume(Whole, Whole, false));
  ConfigureFit(serial);
  serial->Update();
  etf_test::Check(OnEveryRank(messages->GetErrors() == 0 && executive->GetErrors() == 0 &&
                    SameSet(fit->GetTransferFunction(), serial->GetTransferFunction(), 1e-9)),
    "the mixture filter: after the fix, the next Update fits the serial set on every rank");
}

// vtkPGMMHistogramFilter whose RequestData runs as the executive would call
// it, but with no input data object (the filter's "No input image" path,
// which a pipeline reaches only through a broken producer).
class NoInputFit : public vtkPGMMHistogramFilter
{
public:
  static NoInputFit* New();
  vtkTypeMacro(NoInputFit, vtkPGMMHistogramFilter);
  int ExecuteWithoutInput()
  {
    this->UpdateDataObject(); // the output data objects exist
    vtkNew<vtkInformation> request;
    vtkNew<vtkInformationVector> data, model;
    data->SetNumberOfInformationObjects(1); // a connection without a data object
    vtkInformationVector* inputs[2] = { data, model };
    return this->RequestData(request, inputs, this->GetExecutive()->GetOutputInformation());
  }
};
vtkStandardNewMacro(NoInputFit);

// One rank's mixture filter executes without input: it takes part in the
// histogram's agreement as a failed piece, so every rank fails (no hang);
// with its input back, the next Update fits the serial set on every rank.
void TestNoInputOnOneRank()
{
  const int missing = Ranks > 2 ? 1 : 0;
  vtkNew<vtkTrivialProducer> producer;
  vtkNew<NoInputFit> fit;
  FitHandPiece(producer, HandPiece(), fit);
  vtkNew<etf_test::MessageObserver> messages, executive;
  messages->Observe(fit);
  executive->Observe(fit->GetExecutive());
  int result = 0;
  if (Rank == missing)
  {
    result = fit->ExecuteWithoutInput();
  }
  else
  {
    fit->Update();
    result = fit->GetTransferFunction()->GetNumberOfFunctions() > 0 ? 1 : 0;
  }
  const bool told = Rank == missing ? messages->LastContains("No input image") : messages->LastContains("another piece");
  std::cout << "rank " << Rank << " without input on rank " << missing << ": " << messages->GetErrors()
            << " error(s), last: "
            << messages->GetLast().substr(messages->GetLast().find("): ") == std::string::npos ? 0 : messages->GetLast().find("): ") + 3);
  etf_test::Check(OnEveryRank(result == 0 && messages->GetErrors() >= 1 && fit->GetTransferFunction()->GetNumberOfFunctions() == 0),
    "a rank without input: the mixture filter fails on every rank");
  etf_test::Check(OnEveryRank(told), "the rank without input says so, the others that another piece failed");

  messages->Reset();
  fit->Update(); // the others re-execute (they failed), the rank without input executes for the first time
  vtkNew<vtkGMMHistogramFilter> serial;
  serial->SetInputData(Volume(Whole, Whole, false));
  ConfigureFit(serial);
  serial->Update();
  etf_test::Check(OnEveryRank(messages->GetErrors() == 0 && SameSet(fit->GetTransferFunction(), serial->GetTransferFunction(), 1e-9)),
    "with the input back, the next Update fits the serial set on every rank");
}

// A setting that decides the collective calls or the bins differs on one
// rank: one clear error on every rank naming it, empty outputs, no hang;
// after the setting is fixed the next Update gives the serial counts.
void TestSettingsDiffer()
{
  const int odd = Ranks > 2 ? 1 : 0; // a rank that holds points
  const char* names[3] = { "NumberOfBins[0]", "UseOwnedExtent", "AutomaticRange[0]" };
  for (int kind = 0; kind < 3; ++kind)
  {
    vtkSmartPointer<vtkImageData> piece = HandPiece();
    vtkNew<vtkPETFFeatureHistogram> parallel;
    parallel->SetInputData(piece);
    parallel->SetGlobalExtent(const_cast<int*>(Whole));
    parallel->SetNumberOfBins(40, 30);
    if (Rank == odd && kind == 0)
    {
      parallel->SetNumberOfBins(41, 30);
    }
    if (Rank == odd && kind == 1)
    {
      int owned[6];
      vtkPETFFeatureHistogram::ComputeOwnedExtent(piece, Whole, owned);
      parallel->SetOwnedExtent(owned); // its own points: right alone, but the others make another collective call
      parallel->UseOwnedExtentOn();
    }
    if (Rank == odd && kind == 2)
    {
      parallel->SetRange(0, 0.0, 120.0);
    }
    vtkNew<etf_test::MessageObserver> messages, executive;
    messages->Observe(parallel);
    executive->Observe(parallel->GetExecutive());
    parallel->Update();
    const bool failed = messages->GetErrors() == 1 && executive->GetErrors() == 1 &&
      parallel->GetOutput()->GetNumberOfPoints() == 0 && parallel->GetSamplesOutput()->GetNumberOfRows() == 0;
    const bool told = messages->LastContains("settings differ") && messages->LastContains(names[kind]);
    std::cout << "rank " << Rank << " settings case " << kind << ": " << messages->GetErrors() << " error(s), last: "
              << messages->GetLast().substr(messages->GetLast().find("): ") == std::string::npos ? 0 : messages->GetLast().find("): ") + 3);
    etf_test::Check(OnEveryRank(failed), "a setting differs on one rank: one error and empty outputs on every rank", kind);
    etf_test::Check(OnEveryRank(told), "every rank's error says which setting differs", kind);

    if (Rank == odd)
    {
      parallel->SetNumberOfBins(40, 30);
      parallel->UseOwnedExtentOff();
      parallel->SetAutomaticRange(0, true);
    }
    messages->Reset();
    parallel->Update();
    const std::vector<double> counts = Counts(parallel->GetOutput());
    etf_test::Check(OnEveryRank(messages->GetErrors() == 0 && !counts.empty() && counts == SerialCounts(false)),
      "after the setting is fixed, the next Update gives serial counts on every rank", kind);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  Controller = controller;
  Rank = controller->GetLocalProcessId();
  Ranks = controller->GetNumberOfProcesses();
  std::signal(SIGALRM, Hung);
  alarm(100);
  if (Ranks < 2)
  {
    std::cout << "TestPETFFeatureHistogramMPI needs 2 or more ranks (mpiexec -n 2); skipped.\n";
    controller->Finalize();
    return 125;
  }
  const int alongX[6] = { 0, 39, 0, 19, 0, 15 }, alongY[6] = { 0, 15, 0, 39, 0, 19 }, alongZ[6] = { 0, 19, 0, 15, 0, 39 };
  TestPipeline(alongX, 0);
  TestPipeline(alongY, 1);
  TestPipeline(alongZ, 2);
  TestReplicatedInput();
  TestReplicatedBlankedInput();
  TestHandPieces();
  TestHandPiecesFit();
  TestErrorOnOneRank();
  TestSettingsDiffer();
  TestNoInputOnOneRank();
  int failures = etf_test::FailureCount(), any = 0;
  controller->AllReduce(&failures, &any, 1, vtkCommunicator::MAX_OP);
  if (Rank == 0)
  {
    std::cout << Ranks << " ranks: " << (any == 0 ? "all checks passed" : "checks FAILED") << "\n";
  }
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return any == 0 ? 0 : 1;
}
