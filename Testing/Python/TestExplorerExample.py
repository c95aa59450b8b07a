"""Runs Examples/Python/explorer.py as written (--offscreen, the Engine) and
checks what it built: one thumbnail per ETF at the first frame and exactly one
more after its edit of ETF 0; the edit reached the mapper with no shader
build; the 3D viewport shows the volume (bright pixels) over a clear
background (the corners stay black); the editor and strip got their
viewports."""
import os
import runpy
import sys

from etf_test_support import check, exit_code

top = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
os.chdir(top)
sys.argv = ["explorer.py", "Data/engine_ct.nhdr", "--offscreen"]
example = runpy.run_path(os.path.join(top, "Examples", "Python", "explorer.py"))
explorer, etfs, window = example["explorer"], example["etfs"], example["window"]

n = etfs.GetNumberOfFunctions()
renders = explorer.GetPreviewStrip().GetPreviews().GetNumberOfPreviewRenders()
check(n >= 2, "the fit gave several ETFs (%d)" % n)
check(renders == n + 1, "thumbnails: %d at first, then one more (got %d)" % (n, renders))
check(explorer.GetNumberOfFrames() == 2, "two frames (got %d)" % explorer.GetNumberOfFrames())
check(explorer.GetMapper().GetNumberOfShaderBuilds() == 1, "the edit rebuilt no shader")

from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
w, h = window.GetSize()
vx0, vy0 = 0, int(round(explorer.GetVolumeRenderer().GetViewport()[1] * h))
pixels = vtkUnsignedCharArray()
window.GetPixelData(vx0, vy0, w // 2 - 1, h - 1, 0, pixels, 0)
values = [pixels.GetValue(i) for i in range(0, pixels.GetNumberOfValues(), 3 * 97)]
check(max(values) > 100, "the 3D view shows the volume (max %d)" % max(values))
corner = vtkUnsignedCharArray()
window.GetPixelData(vx0, h - 20, vx0 + 19, h - 1, 0, corner, 0)
check(max(corner.GetValue(i) for i in range(corner.GetNumberOfValues())) < 8,
      "no fog over the air in the view's corner")
check(explorer.GetEditorRenderer().GetViewport()[0] == 0.5, "the editor on the right half")
sys.exit(exit_code())
