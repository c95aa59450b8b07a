"""Writes an uncompressed copy of a gzip NRRD volume (header + .raw).

Under MPI ParaView reads NRRD with vtkPNrrdReader, which cannot read
sub-extents of gzip data (it delivers zeros), so the MPI tests read a raw copy.
usage: python3 make_raw_volume.py <in.nhdr> <out.nhdr>
"""
import gzip
import os
import sys

source, target = sys.argv[1], sys.argv[2]
header, data_file = [], None
with open(source) as f:
    for line in f:
        key = line.split(":", 1)[0].strip()
        if key == "encoding":
            line = "encoding: raw\n"
        elif key == "data file":
            data_file = line.split(":", 1)[1].strip()
            line = "data file: %s\n" % (os.path.splitext(os.path.basename(target))[0] + ".raw")
        header.append(line)
if data_file is None:
    raise SystemExit("no data file in " + source)
raw = os.path.join(os.path.dirname(target), os.path.splitext(os.path.basename(target))[0] + ".raw")
with gzip.open(os.path.join(os.path.dirname(source), data_file)) as f:
    data = f.read()
with open(raw, "wb") as out:
    out.write(data)
with open(target, "w") as out:
    out.writelines(header)
print("wrote %s (%d bytes)" % (raw, len(data)))
