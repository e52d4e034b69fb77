#!/usr/bin/env python3
"""Plot the snapshots of a particula run directory next to the exact solution.

    python3 particula_plot.py RUN_DIR [--fields rho,p]

Writes RUN_DIR/plot_NNNN.png for every snapshot_NNNN.h5: particles as markers, the exact
solution (exact_NNNN.csv) and other curves (e.g. interpolant_NNNN.csv) as lines.  1D runs are
plotted against x; 2D/3D runs against the radius from the box centre when the exact curve is
radial (column "r") or against x when it is along the axis, beside maps of the density (or
the first --fields field) by SPH interpolation: the map in 2D, the slice through the middle
and the mass-weighted projection along z in 3D, with one colour scale for all frames.
"""
import argparse
import glob
import os
import re
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

try:
    import h5py
except ImportError:  # CSV is enough for 1D runs
    h5py = None

# Axis labels by CSV name; a field not listed here is labelled with the Description its
# descriptor (include/particula/core/fields.hpp) wrote into the HDF5 snapshot.
LABELS = {
    "rho": r"density $\rho$",
    "u": "$u$",
    "depth": "depth $h$",
    "vx": "velocity $v_x$",
    "v": "velocity $v$",
    "vphi": r"azimuthal velocity $v_\varphi$",
    "p": "pressure $p$",
    "e": "internal energy $e$",
    "h": "smoothing length $h$",
    "m": "mass $m$",
}
PREFERRED = ["rho", "u", "depth", "vx", "v", "p", "e"]


