#!/usr/bin/env python3
"""Read a .vtu file with meshio (Debian's python3-meshio) and dump what it holds as text.

    read_vtu.py FILE.vtu OUT.txt

One line per array: `<kind> <name> <components> <values...>`, kind being points, point, cell
(connectivity of each cell block, named by its cell type) or field; floats are written with
repr(), which round-trips doubles exactly.  The unit test test_vtk.cpp compares the dump with
the values it wrote.
"""
import sys

import meshio
import numpy as np


def line(kind, name, array):
    a = np.asarray(array)
    comps = 1 if a.ndim == 1 else int(np.prod(a.shape[1:]))
    values = " ".join(repr(float(v)) if a.dtype.kind == "f" else str(int(v)) for v in a.ravel())
    return f"{kind} {name} {comps} {values}\n"


def main():
    mesh = meshio.read(sys.argv[1])
    with open(sys.argv[2], "w") as out:
        out.write(line("points", "Points", mesh.points))
        for name, data in mesh.point_data.items():
            out.write(line("point", name, data))
        for block in mesh.cells:
            out.write(line("cell", block.type, block.data))
        for name, data in mesh.field_data.items():
            out.write(line("field", name, data))
    return 0


if __name__ == "__main__":
    sys.exit(main())
