"""vtkETFHistogramEditorItem from Python: the editor in a vtkContextView on
the fitted Engine CT, driven by interactor events (a 40-move drag, a handle
drag, a key) and by its public methods (every operation without events),
with the set checked numerically after each and the selection and
interaction events observed from Python.

Run as: python3 TestHistogramEditorPython.py -D <data> -V <baseline> -T <temp>
Exits non-zero on any failure.
"""
import math
import os
import sys

import vtkmodules.vtkInteractionStyle  # noqa: F401 (the interactor style factories)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOImage import vtkNrrdReader
from vtkmodules.vtkViewsContext2D import vtkContextView

from etf_test_support import check, data_dir, exit_code, temp_dir
from vtketf import (vtkEllipsoidalGaussianTransferFunction, vtkETFHistogramEditorItem,
                    vtkGMMHistogramFilter)

data = data_dir()
temporary = temp_dir()

reader = vtkNrrdReader()
reader.SetFileName(os.path.join(data, "engine_ct.nhdr"))
fit = vtkGMMHistogramFilter()
fit.SetInputConnection(reader.GetOutputPort())
fit.Update()
etfs = vtkEllipsoidalGaussianTransferFunction()
etfs.DeepCopy(fit.GetTransferFunction())       # the editor edits a copy, not the output

editor = vtkETFHistogramEditorItem()
editor.SetTransferFunction(etfs)
editor.SetHistogram(fit.GetOutputDataObject(vtkGMMHistogramFilter.OUTPUT_HISTOGRAM))
editor.SetMixtureFilter(fit)
view = vtkContextView()
view.GetScene().AddItem(editor)
view.GetRenderWindow().SetSize(800, 600)
interactor = view.GetInteractor()
interactor.Initialize()
view.Render()

seen = {"start": 0, "move": 0, "end": 0, "selection": []}
editor.AddObserver(vtkCommand.StartInteractionEvent, lambda o, e: seen.__setitem__("start", seen["start"] + 1))
editor.AddObserver(vtkCommand.InteractionEvent, lambda o, e: seen.__setitem__("move", seen["move"] + 1))
editor.AddObserver(vtkCommand.EndInteractionEvent, lambda o, e: seen.__setitem__("end", seen["end"] + 1))
editor.AddObserver(vtkCommand.SelectionChangedEvent,
                   lambda o, e: seen["selection"].append(o.GetSelectedFunction()))


def mouse(event, x, y, ctrl=0, shift=0):
    interactor.SetEventInformation(x, y, ctrl, shift)
    interactor.InvokeEvent(event)


def pixel(feature):
    x, y = [0.0, 0.0], feature
    editor.FeatureToScene(list(feature), x)
    return int(round(x[0])), int(round(x[1]))


plot = [0.0] * 4
editor.GetPlotRectangle(plot)
x0, x1, y0, y1 = editor.GetViewRange()
per_pixel = ((x1 - x0) / plot[2], (y1 - y0) / plot[3])

# A hand-made ETF in the middle; a 40-move drag of (-50, +20) pixels from its centre.
j = etfs.AddFunctionFromRadii([0.5 * (x0 + x1), 0.5 * (y0 + y1)], 25 * per_pixel[0] * 3,
                              25 * per_pixel[0], 0.0, 0.3, [1.0, 1.0, 1.0])
before = etfs.GetCenter(j)
steps = etfs.GetNumberOfUndoSteps()
start = pixel(before)
mouse(vtkCommand.LeftButtonPressEvent, *start)
for i in range(1, 41):
    mouse(vtkCommand.MouseMoveEvent, start[0] - round(50 * i / 40), start[1] + round(20 * i / 40))
mouse(vtkCommand.LeftButtonReleaseEvent, start[0] - 50, start[1] + 20)
after = etfs.GetCenter(j)
print("drag: centre moved by (%.9g, %.9g); -50 and +20 pixels are (%.9g, %.9g)"
      % (after[0] - before[0], after[1] - before[1], -50 * per_pixel[0], 20 * per_pixel[1]))
check(editor.GetSelectedFunction() == j and seen["selection"] == [j], "the press selects the ETF")
check(seen["start"] == 1 and seen["move"] == 40 and seen["end"] == 1, "drag events %s" % seen)
check(abs(after[0] - before[0] + 50 * per_pixel[0]) < 1e-9 * (x1 - x0), "drag moves x by 50 pixels")
check(abs(after[1] - before[1] - 20 * per_pixel[1]) < 1e-9 * (y1 - y0), "drag moves y by 20 pixels")
check(etfs.GetNumberOfUndoSteps() == steps + 1, "a 40-move drag is one undo step")
check(etfs.Undo() and etfs.GetCenter(j) == before, "one undo restores the centre")
check(etfs.Redo() and etfs.GetCenter(j) == after, "redo re-applies it")

