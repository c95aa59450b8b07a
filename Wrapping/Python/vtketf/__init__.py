"""Ellipsoidal Gaussian transfer functions for VTK.

    from vtketf import vtkGMMHistogramFilter, vtkEllipsoidalGaussianTransferFunction
    from vtketf import vtkEllipsoidalGaussianVolumeMapper, vtkETFJSONReader, vtkETFJSONWriter

The package gathers the wrapped modules, in pipeline order:
vtketfCommonTransferFunction (the ETF set and its undo history), vtketfIOJSON
(JSON reader and writer), vtketfFiltersHistogram (the feature histogram),
vtketfFiltersMixture (greedy EM on it), vtketfRenderingVolume (the GPU mapper),
vtketfRenderingReference (the CPU reference), vtketfInteractionEditor (the
histogram editor, a Context2D item) and, where built,
vtketfRenderingHeadless (EGL window); etf_arrays(etfs) gives a set's ETFs as
numpy arrays.
"""
# The VTK classes these modules derive from must be registered first.
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingContext2D  # noqa: F401
import vtkmodules.vtkRenderingContextOpenGL2  # noqa: F401

from .vtketfCommonTransferFunction import *  # noqa: F401,F403
from .vtketfIOJSON import *  # noqa: F401,F403
from .vtketfFiltersHistogram import *  # noqa: F401,F403
from .vtketfFiltersMixture import *  # noqa: F401,F403
from .vtketfRenderingVolume import *  # noqa: F401,F403
from .vtketfRenderingReference import *  # noqa: F401,F403
from .vtketfInteractionEditor import *  # noqa: F401,F403
from .vtketfIOVolume import *  # noqa: F401,F403
import vtkmodules.vtkInteractionStyle  # noqa: F401 (the explorer's interactor style)
from .vtketfInteractionExplorer import *  # noqa: F401,F403
from .arrays import etf_arrays  # noqa: F401

try:
    from .vtketfRenderingHeadless import *  # noqa: F401,F403
except ImportError:  # built only for VTK < 9.4 with EGL
    pass
