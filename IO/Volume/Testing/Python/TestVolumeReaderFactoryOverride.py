"""vtkETFVolumeReader reads NRRD after `import vtkmodules.all`.

That import loads VTK's IOMPIImage module, whose object factory replaces
vtkNrrdReader by vtkPNrrdReader; in VTK 9.1 that reader fails on every file
without an MPI controller ("No MPI Controller available"). The reader must
not depend on which VTK modules a script happened to import: it reads a small
NRRD written here, and its values, dimensions and spacing must be the file's,
with no error.

Run as: python3 TestVolumeReaderFactoryOverride.py -D <data> -V <baseline> -T <temp>
Exits non-zero on any failure.
"""
import os
import sys

import vtkmodules.all  # noqa: F401  (the point of the test: every module, factories included)
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOImage import vtkNrrdReader

from etf_test_support import check, exit_code, temp_dir
from vtketf import vtkETFVolumeReader


def write_nrrd(folder):
    """A 10 x 4 x 2 unsigned char volume, value = index, spacing (1, 2, 3).

    (vtkNrrdReader reads a first axis of at most 9 samples as components.)
    """
    raw = os.path.join(folder, "factory_override.raw")
    with open(raw, "wb") as f:
        f.write(bytes(range(80)))
    header = os.path.join(folder, "factory_override.nhdr")
    with open(header, "w") as f:
        f.write("NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 10 4 2\n"
                "spacings: 1 2 3\nencoding: raw\ndata file: factory_override.raw\n")
    return header


def main():
    override = vtkNrrdReader().GetClassName()
    print("vtkNrrdReader() is a %s after import vtkmodules.all" % override)
    if override == "vtkNrrdReader":
        print("this VTK's factory replaces nothing (no IOMPIImage): skipped")
        return 125

    errors = []

    def on_error(caller, event):
        errors.append(event)

    reader = vtkETFVolumeReader()
    reader.AddObserver(vtkCommand.ErrorEvent, on_error)
    reader.SetFileName(write_nrrd(temp_dir()))
    reader.Update()
    image = reader.GetOutput()
    check(not errors, "no error reading the NRRD (got %d)" % len(errors))
    check(image.GetDimensions() == (10, 4, 2), "dimensions %s" % (image.GetDimensions(),))
    check(image.GetSpacing() == (1.0, 2.0, 3.0), "spacing %s" % (image.GetSpacing(),))
    scalars = image.GetPointData().GetScalars()
    check(scalars is not None and scalars.GetNumberOfTuples() == 80, "80 scalars")
    if scalars is not None and scalars.GetNumberOfTuples() == 80:
        values = [scalars.GetTuple1(i) for i in range(80)]
        check(values == [float(i) for i in range(80)], "values are the file's")
    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