# The major-axis handle dragged to twice the radius: major x2, minor kept.
r0, r1 = etfs.GetRadii(j)
handle = [0.0, 0.0]
check(editor.GetHandlePosition(0, 1, handle), "the selected ETF has handles")
press = (int(round(handle[0])), int(round(handle[1])))
target = pixel((after[0] + 2 * r0, after[1]))
mouse(vtkCommand.LeftButtonPressEvent, *press)
mouse(vtkCommand.MouseMoveEvent, *target)
mouse(vtkCommand.LeftButtonReleaseEvent, *target)
released = [0.0, 0.0]
editor.SceneToFeature([float(target[0]), float(target[1])], released)
n0, n1 = etfs.GetRadii(j)
print("handle: radii (%.6g, %.6g) -> (%.6g, %.6g)" % (r0, r1, n0, n1))
check(abs(n0 - (released[0] - after[0])) < 1e-9 * r0, "the major radius follows the mouse")
check(abs(n0 / r0 - 2.0) < 0.02 and abs(n1 - r1) < 1e-12 * r1, "major x2, minor kept")

# A key through the interactor: v hides the selected ETF.
interactor.SetEventPosition(400, 300)
interactor.SetKeyEventInformation(0, 0, "v", 1, "v")
interactor.InvokeEvent(vtkCommand.KeyPressEvent)
check(not etfs.GetVisibility(j), "v hides the selected ETF")

# The public methods, without events.
k = etfs.GetNumberOfFunctions()
editor.ToggleSelectedVisibility()
check(etfs.GetVisibility(j), "ToggleSelectedVisibility shows it again")
editor.ToggleSelectedLock()
check(etfs.GetLocked(j), "ToggleSelectedLock")
editor.CycleSelectedColor()
first = [0.0, 0.0, 0.0]
vtkETFHistogramEditorItem.GetPaletteColor(0, first)
check(etfs.GetColor(j) == tuple(first), "CycleSelectedColor gives palette colour 0")
o = etfs.GetPeakOpacity(j)
editor.ChangeSelectedOpacity(2)
check(abs(etfs.GetPeakOpacity(j) - o * 1.25 ** 2) < 1e-15, "ChangeSelectedOpacity(2) = x 1.5625")
editor.SubdivideSelectedFunction()
check(etfs.GetNumberOfFunctions() == k + 1, "SubdivideSelectedFunction")
editor.RemoveSelectedFunction()
check(etfs.GetNumberOfFunctions() == k and editor.GetSelectedFunction() == -1, "RemoveSelectedFunction")
added = editor.AddFunctionAt(100.0, 50.0)
check(added == k and etfs.GetCenter(added) == (100.0, 50.0), "AddFunctionAt")
check(editor.GetReadoutText().startswith("ETF %d" % added), "the readout names the selected ETF")
# EM on the fitted set (after the hand-made ETFs above greedy EM finds no
# candidate that raises the likelihood: Documentation/editor.md).
etfs.DeepCopy(fit.GetTransferFunction())
k = etfs.GetNumberOfFunctions()
etfs.SetLocked(0, True)
kept = (etfs.GetCenter(0), etfs.GetCovariance(0), etfs.GetColor(0), etfs.GetPeakOpacity(0))
steps = etfs.GetNumberOfUndoSteps()
check(editor.InsertComponentByEM() and etfs.GetNumberOfFunctions() == k + 1, "InsertComponentByEM")
check(etfs.GetNumberOfUndoSteps() == steps + 1, "the insertion is one undo step")
check((etfs.GetCenter(0), etfs.GetCovariance(0), etfs.GetColor(0), etfs.GetPeakOpacity(0)) == kept,
      "the locked ETF is kept bit for bit")
check(editor.RefitUnlockedFunctions() and etfs.GetNumberOfFunctions() == k + 1, "RefitUnlockedFunctions")
path = os.path.join(temporary, "TestHistogramEditorPython.json")
editor.SetFileName(path)
saved = [etfs.GetCenter(i) for i in range(etfs.GetNumberOfFunctions())]
check(editor.Save(), "Save")
etfs.RemoveFunction(0)
check(editor.Load() and [etfs.GetCenter(i) for i in range(etfs.GetNumberOfFunctions())] == saved, "Load")
check(editor.Undo() and etfs.GetNumberOfFunctions() == k, "Undo of the load")
check(editor.Redo() and etfs.GetNumberOfFunctions() == k + 1, "Redo of the load")
fractions = [editor.GetVoxelFraction(i) for i in range(etfs.GetNumberOfFunctions())]
check(abs(sum(fractions) - 1.0) < 1e-12, "voxel fractions sum to 1 (%r)" % sum(fractions))
editor.Zoom(2.0, 400.0, 300.0)
z0, z1, _, _ = editor.GetViewRange()
check(abs((z1 - z0) * 2.0 - (x1 - x0)) < 1e-9 * (x1 - x0), "Zoom(2) halves the view")
editor.ResetView()
check(editor.GetViewRange() == (x0, x1, y0, y1), "ResetView")
view.Render()

sys.exit(exit_code())
