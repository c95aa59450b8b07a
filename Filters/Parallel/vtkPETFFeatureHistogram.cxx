#include "vtkPETFFeatureHistogram.h"

#include "vtkCommunicator.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cfloat>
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
int vtkPETFFeatureHistogram::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  if (!this->Distributed())
  {
    this->SetUseOwnedExtent(false);
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    // Nothing here to bin, but the other ranks wait for this one's share.
    this->TakePartWithoutPoints();
    vtkImageData::GetData(outputVector, 0)->Initialize();
    vtkTable::GetData(outputVector, 1)->Initialize();
    return 1;
  }
  int whole[6];
  std::copy(this->GlobalExtent, this->GlobalExtent + 6, whole);
  if (whole[0] > whole[1])
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    }
    else
    {
      input->GetExtent(whole);
    }
  }
  int owned[6];
  ComputeOwnedExtent(input, whole, owned);
  this->SetOwnedExtent(owned);
  this->SetUseOwnedExtent(true);
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

void vtkPETFFeatureHistogram::TakePartWithoutPoints()
{
  double minimum[2] = { DBL_MAX, DBL_MAX }, maximum[2] = { -DBL_MAX, -DBL_MAX };
  std::int64_t valid = 0;
  if (this->AutomaticRange[0] || this->AutomaticRange[1])
  {
    this->ReduceFeatureRange(minimum, maximum, valid);
    if (valid == 0)
    {
      return; // every rank fails alike: no valid voxel anywhere
    }
  }
  const std::int64_t bins = static_cast<std::int64_t>(this->NumberOfBins[0]) * this->NumberOfBins[1];
  if (this->NumberOfBins[0] < 1 || this->NumberOfBins[1] < 1 || bins > GetMaximumNumberOfBins())
  {
    return; // the other ranks stop at the same check, before binning
  }
  std::vector<std::int64_t> counts(static_cast<std::size_t>(bins), 0);
  std::vector<double> sums(2 * static_cast<std::size_t>(bins), 0.0);
  std::int64_t skipped = 0, outOfRange = 0;
  this->ReduceHistogram(counts.data(), sums.data(), bins, skipped, outOfRange);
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
  std::vector<vtkTypeInt64> local(counts, counts + bins), global(static_cast<std::size_t>(bins));
  vtkTypeInt64 localTotals[2] = { skipped, outOfRange }, globalTotals[2] = { 0, 0 };
  // The sums in rank order on every rank (reproducible), not in whatever
  // order the MPI implementation's reduction adds them.
  std::vector<double> gathered(static_cast<std::size_t>(2 * bins) * processes);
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
