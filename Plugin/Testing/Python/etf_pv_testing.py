"""Shared helpers of the ParaView plugin tests (pvpython / pvbatch scripts).

Each test script is run as  <pvpython|pvbatch> Test.py --plugin <.so>
--data <raw engine .nhdr> --baseline <dir> --temp <dir>  (see CMakeLists.txt).
"""
import argparse
import json
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--baseline", default="")
    parser.add_argument("--temp", required=True)
    args, _ = parser.parse_known_args()
    return args


def check(condition, message):
    """Raise (never sys.exit: mpiexec would report a failure on success too)."""
    if not condition:
        raise AssertionError(message)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    check(image.GetNumberOfPoints() > 0, "cannot read " + path)
    nx, ny, _ = image.GetDimensions()
    scalars = vtk_to_numpy(image.GetPointData().GetScalars())
    return scalars.reshape(ny, nx, -1)[:, :, :3].astype(np.int32)


def image_difference(a, b):
    """(fraction of pixels with a channel off by more than 8/255, max difference, RMSE)."""
    check(a.shape == b.shape, "image sizes differ: %s vs %s" % (a.shape, b.shape))
    d = np.abs(a - b)
    per_pixel = d.max(axis=2)
    return float((per_pixel > 8).mean()), int(d.max()), float(np.sqrt((d.astype(np.float64) ** 2).mean()))


def foreground_fraction(image, background):
    """Fraction of pixels that differ from the background colour (0-255 RGB)."""
    bg = np.array(background, dtype=np.int32).reshape(1, 1, 3)
    return float((np.abs(image - bg).max(axis=2) > 8).mean())


def etf_arrays(text):
    """Centres, covariances (k x 3: xx, xy, yy or as stored) and opacities of a JSON ETF set."""
    doc = json.loads(text)
    functions = doc["functions"]
    return doc, functions


def compare_etf_sets(a_text, b_text, relative):
    """Max relative difference of every number of two ETF sets of the same shape."""
    a = json.loads(a_text)["functions"]
    b = json.loads(b_text)["functions"]
    check(len(a) == len(b), "ETF counts differ: %d vs %d" % (len(a), len(b)))
    worst = 0.0

    def walk(x, y, path):
        nonlocal worst
        if isinstance(x, dict):
            check(sorted(x) == sorted(y), "keys differ at " + path)
            for key in x:
                walk(x[key], y[key], path + "." + key)
        elif isinstance(x, list):
            check(len(x) == len(y), "lengths differ at " + path)
            for i, (u, v) in enumerate(zip(x, y)):
                walk(u, v, "%s[%d]" % (path, i))
        elif isinstance(x, bool) or isinstance(x, str):
            check(x == y, "%s differs: %r vs %r" % (path, x, y))
        elif isinstance(x, (int, float)):
            scale = max(abs(x), abs(y), 1e-300)
            worst = max(worst, abs(x - y) / scale if x != y else 0.0)

    walk(a, b, "functions")
    check(worst <= relative, "ETF sets differ by %.3g (relative), more than %.3g" % (worst, relative))
    return worst


def timed(function, repeat=1):
    """Mean wall time of function() in seconds over repeat calls."""
    start = time.perf_counter()
    for _ in range(repeat):
        function()
    return (time.perf_counter() - start) / repeat


def engine_view(simple, size=(400, 400)):
    """A render view with the camera used by every plugin test."""
    view = simple.CreateRenderView()
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.Background = [0.0, 0.0, 0.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.CameraFocalPoint = [127.5, 127.5, 63.5]
    view.CameraPosition = [127.5 + 300.0, 127.5 - 520.0, 63.5 + 300.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    return view


def fit_volume(simple, make_filter, path):
    """Reads the .nhdr at path, fits it with make_filter (the plugin's
    GaussianMixtureHistogram, which LoadPlugin defines in the script's
    namespace) on its ImageFile array, and returns (reader, filter, the
    fitted set's JSON text); fails when the filter gives no set."""
    reader = simple.NrrdReader(FileName=path)
    reader.UpdatePipeline()
    fit = make_filter(Input=reader)
    fit.Scalars = ["POINTS", "ImageFile"]
    fit.UpdatePipeline()
    fit.UpdatePropertyInformation()
    fitted = fit.GetProperty("TransferFunctionJSON").GetElement(0)
    check(fitted, "no ETF set from the filter")
    return reader, fit, fitted


def show_etf_volume(simple, source, view, json_text):
    display = simple.Show(source, view)
    display.Representation = "Ellipsoidal Gaussian Volume"
    simple.ColorBy(display, ("POINTS", "ImageFile"))
    display.ETFSet = json_text
    # The representation starts as the mapper does (ADAPTIVE, AUTOMATIC gradient source).
    if display.IntegrationMode != "Adaptive" or display.GradientMagnitudeSource != "Automatic":
        raise AssertionError("representation defaults %s / %s, not the mapper's Adaptive / Automatic"
                             % (display.IntegrationMode, display.GradientMagnitudeSource))
    display.IntegrationMode = "Analytic"
    # The unit distance the filter's suggested opacities are meant for
    # (vtkGMMHistogramFilter::OpacityUnitDistance). Set explicitly: ParaView
    # derives its default from the data, and under pvbatch --sym it stays 1
    # while serial gets 1.89 for the Engine (a 20% brighter MPI picture).
    display.ScalarOpacityUnitDistance = 1.0
    return display