def read_csv(path):
    """A CSV with a header line, as a dict of numpy columns."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        return {n: np.empty(0) for n in names}
    return {n: data[:, i] for i, n in enumerate(names)}


def decoded(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_h5(path):
    """Particle columns of an HDF5 snapshot under their CSV names, plus header facts; the
    descriptions of the columns go into LABELS where it has none."""
    with h5py.File(path, "r") as f:
        head = f["Header"].attrs
        dim = int(np.ravel(head["Dimension"])[0])
        time = float(np.ravel(head["Time"])[0])
        box = np.array(head["BoxSize"], dtype=float)
        lo = np.array(head["BoxOrigin"], dtype=float) if "BoxOrigin" in head else np.zeros(3)
        part = f["PartType0"]
        cols = {}
        pos = part["Coordinates"][...]
        for a, name in enumerate("xyz"[:dim]):
            cols[name] = pos[:, a] + lo[a]  # stored relative to BoxOrigin
        if "Velocities" in part:
            vel = part["Velocities"][...]
            for a, name in enumerate("xyz"[:dim]):
                cols["v" + name] = vel[:, a]
        for name, ds in part.items():
            if isinstance(part.get(name, getlink=True), h5py.SoftLink):
                continue
            csv = ds.attrs.get("CsvName")
            if csv is None or ds.ndim != 1:
                continue
            cols[decoded(csv)] = ds[...]
            if "Description" in ds.attrs:
                LABELS.setdefault(decoded(csv), decoded(ds.attrs["Description"]))
    return dim, time, lo, box, cols


def curves_for(run_dir, index):
    """Named curves written beside snapshot `index`."""
    out = {}
    for path in sorted(glob.glob(os.path.join(run_dir, f"*_{index:04d}.csv"))):
        name = os.path.basename(path)[: -len(f"_{index:04d}.csv")]
        if name != "snapshot":
            out[name] = read_csv(path)
    return out


def choose_fields(particles, curves, requested):
    if requested:
        return [f for f in requested if f in particles]
    exact = curves.get("exact", {})
    fields = [f for f in PREFERRED if f in particles and f in exact]
    if not fields:
        fields = [f for f in PREFERRED if f in particles]
    return fields[:4]


def water_figure(particles, exact):
    """Shallow water: bed, free surface h + b and depth in one panel, the velocity below,
    each against the exact solution (the exact surface is drawn where the water is wet, over
    the bed at the particles, or everywhere on a flat bed)."""
    order = np.argsort(particles["x"])
    x = particles["x"][order]
    bed = particles["b"][order]
    depth = particles["depth"][order]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8.0, 6.8), sharex=True,
                                      gridspec_kw=dict(height_ratios=[3, 2]))
    floor = min(bed.min(), 0.0)
    top.fill_between(x, floor, bed, color="#b08d57", alpha=0.6, lw=0, label="bed $b$")
    top.plot(x, bed + depth, ".", ms=3.0, color="tab:blue", label="surface $h + b$ (particles)")
    top.plot(x, depth, "--", lw=0.9, color="tab:cyan", label="depth $h$ (particles)")
    if "depth" in exact and "x" in exact:
        ex, eh = np.asarray(exact["x"]), np.asarray(exact["depth"])
        # The bed is known at the particles only; a flat bed is known everywhere.
        inside = (ex >= x.min()) & (ex <= x.max()) if np.ptp(bed) > 0 else True
        wet = (eh > 0) & inside
        surface = np.where(wet, eh + np.interp(ex, x, bed), np.nan)
        top.plot(ex, surface, "-", color="k", lw=1.2, label="surface (exact)")
    top.set_ylabel("elevation")
    top.legend(loc="best", fontsize=8)
    top.grid(alpha=0.3)
    bottom.plot(x, particles["vx"][order], ".", ms=3.0, color="tab:blue", label="particles")
    if "vx" in exact:
        bottom.plot(exact["x"], exact["vx"], "-", color="k", lw=1.2, label="exact")
    bottom.set_xlabel("x")
    bottom.set_ylabel(LABELS["vx"])
    bottom.legend(loc="best", fontsize=8)
    bottom.grid(alpha=0.3)
    return fig


def particula_package():
    """The particula package (its SPH interpolant), from the interpreter's path or the build
    tree that `particula plot` names in PARTICULA_PACKAGE_DIR; None when it cannot be imported."""
    extra = os.environ.get("PARTICULA_PACKAGE_DIR")
    if extra and extra not in sys.path:
        sys.path.insert(0, extra)
    try:
        import particula
    except ImportError:
        return None
    return particula if hasattr(particula, "sph") else None


def read_scheme(path):
    """The kernel and the periodic axes of an SPH snapshot (cubic, none when not recorded)."""
    kernel, periodic = "cubic", []
    with h5py.File(path, "r") as f:
        if "HydroScheme" in f and "Kernel" in f["HydroScheme"].attrs:
            kernel = decoded(np.ravel(f["HydroScheme"].attrs["Kernel"])[0])
        if "RuntimePars" in f and "PeriodicAxes" in f["RuntimePars"].attrs:
            periodic = [bool(p) for p in np.ravel(f["RuntimePars"].attrs["PeriodicAxes"])]
    return kernel, periodic


def map_points(dim, lo, box, pixels):
    """The pixel centres of the map (the slice through the middle in 3D), shape (ny*nx, dim)."""
    nx = pixels
    ny = max(1, int(round(pixels * box[1] / box[0])))
    xs = lo[0] + (np.arange(nx) + 0.5) * box[0] / nx
    ys = lo[1] + (np.arange(ny) + 0.5) * box[1] / ny
    gx, gy = np.meshgrid(xs, ys)
    cols = [gx.ravel(), gy.ravel()]
    if dim == 3:
        cols.append(np.full(gx.size, lo[2] + 0.5 * box[2]))
    return nx, ny, np.stack(cols, axis=1)


def sph_map(particles, field, dim, lo, box, scheme=("cubic", []), pixels=256):
    """`field` on a pixel grid over the box (the slice through the middle in 3D) by the
    Shepard-normalised SPH interpolant sum_j f_j V_j W_j / sum_j V_j W_j, V_j = m_j / rho_j,
    each particle with its own h: the library's (particula.sph.interpolate, with the run's
    kernel and periodic axes) when the package can be imported, else the same sum in NumPy with a
    Wendland C2 shape of support 2 h_j (the normalisation makes the picture insensitive to the
    shape).  Pixels no particle reaches are blank."""
    nx, ny, points = map_points(dim, lo, box, pixels)
    lib = particula_package()
    if lib is not None:
        pos = np.stack([particles[a] for a in "xyz"[:dim]], axis=1)
        value, _ = lib.sph.interpolate(pos, particles["m"], particles["rho"], particles["h"],
                                       particles[field], points, kernel=scheme[0],
                                       form="shepard", lo=list(lo[:dim]),
                                       hi=list(lo[:dim] + box[:dim]), periodic=scheme[1])
        return value.reshape(ny, nx)
    dx, dy = box[0] / nx, box[1] / ny
    num = np.zeros((ny, nx))
    den = np.zeros((ny, nx))
    x, y, h = particles["x"], particles["y"], particles["h"]
    z_off = particles["z"] - (lo[2] + 0.5 * box[2]) if dim == 3 else np.zeros_like(x)
    volume = particles["m"] / particles["rho"]
    values = particles[field]
    for j in np.nonzero(np.abs(z_off) < 2 * h)[0]:
        support = 2 * h[j]
        ix = np.arange(max(int((x[j] - support - lo[0]) / dx), 0),
                       min(int((x[j] + support - lo[0]) / dx) + 1, nx))
        iy = np.arange(max(int((y[j] - support - lo[1]) / dy), 0),
                       min(int((y[j] + support - lo[1]) / dy) + 1, ny))
        if ix.size == 0 or iy.size == 0:
            continue
        px = lo[0] + (ix + 0.5) * dx - x[j]
        py = lo[1] + (iy + 0.5) * dy - y[j]
        q = np.sqrt(px[None, :] ** 2 + py[:, None] ** 2 + z_off[j] ** 2) / h[j]
        w = np.where(q < 2, (1 - q / 2) ** 4 * (1 + 2 * q), 0.0) / h[j] ** dim
        num[np.ix_(iy, ix)] += values[j] * volume[j] * w
        den[np.ix_(iy, ix)] += volume[j] * w
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, num / den, np.nan)


def projection_map(particles, field, lo, box, scheme, pixels=96, layers=32):
    """3D: the mass-weighted projection of `field` along z, int rho f dz / int rho dz, from the
    library's SPH interpolant (Shepard form) on `layers` planes through the box; in the units of
    the field, so that it shares the slice's colour scale.  None without the package."""
    lib = particula_package()
    if lib is None:
        return None
    nx, ny, plane = map_points(2, lo, box, pixels)
    zs = lo[2] + (np.arange(layers) + 0.5) * box[2] / layers
    points = np.concatenate([np.column_stack([plane, np.full(len(plane), z)]) for z in zs])
    pos = np.stack([particles[a] for a in "xyz"], axis=1)

    def interpolate(values):
        value, _ = lib.sph.interpolate(pos, particles["m"], particles["rho"], particles["h"],
                                       values, points, kernel=scheme[0], form="shepard",
                                       lo=list(lo), hi=list(lo + box), periodic=scheme[1])
        return value.reshape(layers, ny, nx)

    rho = interpolate(particles["rho"])
    f = rho if field == "rho" else interpolate(particles[field])
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.nansum(rho * f, axis=0) / np.nansum(np.where(np.isfinite(f), rho, 0), axis=0)


