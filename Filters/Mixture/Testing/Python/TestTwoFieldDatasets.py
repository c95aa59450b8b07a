"""vtkGMMHistogramFilter in TWO_FIELDS mode on the shipped multivariate data:
Bi2O3 (two components of one array) and the carotid (MR angiography value
against the blood-flow speed, the magnitude of a second array). Checks the
histogram against the arrays themselves (ranges, voxel counts), the mixture
(weights, means inside the data), and, for the carotid, that the component
of the brightest vessel voxels carries faster flow than the volume on average."""
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkNrrdReader

from etf_test_support import check, data_dir, echo_passing_checks, exit_code
from vtketf import vtkGMMHistogramFilter


def read(data, name):
    reader = vtkNrrdReader()
    reader.SetFileName(os.path.join(data, name + ".nhdr"))
    reader.Update()
    return reader.GetOutput()


def fit_two_fields(image, fields, k):
    gmm = vtkGMMHistogramFilter()
    gmm.SetInputData(image)
    gmm.SetFeatureModeToTwoFields()
    for axis, (name, component) in enumerate(fields):
        gmm.SetFeatureArray(axis, name, component)
    gmm.SetMaximumNumberOfComponents(k)
    gmm.SetComponentCountCriterionToFixed()
    gmm.Update()
    return gmm


def check_fit(label, gmm, image, ranges, k):
    voxels = image.GetNumberOfPoints()
    histogram = gmm.GetOutput(0)
    counts = histogram.GetPointData().GetScalars()
    total = sum(counts.GetValue(i) for i in range(counts.GetNumberOfTuples()))
    check(gmm.GetNumberOfSkippedVoxels() == 0, "%s: no voxel skipped" % label)
    check(total == voxels, "%s: histogram holds all %d voxels (got %d)" % (label, voxels, total))
    for axis in range(2):
        used = [0.0, 0.0]
        gmm.GetUsedRange(axis, used)
        expected = ranges[axis]
        tolerance = 1e-9 * max(1.0, abs(expected[1]))
        check(abs(used[0] - expected[0]) <= tolerance and abs(used[1] - expected[1]) <= tolerance,
              "%s: axis %d range %s equals the array's %s" % (label, axis, used, expected))
    table = gmm.GetOutputDataObject(1)
    check(table.GetNumberOfRows() == k, "%s: %d components (got %d)" % (label, k, table.GetNumberOfRows()))
    weights = [table.GetValueByName(r, "Weight").ToDouble() for r in range(table.GetNumberOfRows())]
    check(abs(sum(weights) - 1.0) < 1e-9, "%s: weights sum to 1" % label)
    for r in range(table.GetNumberOfRows()):
        for axis in range(2):
            mean = table.GetValueByName(r, "Mean%d" % axis).ToDouble()
            lo, hi = ranges[axis]
            check(lo <= mean <= hi, "%s: component %d mean %d = %g inside [%g, %g]" % (label, r, axis, mean, lo, hi))
    return table


def main():
    echo_passing_checks()
    data = data_dir()

    # Bi2O3: components 0 and 1 of one two-component array.
    bi2o3 = read(data, "bi2o3_vec2")
    scalars = bi2o3.GetPointData().GetScalars()
    gmm = fit_two_fields(bi2o3, [(scalars.GetName(), 0), (scalars.GetName(), 1)], 4)
    check_fit("bi2o3", gmm, bi2o3, [scalars.GetRange(0), scalars.GetRange(1)], 4)

    # Carotid: MRA value against flow speed (the velocity array's magnitude).
    mra = read(data, "carotid_mra")
    velocity = read(data, "carotid_velocity").GetPointData().GetScalars()
    carotid = vtkImageData()
    carotid.ShallowCopy(mra)
    carotid.GetPointData().GetScalars().SetName("mra")
    speed = velocity.NewInstance()
    speed.DeepCopy(velocity)
    speed.SetName("velocity")
    carotid.GetPointData().AddArray(speed)
    ranges = [carotid.GetPointData().GetArray("mra").GetRange(0), speed.GetRange(-1)]
    gmm = fit_two_fields(carotid, [("mra", 0), ("velocity", -1)], 3)
    table = check_fit("carotid", gmm, carotid, ranges, 3)

    n = speed.GetNumberOfTuples()
    mean_speed = sum((sum(c * c for c in speed.GetTuple3(i))) ** 0.5 for i in range(n)) / n
    brightest = max(range(table.GetNumberOfRows()), key=lambda r: table.GetValueByName(r, "Mean0").ToDouble())
    vessel_speed = table.GetValueByName(brightest, "Mean1").ToDouble()
    check(vessel_speed > mean_speed,
          "carotid: the brightest component (the vessel) flows faster (%.3g) than the volume on average (%.3g)"
          % (vessel_speed, mean_speed))

    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
