"""The README's first Python example, run exactly as written (the code block
that starts with "# README example: first picture"), from the repository root.
Its picture must show the Engine and not fog: the box's corners stay black
(no ETF fogs the air around the object), the centre shows the materials, and
the image matches Testing/Data/Baseline/ReadmeFirstPicture.png (RMSE <= 2
grey levels; ETF_UPDATE_BASELINES=1 writes it). With the paper's settings
(counts, opacity = weight: the old default) the same code drew an opaque
green box: corners at 245 of 255. Exits non-zero on failure.
"""
import os
import re
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

from etf_test_support import check, exit_code

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BASELINE = os.path.join(ROOT, "Testing", "Data", "Baseline", "ReadmeFirstPicture.png")
MARKER = "# README example: first picture"


def example_code():
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        text = f.read()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", text, re.S) if b.startswith(MARKER)]
    if len(blocks) != 1:
        sys.exit("expected exactly one README block starting with %r, found %d" % (MARKER, len(blocks)))
    return blocks[0]


def grab(window):
    grabber = vtkWindowToImageFilter()
    grabber.SetInput(window)
    grabber.SetInputBufferTypeToRGB()
    grabber.ReadFrontBufferOff()
    grabber.ShouldRerenderOff()
    grabber.Update()
    image = grabber.GetOutput()
    w, h, _ = image.GetDimensions()
    return image, vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 3).astype(float)


def main():
    os.chdir(ROOT)
    namespace = {"__name__": "readme_example"}
    exec(compile(example_code(), "README.md", "exec"), namespace)
    image, rgb = grab(namespace["window"])
    h, w, _ = rgb.shape
    corner = max(rgb[:20, :20].max(), rgb[:20, -20:].max(), rgb[-20:, :20].max(), rgb[-20:, -20:].max())
    centre = rgb[h // 4: 3 * h // 4, w // 4: 3 * w // 4].mean()
    print("corners max %.1f, centre mean %.1f" % (corner, centre))
    check(corner <= 8.0, "the air around the Engine stays clear (corners max %.1f <= 8)" % corner)
    check(centre >= 20.0, "the centre shows the materials (mean %.1f >= 20)" % centre)

    if os.environ.get("ETF_UPDATE_BASELINES") == "1":
        writer = vtkPNGWriter()
        writer.SetFileName(BASELINE)
        writer.SetInputData(image)
        writer.Write()
        print("wrote " + BASELINE)
    reader = vtkPNGReader()
    reader.SetFileName(BASELINE)
    reader.Update()
    bw, bh, _ = reader.GetOutput().GetDimensions()
    baseline = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).reshape(bh, bw, -1)[:, :, :3]
    check(baseline.shape == rgb.shape, "baseline size %s == image size %s" % (baseline.shape, rgb.shape))
    if baseline.shape == rgb.shape:
        rmse = float(np.sqrt(np.mean((baseline.astype(float) - rgb) ** 2)))
        flipped = float(np.sqrt(np.mean((baseline[::-1].astype(float) - rgb) ** 2)))
        print("RMSE against the baseline %.3f levels (flipped baseline: %.1f)" % (rmse, flipped))
        check(rmse <= 2.0, "RMSE %.3f <= 2 grey levels" % rmse)
        check(flipped > 2.0, "a flipped baseline fails (%.1f)" % flipped)
    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
