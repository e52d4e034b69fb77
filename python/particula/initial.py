"""SPH initial conditions of one's own from Python: a case from a dict of keys (expression
initial data, or any other case), and SWIFT-layout initial-condition files from NumPy arrays
for ``initial.kind = "file"``."""
import atexit
import os
import re
import shutil
import tempfile

import numpy as np

from . import _particula
from .case import Case, _dotted, _toml_value

_folder = None


def _case_folder():
    """A folder for the case files made here, removed when Python exits."""
    global _folder
    if _folder is None:
        _folder = tempfile.mkdtemp(prefix="particula_cases_")
        atexit.register(shutil.rmtree, _folder, True)
    return _folder


def make_case(keys=None, name="case", **more):
    """A Case from its keys, without a file of one's own: ``make_case({"method": "sph",
    "domain.dimension": 2, "initial.kind": "expression", "initial.density": "1 + 0.1*x",
    "initial.pressure": "1", "particles.count": 32})``; keyword arguments add keys
    (``initial__kind="expression"``: ``__`` stands for ``.``).  The keys are written as a TOML
    case file (dotted keys) and validated as any case: a bad key raises ``InputError``."""
    if not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise _particula.InputError(f"case name {name!r}: use letters, digits, '_', '-', '.'")
    values = {**dict(keys or {}), **_dotted(more)}
    lines = [f"{key} = {_toml_value(value)}" for key, value in values.items()]
    path = os.path.join(_case_folder(), name + ".toml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return Case(path)


def _column(values, n, name, width=None):
    a = np.asarray(values, dtype=np.float64)
    expect = (n,) if width is None else (n, width)
    if a.shape != expect:
        raise _particula.InputError(f"write_ic: {name} has shape {a.shape}, expected {expect}")
    if not np.all(np.isfinite(a)):
        raise _particula.InputError(f"write_ic: {name} holds a value that is not finite")
    return a


def write_ic(path, position, mass, internal_energy, velocity=None, smoothing_length=None,
             ids=None, box_size=None, dimension=None, units=None):
    """Write an initial-condition file in SWIFT's layout, which ``initial.kind = "file"``
    (``initial.file = path``) starts an SPH run from.

    ``position`` is N x D (D = 1, 2, 3; or N x 3 with ``dimension``), in ``[0, box_size)`` per
    axis; ``mass`` and ``internal_energy`` (specific) have N values, ``velocity`` N x D (default
    0), ``smoothing_length`` N (default: the run's first guess, then solved), ``ids`` N
    distinct integers (default 1..N; the run takes the particles in their order).
    ``units``: None (dimensionless numbers) or the cgs values of the file's units
    ``{"length": 3.0857e18, "mass": 1.989e33, "time": 3.156e7}`` (a case with physical
    ``[units]`` converts them to its own)."""
    import h5py

    pos = np.asarray(position, dtype=np.float64)
    if pos.ndim == 1:
        pos = pos[:, None]
    n, width = pos.shape
    dim = dimension or width
    if dim not in (1, 2, 3) or width not in (dim, 3):
        raise _particula.InputError(f"write_ic: position has {width} columns for dimension {dim}")
    padded = np.zeros((n, 3))
    padded[:, :width] = _column(pos, n, "position", width)
    vel = np.zeros((n, 3))
    if velocity is not None:
        v = np.asarray(velocity, dtype=np.float64)
        v = v[:, None] if v.ndim == 1 else v
        vel[:, : v.shape[1]] = _column(v, n, "velocity", width)
    box = np.ones(3)
    if box_size is None:
        raise _particula.InputError("write_ic: give box_size (one value per axis)")
    box[:dim] = np.broadcast_to(np.asarray(box_size, dtype=np.float64), (dim,))
    ids = np.arange(1, n + 1, dtype=np.uint64) if ids is None else np.asarray(ids, np.uint64)
    if ids.shape != (n,) or len(np.unique(ids)) != n:
        raise _particula.InputError("write_ic: ids must be N distinct integers")
    with h5py.File(path, "w") as f:
        header = f.create_group("Header")
        header.attrs["BoxSize"] = box
        header.attrs["Dimension"] = np.int32(dim)
        header.attrs["NumPart_ThisFile"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
        header.attrs["NumPart_Total"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
        header.attrs["NumPart_Total_HighWord"] = np.zeros(6, dtype=np.uint32)
        header.attrs["MassTable"] = np.zeros(6)
        header.attrs["Time"] = 0.0
        header.attrs["NumFilesPerSnapshot"] = np.int32(1)
        header.attrs["Flag_Entropy_ICs"] = np.int32(0)
        if units is not None:
            group = f.create_group("Units")
            for key, label in (("length", "U_L"), ("mass", "U_M"), ("time", "U_t")):
                group.attrs[f"Unit {key} in cgs ({label})"] = float(units[key])
            group.attrs["Unit current in cgs (U_I)"] = 1.0
            group.attrs["Unit temperature in cgs (U_T)"] = 1.0
        part = f.create_group("PartType0")
        part["Coordinates"] = padded
        part["Velocities"] = vel
        part["Masses"] = _column(mass, n, "mass")
        part["InternalEnergy"] = _column(internal_energy, n, "internal_energy")
        if smoothing_length is not None:
            part["SmoothingLength"] = _column(smoothing_length, n, "smoothing_length")
        part["ParticleIDs"] = ids
