/**
 * @class   vtkETFFeatureHistogram
 * @brief   2D feature-space histogram of a volume, and the weighted samples
 *          (bin centroids and counts) a mixture is fitted to
 *
 * Input: vtkImageData with point data. The feature space is described by a
 * vtkETFFeatureSpace (GetFeatureSpace()), the one definition shared with the
 * ETF set and the renderers:
 * - VALUE_GRADIENT_MAGNITUDE (initial): axis 0 is component
 *   GetArrayComponent(0) of the point array GetArrayName(0) or, when that name
 *   is empty (initially), of the array chosen with SetInputArrayToProcess(0,
 *   ...) (the active scalars by default); axis 1 is its gradient magnitude in
 *   world units by central differences with indices clamped to the extent
 *   (Core/FeatureSpace.h, Documentation/feature-space.md).
 * - TWO_FIELDS: axis a is component GetArrayComponent(a) of the point array
 *   GetArrayName(a); component -1 is the tuple magnitude.
 *
 * Output port 0: the histogram, vtkImageData NumberOfBins[0] x
 * NumberOfBins[1] x 1 in feature units (origin = range minimum + half a bin,
 * spacing = bin width), point scalars "Count" (vtkDoubleArray).
 * Output port 1: vtkTable, one row per non-empty bin in bin order (axis 0
 * fastest): "Centroid0", "Centroid1" (the mean features of the bin's voxels),
 * "Count" (its voxels, vtkDoubleArray) and "Bin" (flat index b0 + n0 * b1,
 * vtkIdTypeArray).
 *
 * Voxels are binned with bin b holding min + b w <= x < min + (b + 1) w and
 * x == max in the last bin. A voxel whose value or any neighbour read by the
 * gradient is not finite is skipped (GetNumberOfSkippedVoxels); with a user
 * range, voxels outside it are counted in GetNumberOfOutOfRangeVoxels. A
 * constant automatic axis is widened to [v - 0.5, v + 0.5].
 *
 * Limits, checked before anything is allocated: at most
 * GetMaximumNumberOfBinsPerAxis() (65536) bins per axis and
 * GetMaximumNumberOfBins() (4,194,304 = 2048 x 2048) in all, which keeps
 * the filter's working memory under about 350 MiB (Core/FeatureHistogram.h).
 * A range whose bound is not finite (e.g. a gradient that overflows a double:
 * values near 1e308, or a spacing of 1e-300), whose width overflows (e.g.
 * [-1e308, 1e308]) or whose bins are too narrow to index is an error too.
 * Every error gives vtkErrorMacro and empty outputs on both ports; running
 * out of memory (std::bad_alloc) is caught and reported the same way.
 *
 * Reproducibility: the counts and the centroids are the same bit for bit
 * whatever the number of threads (vtkSMPTools): the z-slices are binned in
 * fixed slabs whose sums are added in slab order (Core/FeatureHistogram.h).
 *
 * Distributed use (issue 11): the range and the counts are separate steps
 * with a hook after each (ReduceFeatureRange, ReduceHistogram), so a
 * parallel subclass can reduce the ranges (min/max, exact) before binning
 * and the counts (exact) and sums after. Each point is counted once by
 * binning only the points a piece owns: OwnedExtent (with UseOwnedExtent
 * on) restricts both steps to a sub-extent of the input while the gradient
 * still reads the whole input extent (the ghost layer included), and points
 * whose vtkGhostType flags have a bit of GhostPointMask set (initially
 * DUPLICATEPOINT | HIDDENPOINT) are left out of both steps. A piece with no
 * point to bin still calls both hooks; only when the reduced result is empty
 * is the execution an error. An error on one piece (a missing or bad array,
 * an owned extent outside the input, running out of memory) must not leave
 * the others waiting in a reduction: before each reduction and at the end
 * every piece calls AllPiecesSucceeded (a distributed subclass reduces the
 * flag; ReduceHistogram makes that agreement itself), and a piece that
 * failed calls it once more with false, so that every piece ends the
 * execution with an error together. The settings that decide which
 * reductions run and what they add up (UseOwnedExtent, AutomaticRange,
 * Range, NumberOfBins, GhostPointMask, the feature-space mode) must be the
 * same on every piece: a distributed subclass checks that in
 * ComputeBinnedExtent (vtkPETFFeatureHistogram does).
 */
