/**
 * @class   vtkPETFFeatureHistogram
 * @brief   vtkETFFeatureHistogram over distributed pieces: every rank gets
 *          the histogram of the whole volume
 *
 * Each process holds a piece of the volume (ParaView under MPI, or any
 * pipeline that requests pieces) with one ghost level around it, which the
 * gradient of the points next to the piece's border reads. The global
 * histogram is exact, the same count for count as the serial one:
 * - each point is binned by exactly one piece: points flagged
 *   vtkDataSetAttributes::DUPLICATEPOINT in vtkGhostType (the ghost layer)
 *   are left out, and of the point plane that adjacent pieces of an image
 *   share (their extents overlap by one point), the piece above keeps it:
 *   a piece's upper non-ghost plane is dropped unless it is the whole
 *   extent's last (the owned extent, vtkETFFeatureHistogram::OwnedExtent);
 * - the automatic ranges are reduced (MIN / MAX, exact) before binning, so
 *   every piece lays out the same bins, and the counts, skipped and
 *   out-of-range voxels are summed (integers, exact) after it; the per-bin
 *   feature sums (for the centroids) are gathered and added in rank order,
 *   so the result is the same on every rank and in every run with the same
 *   number of ranks (not bit for bit the serial sums: a different order of
 *   additions; see Documentation/paraview.md).
 * Every rank makes every collective call, a rank with an empty piece too,
 * and an error on one rank (a missing or bad array, out of memory) is an
 * error on every rank: the ranks agree on success before each reduction
 * (vtkETFFeatureHistogram::AllPiecesSucceeded), so none waits forever.
 *
 * The pieces: with more than one process the filter asks its input for
 * piece GetLocalProcessId() of GetNumberOfProcesses() with one ghost level
 * more than it is asked for (RequestUpdateExtent), whatever the downstream
 * asked; an image source that can produce sub-extents then gives each rank
 * its piece with a vtkGhostType layer. What each rank bins is decided in
 * ComputeBinnedExtent, from the piece itself (ComputeOwnedExtent), never
 * written into the filter's settings: a user OwnedExtent (UseOwnedExtent on)
 * is used as given; when every rank holds the whole volume without
 * DUPLICATEPOINT ghost flags (a producer that ignores piece requests, e.g.
 * SetInputData of the same image on every rank; a vtkGhostType array that
 * only blanks points with HIDDENPOINT does not make a piece) each rank bins
 * the extent translator's piece of its rank, so every voxel is still
 * counted once.
 *
 * The settings must be the same on every rank: UseOwnedExtent and
 * AutomaticRange decide which collective calls an execution makes,
 * NumberOfBins the length of the count reduction, a fixed Range,
 * GhostPointMask and the feature-space mode what the summed bins mean. They
 * are compared in the execution's first collective call (one AllReduce,
 * which also tells whether every rank holds the whole volume); where one
 * differs every rank reports the same error and the execution fails on
 * every rank (no hang, outputs empty, executed again at the next Update).
 * Without a controller, or with one process, it is vtkETFFeatureHistogram.
 *
 * VTK's vtkPExtractHistogram2D (Filters/ParallelImaging) reduces a 2D
 * histogram the same way (AllReduce of the ranges, then of the counts) but
 * of two columns of a table: no gradient, no ghost points, so each shared
 * point would be counted twice; it is not used here.
 */
#ifndef vtkPETFFeatureHistogram_h
#define vtkPETFFeatureHistogram_h

#include "vtkETFFeatureHistogram.h"
#include "vtketfFiltersParallelModule.h" // For export macro

class vtkMultiProcessController;

class VTKETFFILTERSPARALLEL_EXPORT vtkPETFFeatureHistogram : public vtkETFFeatureHistogram
{
public:
  /** A histogram filter on the global controller (vtkMultiProcessController::GetGlobalController()). */
  static vtkPETFFeatureHistogram* New();
  vtkTypeMacro(vtkPETFFeatureHistogram, vtkETFFeatureHistogram);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The processes reduced over (null or one process: serial). Initially the global controller. */
  virtual void SetController(vtkMultiProcessController* controller);
  /** The processes reduced over. */
  vtkGetObjectMacro(Controller, vtkMultiProcessController);

  /**
   * The extent of the whole distributed volume, which decides whose the
   * shared point planes are. Initially empty (min > max): the input's
   * WHOLE_EXTENT. vtkPGMMHistogramFilter sets it, since it gives this filter
   * its piece as a data object (whose whole extent is the piece's).
   */
  vtkSetVector6Macro(GlobalExtent, int);
  /** The extent of the whole distributed volume (empty: the input's WHOLE_EXTENT). */
  vtkGetVector6Macro(GlobalExtent, int);

  /**
   * The owned extent of a piece: its extent without the ghost points
   * (vtkGhostType DUPLICATEPOINT), less its upper point plane on each axis
   * where that is not the whole extent's last. Empty (min > max) when the
   * piece has no non-ghost point. For tests and for callers that bin pieces
   * themselves.
   */
  static void ComputeOwnedExtent(vtkImageData* piece, const int wholeExtent[6], int owned[6]);

  /**
   * The input request of a distributed histogram: piece (the rank) of pieces
   * (the number of ranks) with ghostLevels ghost levels (the downstream's
   * request plus one, for the gradient), UPDATE_EXTENT the whole extent (a
   * sub-extent producer splits it). Also used by vtkPGMMHistogramFilter.
   */
  static void RequestPiece(vtkInformation* inputInfo, int piece, int pieces, int ghostLevels);

protected:
  vtkPETFFeatureHistogram();
  ~vtkPETFFeatureHistogram() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool ComputeBinnedExtent(vtkImageData* input, vtkInformation* inputInfo, int extent[6]) override;
  bool AllPiecesSucceeded(bool thisPieceSucceeded) override;
  bool ReduceFeatureRange(double minimum[2], double maximum[2], std::int64_t& valid) override;
  bool ReduceHistogram(std::int64_t* counts, double* sums, std::int64_t bins, std::int64_t& skipped,
    std::int64_t& outOfRange) override;

  vtkMultiProcessController* Controller = nullptr;
  int GlobalExtent[6] = { 0, -1, 0, -1, 0, -1 };

private:
  vtkPETFFeatureHistogram(const vtkPETFFeatureHistogram&) = delete;
  void operator=(const vtkPETFFeatureHistogram&) = delete;

  bool Distributed();
};

#endif
