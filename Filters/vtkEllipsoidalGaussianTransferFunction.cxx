#include "vtkEllipsoidalGaussianTransferFunction.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkEllipsoidalGaussianTransferFunction);
// Implementation to come: the helper owning this class fills it in.
