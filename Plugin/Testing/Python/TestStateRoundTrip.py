"""pvpython: load the plugin, apply the filter, show the volume with the
Ellipsoidal Gaussian Volume representation, edit an ETF from Python, save a
screenshot and a .pvsm state, reset the session, load the state and render
again.

Asserts: the edit (ETF 0 moved and made more opaque, an ETF hidden) changes
the picture (RMSE > 1 level vs before the edit), so the image compare below
can fail; the state file holds the edited set; after loading the state the
representation's ETF Set is the edited JSON text, its Integration Mode and
Sample Distance are restored, and the picture is the edited one (at most
0.1% of pixels off by more than 8/255, RMSE <= 1).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview import simple

import etf_pv_testing as t

args = t.arguments()
simple.LoadPlugin(args.plugin, remote=False, ns=globals())

reader, fit, fitted = t.fit_volume(simple, GaussianMixtureHistogram, args.data)  # noqa: F821 (LoadPlugin defines it)

view = t.engine_view(simple)
display = t.show_etf_volume(simple, reader, view, fitted)
display.IntegrationMode = "Numerical"
display.GradientMagnitudeSource = "Uploaded Per Voxel"
display.ETFSampleDistance = 0.7
simple.Render(view)
before = os.path.join(args.temp, "pv_state_before_edit.png")
simple.SaveScreenshot(before, view, ImageResolution=[400, 400])

# The edit, from Python: through the JSON text of the set.
doc = json.loads(fitted)
visible = [i for i, f in enumerate(doc["functions"]) if f["visible"]]
t.check(len(visible) >= 2, "need two visible ETFs to edit")
first = doc["functions"][visible[0]]
first["center"][0] += 0.25 * (first["covariance"][0] ** 0.5)
first["peakOpacity"] = min(1.0, first["peakOpacity"] * 2.0)
doc["functions"][visible[1]]["visible"] = False
edited = json.dumps(doc, indent=2)
display.ETFSet = edited
simple.Render(view)
shot = os.path.join(args.temp, "pv_state_edited.png")
simple.SaveScreenshot(shot, view, ImageResolution=[400, 400])
_, _, edit_rmse = t.image_difference(t.read_png(shot), t.read_png(before))
t.check(edit_rmse > 1.0, "the edit did not change the picture (RMSE %.2f)" % edit_rmse)

state = os.path.join(args.temp, "pv_state.pvsm")
simple.SaveState(state)
with open(state) as f:
    t.check("ETFSet" in f.read(), "the state file has no ETFSet property")

simple.ResetSession()
simple.LoadPlugin(args.plugin, remote=False, ns=globals())
simple.LoadState(state)
view = simple.GetActiveViewOrCreate("RenderView")
view.ViewSize = [400, 400]
restored = None
for (name, _), proxy in simple.GetSources().items():
    if proxy.GetXMLName() == "NrrdReader":
        restored = simple.GetDisplayProperties(proxy, view)
t.check(restored is not None, "no reader display in the loaded state")
t.check(restored.Representation == "Ellipsoidal Gaussian Volume", "representation type not restored: %s" % restored.Representation)
t.check(restored.ETFSet == edited, "the ETF Set was not restored as saved")
t.check(restored.IntegrationMode == "Numerical", "integration mode not restored")
t.check(restored.GradientMagnitudeSource == "Uploaded Per Voxel", "gradient magnitude source not restored")
t.check(abs(restored.ETFSampleDistance - 0.7) < 1e-12, "sample distance not restored")
simple.Render(view)
again = os.path.join(args.temp, "pv_state_reloaded.png")
simple.SaveScreenshot(again, view, ImageResolution=[400, 400])
off, worst, rmse = t.image_difference(t.read_png(again), t.read_png(shot))
print("reloaded vs saved: %.3f%% pixels > 8/255, max %d, RMSE %.2f (edit changed RMSE %.2f)" % (
    100 * off, worst, rmse, edit_rmse))
t.check(off <= 0.001 and rmse <= 1.0, "the reloaded state renders differently")
