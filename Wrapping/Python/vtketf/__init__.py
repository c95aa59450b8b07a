"""Ellipsoidal Gaussian transfer functions for VTK.

    from vtketf import vtkGMMHistogramFilter, vtkEllipsoidalGaussianTransferFunction
"""
# The VTK classes these modules derive from must be registered first.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

from .vtketfFilters import *  # noqa: F401,F403
from .vtketfRendering import *  # noqa: F401,F403
