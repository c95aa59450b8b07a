"""The paper's Fig. 7 exploration of the tooth, recorded as an event log.

    python3 Examples/Python/tooth_fig7.py [OUTPUT_DIR]

Builds the explorer as etf-explore does (the tooth fitted with the defaults,
seed 1; window 1200 x 750, strip 150, sample distance 1), then performs the
figure's steps with the mouse and keys, each one through the explorer's
interactor (display-less) as a user's events would arrive:
  (a) the automatic ETFs;
  (b) delete the noisy one: click the wide high-gradient ETF, press x;
  (c) move one onto the pulp: drag the low-value ETF to (110, 25) on the
      histogram, shrink its minor axis (handle drag), rotate it (rotation
      handle drag);
  (d) subdivide the dentin ETF: click it, press d.
Every event goes into tooth-fig7.log (vtkInteractorEventRecorder format), so
    etf-explore Data/tooth_ct.nhdr --sample-distance 1 --replay tooth-fig7.log
replays the same session; the explorer window after each step is written to
tooth-fig7-{a,b,c,d}.png and the final set to tooth-fig7-etf.json.
"""
import math
import os
import sys
sys.path.insert(0, "build/lib/python3/dist-packages")
import vtkmodules.vtkRenderingOpenGL2, vtkmodules.vtkRenderingContextOpenGL2  # noqa: E401,F401
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter
from vtkmodules.vtkRenderingUI import vtkGenericRenderWindowInteractor
from vtkmodules.vtkRenderingCore import vtkInteractorEventRecorder as Recorder
from vtketf import (vtkETFVolumeReader, vtkGMMHistogramFilter, vtkETFExplorer, vtkETFJSONWriter,
                    vtkEllipsoidalGaussianTransferFunction)

out = sys.argv[1] if len(sys.argv) > 1 else "Documentation/images"
os.makedirs(out, exist_ok=True)
reader = vtkETFVolumeReader(); reader.SetFileName("Data/tooth_ct.nhdr")
fit = vtkGMMHistogramFilter(); fit.SetInputConnection(reader.GetOutputPort())
fit.SetSeed(1); fit.SetMaximumNumberOfComponents(6); fit.Update()
etfs = vtkEllipsoidalGaussianTransferFunction(); etfs.DeepCopy(fit.GetTransferFunction())

W, H = 1200, 750
window = vtkRenderWindow(); window.SetSize(W, H); window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
explorer = vtkETFExplorer()
explorer.SetInputData(reader.GetOutput()); explorer.SetTransferFunction(etfs)
explorer.SetMixtureFilter(fit); explorer.SetSampleDistance(1.0)
explorer.SetRenderWindow(window); explorer.ResetCamera()
interactor = vtkGenericRenderWindowInteractor(); explorer.SetupInteractor(interactor)
interactor.Initialize(); explorer.Render()
editor = explorer.GetEditor()
log = []


def play(lines):
    recorder = Recorder(); recorder.SetInteractor(interactor); recorder.ReadFromInputStringOn()
    recorder.SetInputString("# StreamVersion 1.1\n" + "\n".join(lines) + "\n"); recorder.Play()
    log.extend(lines)


def window_pixel(scene):
    vp = explorer.GetEditorRenderer().GetViewport()
    return (int(round(scene[0])) + int(vp[0] * W + 0.5), int(round(scene[1])) + int(vp[1] * H + 0.5))


def pixel(feature):
    scene = [0.0, 0.0]; editor.FeatureToScene(list(feature), scene)
    return window_pixel(scene)


def handle(kind, sign):
    scene = [0.0, 0.0]; editor.GetHandlePosition(kind, sign, scene)
    return window_pixel(scene)


def event(name, p, modifiers=0, code=0, sym="0"):
    return "%s %d %d %d %d %d %s" % (name, p[0], p[1], modifiers, code, 1 if code else 0, sym)


def drag(p0, p1, moves=15):
    lines = [event("MouseMoveEvent", p0), event("LeftButtonPressEvent", p0)]
    for i in range(1, moves + 1):
        lines.append(event("MouseMoveEvent", (p0[0] + (p1[0] - p0[0]) * i // moves,
                                              p0[1] + (p1[1] - p0[1]) * i // moves)))
    play(lines + [event("LeftButtonReleaseEvent", p1)])


def click_key(p, char):
    """Click at p (selects the ETF there), then press char over it."""
    play([event("MouseMoveEvent", p), event("LeftButtonPressEvent", p),
          event("LeftButtonReleaseEvent", p)] +
         [event(e, p, 0, ord(char), char) for e in ("KeyPressEvent", "CharEvent", "KeyReleaseEvent")])


def snapshot(name):
    grab = vtkWindowToImageFilter(); grab.SetInput(window); grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff(); grab.Update()
    png = vtkPNGWriter(); png.SetFileName(os.path.join(out, name)); png.SetInputData(grab.GetOutput())
    png.Write(); print("wrote", os.path.join(out, name))


def find(test):
    """Index of the visible ETF with the largest test(center, radii) score."""
    best = max((j for j in range(etfs.GetNumberOfFunctions()) if etfs.GetVisibility(j)),
               key=lambda j: test(etfs.GetCenter(j), etfs.GetRadii(j)))
    return best


snapshot("tooth-fig7-a.png")
# (b) the noisy ETF: the widest one over high gradients (boundary noise); click, x.
noisy = find(lambda c, r: c[1] * r[0])
click_key(pixel(etfs.GetCenter(noisy)), "x")
print("(b) deleted ETF %d; %d left" % (noisy, etfs.GetNumberOfFunctions()))
explorer.Render(); snapshot("tooth-fig7-b.png")
# (c) the low-value ETF onto the pulp: move, shrink its minor axis, rotate.
mover = find(lambda c, r: -c[0])
drag(pixel(etfs.GetCenter(mover)), pixel((110.0, 25.0)))
p = handle(1, 1); c = pixel(etfs.GetCenter(mover))
drag(p, (c[0] + (p[0] - c[0]) * 6 // 10, c[1] + (p[1] - c[1]) * 6 // 10))
p = handle(2, 1); c = pixel(etfs.GetCenter(mover))
a = math.atan2(p[1] - c[1], p[0] - c[0]) + math.radians(20.0); r = math.hypot(p[0] - c[0], p[1] - c[1])
drag(p, (int(c[0] + r * math.cos(a)), int(c[1] + r * math.sin(a))))
print("(c) ETF %d at %s, radii %s, angle %.1f" % (mover, etfs.GetCenter(mover), etfs.GetRadii(mover),
                                              etfs.GetAngle(mover)))
explorer.Render(); snapshot("tooth-fig7-c.png")
# (d) subdivide the dentin ETF: the visible one owning most voxels; click, d.
dentin = max((j for j in range(etfs.GetNumberOfFunctions()) if etfs.GetVisibility(j)),
             key=editor.GetVoxelFraction)
click_key(pixel(etfs.GetCenter(dentin)), "d")
print("(d) subdivided ETF %d; %d ETFs" % (dentin, etfs.GetNumberOfFunctions()))
explorer.Render(); snapshot("tooth-fig7-d.png")
with open(os.path.join(out, "tooth-fig7.log"), "w") as f:
    f.write("# StreamVersion 1.1\n" + "\n".join(log) + "\n")
writer = vtkETFJSONWriter(); writer.SetFileName(os.path.join(out, "tooth-fig7-etf.json"))
writer.WriteSet(etfs); print("wrote", os.path.join(out, "tooth-fig7.log"), "and the set")
