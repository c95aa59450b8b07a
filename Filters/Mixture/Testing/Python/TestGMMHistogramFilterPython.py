"""vtkGMMHistogramFilter from Python on the Engine CT: the pipeline runs, the
mixture table has one row per ETF with the documented columns, the weights sum
to 1, the histogram counts add up to the voxel count, and an edited copy of the
fit goes back in as the input model (InsertComponents, then RemoveFunction on
the model and Update refits)."""
import os
import sys

from vtkmodules.vtkIOImage import vtkNrrdReader

from etf_test_support import check, data_dir, exit_code
from vtketf import vtkEllipsoidalGaussianTransferFunction, vtkGMMHistogramFilter


def main():
    reader = vtkNrrdReader()
    reader.SetFileName(os.path.join(data_dir(), "engine_ct.nhdr"))
    gmm = vtkGMMHistogramFilter()
    gmm.SetInputConnection(reader.GetOutputPort())
    gmm.SetMaximumNumberOfComponents(4)
    gmm.SetComponentCountCriterionToFixed()
    gmm.Update()

    tf = gmm.GetTransferFunction()
    check(isinstance(tf, vtkEllipsoidalGaussianTransferFunction), "GetTransferFunction type")
    table = gmm.GetOutputDataObject(1)
    columns = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    check(columns == ["Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11", "VoxelFraction"],
          "table columns %s" % columns)
    check(table.GetNumberOfRows() == 4, "4 rows with FIXED k = 4, got %d" % table.GetNumberOfRows())
    check(tf.GetNumberOfFunctions() == table.GetNumberOfRows(), "one ETF per table row")
    weights = sum(table.GetValueByName(r, "Weight").ToDouble() for r in range(table.GetNumberOfRows()))
    check(abs(weights - 1.0) < 1e-9, "weights sum to 1, got %r" % weights)

    histogram = gmm.GetOutput()
    check(histogram.GetDimensions() == (256, 256, 1), "256 x 256 x 1 histogram")
    counts = histogram.GetPointData().GetArray("Count")
    total = sum(counts.GetValue(i) for i in range(counts.GetNumberOfTuples()))
    voxels = reader.GetOutput().GetNumberOfPoints()
    check(total == voxels, "counts sum to the voxel count (%r vs %r)" % (total, voxels))

    check(tf is gmm.GetOutputDataObject(2), "GetTransferFunction() is output port 2")
    # Edits go into a copy that comes back as the input model (port 1).
    model = vtkEllipsoidalGaussianTransferFunction()
    model.DeepCopy(tf)
    model.SetLocked(0, True)
    model.SetColor(0, 0.1, 0.2, 0.3)
    gmm.SetInputModel(model)
    inserted = gmm.InsertComponents(1)
    check(inserted == 1 and tf.GetNumberOfFunctions() == 5, "InsertComponents(1) from Python")
    check(model.GetNumberOfFunctions() == 4, "the model is left as it was")
    color = [0.0] * 3
    locked = [j for j in range(tf.GetNumberOfFunctions()) if tf.GetLocked(j)]
    if locked:
        tf.GetColor(locked[0], color)
    check(len(locked) == 1 and color == [0.1, 0.2, 0.3], "the locked ETF keeps its colour")
    model.RemoveFunction(3)
    model.RemoveFunction(2)
    gmm.Update()
    check(tf.GetNumberOfFunctions() == 3, "Update() after RemoveFunction twice on the model refits (2 + 1 inserted)")
    print("components:", tf.GetNumberOfFunctions(), "skipped voxels:", gmm.GetNumberOfSkippedVoxels())
    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
