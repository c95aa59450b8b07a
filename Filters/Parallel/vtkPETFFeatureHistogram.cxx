#include "vtkPETFFeatureHistogram.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkETFFeatureSpace.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cfloat>
#include <new>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPETFFeatureHistogram);
vtkCxxSetObjectMacro(vtkPETFFeatureHistogram, Controller, vtkMultiProcessController);

vtkPETFFeatureHistogram::vtkPETFFeatureHistogram()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkPETFFeatureHistogram::~vtkPETFFeatureHistogram()
{
  this->SetController(nullptr);
}

bool vtkPETFFeatureHistogram::Distributed()
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

//------------------------------------------------------------------------------
void vtkPETFFeatureHistogram::ComputeOwnedExtent(vtkImageData* piece, const int wholeExtent[6], int owned[6])
{
  int extent[6];
  piece->GetExtent(extent);
  std::copy(extent, extent + 6, owned);
  auto* ghosts = vtkArrayDownCast<vtkUnsignedCharArray>(
    piece->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (ghosts && ghosts->GetNumberOfTuples() == piece->GetNumberOfPoints())
  {
    // The bounding box of the points that are not ghosts (the ghost layer
    // is a shell around the piece, so this is the piece the reader gave).
    int lo[3] = { extent[1] + 1, extent[3] + 1, extent[5] + 1 };
    int hi[3] = { extent[0] - 1, extent[2] - 1, extent[4] - 1 };
    const unsigned char* flags = ghosts->GetPointer(0);
    vtkIdType id = 0;
    for (int k = extent[4]; k <= extent[5]; ++k)
    {
      for (int j = extent[2]; j <= extent[3]; ++j)
      {
        for (int i = extent[0]; i <= extent[1]; ++i, ++id)
        {
          if (!(flags[id] & vtkDataSetAttributes::DUPLICATEPOINT))
          {
            const int ijk[3] = { i, j, k };
            for (int a = 0; a < 3; ++a)
            {
              lo[a] = std::min(lo[a], ijk[a]);
              hi[a] = std::max(hi[a], ijk[a]);
            }
          }
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      owned[2 * a] = lo[a];
      owned[2 * a + 1] = hi[a];
    }
  }
  // The plane two pieces share belongs to the upper one (it is the lower
  // one's last plane and the upper one's first).
  for (int a = 0; a < 3; ++a)
  {
    if (owned[2 * a] <= owned[2 * a + 1] && owned[2 * a + 1] < wholeExtent[2 * a + 1])
    {
      owned[2 * a + 1] -= 1;
    }
  }
}

//------------------------------------------------------------------------------
void vtkPETFFeatureHistogram::RequestPiece(vtkInformation* inInfo, int piece, int pieces, int ghostLevels)
{
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), piece);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), pieces);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghostLevels);
}

int vtkPETFFeatureHistogram::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!this->Distributed() || !inInfo)
  {
    return this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  }
  // Each rank its piece of the whole volume, as the reduction expects (not
  // the whole volume on every rank, which would count every voxel N times),
  // with one ghost level more for the gradient at the piece's border.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  RequestPiece(
    inInfo, this->Controller->GetLocalProcessId(), this->Controller->GetNumberOfProcesses(), ghosts + 1);
  return 1;
}

namespace
{
// Whether a piece has points flagged DUPLICATEPOINT (a ghost layer: the
// piece of a distributed volume) or a vtkGhostType array this filter cannot
// read (the superclass reports it). A ghost array with HIDDENPOINT flags
// only (blanking) does not make a piece.
bool HasDuplicatePoints(vtkImageData* input)
{
  vtkDataArray* array = input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  if (!array)
  {
    return false;
  }
  auto* ghosts = vtkArrayDownCast<vtkUnsignedCharArray>(array);
  if (!ghosts || ghosts->GetNumberOfComponents() != 1)
  {
    return true;
  }
  const unsigned char* flags = ghosts->GetPointer(0);
  return std::any_of(flags, flags + ghosts->GetNumberOfTuples(),
    [](unsigned char f) { return (f & vtkDataSetAttributes::DUPLICATEPOINT) != 0; });
}

// The settings that must be the same on every rank: they decide which
// collective calls an execution makes (UseOwnedExtent, AutomaticRange), the
// length of the count reduction (NumberOfBins) and what the summed bins mean
// (a fixed Range, GhostPointMask, the feature-space mode).
enum Setting
{
  UseOwnedExtentSetting,
  AutomaticRange0,
  AutomaticRange1,
  Bins0,
  Bins1,
  Range0Minimum,
  Range0Maximum,
  Range1Minimum,
  Range1Maximum,
  GhostMaskSetting,
  FeatureSpaceMode,
  NumberOfSettings
};
const char* const SettingNames[NumberOfSettings] = { "UseOwnedExtent", "AutomaticRange[0]", "AutomaticRange[1]",
  "NumberOfBins[0]", "NumberOfBins[1]", "Range[0] minimum", "Range[0] maximum", "Range[1] minimum",
  "Range[1] maximum", "GhostPointMask", "the feature-space mode" };
} // namespace

