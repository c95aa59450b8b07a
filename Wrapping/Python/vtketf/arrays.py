"""numpy arrays of an ETF set, for scripting (issue 6: a numpy-friendly way
to read an edited set)."""


def etf_arrays(etfs):
    """Every ETF of etfs (a vtkEllipsoidalGaussianTransferFunction) as numpy
    arrays, k = etfs.GetNumberOfFunctions():

    centers (k, 2), covariances (k, 2, 2) (symmetric), colors (k, 3),
    peak_opacities (k,), weights (k,), visible (k,) and locked (k,) (bool).

    The arrays are copies: changing them does not edit the set (use the
    set's methods, which validate and record undo steps). Needs numpy.
    """
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkTable

    table = vtkTable()
    etfs.GetFunctionTable(table)
    k = etfs.GetNumberOfFunctions()

    def column(name, components):
        values = vtk_to_numpy(table.GetColumnByName(name))
        return numpy.array(values).reshape((k, components) if components > 1 else (k,))

    packed = column("Covariance", 3)
    covariances = numpy.empty((k, 2, 2))
    covariances[:, 0, 0] = packed[:, 0]
    covariances[:, 0, 1] = covariances[:, 1, 0] = packed[:, 1]
    covariances[:, 1, 1] = packed[:, 2]
    return {
        "centers": column("Center", 2),
        "covariances": covariances,
        "colors": column("Color", 3),
        "peak_opacities": column("PeakOpacity", 1),
        "weights": column("Weight", 1),
        "visible": column("Visible", 1).astype(bool),
        "locked": column("Locked", 1).astype(bool),
    }
