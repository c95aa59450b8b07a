"""The explorer from vtketf classes: 3D view, histogram editor, preview strip.

    python3 Examples/Python/explorer.py [VOLUME] [--offscreen]

VOLUME is anything vtkETFVolumeReader opens (its list:
vtkETFVolumeReader.GetSupportedExtensions()); the Engine CT by default. --offscreen
renders without showing a window (what Testing/Python/TestExplorerExample.py
runs): one frame, one edit, one more frame.
"""
import sys
sys.path.insert(0, "build/lib/python3/dist-packages")  # the build tree's vtketf
import vtkmodules.vtkRenderingOpenGL2, vtkmodules.vtkRenderingContextOpenGL2  # noqa: E401,F401
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderWindowInteractor
from vtketf import (vtkETFVolumeReader, vtkGMMHistogramFilter, vtkETFExplorer,
                    vtkEllipsoidalGaussianTransferFunction)

args = [a for a in sys.argv[1:] if not a.startswith("--")]
offscreen = "--offscreen" in sys.argv
reader = vtkETFVolumeReader(); reader.SetFileName(args[0] if args else "Data/engine_ct.nhdr")
fit = vtkGMMHistogramFilter(); fit.SetInputConnection(reader.GetOutputPort()); fit.Update()
etfs = vtkEllipsoidalGaussianTransferFunction()
etfs.DeepCopy(fit.GetTransferFunction())  # the editor edits a copy (it refits through fit)

window = vtkRenderWindow(); window.SetSize(1200, 750); window.SetOffScreenRendering(offscreen)
explorer = vtkETFExplorer()
explorer.SetInputData(reader.GetOutput()); explorer.SetTransferFunction(etfs)
explorer.SetMixtureFilter(fit); explorer.SetRenderWindow(window); explorer.ResetCamera()
if offscreen:  # a frame, an edit of ETF 0, the next frame: only its thumbnail re-renders
    explorer.Render(); etfs.Translate(0, 5.0, 0.0); explorer.Render()
else:
    interactor = vtkRenderWindowInteractor(); explorer.SetupInteractor(interactor)
    interactor.Initialize(); explorer.Render(); interactor.Start()
