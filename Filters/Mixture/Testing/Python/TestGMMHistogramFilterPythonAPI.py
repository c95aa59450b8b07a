"""vtkGMMHistogramFilter's Python API (issue 6 point 8, issue 8 item 11):
out-parameter getters return tuples (GetUsedRange(0) raised TypeError before:
only the two-argument form existed), an axis or a count out of range raises
ValueError (VTK_EXPECTS) where the old filter logged, clamped or returned the
other axis, every public method has its own docstring (the old header's
grouped comments left SetRange, SetSeed and others without one), and the
feature modes are the feature space's."""
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkFloatArray

from etf_test_support import check, echo_passing_checks, exit_code, raises, undocumented_methods
from vtketf import vtkETFFeatureSpace, vtkGMMHistogramFilter


def main():
    echo_passing_checks()

    image = vtkImageData()
    image.SetDimensions(12, 10, 8)
    values = vtkFloatArray()
    values.SetName("density")
    values.SetNumberOfTuples(image.GetNumberOfPoints())
    for i in range(image.GetNumberOfPoints()):
        values.SetValue(i, float((i * 7) % 13))
    image.GetPointData().SetScalars(values)

    gmm = vtkGMMHistogramFilter()
    gmm.SetInputData(image)
    gmm.SetNumberOfBins(32, 16)
    gmm.SetMaximumNumberOfComponents(3)
    gmm.Update()

    check(gmm.GetUsedRange(0) == (0.0, 12.0), "GetUsedRange(0) returns a tuple: %r" % (gmm.GetUsedRange(0),))
    check(len(gmm.GetUsedRange(1)) == 2, "GetUsedRange(1) returns a pair")
    check(gmm.GetNumberOfBins() == (32, 16), "GetNumberOfBins() returns a tuple")
    low, high = gmm.GetUsedRange(1)
    widths = gmm.GetBinWidths()
    check(isinstance(widths, tuple) and widths[0] == 12.0 / 32 and abs(widths[1] - (high - low) / 16) < 1e-12,
          "GetBinWidths() returns a tuple: %r" % (widths,))
    gmm.SetRange(1, 0.0, 5.0)
    check(gmm.GetRange(1) == (0.0, 5.0), "GetRange(1) returns a tuple")

    for call in (lambda: gmm.GetUsedRange(2), lambda: gmm.GetRange(-1), lambda: gmm.SetRange(2, 0.0, 1.0),
                 lambda: gmm.SetAutomaticRange(3, True), lambda: gmm.GetFeatureArrayName(2),
                 lambda: gmm.SetFeatureArray(2, "density", 0)):
        check(raises(ValueError, call), "an axis out of range raises ValueError")
    for k in (0, 65, 100):
        check(raises(ValueError, lambda: gmm.SetMaximumNumberOfComponents(k)),
              "SetMaximumNumberOfComponents(%d) raises ValueError" % k)
    check(gmm.GetMaximumNumberOfComponents() == 3, "the maximum stays as it was")
    check(vtkGMMHistogramFilter.GetComponentLimit() == 64, "the documented limit is 64")
    check(raises(ValueError, lambda: gmm.InsertComponents(0)), "InsertComponents(0) raises ValueError")
    check(raises(ValueError, lambda: gmm.SetNumberOfComponentsToInsert(65)), "65 to insert raises ValueError")

    check(vtkGMMHistogramFilter.TWO_FIELDS == vtkETFFeatureSpace.TWO_FIELDS and
          vtkGMMHistogramFilter.VALUE_GRADIENT_MAGNITUDE == vtkETFFeatureSpace.VALUE_GRADIENT_MAGNITUDE,
          "the feature modes are the feature space's")
    gmm.SetFeatureModeToTwoFields()
    check(gmm.GetFeatureSpace().GetMode() == vtkETFFeatureSpace.TWO_FIELDS, "SetFeatureMode writes the feature space")
    gmm.SetFeatureModeToValueGradientMagnitude()
    gmm.SetAutomaticRange(1, True)
    gmm.Update()
    space = gmm.GetTransferFunction().GetFeatureSpace()
    check(space.GetAxisLabel(0) == "value (density)", "the output set's axis label names the array")

    missing = undocumented_methods(vtkGMMHistogramFilter)
    check(not missing, "every public method has its own docstring (missing: %s)" % missing)

    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