#ifndef vtkETFFeatureHistogram_h
#define vtkETFFeatureHistogram_h

#include "vtkImageAlgorithm.h"

#include <string> // For CheckRange
#include "vtkSmartPointer.h"                 // For the feature spaces
#include "vtketfFiltersHistogramModule.h" // For export macro

#include <cstdint> // For the reduction hooks
#include <memory>  // For std::unique_ptr

class vtkETFFeatureSpace;
class vtkTable;

class VTKETFFILTERSHISTOGRAM_EXPORT vtkETFFeatureHistogram : public vtkImageAlgorithm
{
public:
  /** Create a histogram filter with 256 x 256 bins and automatic ranges. */
  static vtkETFFeatureHistogram* New();
  vtkTypeMacro(vtkETFFeatureHistogram, vtkImageAlgorithm);
  /** Print the settings and the counts of the last execution. */
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The feature space to histogram (never null; edit it in place). Its axis
   * labels do not matter here.
   */
  vtkETFFeatureSpace* GetFeatureSpace();
  /** Copy a feature-space description into GetFeatureSpace(). */
  void SetFeatureSpace(vtkETFFeatureSpace* space);
  /**
   * The feature space of the last successful execution: GetFeatureSpace()
   * with the array actually read named (e.g. the active scalars' name) and
   * axis labels naming the arrays, e.g. "value (density)". Never null.
   */
  vtkETFFeatureSpace* GetUsedFeatureSpace();

  /** Number of bins per feature axis (checked at execution). Initial value 256 x 256. */
  vtkSetVector2Macro(NumberOfBins, int);
  /** Number of bins per feature axis. */
  vtkGetVector2Macro(NumberOfBins, int);
  /** The most bins allowed on one axis: 65536. */
  static int GetMaximumNumberOfBinsPerAxis();
  /** The most bins allowed in all (NumberOfBins[0] * NumberOfBins[1]): 4,194,304. */
  static vtkIdType GetMaximumNumberOfBins();

  /**
   * On (initially, for both axes): the range of an axis is the data range of
   * the valid voxels. SetRange turns it off for that axis.
   */
  void SetAutomaticRange(int axis, bool automatic) VTK_EXPECTS(0 <= axis && axis < 2);
  /** Whether an axis takes its range from the data. */
  bool GetAutomaticRange(int axis) const VTK_EXPECTS(0 <= axis && axis < 2);
  /**
   * A fixed range for an axis (finite, minimum < maximum, finite width; else
   * vtkErrorMacro and nothing changes); turns AutomaticRange off for it.
   */
  void SetRange(int axis, double minimum, double maximum) VTK_EXPECTS(0 <= axis && axis < 2);
#ifndef __VTK_WRAP__
  /**
   * Why SetRange(axis, minimum, maximum) would be refused ("" when it would
   * be accepted); for filters that forward SetRange and report the error.
   */
  static std::string CheckRange(int axis, double minimum, double maximum);
#endif
  /** The fixed range of an axis (used when AutomaticRange is off), as (min, max). */
  double* GetRange(int axis) VTK_SIZEHINT(2) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The fixed range of an axis, copied into range. */
  void GetRange(int axis, double range[2]) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The range an axis had at the last execution, as (min, max). */
  double* GetUsedRange(int axis) VTK_SIZEHINT(2) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The range an axis had at the last execution, copied into range. */
  void GetUsedRange(int axis, double range[2]) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The bin widths of the last execution, as (w0, w1). */
  vtkGetVector2Macro(BinWidths, double);

