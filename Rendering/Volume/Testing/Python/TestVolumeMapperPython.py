"""vtkEllipsoidalGaussianVolumeMapper from Python: the import works, the mode
setters and counters are wrapped, and a tiny render (a 16^3 uniform volume
and one white ETF, 64x64 window) gives the closed-form opacity
1 - exp(-tau L exp(-z^2/2)) at the centre pixel. Also (issue 6, points 2, 4
and 8): array getters return tuples, an out-of-range index raises, every
public method of the class has its own docstring, an ETF edit bumps the
mapper's MTime and fires its ModifiedEvent, and the feature space comes from
the ETF set (a two-field space on a one-component input is an error, caught
here). Run under xvfb-run."""
import math
import re
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (factory overrides)
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray, VTK_FLOAT, VTK_STRING
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty

from vtketf import vtkEllipsoidalGaussianTransferFunction, vtkEllipsoidalGaussianVolumeMapper


def main():
    failures = []

    def check(ok, what):
        print(("ok  : " if ok else "FAIL: ") + what)
        if not ok:
            failures.append(what)

    image = vtkImageData()
    image.SetDimensions(16, 16, 16)
    image.AllocateScalars(VTK_FLOAT, 1)
    image.GetPointData().GetScalars().Fill(50.0)

    functions = vtkEllipsoidalGaussianTransferFunction()
    functions.AddFunction((48.0, 0.0), (4.0, 0.0, 4.0), 0.1, (1.0, 1.0, 1.0))  # z = 1

    mapper = vtkEllipsoidalGaussianVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetTransferFunction(functions)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5)
    check(mapper.GetIntegrationMode() == vtkEllipsoidalGaussianVolumeMapper.ADAPTIVE,
          "ADAPTIVE is the initial integration mode")
    mapper.SetIntegrationModeToAnalytic()
    check(mapper.GetIntegrationMode() == vtkEllipsoidalGaussianVolumeMapper.ANALYTIC,
          "integration mode setter wrapped")
    check(mapper.GetAdaptiveThreshold() == 1.0, "adaptive threshold wrapped")
    check(mapper.GetMaximumNumberOfFunctions() == 64, "maximum number of ETFs is 64")

    prop = vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(1.0)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    window = vtkRenderWindow()
    window.SetSize(64, 64)
    window.SetMultiSamples(0)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetFocalPoint(7.5, 7.5, 7.5)
    camera.SetPosition(7.5, 7.5, 60.0)
    camera.SetParallelScale(10.0)
    renderer.ResetCameraClippingRange()
    window.Render()

    pixels = vtkFloatArray()
    window.GetRGBAPixelData(0, 0, 63, 63, 0, pixels)
    alpha = pixels.GetValue(4 * (32 * 64 + 32) + 3)
    tau = -math.log(1.0 - 0.1)
    # Integrated length between L - D and L (from the entry to the last sample), L = 15.
    low = 1.0 - math.exp(-tau * math.exp(-0.5) * 14.5)
    high = 1.0 - math.exp(-tau * math.exp(-0.5) * 15.0)
    check(low - 0.005 < alpha < high + 0.005,
          "centre alpha %.4f in [%.4f, %.4f]" % (alpha, low, high))
    check(mapper.GetNumberOfVolumeUploads() == 1, "one volume upload")

    builds = mapper.GetNumberOfShaderBuilds()
    functions.SetPeakOpacity(0, 0.2)
    window.Render()
    window.GetRGBAPixelData(0, 0, 63, 63, 0, pixels)
    check(pixels.GetValue(4 * (32 * 64 + 32) + 3) > alpha + 0.05, "an opacity edit brightens the image")
    check(mapper.GetNumberOfShaderBuilds() == builds, "the edit rebuilt no shader")

    # Array getters give tuples (VTK_SIZEHINT); indices are checked (VTK_EXPECTS).
    counts = mapper.GetBlockCounts()
    check(isinstance(counts, tuple) and counts == (2, 2, 2),
          "GetBlockCounts() is the tuple %s of the 16^3 volume's 8^3 blocks" % (counts,))
    check(mapper.GetRenderedFunctionIndex(0) == 0, "GetRenderedFunctionIndex(0) is 0")
    try:
        mapper.GetRenderedFunctionIndex(5)
        check(False, "GetRenderedFunctionIndex(5) raises")
    except ValueError:
        check(True, "GetRenderedFunctionIndex(5) raises ValueError")
    check(not hasattr(mapper, "SetFeatureMode"), "no feature mode of the mapper's own")

    # Every public method of the class has its own docstring (besides the
    # signature lines); vtkTypeMacro's methods are VTK's.
    typeMacro = {"IsA", "IsTypeOf", "NewInstance", "SafeDownCast", "GetNumberOfGenerationsFromBase",
                 "GetNumberOfGenerationsFromBaseType"}
    undocumented = []
    for name, method in sorted(vtkEllipsoidalGaussianVolumeMapper.__dict__.items()):
        if name.startswith("_") or name in typeMacro or not callable(method) or name[0].islower():
            continue
        if not hasattr(method, "__doc__") or isinstance(method, type):
            continue
        text = [line for line in (method.__doc__ or "").split("\n")
                if line.strip() and not re.match(r"^(\w+\(|C\+\+:|    )", line)]
        if not text:
            undocumented.append(name)
    check(not undocumented, "every method has a docstring (missing: %s)" % ", ".join(undocumented))

    # An ETF edit: the mapper is newer and says so.
    events = []
    mapper.AddObserver(vtkCommand.ModifiedEvent, lambda caller, event: events.append(event))
    before = mapper.GetMTime()
    functions.Translate(0, 1.0, 0.0)
    check(mapper.GetMTime() > before and len(events) == 1,
          "an ETF edit bumps the mapper's MTime and fires one ModifiedEvent")

    # The feature space is the set's: two fields need two components.
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message)

    mapper.AddObserver(vtkCommand.ErrorEvent, on_error)
    functions.GetFeatureSpace().SetModeToTwoFields()
    window.Render()
    check(len(errors) == 1 and "does not exist" in errors[0],
          "a two-field feature space on a one-component input is an error")
    functions.GetFeatureSpace().SetModeToValueGradientMagnitude()
    window.Render()
    check(len(errors) == 1, "back to value and gradient magnitude: no error")

    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
