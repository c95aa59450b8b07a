"""vtkETFJSONReader / vtkETFJSONWriter from Python: the document's fields, an
exact round trip through a string and through a file in -T, the reader as a
pipeline source, rejections that leave the set untouched, and a 1000-deep
document that is an error, not an abort (issue 8 item 1).

Run as: python3 TestJSONPython.py -D <data> -V <baseline> -T <temp>
Exits non-zero on any failure.
"""
import json
import os
import sys

from etf_test_support import ErrorCounter, check, exit_code, temp_dir
from vtketf import vtkEllipsoidalGaussianTransferFunction, vtkETFJSONReader, vtkETFJSONWriter


def state(tf):
    """Every stored value, as Python floats (exact doubles)."""
    return [(tf.GetCenter(j), tf.GetCovariance(j), tf.GetPeakOpacity(j), tf.GetColor(j),
             tf.GetVisibility(j), tf.GetLocked(j), tf.GetWeight(j))
            for j in range(tf.GetNumberOfFunctions())]


def to_string(tf):
    writer = vtkETFJSONWriter()
    writer.SetInputData(tf)
    writer.WriteToOutputStringOn()
    check(writer.Write() == 1, "Write to a string")
    return writer.GetOutputString()


def read_string(tf, text, reader=None):
    reader = reader or vtkETFJSONReader()
    reader.SetInputString(text)
    reader.ReadFromInputStringOn()
    return reader.ReadInto(tf)


def test_json_round_trip():
    tf = vtkEllipsoidalGaussianTransferFunction()
    tf.AddFunctionFromRadii([1.0 / 3.0, 2.0 / 7.0], 1e-3 / 3.0, 1e-4 / 7.0, 17.0, 0.123456789,
                            [0.1, 0.2, 0.3])
    tf.AddFunctionFromComponent(0.3, [5.0, -1.0], [2.0, 0.5, 1.0])
    tf.SetVisibility(1, False)
    tf.SetLocked(0, True)
    tf.GetFeatureSpace().SetAxisLabel(0, "value")
    tf.GetFeatureSpace().SetAxisLabel(1, "gradient magnitude")
    text = to_string(tf)
    document = json.loads(text)
    check(document["format"] == "vtketf-transfer-function" and document["version"] == 2,
          "format and version")
    space = document["featureSpace"]
    check(space["mode"] == "ValueGradientMagnitude" and len(space["axes"]) == 2,
          "the feature space is saved")
    check(space["axes"][1]["label"] == "gradient magnitude", "axis labels in the JSON")
    check(len(document["functions"]) == 2, "two functions in the document")
    check(document["functions"][0]["peakOpacity"] == 0.123456789, "peakOpacity in the JSON")
    check(document["functions"][1]["visible"] is False, "visible in the JSON")

    copy = vtkEllipsoidalGaussianTransferFunction()
    check(read_string(copy, text), "ReadInto")
    check(state(copy) == state(tf), "JSON round trip is exact")
    check(copy.GetFeatureSpace().GetAxisLabel(1) == "gradient magnitude", "feature labels")
    check(copy.GetNumberOfUndoSteps() == 1, "ReadInto is one undo step")

    path = os.path.join(temp_dir(), "TestJSONPython.json")
    writer = vtkETFJSONWriter()
    writer.SetFileName(path)
    check(writer.WriteSet(tf), "WriteSet to a file")
    loaded = vtkEllipsoidalGaussianTransferFunction()
    reader = vtkETFJSONReader()
    reader.SetFileName(path)
    check(reader.ReadInto(loaded), "ReadInto from a file")
    check(state(loaded) == state(tf), "file round trip is exact")
    reader.Update()
    output = reader.GetOutput()
    check(state(output) == state(tf) and output.GetCenter(1) == (5.0, -1.0),
          "the reader's pipeline output")
    os.remove(path)

    errors = ErrorCounter(reader)
    before = state(copy)
    mtime = copy.GetMTime()
    check(not read_string(copy, '{"format": "vtketf-transfer-function", "version": 3, '
                                '"functions": []}', reader), "version 3 rejected")
    check(not read_string(copy, "{not json", reader), "bad JSON rejected")
    check(errors.count == 2 and state(copy) == before and copy.GetMTime() == mtime,
          "rejections leave the set untouched")
    check("invalid JSON" in reader.GetLastError(), "GetLastError names the defect")


def test_deep_nesting():
    """Aborted the interpreter before (uncaught Json::RuntimeError)."""
    tf = vtkEllipsoidalGaussianTransferFunction()
    tf.AddFunctionFromRadii([0.0, 0.0], 1.0, 1.0, 0.0, 0.5, [1.0, 0.0, 0.0])
    before = state(tf)
    reader = vtkETFJSONReader()
    errors = ErrorCounter(reader)
    for depth in (1000, 100000):
        text = ('{"format": "vtketf-transfer-function", "version": 1, "x": ' + "[" * depth
                + "]" * depth + ', "functions": []}')
        check(not read_string(tf, text, reader), "%d-deep document rejected" % depth)
        check("nested deeper than 64" in reader.GetLastError(), "the error names the depth")
    check(errors.count == 2 and state(tf) == before and tf.GetNumberOfUndoSteps() == 1,
          "one error each, the set untouched")


def main():
    test_json_round_trip()
    test_deep_nesting()
    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
