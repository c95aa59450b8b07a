"""vtkEllipsoidalGaussianTransferFunction from Python: edits, undo/redo,
evaluation against the closed form, errors, tuple getters and index checks
(ValueError), a doc comment for every method, numpy arrays of the set, a drag
as one undo step. JSON from Python: IO/JSON/Testing/Python.

Run as: python3 TestTransferFunctionPython.py -D <data> -V <baseline> -T <temp>
Exits non-zero on any failure.
"""
import math
import sys

from etf_test_support import ErrorCounter, check, exit_code
from vtketf import vtkEllipsoidalGaussianTransferFunction


def state(tf):
    """Every stored value, as Python floats (exact doubles)."""
    values = []
    for j in range(tf.GetNumberOfFunctions()):
        c, s, rgb = [0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
        tf.GetCenter(j, c)
        tf.GetCovariance(j, s)
        tf.GetColor(j, rgb)
        values.append((tuple(c), tuple(s), tf.GetPeakOpacity(j), tuple(rgb),
                       tf.GetVisibility(j), tf.GetLocked(j), tf.GetWeight(j)))
    return values


def test_edits_and_undo():
    tf = vtkEllipsoidalGaussianTransferFunction()
    errors = ErrorCounter(tf)
    a, major, minor, degrees = 0.4, 2.0, 0.5, 30.0
    index = tf.AddFunctionFromRadii([1.0, 2.0], major, minor, degrees, a, [1.0, 0.0, 0.0])
    check(index == 0 and tf.GetNumberOfFunctions() == 1, "AddFunctionFromRadii")

    # Covariance R diag(a^2, b^2) R^T, computed here.
    t = math.radians(degrees)
    expected = (major**2 * math.cos(t)**2 + minor**2 * math.sin(t)**2,
                (major**2 - minor**2) * math.cos(t) * math.sin(t),
                major**2 * math.sin(t)**2 + minor**2 * math.cos(t)**2)
    s = [0.0, 0.0, 0.0]
    tf.GetCovariance(0, s)
    check(max(abs(x - y) for x, y in zip(s, expected)) < 1e-12, "covariance from radii")

    # Opacity at the center and at one sigma along the major axis.
    check(abs(tf.EvaluateOpacity([1.0, 2.0]) - a) < 1e-14, "opacity at the center")
    x = [1.0 + major * math.cos(t), 2.0 + major * math.sin(t)]
    check(abs(tf.EvaluateOpacity(x) - (1.0 - (1.0 - a) ** math.exp(-0.5))) < 1e-14,
          "opacity at one sigma")

    initial = state(tf)
    mtime = tf.GetMTime()
    tf.Translate(0, 0.5, -0.25)
    c = [0.0, 0.0]
    tf.GetCenter(0, c)
    check(c == [1.0 + 0.5, 2.0 - 0.25], "Translate moves the center exactly")
    check(tf.GetMTime() > mtime, "MTime increases on an edit")
    tf.Rotate(0, 45.0)
    tf.Scale(0, 2.0, 0.5)
    tf.SetColor(0, 0.0, 1.0, 0.0)
    tf.SetPeakOpacity(0, 0.9)
    second = tf.Subdivide(0)
    check(second == 1 and tf.GetNumberOfFunctions() == 2, "Subdivide gives two ETFs")
    edited = state(tf)
    for _ in range(6):
        check(tf.Undo(), "Undo")
    check(state(tf) == initial, "six undos restore the initial state exactly")
    check(tf.GetNumberOfUndoSteps() == 1, "back at the Add (one step left)")
    for _ in range(6):
        check(tf.Redo(), "Redo")
    check(state(tf) == edited, "six redos re-apply exactly")
    check(errors.count == 0, "no errors from valid edits")

    # Bad input: one error each, nothing changes.
    mtime = tf.GetMTime()
    try:  # an index out of range is refused by the wrapper (VTK_EXPECTS)
        tf.Translate(7, 1.0, 1.0)
        check(False, "Translate(7) raises ValueError")
    except ValueError:
        pass
    tf.SetPeakOpacity(0, float("nan"))
    tf.Scale(0, 0.0, 1.0)
    tf.SetCovariance(0, [1.0, 2.0, 1.0])
    check(errors.count == 3, "three bad values give three errors (got %d)" % errors.count)
    check(state(tf) == edited and tf.GetMTime() == mtime, "bad edits change nothing")


def test_tuples_and_index_checks():
    """Issue 6 point 8: getters return tuples, a bad index raises."""
    tf = vtkEllipsoidalGaussianTransferFunction()
    tf.AddFunctionFromRadii([1.0, 2.0], 3.0, 1.0, 30.0, 0.5, [1.0, 0.5, 0.0])
    tf.AddFunctionFromRadii([4.0, 5.0], 1.0, 1.0, 0.0, 0.25, [0.0, 0.0, 1.0])
    check(tf.GetCenter(0) == (1.0, 2.0), "GetCenter(0) is a tuple")
    check(tf.GetCenter(1) == (4.0, 5.0), "GetCenter(1) is a tuple")
    out = [0.0, 0.0, 0.0]
    tf.GetCovariance(0, out)
    check(tf.GetCovariance(0) == tuple(out), "GetCovariance(0) is the out-parameter's tuple")
    radii = tf.GetRadii(0)
    check(len(radii) == 2 and abs(radii[0] - 3.0) < 1e-12 and abs(radii[1] - 1.0) < 1e-12,
          "GetRadii(0)")
    check(tf.GetColor(0) == (1.0, 0.5, 0.0), "GetColor(0) is a tuple")
    w = tf.GetWhitening(1)
    check(len(w) == 4 and w == (1.0, 0.0, 0.0, 1.0), "GetWhitening(1) of a unit circle")

    errors = ErrorCounter(tf)
    for call in (lambda: tf.GetCenter(99), lambda: tf.GetCenter(-1), lambda: tf.GetColor(2),
                 lambda: tf.GetPeakOpacity(2), lambda: tf.SetCenter(99, 0.0, 0.0),
                 lambda: tf.Rotate(5, 10.0), lambda: tf.RemoveFunction(2),
                 lambda: tf.GetCenter(99, [0.0, 0.0])):
        try:
            call()
            check(False, "a bad index raises ValueError")
        except ValueError as error:
            check("GetNumberOfFunctions" in str(error), "the message names the bound")
    check(errors.count == 0 and tf.GetNumberOfFunctions() == 2,
          "a refused call never reaches C++ (no error, nothing removed)")


def test_docstrings():
    """Issue 6 point 8: every public method has its own doc comment in help()."""
    from vtkmodules.vtkCommonCore import vtkObject
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    from vtketf import vtkETFEditHistory, vtkETFFeatureSpace

    for cls, base in ((vtkEllipsoidalGaussianTransferFunction, vtkDataObject),
                      (vtkETFEditHistory, vtkObject), (vtkETFFeatureSpace, vtkObject)):
        own = sorted(set(dir(cls)) - set(dir(base)) - {"__dict__", "__module__", "__doc__"})
        overridden = ["Initialize", "DeepCopy", "ShallowCopy", "GetMTime", "GetData"]
        undocumented = []
        for name in own + [n for n in overridden if cls is vtkEllipsoidalGaussianTransferFunction]:
            member = getattr(cls, name)
            if not callable(member) or isinstance(member, type):
                continue  # enumeration values and types
            doc = member.__doc__ or ""
            text = [line for line in doc.splitlines() if line.strip() and "(self" not in line
                    and not line.startswith("C++:") and not line.startswith(name + "(")]
            if not text:
                undocumented.append(name)
        check(not undocumented, "%s: methods without a doc comment: %s"
              % (cls.__name__, ", ".join(undocumented)))
        check(len(own) > 5, "%s: found its own methods" % cls.__name__)
    text = vtkEllipsoidalGaussianTransferFunction.Rotate.__doc__
    check("counter-clockwise" in text, "Rotate's own comment is in help()")
    check("major and minor radii" in vtkEllipsoidalGaussianTransferFunction.Scale.__doc__,
          "Scale's own comment is in help()")
    check("Re-apply" in vtkEllipsoidalGaussianTransferFunction.Redo.__doc__,
          "Redo's own comment is in help()")


def test_numpy_arrays_and_drag():
    """etf_arrays: the whole set as numpy arrays; a drag is one undo step."""
    import numpy
    import vtketf

    tf = vtkEllipsoidalGaussianTransferFunction()
    empty = vtketf.etf_arrays(tf)
    check(empty["centers"].shape == (0, 2) and empty["covariances"].shape == (0, 2, 2),
          "an empty set gives empty arrays")
    tf.AddFunctionFromRadii([1.0, 2.0], 3.0, 1.0, 30.0, 0.5, [1.0, 0.5, 0.0])
    tf.AddFunctionFromComponent(0.3, [5.0, -1.0], [2.0, 0.5, 1.0])
    tf.SetVisibility(1, False)
    tf.SetLocked(0, True)
    arrays = vtketf.etf_arrays(tf)
    check(arrays["centers"].shape == (2, 2) and tuple(arrays["centers"][1]) == (5.0, -1.0),
          "centers (k, 2)")
    cov = arrays["covariances"]
    check(cov.shape == (2, 2, 2) and numpy.all(cov == cov.transpose(0, 2, 1)),
          "covariances (k, 2, 2), symmetric")
    check(tuple(cov[1].ravel()) == (2.0, 0.5, 0.5, 1.0), "covariance of ETF 1")
    check(tuple(cov[0][0]) == tf.GetCovariance(0)[:2], "covariance of ETF 0")
    check(arrays["colors"].shape == (2, 3) and tuple(arrays["colors"][0]) == (1.0, 0.5, 0.0),
          "colors (k, 3)")
    check(list(arrays["peak_opacities"]) == [0.5, 0.3], "peak opacities")
    check(list(arrays["weights"]) == [1.0, 0.3], "weights")
    check(arrays["visible"].dtype == bool and list(arrays["visible"]) == [True, False],
          "visible flags")
    check(list(arrays["locked"]) == [True, False], "locked flags")

    steps = tf.GetNumberOfUndoSteps()
    tf.BeginEdit("Drag")
    for _ in range(40):
        tf.Translate(0, 0.125, 0.0)
    tf.EndEdit()
    check(tf.GetCenter(0) == (6.0, 2.0), "the drag moved the ETF")
    check(tf.GetNumberOfUndoSteps() == steps + 1, "a 40-event drag is one undo step")
    check(tf.GetEditHistory().GetUndoLabel() == "Drag", "the step is named")
    check(tf.Undo() and tf.GetCenter(0) == (1.0, 2.0), "one Undo reverts the drag")


def main():
    test_edits_and_undo()
    test_tuples_and_index_checks()
    test_docstrings()
    test_numpy_arrays_and_drag()
    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
