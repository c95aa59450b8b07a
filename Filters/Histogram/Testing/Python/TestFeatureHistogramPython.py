"""vtkETFFeatureHistogram from Python (issue 6 point 8): out-parameter getters
return tuples (GetUsedRange(0) raised TypeError before, with only the
two-argument form), an axis out of range raises ValueError (VTK_EXPECTS)
instead of logging and returning the other axis, every public method has its
own docstring, and the histogram of the Engine adds up."""
import os
import sys

from vtkmodules.vtkIOImage import vtkNrrdReader

from etf_test_support import check, data_dir, echo_passing_checks, exit_code, raises, undocumented_methods
from vtketf import vtkETFFeatureHistogram


def main():
    echo_passing_checks()

    reader = vtkNrrdReader()
    reader.SetFileName(os.path.join(data_dir(), "engine_ct.nhdr"))
    histogram = vtkETFFeatureHistogram()
    histogram.SetInputConnection(reader.GetOutputPort())
    histogram.SetNumberOfBins(128, 64)
    histogram.Update()

    used = histogram.GetUsedRange(0)
    check(isinstance(used, tuple) and len(used) == 2, "GetUsedRange(0) returns a 2-tuple: %r" % (used,))
    check(used == (0.0, 255.0), "the Engine's value range is (0, 255): %r" % (used,))
    check(histogram.GetUsedRange(1)[0] == 0.0, "gradient range starts at 0")
    out = [0.0, 0.0]
    histogram.GetUsedRange(1, out)
    check(tuple(out) == histogram.GetUsedRange(1), "the two-argument form still fills a list")
    check(histogram.GetBinWidths() == (255.0 / 128, histogram.GetUsedRange(1)[1] / 64), "GetBinWidths tuple")
    check(histogram.GetNumberOfBins() == (128, 64), "GetNumberOfBins tuple")
    histogram.SetRange(0, 10.0, 20.0)
    check(histogram.GetRange(0) == (10.0, 20.0) and not histogram.GetAutomaticRange(0), "SetRange / GetRange(0)")

    for call in (lambda: histogram.GetUsedRange(2), lambda: histogram.GetRange(-1),
                 lambda: histogram.SetRange(2, 0.0, 1.0), lambda: histogram.SetAutomaticRange(5, True),
                 lambda: histogram.GetAutomaticRange(2)):
        check(raises(ValueError, call), "an axis out of range raises ValueError")

    histogram.SetAutomaticRange(0, True)
    histogram.Update()
    counts = histogram.GetOutput().GetPointData().GetArray("Count")
    total = sum(counts.GetValue(i) for i in range(counts.GetNumberOfTuples()))
    samples = histogram.GetSamplesOutput()
    check(total == reader.GetOutput().GetNumberOfPoints(), "counts add up to the voxels")
    check(samples.GetNumberOfRows() == histogram.GetNumberOfNonEmptyBins(), "one sample per non-empty bin")
    check(sum(samples.GetValueByName(r, "Count").ToDouble() for r in range(samples.GetNumberOfRows())) == total,
          "sample weights add up to the voxels")
    space = histogram.GetUsedFeatureSpace()
    check(space.GetAxisLabel(0) == "value (%s)" % reader.GetOutput().GetPointData().GetScalars().GetName(),
          "used feature space names the array: %r" % space.GetAxisLabel(0))

    missing = undocumented_methods(vtkETFFeatureHistogram)
    check(not missing, "every public method has its own docstring (missing: %s)" % missing)

    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
