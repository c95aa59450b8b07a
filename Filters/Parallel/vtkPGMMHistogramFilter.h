/**
 * @class   vtkPGMMHistogramFilter
 * @brief   vtkGMMHistogramFilter over distributed pieces: the histogram of
 *          the whole volume and the same mixture on every rank
 *
 * The histogram is computed by a vtkPETFFeatureHistogram (ghost-aware
 * binning, exact reduction over the controller's processes; see there), so
 * every rank holds the global histogram and fits the same mixture from the
 * same samples (greedy EM is deterministic for a seed). With more than one
 * process the filter asks its input for the piece of its rank (piece
 * GetLocalProcessId() of GetNumberOfProcesses(), whatever the downstream
 * asked) with one ghost level more than it is asked for (the gradient of the
 * points on a piece's border reads the neighbour's points), so that in a
 * plain VTK pipeline each rank reads its piece, not the whole volume. An
 * error on one rank is an error on every rank. All outputs are on every
 * rank. With one process it is vtkGMMHistogramFilter.
 */
#ifndef vtkPGMMHistogramFilter_h
#define vtkPGMMHistogramFilter_h

#include "vtkGMMHistogramFilter.h"
#include "vtketfFiltersParallelModule.h" // For export macro

class vtkMultiProcessController;
class vtkPETFFeatureHistogram;

class VTKETFFILTERSPARALLEL_EXPORT vtkPGMMHistogramFilter : public vtkGMMHistogramFilter
{
public:
  /** A mixture filter on the global controller. */
  static vtkPGMMHistogramFilter* New();
  vtkTypeMacro(vtkPGMMHistogramFilter, vtkGMMHistogramFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The processes reduced over (null or one process: serial). Initially the global controller. */
  void SetController(vtkMultiProcessController* controller);
  /** The processes reduced over. */
  vtkMultiProcessController* GetController();

protected:
  vtkPGMMHistogramFilter();
  ~vtkPGMMHistogramFilter() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPGMMHistogramFilter(const vtkPGMMHistogramFilter&) = delete;
  void operator=(const vtkPGMMHistogramFilter&) = delete;

  vtkPETFFeatureHistogram* ParallelHistogram;
};

#endif
