"""The plot scripts: 3D SPH snapshots drawn as a slice and a mass-weighted projection beside
the radial profiles, and convergence plots that mark errors at round-off as such."""
import importlib.util
import os

import numpy as np

import particula

HERE = os.path.dirname(os.path.abspath(__file__))


def script(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(HERE, os.pardir, name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def lattice_3d(n, density):
    """A periodic cubic lattice of the unit box with masses density(z) / n^3."""
    c = (np.arange(n) + 0.5) / n
    x, y, z = (a.ravel() for a in np.meshgrid(c, c, c, indexing="ij"))
    rho = density(z)
    return {"x": x, "y": y, "z": z, "m": rho / n**3, "rho": rho, "h": np.full(x.size, 1.2 / n)}


def test_the_projection_is_the_mass_weighted_mean_along_z():
    plot = script("particula_plot")
    lo, box, periodic = np.zeros(3), np.ones(3), ("cubic", [True, True, True])
    uniform = lattice_3d(8, lambda z: np.ones_like(z))
    image = plot.projection_map(uniform, "rho", lo, box, periodic, pixels=6, layers=8)
    np.testing.assert_allclose(image, 1.0, rtol=1e-12)
    # rho = 1 + 0.5 sin(2 pi z): the projection of rho weighted by rho is
    # int rho^2 dz / int rho dz = 1 + 0.5^2 / 2, to the accuracy of the interpolant.
    layered = lattice_3d(16, lambda z: 1 + 0.5 * np.sin(2 * np.pi * z))
    image = plot.projection_map(layered, "rho", lo, box, periodic, pixels=6, layers=32)
    np.testing.assert_allclose(image, 1.125, rtol=2e-2)
    assert np.ptp(image) < 1e-4  # the same along every line of sight (to the lattice's ripple)


def test_a_3d_run_is_drawn_as_profiles_a_slice_and_a_projection(tmp_path):
    case = particula.load_case("sedov_3d", **{"particles.count": 10, "time.end": 0.005,
                                              "output.times": [0.005]})
    particula.run(case, output=tmp_path / "run", progress=False)
    plot = script("particula_plot")
    path = str(tmp_path / "run" / "snapshot_0001.h5")
    dim, _, lo, box, particles = plot.read_h5(path)
    curves = plot.curves_for(str(tmp_path / "run"), 1)
    limits = plot.colour_limits([path], "rho")
    fig = plot.snapshot_figure(particles, curves, dim, lo, box, [], plot.read_scheme(path), limits)
    titles = [ax.get_title() for ax in fig.axes]
    assert any(t.startswith("slice z = ") for t in titles), titles
    assert "projection along z (mass-weighted)" in titles
    assert sum(ax.get_xlabel() == "r" for ax in fig.axes) >= 3  # rho, p, e, v against r
    images = [im for ax in fig.axes for im in ax.get_images()]
    assert len(images) == 2
    for im in images:  # one colour scale for every frame
        assert im.get_clim() == limits["rho"]


def test_convergence_orders_at_round_off_are_marked_as_such(tmp_path):
    plot = script("plot_convergence")
    assert plot.order_text(3e-16, 5e-16, -0.7) == "round-off"
    assert plot.order_text(1e-3, 2.5e-4, 2.0) == "2.00"
    assert plot.legend_label("u_L1", np.array([1e-16, 2e-16]), np.array([np.nan, -1.0])) == \
        "u_L1  (at round-off)"
    csv = tmp_path / "convergence.csv"
    csv.write_text("level,count,dt,particles,wall_s,u_L1,u_L1_order\n"
                   "0,100,nan,100,0.1,1e-3,nan\n1,200,nan,200,0.1,2.5e-4,2\n"
                   "2,400,nan,400,0.1,3e-16,39.6\n")
    import sys
    argv = sys.argv
    try:
        sys.argv = ["plot_convergence.py", str(csv), str(tmp_path / "c.png")]
        assert plot.main() == 0
    finally:
        sys.argv = argv
    assert (tmp_path / "c.png").stat().st_size > 0


def test_a_2d_snapshot_without_an_exact_solution_is_one_map():
    plot = script("particula_plot")
    c = (np.arange(8) + 0.5) / 8
    x, y = (a.ravel() for a in np.meshgrid(c, c, indexing="ij"))
    parts = {"x": x, "y": y, "m": np.full(x.size, 1 / 64), "rho": 1 + x, "h": np.full(x.size, 0.15)}
    lo, box = np.zeros(3), np.array([1.0, 1.0, 1.0])
    fig = plot.snapshot_figure(parts, {}, 2, lo, box, [], ("cubic", [True, True]), {})
    images = [im for ax in fig.axes for im in ax.get_images()]
    assert len(images) == 1 and fig.axes[0].get_xlabel() == "x"
