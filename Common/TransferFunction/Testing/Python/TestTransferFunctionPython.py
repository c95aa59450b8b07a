"""vtkEllipsoidalGaussianTransferFunction from Python: edits, undo/redo,
evaluation against the closed form, errors, JSON round trip and a file in -T.

Run as: python3 TestTransferFunctionPython.py -D <data> -V <baseline> -T <temp>
Exits non-zero on any failure.
"""
import json
import math
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkCommand

from vtketf import vtkEllipsoidalGaussianTransferFunction

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print("FAILED: " + what)


def temp_dir():
    args = sys.argv[1:]
    for i, arg in enumerate(args[:-1]):
        if arg == "-T":
            return args[i + 1]
    return tempfile.gettempdir()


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


class ErrorCounter:
    def __init__(self, obj):
        self.count = 0
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event):
        self.count += 1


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
    tf.Translate(7, 1.0, 1.0)
    tf.SetPeakOpacity(0, float("nan"))
    tf.Scale(0, 0.0, 1.0)
    tf.SetCovariance(0, [1.0, 2.0, 1.0])
    check(errors.count == 4, "four bad edits give four errors (got %d)" % errors.count)
    check(state(tf) == edited and tf.GetMTime() == mtime, "bad edits change nothing")


def test_json_round_trip():
    tf = vtkEllipsoidalGaussianTransferFunction()
    tf.AddFunctionFromRadii([1.0 / 3.0, 2.0 / 7.0], 1e-3 / 3.0, 1e-4 / 7.0, 17.0, 0.123456789,
                            [0.1, 0.2, 0.3])
    tf.AddFunctionFromComponent(0.3, [5.0, -1.0], [2.0, 0.5, 1.0])
    tf.SetVisibility(1, False)
    tf.SetLocked(0, True)
    tf.SetFeatureNames("value", "gradient magnitude")
    text = tf.ToJSON()
    document = json.loads(text)
    check(document["format"] == "vtketf-transfer-function" and document["version"] == 1,
          "format and version")
    check(len(document["functions"]) == 2, "two functions in the document")
    check(document["functions"][0]["peakOpacity"] == 0.123456789, "peakOpacity in the JSON")
    check(document["functions"][1]["visible"] is False, "visible in the JSON")

    copy = vtkEllipsoidalGaussianTransferFunction()
    check(copy.FromJSON(text), "FromJSON")
    check(state(copy) == state(tf), "JSON round trip is exact")
    check(copy.GetFeatureName(1) == "gradient magnitude", "feature names")

    path = os.path.join(temp_dir(), "TestTransferFunctionPython.json")
    check(tf.Save(path), "Save")
    loaded = vtkEllipsoidalGaussianTransferFunction()
    check(loaded.Load(path), "Load")
    check(state(loaded) == state(tf), "file round trip is exact")
    os.remove(path)

    errors = ErrorCounter(copy)
    before = state(copy)
    check(not copy.FromJSON('{"format": "vtketf-transfer-function", "version": 2, "functions": []}'),
          "version 2 rejected")
    check(not copy.FromJSON("{not json"), "bad JSON rejected")
    check(errors.count == 2 and state(copy) == before, "rejections leave the set untouched")


def main():
    test_edits_and_undo()
    test_json_round_trip()
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
