"""A snapshot as a yt dataset (yt.load_particles), in the case's units, in 1D, 2D and 3D.

yt's SWIFT reader opens only 3D files; load_particles takes any particles, in a 3D domain
whose unused axes get the unit extent the snapshots' BoxSize gives them.  Lengths, masses and
times are in the case's units (yt's code_length is one case length unit, and so on); a
dimensionless case is loaded with unit factors 1 (yt calls them cm, g, s) and
``ds.parameters["unit_system"] == "dimensionless"``."""
import numpy as np


def to_yt(snapshot):
    """A yt StreamParticlesDataset of `snapshot` (a particula Snapshot, or a path to a
    snapshot file).  Fields are under ("io", name): particle_position_x/y/z, particle_velocity_x
    /y/z, particle_mass, particle_index, and the other fields by their attribute names
    (density, pressure, internal_energy, depth, ...).  Smoothing lengths are given to yt
    (which then interpolates with its 3D SPH kernel) only for 3D snapshots."""
    import yt

    from .snapshot import Snapshot, python_name, read

    if not isinstance(snapshot, Snapshot):
        snapshot = read(snapshot)
    s = snapshot
    u = s.units
    dim = s.dimension
    lo = np.array(s.box_lo, dtype=float)
    size = np.array(s.box_size, dtype=float)
    size[dim:] = np.where(size[dim:] > 0, size[dim:], 1.0)
    bbox = np.stack([lo, lo + size], axis=1)
    # Unused axes: the particles sit in the middle of their unit extent.
    pos = np.array(s.hdf5["Coordinates"], dtype=float)
    pos[:, dim:] = lo[dim:] + 0.5 * size[dim:]
    data = {f"particle_position_{a}": pos[:, k] for k, a in enumerate("xyz")}
    if "Velocities" in s.hdf5:
        vel = s.hdf5["Velocities"]
        for k, a in enumerate("xyz"):
            data[f"particle_velocity_{a}"] = (np.array(vel[:, k], dtype=float), "code_velocity")
    data["particle_index"] = np.asarray(s.hdf5["ParticleIDs"])
    for hdf5_name, values in s.hdf5.items():
        name = python_name(hdf5_name)
        if name in ("position", "velocity", "id") or (name == "smoothing_length" and dim < 3):
            continue
        key = "particle_mass" if name == "mass" else name
        values = np.asarray(values, dtype=float)
        unit = _code_units(hdf5_name)
        data[key] = (values, unit) if unit else values
    ds = yt.load_particles(
        data,
        length_unit=(u["length_cgs"], "cm"),
        mass_unit=(u["mass_cgs"], "g"),
        time_unit=(u["time_cgs"], "s"),
        bbox=bbox,
        sim_time=s.time,
        periodicity=tuple(bool(p) for p in s.periodic),
        parameters={"unit_system": u["system"], "dimensionality": dim},
    )
    return ds


def _code_units(hdf5_name):
    """yt's code-unit expression of a field from its dimensions (core/fields.hpp), or None for
    a dimensionless number."""
    from . import _particula

    mass, length, time = _particula.field_dimensions()[hdf5_name]
    parts = [f"code_{n}**{p:g}" for n, p in (("mass", mass), ("length", length), ("time", time))
             if p != 0]
    return "*".join(parts) or None
