#ifndef vtkGMMHistogramFilter_h
#define vtkGMMHistogramFilter_h

#include "vtkETFFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKETFFILTERS_EXPORT vtkGMMHistogramFilter : public vtkImageAlgorithm
{
public:
  static vtkGMMHistogramFilter* New();
  vtkTypeMacro(vtkGMMHistogramFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkGMMHistogramFilter();
  ~vtkGMMHistogramFilter() override;

private:
  vtkGMMHistogramFilter(const vtkGMMHistogramFilter&) = delete;
  void operator=(const vtkGMMHistogramFilter&) = delete;
};

#endif
