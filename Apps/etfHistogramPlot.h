// Draws a feature-space histogram (log counts, grey) with each visible ETF as its
// one- and two-sigma ellipses in its own colour, as an RGB image for PNG output.
#ifndef etfHistogramPlot_h
#define etfHistogramPlot_h

#include "vtkSmartPointer.h"

class vtkImageData;
class vtkEllipsoidalGaussianTransferFunction;

/// histogram: the 2D image from vtkGMMHistogramFilter's port 0 (geometry in feature
/// units). The plot is size x size pixels, feature axis 0 to the right, axis 1 up.
vtkSmartPointer<vtkImageData> PlotHistogramWithEllipses(vtkImageData* histogram,
  vtkEllipsoidalGaussianTransferFunction* functions, int size);

#endif
