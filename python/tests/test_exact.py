"""The exact solutions and kernels as functions: checked against published values and the
relations the solutions satisfy."""
import numpy as np
import pytest

import particula
from particula import exact, kernels


def test_euler_riemann_gives_toros_star_state_for_sod():
    # Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics (2009), Table 4.3, test 1:
    # p* = 0.30313, u* = 0.92745, rho*L = 0.42632, rho*R = 0.26557 (five digits printed).
    t = 0.2
    x = np.array([0.92745 * t - 1e-6, 0.92745 * t + 1e-6])
    s = exact.euler_riemann((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 1.4, x, t)
    np.testing.assert_allclose(s["p"], 0.30313, atol=5e-6)
    np.testing.assert_allclose(s["u"], 0.92745, atol=5e-6)
    np.testing.assert_allclose(s["rho"], [0.42632, 0.26557], atol=5e-6)
    np.testing.assert_allclose(s["e"], s["p"] / (0.4 * s["rho"]), rtol=1e-14)


def test_stoker_keeps_the_riemann_invariant_across_the_rarefaction():
    g, hl, hr = 9.81, 10.0, 5.0
    x = np.linspace(-500, 500, 1001)
    s = exact.stoker((hl, 0.0), (hr, 0.0), g, x, 10.0)
    # Left of the bore, u + 2 sqrt(g h) is the left state's value everywhere (to round-off).
    left = x < 0
    np.testing.assert_allclose(s["u"][left] + 2 * np.sqrt(g * s["depth"][left]),
                               2 * np.sqrt(g * hl), rtol=1e-12)
    assert s["depth"][0] == hl and s["depth"][-1] == hr


def test_sedov_density_jumps_by_the_strong_shock_ratio():
    gamma = 1.4
    # Find the shock radius at t = 1 from the profile: the density peak.
    r = np.linspace(0.01, 2.0, 20001)
    s = exact.sedov(r, 1.0, geometry=3, gamma=gamma, energy=1.0, rho0=1.0)
    i = int(np.argmax(s["rho"]))
    assert s["rho"][i] == pytest.approx((gamma + 1) / (gamma - 1), rel=1e-3)
    assert np.all(s["rho"][i + 1:] == 1.0)


def test_lax_oleinik_solves_the_implicit_burgers_equation_before_breaking():
    x = np.linspace(0, 2 * np.pi, 101)
    t = 0.5  # breaking at t = 1 for u0 = sin x
    u = exact.lax_oleinik("burgers", "sin(x)", x, t, period=2 * np.pi)
    np.testing.assert_allclose(u, np.sin(x - u * t), atol=1e-10)
    u_callable = exact.lax_oleinik("burgers", np.sin, x, t, period=2 * np.pi)
    np.testing.assert_allclose(u_callable, u, atol=1e-12)


def test_scalar_riemann_rarefaction_is_the_fan():
    x = np.linspace(0.1, 0.9, 9)
    u = exact.scalar_riemann("burgers", 0.0, 1.0, x, 1.0)
    np.testing.assert_allclose(u, x, rtol=1e-14)
    with pytest.raises(particula.InputError, match="flux"):
        exact.scalar_riemann("nonsense(", 0.0, 1.0, x, 1.0)


@pytest.mark.parametrize("name", kernels.names())
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_kernels_are_normalised(name, dim):
    h = 0.7
    r = np.linspace(0, 3 * h, 60001)
    w = kernels.w(name, r, h, dim)
    measure = {1: 2.0, 2: 2 * np.pi * r, 3: 4 * np.pi * r**2}[dim]
    # Trapezoid rule on 6e4 intervals: error <= L dr^2 max|f''| / 12, about 1e-9 here.
    assert np.trapz(w * measure, r) == pytest.approx(1.0, abs=1e-8)
    dw = kernels.dw_dr(name, r, h, dim)
    np.testing.assert_allclose(np.gradient(w, r)[1:-1], dw[1:-1], atol=1e-4 * w.max() / h)


def test_an_unknown_kernel_raises_input_error_naming_the_allowed_ones():
    with pytest.raises(particula.InputError, match="cubic"):
        kernels.w("gauss", np.array([0.0]), 1.0)