bool vtkPETFFeatureHistogram::ComputeBinnedExtent(vtkImageData* input, vtkInformation* inInfo, int extent[6])
{
  if (!this->Distributed())
  {
    return this->Superclass::ComputeBinnedExtent(input, inInfo, extent);
  }
  int whole[6];
  std::copy(this->GlobalExtent, this->GlobalExtent + 6, whole);
  if (whole[0] > whole[1] && inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  }
  else if (whole[0] > whole[1] && input)
  {
    input->GetExtent(whole);
  }
  // One collective, the first of every execution whatever the settings: do
  // the settings agree (MIN of each and of its negation: equal everywhere iff
  // min == max), and does every rank hold the whole volume with no ghost
  // layer? Then no piece was produced (the producer ignored the request, or
  // the same image was given to every rank) and the ranks split the volume
  // among themselves as the extent translator would.
  double settings[NumberOfSettings] = {};
  settings[UseOwnedExtentSetting] = this->UseOwnedExtent ? 1.0 : 0.0;
  for (int a = 0; a < 2; ++a)
  {
    settings[AutomaticRange0 + a] = this->AutomaticRange[a] ? 1.0 : 0.0;
    settings[Bins0 + a] = this->NumberOfBins[a];
    settings[Range0Minimum + 2 * a] = this->AutomaticRange[a] ? 0.0 : this->Range[a][0];
    settings[Range0Maximum + 2 * a] = this->AutomaticRange[a] ? 0.0 : this->Range[a][1];
  }
  settings[GhostMaskSetting] = this->GhostPointMask;
  settings[FeatureSpaceMode] = this->FeatureSpace->GetMode();
  double local[1 + 2 * NumberOfSettings], reduced[1 + 2 * NumberOfSettings];
  local[0] = 0.0;
  if (!this->UseOwnedExtent && input && input->GetNumberOfPoints() > 0 && !HasDuplicatePoints(input))
  {
    const int* e = input->GetExtent();
    local[0] = std::equal(e, e + 6, whole) ? 1.0 : 0.0;
  }
  for (int s = 0; s < NumberOfSettings; ++s)
  {
    local[1 + s] = settings[s];
    local[1 + NumberOfSettings + s] = -settings[s];
  }
  if (!this->Controller->AllReduce(local, reduced, 1 + 2 * NumberOfSettings, vtkCommunicator::MIN_OP))
  {
    vtkErrorMacro("Comparing the histogram settings over " << this->Controller->GetNumberOfProcesses()
                                                           << " processes failed.");
    return false;
  }
  std::ostringstream differing;
  for (int s = 0; s < NumberOfSettings; ++s)
  {
    const double minimum = reduced[1 + s], maximum = -reduced[1 + NumberOfSettings + s];
    if (minimum != maximum)
    {
      differing << (differing.tellp() > 0 ? ", " : "") << SettingNames[s] << " (from " << minimum << " to "
                << maximum << ", here " << settings[s] << ")";
    }
  }
  if (differing.tellp() > 0)
  {
    vtkErrorMacro("The histogram settings differ between the " << this->Controller->GetNumberOfProcesses()
                                                               << " processes: " << differing.str()
                                                               << ". They must be the same on every process (they "
                                                                  "decide the reductions and the bins): no histogram "
                                                                  "on any process.");
    return false;
  }
  if (this->UseOwnedExtent)
  {
    return this->Superclass::ComputeBinnedExtent(input, inInfo, extent);
  }
  std::fill(extent, extent + 6, 0);
  extent[1] = extent[3] = extent[5] = -1;
  if (reduced[0] == 1.0)
  {
    vtkNew<vtkExtentTranslator> translator;
    int piece[6];
    if (translator->PieceToExtentThreadSafe(this->Controller->GetLocalProcessId(),
          this->Controller->GetNumberOfProcesses(), 0, whole, piece, vtkExtentTranslator::BLOCK_MODE, 0))
    {
      // The translator's pieces share their border planes: the upper piece's.
      for (int a = 0; a < 3; ++a)
      {
        if (piece[2 * a + 1] < whole[2 * a + 1])
        {
          piece[2 * a + 1] -= 1;
        }
      }
      std::copy(piece, piece + 6, extent);
    }
  }
  else if (input && input->GetNumberOfPoints() > 0)
  {
    ComputeOwnedExtent(input, whole, extent);
  }
  return true;
}

