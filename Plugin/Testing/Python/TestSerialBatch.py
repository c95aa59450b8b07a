"""Serial pvbatch: the filter and the representation, and the reference the
MPI tests compare with (written into --temp).

Asserts: the plugin's filter and representation type exist; the histogram
counts every voxel of the Engine exactly once (sum = 256*256*128 - skipped);
the fit has 2..6 components whose JSON set parses and has the same number of
ETFs as the component table; the rendered image shows the Engine (foreground
between 10% and 90% of the view) and matches the baseline image within the
baseline tolerance (RMSE <= 3 levels, <= 1% of pixels off by more than 8/255).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

import etf_pv_testing as t

args = t.arguments()
simple.LoadPlugin(args.plugin, remote=False, ns=globals())

reader = simple.NrrdReader(FileName=args.data)
reader.UpdatePipeline()
fit = GaussianMixtureHistogram(Input=reader)  # noqa: F821 (LoadPlugin defines it)
fit.Scalars = ["POINTS", "ImageFile"]
seconds_fit = t.timed(fit.UpdatePipeline)
fit.UpdatePropertyInformation()
etfs = fit.GetProperty("TransferFunctionJSON").GetElement(0)
t.check(etfs, "the filter gave no ETF set (TransferFunctionJSON empty)")

local = fit.GetClientSideObject()
histogram = vtk_to_numpy(local.GetOutputDataObject(0).GetPointData().GetArray("Count"))
components = local.GetOutputDataObject(1)
voxels = 256 * 256 * 128
fit.UpdatePropertyInformation()
skipped = fit.GetProperty("NumberOfSkippedVoxels").GetElement(0)
t.check(histogram.shape == (256 * 256,), "histogram has %s bins" % (histogram.shape,))
t.check(int(histogram.sum()) == voxels - skipped,
        "histogram counts %d voxels, the Engine has %d (%d skipped)" % (histogram.sum(), voxels, skipped))
k = components.GetNumberOfRows()
t.check(2 <= k <= 6, "%d components (expected 2..6)" % k)
t.check(len(json.loads(etfs)["functions"]) == k, "the JSON set and the table disagree on k")

view = t.engine_view(simple)
display = t.show_etf_volume(simple, reader, view, etfs)
simple.Render(view)
seconds_frame = t.timed(lambda: simple.Render(view), repeat=3)
screenshot = os.path.join(args.temp, "pv_serial.png")
simple.SaveScreenshot(screenshot, view, ImageResolution=[400, 400])

image = t.read_png(screenshot)
fg = t.foreground_fraction(image, (0, 0, 0))
t.check(0.10 < fg < 0.90, "the Engine covers %.1f%% of the view" % (100 * fg))
baseline = os.path.join(args.baseline, "EllipsoidalGaussianVolume.png")
if os.path.exists(baseline):
    off, worst, rmse = t.image_difference(image, t.read_png(baseline))
    print("baseline: %.3f%% pixels > 8/255, max %d, RMSE %.2f" % (100 * off, worst, rmse))
    t.check(rmse <= 3.0 and off <= 0.01, "differs from the baseline (%.2f%% pixels, RMSE %.2f)" % (100 * off, rmse))
else:
    raise AssertionError("no baseline " + baseline + " (new image: " + screenshot + ")")

# The reference of the MPI tests.
np.save(os.path.join(args.temp, "pv_serial_histogram.npy"), histogram)
with open(os.path.join(args.temp, "pv_serial_etfs.json"), "w") as out:
    out.write(etfs)
print("serial: %d components, fit (histogram + EM) %.3f s, frame %.3f s" % (k, seconds_fit, seconds_frame))