def map_panels(fig, axes, particles, field, dim, lo, box, scheme, limits):
    """The field as maps: in 2D the SPH interpolant on a pixel grid, in 3D the slice through
    the middle of z and the mass-weighted projection along z; one colour scale for every
    frame of the run (`limits`).  Without smoothing lengths, a scatter plot."""
    vmin, vmax = (limits or {}).get(field, (None, None))
    extent = (lo[0], lo[0] + box[0], lo[1], lo[1] + box[1])
    label = LABELS.get(field, field)
    if not all(k in particles for k in ("m", "rho", "h")):
        sc = axes[0].scatter(particles["x"], particles["y"], c=particles[field], s=2.0,
                             cmap="viridis", vmin=vmin, vmax=vmax, rasterized=True)
        images = [(axes[0], sc, "")]
    else:
        images = [(axes[0], sph_map(particles, field, dim, lo, box, scheme),
                   f"slice z = {lo[2] + 0.5 * box[2]:.3g}" if dim == 3 else "")]
        if dim == 3 and len(axes) > 1:
            images.append((axes[1], projection_map(particles, field, lo, box, scheme),
                           "projection along z (mass-weighted)"))
    for ax, image, name in images:
        if image is None:
            ax.set_visible(False)
            continue
        if isinstance(image, np.ndarray):
            image = ax.imshow(image, origin="lower", cmap="viridis", vmin=vmin, vmax=vmax,
                              extent=extent)
        fig.colorbar(image, ax=ax, label=label)
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        if name:
            ax.set_title(name, fontsize=9)