  /** Voxels left out at the last execution because a feature was not finite. */
  vtkGetMacro(NumberOfSkippedVoxels, vtkIdType);
  /** Valid voxels outside a user range at the last execution. */
  vtkGetMacro(NumberOfOutOfRangeVoxels, vtkIdType);
  /** Non-empty bins at the last execution (the rows of port 1). */
  vtkGetMacro(NumberOfNonEmptyBins, vtkIdType);

  /**
   * Bin only the points of OwnedExtent (UseOwnedExtent on; initially off: all
   * points of the input). The extent is in the input's structured
   * coordinates, as vtkImageData::GetExtent, and must lie inside the input's
   * extent (else an error) or be empty (min > max on an axis: a piece that
   * owns no point, which still takes part in the reduction hooks). The
   * gradient of an owned point next to the extent's border reads the input's
   * points beyond it (the ghost layer), so a piece's histogram is that of the
   * same points in the whole volume.
   */
  vtkSetVector6Macro(OwnedExtent, int);
  /** The owned extent (used when UseOwnedExtent is on). */
  vtkGetVector6Macro(OwnedExtent, int);
  /** Whether OwnedExtent restricts the points binned. Initially off. */
  vtkSetMacro(UseOwnedExtent, bool);
  /** Whether OwnedExtent restricts the points binned. */
  vtkGetMacro(UseOwnedExtent, bool);
  /** Turn UseOwnedExtent on. */
  virtual void UseOwnedExtentOn() { this->SetUseOwnedExtent(true); }
  /** Turn UseOwnedExtent off: all points of the input are binned. */
  virtual void UseOwnedExtentOff() { this->SetUseOwnedExtent(false); }

  /**
   * Points whose vtkGhostType point flags (the input's
   * vtkDataSetAttributes::GhostArrayName() array, used automatically when
   * present; it must be unsigned char, one per point) have a bit of this mask
   * set are left out of the range and the counts: not binned, not counted
   * as skipped. Initially vtkDataSetAttributes::DUPLICATEPOINT |
   * HIDDENPOINT (3); 0 ignores the array. Their values are still read by
   * their neighbours' gradients.
   */
  void SetGhostPointMask(int mask);
  /** The vtkGhostType bits that leave a point out. */
  vtkGetMacro(GhostPointMask, int);

  /**
   * VALUE_GRADIENT_MAGNITUDE, KeepFeatures on: the gradient magnitude of each
   * binned point is computed once, stored (8 bytes a point) and kept after
   * the execution; an execution on the same input (same value array and
   * MTime, spacing, component, owned extent and ghost flags; only the bins
   * or the ranges changed) bins the stored values without computing the
   * gradient, as a user re-binning does. Off (initially): nothing large is
   * allocated; the gradient is computed row by row for the range and again
   * for the counts (the first touch of fresh memory can cost more than the
   * second gradient pass; see Documentation/feature-space.md). The outputs
   * are the same bit for bit either way.
   */
  void SetKeepFeatures(bool keep);
  /** Whether the gradient magnitudes are kept between executions. */
  vtkGetMacro(KeepFeatures, bool);
  /** Free the kept gradient magnitudes now (the next execution recomputes them). */
  void ReleaseFeatures();
  /** Bytes of gradient magnitudes kept (0 when none). */
  vtkIdType GetKeptFeatureBytes();
  /** Whether the last execution binned kept gradient magnitudes instead of computing them. */
  vtkGetMacro(ReusedFeatures, bool);

  /** The weighted samples of port 1. */
  vtkTable* GetSamplesOutput();

  /**
   * For a filter that runs this histogram inside its own execution and has
   * no input image on this piece (vtkGMMHistogramFilter): makes the
   * collective calls of an execution that fails for want of an input, so
   * that in a distributed subclass every other piece fails with this one
   * instead of waiting in a reduction. The caller reports the missing input.
   * Serial: does nothing. Only for use inside an execution that every
   * piece runs: called alone on one rank of a distributed run it waits in a
   * collective call that no other rank makes.
   */
  void TakePartWithoutInput();

