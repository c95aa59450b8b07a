"""mpiexec -n N pvbatch --sym: the distributed histogram and fit against the
serial reference (TestSerialBatch's outputs in --temp), and the composited
image against the serial image.

Asserts, on every rank: the rank holds a piece, not the whole volume (the
distribution is real); its own fit (the filter object of this rank) is the
serial ETF set (same count, every number within 1e-9 relative: the bin
centroids are sums in another order). On rank 0: the histogram equals the
serial one bit for bit; the composited image differs from the serial one by
at most 2% of pixels off by more than 8/255 and an RMSE of 3 levels (measured
0.6% / 1.0% on 2 / 3 ranks; the causes in Documentation/paraview.md).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkParallelCore import vtkMultiProcessController

import etf_pv_testing as t

args = t.arguments()
simple.LoadPlugin(args.plugin, remote=False, ns=globals())
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
t.check(ranks > 1, "run this under mpiexec -n 2 or more with --sym")

reader = simple.NrrdReader(FileName=args.data)
reader.UpdatePipeline()
fit = GaussianMixtureHistogram(Input=reader)  # noqa: F821 (LoadPlugin defines it)
fit.Scalars = ["POINTS", "ImageFile"]
seconds_histogram_fit = t.timed(fit.UpdatePipeline)

local = fit.GetClientSideObject()  # this rank's filter (--sym: every rank runs the script)
local_etfs = local.GetOutputDataObject(1).GetFieldData().GetAbstractArray("ETFSetJSON").GetValue(0)
piece = local.GetInputDataObject(0, 0)
t.check(0 < piece.GetNumberOfPoints() < 256 * 256 * 128,
        "rank %d holds %d points: not a piece" % (rank, piece.GetNumberOfPoints()))
ghosts = piece.GetPointData().GetArray("vtkGhostType")
t.check(ghosts is not None, "rank %d: no ghost layer (vtkGhostType) on the piece" % rank)
with open(os.path.join(args.temp, "pv_serial_etfs.json")) as f:
    serial_etfs = f.read()
difference = t.compare_etf_sets(local_etfs, serial_etfs, 1e-9)
print("rank %d/%d: piece extent %s (%d points), fit = serial within %.2g" % (
    rank, ranks, piece.GetExtent(), piece.GetNumberOfPoints(), difference))

view = t.engine_view(simple)
display = t.show_etf_volume(simple, reader, view, local_etfs)
simple.Render(view)
seconds_frame = t.timed(lambda: simple.Render(view), repeat=3)
screenshot = os.path.join(args.temp, "pv_mpi%d.png" % ranks)
simple.SaveScreenshot(screenshot, view, ImageResolution=[400, 400])

if rank == 0:
    histogram = vtk_to_numpy(local.GetOutputDataObject(0).GetPointData().GetArray("Count"))
    serial = np.load(os.path.join(args.temp, "pv_serial_histogram.npy"))
    t.check(histogram.shape == serial.shape and np.array_equal(histogram, serial),
            "the %d-rank histogram differs from the serial one in %d bins" % (
                ranks, int((histogram != serial).sum()) if histogram.shape == serial.shape else -1))
    off, worst, rmse = t.image_difference(t.read_png(screenshot), t.read_png(os.path.join(args.temp, "pv_serial.png")))
    print("composited %d ranks vs serial: %.3f%% pixels > 8/255, max %d/255, RMSE %.2f" % (
        ranks, 100 * off, worst, rmse))
    print("timing %d ranks: histogram + fit %.3f s, frame %.3f s" % (ranks, seconds_histogram_fit, seconds_frame))
    # Tolerance and its causes: Documentation/paraview.md ("Compositing").
    t.check(off <= 0.02 and rmse <= 3.0, "composited image differs from serial beyond the tolerance")