def profile_abscissa(particles, exact, dim, lo, box, fields, requested):
    """The abscissa of the profiles (x, or the radius from the box centre for a radial exact
    solution), its name and the fields to draw (the radial or azimuthal velocity added where
    the exact solution has it)."""
    if not (dim > 1 and "r" in exact):
        return particles["x"], "x", fields
    centre = lo[:dim] + 0.5 * box[:dim]
    pos = np.stack([particles[a] for a in "xyz"[:dim]], axis=1)
    absc = np.linalg.norm(pos - centre, axis=1)
    if "v" in exact and "v" not in particles and "vx" in particles:
        vel = np.stack([particles["v" + a] for a in "xyz"[:dim]], axis=1)
        particles["v"] = np.sum(vel * (pos - centre), axis=1) / np.maximum(absc, 1e-300)
        if "v" not in fields:
            fields = (fields + ["v"])[:4]
    if "vphi" in exact and dim == 2 and "vx" in particles:
        # The azimuthal velocity (d x v)_z / |d| against the exact one (a vortex).
        d = pos - centre
        particles["vphi"] = (d[:, 0] * particles["vy"] - d[:, 1] * particles["vx"]) / \
            np.maximum(absc, 1e-300)
        if not requested:
            fields = [f for f in ["rho", "vphi", "p", "e"] if f in particles][:4]
    return absc, "r", fields


def profile_panels(axes, absc, xname, particles, fields, curves, exact):
    """One panel per field: the particles against the abscissa, with the exact solution and
    the other curves of the snapshot."""
    if not fields:
        return
    many = absc.size > 5000
    for ax, field in zip(axes, fields):
        ax.plot(absc, particles[field], ".", ms=1.0 if many else 3.0, alpha=0.5 if many else 0.9,
                color="tab:blue", label="particles", rasterized=many)
        for name, curve in curves.items():
            if field in curve and xname in curve:
                style = dict(color="k", lw=1.3) if name == "exact" else dict(color="tab:orange", lw=0.9)
                ax.plot(curve[xname], curve[field], "-", label=name, **style)
        # An exact solution that is singular somewhere (Sedov's e at r = 0) must not
        # flatten the particles: then the particles' range sets the axis.
        vals = particles[field][np.isfinite(particles[field])]
        ex = exact.get(field)
        if vals.size and ex is not None and np.nanmax(np.abs(ex)) > 5 * max(np.abs(vals).max(), 1e-300):
            lo_, hi_ = vals.min(), vals.max()
            pad = 0.05 * (hi_ - lo_ if hi_ > lo_ else max(abs(hi_), 1.0))
            ax.set_ylim(lo_ - pad, hi_ + pad)
        ax.set_xlabel(xname)
        ax.set_ylabel(LABELS.get(field, field))
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)