  /** Includes the feature space's MTime. */
  vtkMTimeType GetMTime() override;

protected:
  vtkETFFeatureHistogram();
  ~vtkETFFeatureHistogram() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Called with this piece's feature range (automatic axes only are used)
   * and its number of valid voxels before the bins are laid out; a
   * distributed subclass reduces them (min, max, sum) over all pieces, empty
   * ones included. Returns false to fail the execution (after reporting why
   * with vtkErrorMacro). Serial: true.
   */
  virtual bool ReduceFeatureRange(double minimum[2], double maximum[2], std::int64_t& valid);
  /**
   * Called with this piece's counts and per-bin feature sums (2 per bin) and
   * its skipped and out-of-range counts after binning, by every piece that
   * got there without an error; a piece that failed before calls
   * AllPiecesSucceeded(false) instead. A distributed subclass first agrees
   * with AgreeAllPiecesSucceeded (true when its preparation succeeded;
   * this matches the failed pieces' call) and then sums them over all
   * pieces (the sums in a fixed piece order, to stay reproducible). Returns
   * false to fail the execution (after reporting why with vtkErrorMacro).
   * Serial: true.
   */
  virtual bool ReduceHistogram(std::int64_t* counts, double* sums, std::int64_t bins, std::int64_t& skipped,
    std::int64_t& outOfRange);
  /**
   * Called by every piece, with whether it got here without an error, right
   * before ReduceFeatureRange (when a range is automatic) and once after the
   * outputs are filled; a piece that fails anywhere calls it once more with
   * false, unless a call already returned false. ReduceHistogram makes this
   * agreement itself, as its first collective (AgreeAllPiecesSucceeded), so
   * that its own preparation (e.g. buffers that may fail to allocate) is
   * agreed on in the same call. Returns whether every piece succeeded; when
   * false the execution ends with an error on every piece, with no further
   * hook called. A reduction hook that returns false must have failed on
   * every piece alike. Serial: returns thisPieceSucceeded.
   */
  virtual bool AllPiecesSucceeded(bool thisPieceSucceeded);
  /**
   * AllPiecesSucceeded(thisPieceSucceeded) and, where this piece succeeded
   * but another did not, the error that says so (the other piece reports
   * its own). For a reduction hook's own agreement.
   */
  bool AgreeAllPiecesSucceeded(bool thisPieceSucceeded);
  /**
   * The extent whose points this execution bins, in the input's structured
   * coordinates (the OwnedExtent rules apply: inside the input's extent, or
   * empty). Called once per execution on every piece, first of all, input
   * null or not (a distributed subclass makes a collective call here, e.g.
   * to check that the settings agree). Returns false when the execution
   * cannot go on on any piece (it must then return false on every piece
   * alike, after reporting why with vtkErrorMacro): the execution fails
   * with no further hook called. Serial: true, with OwnedExtent when
   * UseOwnedExtent is on, else the input's extent.
   */
  virtual bool ComputeBinnedExtent(vtkImageData* input, vtkInformation* inputInfo, int extent[6]);

  int NumberOfBins[2] = { 256, 256 };
  bool AutomaticRange[2] = { true, true };
  double Range[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  double UsedRange[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  double BinWidths[2] = { 1.0, 1.0 };
  vtkIdType NumberOfSkippedVoxels = 0;
  vtkIdType NumberOfOutOfRangeVoxels = 0;
  vtkIdType NumberOfNonEmptyBins = 0;
  int OwnedExtent[6] = { 0, -1, 0, -1, 0, -1 };
  bool UseOwnedExtent = false;
  int GhostPointMask = 3; // vtkDataSetAttributes::DUPLICATEPOINT | HIDDENPOINT
  bool KeepFeatures = false;
  bool ReusedFeatures = false;
  vtkSmartPointer<vtkETFFeatureSpace> FeatureSpace;
  vtkSmartPointer<vtkETFFeatureSpace> UsedFeatureSpace;

private:
  vtkETFFeatureHistogram(const vtkETFFeatureHistogram&) = delete;
  void operator=(const vtkETFFeatureHistogram&) = delete;

  struct Internals;
  struct FeatureCache;
  std::unique_ptr<FeatureCache> Cache;
};

#endif
