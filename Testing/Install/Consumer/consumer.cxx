// Uses an installed vtketf: a VTK class of a module and the plain C++ core.
#include "EllipseAlgebra.h"
#include "vtkETFFeatureHistogram.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkNew.h"

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkGMMHistogramFilter> filter;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> functions;
  const double center[2] = { 1.0, 2.0 };
  const double color[3] = { 1.0, 0.0, 0.0 };
  const int index = functions->AddFunctionFromRadii(center, 3.0, 1.0, 30.0, 0.5, color);
  double radii[2];
  functions->GetRadii(index, radii);
  vtkNew<vtkETFFeatureHistogram> histogram;
  if (index != 0 || std::abs(radii[0] - 3.0) > 1e-12 || filter->GetNumberOfBins()[0] != 256 ||
    histogram->GetNumberOfBins()[1] != 256 || vtkETFFeatureHistogram::GetMaximumNumberOfBins() != 4194304)
  {
    std::printf("unexpected values from the installed vtketf\n");
    return 1;
  }
  std::printf("vtketf consumer: ok (radii %g %g)\n", radii[0], radii[1]);
  return 0;
}
