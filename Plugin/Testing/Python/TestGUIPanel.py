"""paraview GUI (--script, under Xvfb): the ETF editor dock panel.

Loads the server and GUI plugins, opens the Engine, applies the Gaussian
Mixture Histogram filter, shows the Engine with the Ellipsoidal Gaussian
Volume representation and the fitted set, finds the panel (object name pqETFEditorDock, the class name ParaView gives a plugin dock)
and edits through its editor with synthesized Qt key events (QTest, which
also sends the ShortcutOverride events ParaView's menu shortcuts see).

Asserts: the panel shows the set (status "N ETFs"); "n" then "+" makes ETF 0
1.25 times as opaque in the representation's ETFSet, the others unchanged;
Ctrl+Z in the panel restores ETF 0's opacity (and not ParaView's Edit > Undo:
the representation type stays); Ctrl+Shift+Z redoes it; "v" hides ETF 0;
the rendered view changes with the edits (RMSE > 1 level). Then saves a
screenshot of the window with the panel.

Run by run-paraview-gui.sh with ETF_GUI_* environment variables; the result
goes to $ETF_GUI_RESULT ("PASS" or "FAIL: why"), then the process exits.
"""
import json
import os
import sys
import time
import traceback



def main():
    # --script runs this file without __file__: its folder comes from the wrapper.
    sys.path.insert(0, os.environ["ETF_GUI_PYTHON_DIR"])
    from PyQt5 import QtCore, QtGui, QtWidgets
    from PyQt5.QtTest import QTest
    from paraview import simple

    import etf_pv_testing as t

    app = QtWidgets.QApplication.instance()
    t.check(app is not None, "no QApplication in this process")

    def pump(seconds=0.5):
        end = time.time() + seconds
        while time.time() < end:
            app.processEvents()
            time.sleep(0.02)

    simple.LoadPlugin(os.environ["ETF_GUI_PLUGIN"], remote=False, ns=globals())
    simple.LoadPlugin(os.environ["ETF_GUI_PANEL_PLUGIN"], remote=False, ns=globals())
    pump()

    window = next((w for w in app.topLevelWidgets() if isinstance(w, QtWidgets.QMainWindow)), None)
    t.check(window is not None, "no main window")
    window.resize(1400, 880)
    window.move(0, 0)
    dock = window.findChild(QtWidgets.QDockWidget, "pqETFEditorDock")
    t.check(dock is not None, "the ETF editor dock panel is not in the main window (docks: %s)" % [
        (d.objectName(), d.windowTitle()) for d in window.findChildren(QtWidgets.QDockWidget)])
    dock.show()
    dock.raise_()
    window.resizeDocks([dock], [560], QtCore.Qt.Horizontal)
    editor = dock.findChild(QtWidgets.QWidget, "ETFEditorView")
    status = dock.findChild(QtWidgets.QLabel, "ETFEditorStatus")
    t.check(editor is not None and status is not None, "the panel has no editor view / status")

    reader, fit, fitted = t.fit_volume(
        simple, GaussianMixtureHistogram, os.environ["ETF_GUI_DATA"])  # noqa: F821 (LoadPlugin defines it)

    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    display = t.show_etf_volume(simple, reader, view, fitted)
    simple.Hide(fit, view)
    view.CameraFocalPoint = [127.5, 127.5, 63.5]
    view.CameraPosition = [127.5 + 300.0, 127.5 - 520.0, 63.5 + 300.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.SetActiveView(view)
    simple.SetActiveSource(reader)
    simple.Render(view)
    pump(1.5)

    count = len(json.loads(fitted)["functions"])
    t.check(status.text().startswith("%d ETFs on NrrdReader1" % count),
            "panel status %r, expected %d ETFs" % (status.text(), count))

    def functions():
        return json.loads(display.ETFSet)["functions"]

    def key(k, modifiers=QtCore.Qt.NoModifier):
        editor.setFocus()
        QTest.keyClick(editor, k, modifiers)
        pump(0.3)

    def shot(name):
        path = os.path.join(os.environ["ETF_GUI_TEMP"], name)
        simple.SaveScreenshot(path, view, ImageResolution=[300, 300])
        return t.read_png(path)

    before = functions()
    image_before = shot("gui_panel_before.png")
    key("n")  # select ETF 0
    key(QtCore.Qt.Key_Plus)  # its peak opacity x 1.25
    after = functions()
    t.check(len(after) == len(before), "the edit changed the number of ETFs")
    old, new = before[0]["peakOpacity"], after[0]["peakOpacity"]
    expected = min(1.0, old * 1.25) if old > 0 else 0.01
    t.check(abs(new - expected) < 1e-9,
            "ETF 0 opacity %.6g -> %.6g, expected %.6g" % (old, new, expected))
    for i in range(1, len(before)):
        t.check(after[i] == before[i], "ETF %d changed by an edit of ETF 0" % i)

    key(QtCore.Qt.Key_Z, QtCore.Qt.ControlModifier)
    t.check(abs(functions()[0]["peakOpacity"] - old) < 1e-12,
            "Ctrl+Z in the panel did not restore ETF 0's opacity")
    t.check(display.Representation == "Ellipsoidal Gaussian Volume",
            "Ctrl+Z reached ParaView's undo (representation is %r)" % display.Representation)
    key(QtCore.Qt.Key_Z, QtCore.Qt.ControlModifier | QtCore.Qt.ShiftModifier)
    t.check(abs(functions()[0]["peakOpacity"] - expected) < 1e-9, "Ctrl+Shift+Z did not redo")

    visible = before[0]["visible"]
    key("v")
    t.check(functions()[0]["visible"] == (not visible), "v did not toggle ETF 0's visibility")
    image_after = shot("gui_panel_after.png")
    _, _, rmse = t.image_difference(image_after, image_before)
    t.check(rmse > 1.0, "the panel's edits did not change the rendered view (RMSE %.2f)" % rmse)
    key("v")  # visible again, for the screenshot
    for _ in range(3):  # select ETF 3 (the body material), for the screenshot
        key("n")

    simple.Render(view)
    pump(2.0)
    screen = QtGui.QGuiApplication.primaryScreen()
    frame = window.frameGeometry()
    picture = screen.grabWindow(0, frame.x(), frame.y(), frame.width(), frame.height())
    out = os.environ.get("ETF_GUI_SCREENSHOT", "")
    if out:
        t.check(picture.save(out), "cannot save " + out)
    return "PASS: %d ETFs; ETF 0 opacity %.4g -> %.4g -> undo -> redo; visibility toggled; view RMSE %.2f" % (
        count, old, new, rmse)


result = None
try:
    result = main()
except Exception:
    result = "FAIL: " + traceback.format_exc().replace("\n", " | ")
print(result, flush=True)
with open(os.environ["ETF_GUI_RESULT"], "w") as f:
    f.write(result + "\n")
os._exit(0)