def snapshot_figure(particles, curves, dim, lo, box, requested, scheme, limits):
    """Profiles against the exact solution (1D, radial, or along x) and, in 2D and 3D, maps of
    the first requested field (density by default) beside them."""
    fields = choose_fields(particles, curves, requested)
    exact = curves.get("exact", {})
    profiles = dim == 1 or "r" in exact or "x" in exact
    absc, xname, fields = (profile_abscissa(particles, exact, dim, lo, box, fields, requested)
                           if profiles else (None, None, []))
    map_field = None
    if dim > 1:
        map_field = next((f for f in (requested or ["rho"]) + fields if f in particles), None)
    maps = 0 if map_field is None else (2 if dim == 3 else 1)
    n = len(fields) + maps
    if n == 0:
        return None
    ncol = 1 if n == 1 else 2 if n <= 4 else 3
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.0 * ncol, (3.8 if not maps else 4.6) * nrow),
                             squeeze=False)
    panels = list(axes.flat)
    profile_panels(panels[: len(fields)], absc, xname, particles, fields, curves, exact)
    if maps:
        map_panels(fig, panels[len(fields): n], particles, map_field, dim, lo, box, scheme,
                   limits)
    for ax in panels[n:]:
        ax.set_visible(False)
    return fig


def plot_snapshot(run_dir, index, requested, title, limits=None):
    h5_path = os.path.join(run_dir, f"snapshot_{index:04d}.h5")
    csv_path = os.path.join(run_dir, f"snapshot_{index:04d}.csv")
    curves = curves_for(run_dir, index)
    scheme = ("cubic", [])
    if h5py is not None and os.path.exists(h5_path):
        dim, time, lo, box, particles = read_h5(h5_path)
        scheme = read_scheme(h5_path)
    else:
        particles = read_csv(csv_path)
        dim, time, lo, box = 1, float("nan"), np.zeros(3), np.zeros(3)
    exact = curves.get("exact", {})
    if dim == 1 and not requested and "depth" in particles and "b" in particles:
        fig = water_figure(particles, exact)
    else:
        if "rho" not in particles and all(k in particles for k in ("depth", "m", "h")):
            # 2D shallow water: the depth is the kernel sum of the volumes m, so m / depth is
            # the particle's area, as m / rho is in SPH; the map shows the depth.
            particles = dict(particles, rho=particles["depth"])
            requested = requested or ["depth"]
        fig = snapshot_figure(particles, curves, dim, lo, box, requested, scheme, limits)
    if fig is None:
        print(f"particula_plot: no field to plot in snapshot {index}", file=sys.stderr)
        return None
    fig.suptitle(f"{title}   t = {time:.4g}")
    fig.tight_layout()
    out = os.path.join(run_dir, f"plot_{index:04d}.png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def run_name(path):
    """The case's name as the snapshot records it (Header/RunName), or None."""
    if h5py is None or not path.endswith(".h5"):
        return None
    with h5py.File(path, "r") as f:
        name = f["Header"].attrs.get("RunName")
    return decoded(name) if name is not None else None


def colour_limits(snaps, field):
    """{field: (min, max)} over every 2D/3D snapshot of the run, so that the maps of all frames
    share one colour scale; empty for 1D runs."""
    if h5py is None or not snaps[0].endswith(".h5"):
        return {}
    lo, hi = np.inf, -np.inf
    for path in snaps:
        dim, _, _, _, particles = read_h5(path)
        if dim == 1 or field not in particles:
            return {}
        values = particles[field][np.isfinite(particles[field])]
        if values.size:
            lo, hi = min(lo, values.min()), max(hi, values.max())
    return {field: (lo, hi)} if lo <= hi else {}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--fields", default="", help="comma-separated CSV field names to plot")
    args = ap.parse_args()
    snaps = sorted(glob.glob(os.path.join(args.run_dir, "snapshot_*.h5")))
    if not snaps:
        snaps = sorted(glob.glob(os.path.join(args.run_dir, "snapshot_*.csv")))
    if not snaps:
        print(f"particula_plot: {args.run_dir}: no snapshots", file=sys.stderr)
        return 2
    title = run_name(snaps[0]) or os.path.basename(os.path.normpath(args.run_dir))
    requested = [f for f in args.fields.split(",") if f]
    limits = colour_limits(snaps, (requested or ["rho"])[0])
    written = []
    for path in snaps:
        m = re.search(r"snapshot_(\d+)\.", path)
        out = plot_snapshot(args.run_dir, int(m.group(1)), requested, title, limits)
        if out:
            written.append(out)
    for w in written:
        print(w)
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main())
