"""The library's SPH interpolant from Python (particula.sph.interpolate), and the plots' maps
drawn with it."""
import importlib.util
import os

import numpy as np
import pytest

import particula


def lattice_2d(n, periodic=False):
    """An n x n lattice in the unit box, unit density, h = 1.2 spacings."""
    dx = 1.0 / n
    g = (np.arange(n) + 0.5) * dx
    x, y = np.meshgrid(g, g)
    pos = np.stack([x.ravel(), y.ravel()], axis=1)
    ones = np.ones(len(pos))
    return pos, ones * dx * dx, ones, ones * 1.2 * dx


def test_linear_form_reproduces_a_linear_field_and_its_gradient():
    pos, m, rho, h = lattice_2d(16)
    f = 2.0 + 3.0 * pos[:, 0] - 0.5 * pos[:, 1]
    pts = np.random.default_rng(1).uniform(0.3, 0.7, size=(50, 2))  # away from the edges
    for kernel in particula.kernels.names():
        value, grad = particula.sph.interpolate(pos, m, rho, h, f, pts, kernel=kernel,
                                                form="linear", lo=[0, 0], hi=[1, 1])
        # A (D+1) x (D+1) solve of weighted sums of O(1) terms: round-off, far below 1e-12.
        np.testing.assert_allclose(value, 2.0 + 3.0 * pts[:, 0] - 0.5 * pts[:, 1], atol=1e-12)
        np.testing.assert_allclose(grad, np.tile([3.0, -0.5], (50, 1)), atol=1e-10)


def test_shepard_form_reproduces_constants_across_a_periodic_side():
    pos, m, rho, h = lattice_2d(12)
    pts = np.array([[0.001, 0.5], [0.999, 0.001], [0.5, 0.5]])
    value, grad = particula.sph.interpolate(pos, m, rho, h, np.full(len(pos), 7.0), pts,
                                            lo=[0, 0], hi=[1, 1], periodic=[True, True])
    np.testing.assert_allclose(value, 7.0, rtol=1e-14)
    np.testing.assert_allclose(grad, 0.0, atol=1e-10)


def test_plain_form_is_the_sum_of_the_kernels():
    pos = np.array([[0.0], [0.3]])
    pts = np.array([[0.1]])
    value, _ = particula.sph.interpolate(pos, np.array([1.0, 2.0]), np.array([1.0, 4.0]),
                                         np.array([0.2, 0.2]), np.array([1.0, 1.0]), pts,
                                         form="plain")
    w = particula.kernels.w("cubic", np.array([0.1, 0.2]), 0.2, dimension=1)
    assert value[0] == pytest.approx(1.0 * w[0] + 0.5 * w[1], rel=1e-14)


def test_bad_arguments_are_refused_with_the_reason():
    pos, m, rho, h = lattice_2d(4)
    with pytest.raises(particula.InputError, match="expected plain, shepard or linear"):
        particula.sph.interpolate(pos, m, rho, h, m, pos, form="cubic")
    with pytest.raises(particula.InputError, match="one per particle"):
        particula.sph.interpolate(pos, m[:-1], rho, h, m, pos)


def test_the_plot_map_is_the_librarys_interpolant():
    here = os.path.dirname(os.path.abspath(__file__))
    spec = importlib.util.spec_from_file_location(
        "particula_plot", os.path.join(here, os.pardir, "particula_plot.py"))
    plot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot)
    pos, m, rho, h = lattice_2d(8)
    parts = {"x": pos[:, 0], "y": pos[:, 1], "m": m, "rho": rho, "h": h,
             "u": 1.0 + pos[:, 0]}
    lo, box = np.zeros(3), np.array([1.0, 1.0, 0.0])
    image = plot.sph_map(parts, "u", 2, lo, box, ("cubic", [True, True]), pixels=8)
    _, _, points = plot.map_points(2, lo, box, 8)
    expect, _ = particula.sph.interpolate(pos, m, rho, h, parts["u"], points, lo=[0, 0],
                                          hi=[1, 1], periodic=[True, True])
    np.testing.assert_array_equal(image.ravel(), expect)