bool vtkPETFFeatureHistogram::AllPiecesSucceeded(bool thisPieceSucceeded)
{
  if (!this->Distributed())
  {
    return thisPieceSucceeded;
  }
  int local = thisPieceSucceeded ? 1 : 0, all = 0;
  if (!this->Controller->AllReduce(&local, &all, 1, vtkCommunicator::MIN_OP))
  {
    return false;
  }
  return all == 1;
}

//------------------------------------------------------------------------------
bool vtkPETFFeatureHistogram::ReduceFeatureRange(double minimum[2], double maximum[2], std::int64_t& valid)
{
  if (!this->Distributed())
  {
    return true;
  }
  // A piece without a valid voxel must not pull the range to whatever its
  // empty range holds.
  double localMin[2] = { minimum[0], minimum[1] }, localMax[2] = { maximum[0], maximum[1] };
  if (valid == 0)
  {
    localMin[0] = localMin[1] = DBL_MAX;
    localMax[0] = localMax[1] = -DBL_MAX;
  }
  vtkTypeInt64 localValid = valid, globalValid = 0;
  if (!this->Controller->AllReduce(localMin, minimum, 2, vtkCommunicator::MIN_OP) ||
    !this->Controller->AllReduce(localMax, maximum, 2, vtkCommunicator::MAX_OP) ||
    !this->Controller->AllReduce(&localValid, &globalValid, 1, vtkCommunicator::SUM_OP))
  {
    vtkErrorMacro("Reducing the feature range over " << this->Controller->GetNumberOfProcesses()
                                                      << " processes failed.");
    return false;
  }
  valid = globalValid;
  return true;
}

bool vtkPETFFeatureHistogram::ReduceHistogram(
  std::int64_t* counts, double* sums, std::int64_t bins, std::int64_t& skipped, std::int64_t& outOfRange)
{
  if (!this->Distributed())
  {
    return true;
  }
  const int processes = this->Controller->GetNumberOfProcesses();
  std::vector<vtkTypeInt64> local, global;
  // The sums in rank order on every rank (reproducible), not in whatever
  // order the MPI implementation's reduction adds them.
  std::vector<double> gathered;
  bool allocated = true;
  try
  {
    local.assign(counts, counts + bins);
    global.resize(static_cast<std::size_t>(bins));
    gathered.resize(static_cast<std::size_t>(2 * bins) * processes);
  }
  catch (const std::bad_alloc&)
  {
    allocated = false;
    vtkErrorMacro("Out of memory for reducing " << bins << " bins over " << processes << " processes.");
  }
  // The one agreement before the count reduction: every rank got here and
  // has its buffers (a rank that failed earlier calls AllPiecesSucceeded(false)).
  if (!this->AgreeAllPiecesSucceeded(allocated))
  {
    return false;
  }
  vtkTypeInt64 localTotals[2] = { skipped, outOfRange }, globalTotals[2] = { 0, 0 };
  if (!this->Controller->AllReduce(local.data(), global.data(), bins, vtkCommunicator::SUM_OP) ||
    !this->Controller->AllReduce(localTotals, globalTotals, 2, vtkCommunicator::SUM_OP) ||
    !this->Controller->AllGather(sums, gathered.data(), 2 * bins))
  {
    vtkErrorMacro("Reducing the histogram over " << processes << " processes failed.");
    return false;
  }
  std::copy(global.begin(), global.end(), counts);
  for (std::int64_t b = 0; b < 2 * bins; ++b)
  {
    double sum = 0.0;
    for (int p = 0; p < processes; ++p)
    {
      sum += gathered[static_cast<std::size_t>(p) * 2 * bins + b];
    }
    sums[b] = sum;
  }
  skipped = globalTotals[0];
  outOfRange = globalTotals[1];
  return true;
}

//------------------------------------------------------------------------------
void vtkPETFFeatureHistogram::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "GlobalExtent: " << this->GlobalExtent[0] << " " << this->GlobalExtent[1] << " "
     << this->GlobalExtent[2] << " " << this->GlobalExtent[3] << " " << this->GlobalExtent[4] << " "
     << this->GlobalExtent[5] << "\n";
}
