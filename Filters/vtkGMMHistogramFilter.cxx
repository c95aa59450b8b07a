#include "vtkGMMHistogramFilter.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkGMMHistogramFilter);

vtkGMMHistogramFilter::vtkGMMHistogramFilter() = default;
vtkGMMHistogramFilter::~vtkGMMHistogramFilter() = default;

void vtkGMMHistogramFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
