"""Snapshots as NumPy arrays: from a run in memory or from any snapshot file."""
import numpy as np

from . import _particula

_IRREGULAR = {"Coordinates": "position", "ParticleIDs": "id"}


def python_name(hdf5_name):
    """The attribute name of a field: its SWIFT dataset name in singular snake case
    ("InternalEnergies" -> "internal_energy"), "position" for Coordinates, "id" for ParticleIDs."""
    if hdf5_name in _IRREGULAR:
        return _IRREGULAR[hdf5_name]
    words, word = [], ""
    for c in hdf5_name:
        if c.isupper() and word:
            words.append(word)
            word = ""
        word += c.lower()
    words.append(word)
    last = words[-1]
    if last.endswith("ies"):
        last = last[:-3] + "y"
    elif last.endswith("sses"):
        last = last[:-2]
    elif last.endswith("s"):
        last = last[:-1]
    words[-1] = last
    return "_".join(words)


class Snapshot:
    """The particles at one output time.

    ``time``, ``step``, ``dimension``, ``box_lo``, ``box_size``, ``periodic``, ``units`` (a dict:
    ``system`` is "dimensionless" or e.g. "m kg s", and the cgs value of each unit), the fields
    as attributes (``position`` N x dimension, ``velocity``, ``id``, ``density``, ``depth``, ...)
    and by their CSV column names (``s["rho"]``, ``s["x"]``, ``s["vx"]``), and ``curves`` (the
    exact solution and interpolants written beside the snapshot, as {column: array})."""

    def __init__(self, data, units):
        self.time = data["time"]
        self.step = data["step"]
        self.dimension = data["dimension"]
        self.box_lo = np.array(data["box_lo"])
        self.box_size = np.array(data["box_size"])
        self.periodic = tuple(data["periodic"])
        self.units = dict(units)
        self.curves = dict(data.get("curves", {}))
        self.scheme = dict(data.get("scheme", {}))
        self.hdf5 = dict(data["fields"])  # SWIFT dataset name -> array
        self.fields = {}
        for name, values in self.hdf5.items():
            if name in ("Coordinates", "Velocities"):
                values = values[:, : self.dimension]
            self.fields[python_name(name)] = values
        self._columns = {}
        for name, csv in data.get("csv_names", {}).items():
            self._columns[csv] = self.hdf5[name]
        for axis, letter in enumerate("xyz"[: self.dimension]):
            self._columns[letter] = self.hdf5["Coordinates"][:, axis]
            if "Velocities" in self.hdf5:
                self._columns["v" + letter] = self.hdf5["Velocities"][:, axis]

    def __len__(self):
        return len(self.hdf5["ParticleIDs"])

    def __getattr__(self, name):
        fields = self.__dict__.get("fields", {})
        if name in fields:
            return fields[name]
        raise AttributeError(f"the snapshot has no field {name!r} (it has: "
                             f"{', '.join(sorted(fields))})")

    def __getitem__(self, column):
        """A field by its CSV column name ("rho", "x", "vx", "depth") or attribute name."""
        if column in self._columns:
            return self._columns[column]
        if column in self.fields:
            return self.fields[column]
        raise KeyError(f"{column!r}: no such column (columns: {', '.join(self.columns())})")

    def columns(self):
        return sorted(self._columns)

    def __repr__(self):
        return (f"Snapshot(t={self.time:.6g}, {len(self)} particles, {self.dimension}D, "
                f"units {self.units['system']}, fields {sorted(self.fields)})")


def _units_of_file(path):
    import h5py

    with h5py.File(path, "r") as f:
        # Files without /Units (or from before Header/UnitSystem) are dimensionless.
        u = f["Units"].attrs if "Units" in f else {}
        system = f["Header"].attrs.get("UnitSystem", b"dimensionless")
        system = system.decode() if isinstance(system, bytes) else str(system)
        names = system.split() if system != "dimensionless" else ["dimensionless"] * 3
        return {
            "system": system,
            "length": names[0], "mass": names[1], "time": names[2],
            "length_cgs": float(np.ravel(u.get("Unit length in cgs (U_L)", 1.0))[0]),
            "mass_cgs": float(np.ravel(u.get("Unit mass in cgs (U_M)", 1.0))[0]),
            "time_cgs": float(np.ravel(u.get("Unit time in cgs (U_t)", 1.0))[0]),
        }


def read(path):
    """The snapshot file `path` (snapshot_NNNN.h5 of a run, SWIFT layout).  Raises IoError
    with the program's message when the file is missing or not a particula snapshot."""
    import os

    data = _particula.read_snapshot(os.fspath(path))
    return Snapshot(data, _units_of_file(os.fspath(path)))
