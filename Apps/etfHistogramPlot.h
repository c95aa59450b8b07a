// Draws a feature-space histogram (log counts, grey) with each visible ETF as its
// one- and two-sigma ellipses in its own colour (and, numbered, each hidden one
// dimmed and every ETF's number), as an RGB image for PNG output.
#ifndef etfHistogramPlot_h
#define etfHistogramPlot_h

#include "vtkSmartPointer.h"

class vtkImageData;
class vtkEllipsoidalGaussianTransferFunction;

/// histogram: the 2D image from vtkGMMHistogramFilter's port 0 (geometry in feature
/// units). The plot is size x size pixels, feature axis 0 to the right, axis 1 up.
/// numbered: every ETF, hidden ones dimmed, each with its number at its centre.
vtkSmartPointer<vtkImageData> PlotHistogramWithEllipses(vtkImageData* histogram,
  vtkEllipsoidalGaussianTransferFunction* functions, int size, bool numbered = false);

#endif
