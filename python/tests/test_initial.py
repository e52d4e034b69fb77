"""SPH initial conditions of one's own from Python: expression cases from a dict of keys,
initial-condition files in SWIFT's layout written from NumPy arrays, and runs started from a
snapshot of another run."""
import numpy as np
import pytest

import particula

BLOB = {
    "method": "sph",
    "domain.dimension": 2,
    "domain.lo": [0.0, 0.0],
    "domain.hi": [1.0, 1.0],
    "initial.kind": "expression",
    "initial.density": "1 + 3 * exp(-((x - 0.5)^2 + (y - 0.5)^2) / 0.01)",
    "initial.vx": "0.5",
    "initial.pressure": "1",
    "particles.count": 24,
    "time.end": 0.02,
    "output.times": [0.02],
}


def test_an_expression_case_runs_and_carries_its_masses():
    case = particula.make_case(BLOB, name="blob")
    assert case.method == "sph" and case.dimension == 2 and case.name == "blob"
    sim = particula.Simulation(case)
    p = sim.particles
    x, y = p.position[:, 0], p.position[:, 1]
    rho = 1 + 3 * np.exp(-((x - 0.5) ** 2 + (y - 0.5) ** 2) / 0.01)
    np.testing.assert_allclose(p.mass, rho / 24**2, rtol=1e-14)
    np.testing.assert_array_equal(p.velocity[:, 0], 0.5)
    sim.advance_to(0.02)
    assert sim.time == 0.02
    # Advected by vx = 0.5 (periodic): the mass stays the integral of the density.
    assert sim.totals()["mass"] == pytest.approx(1 + 3 * np.pi * 0.01, rel=1e-3)


def test_bad_expression_keys_raise_input_errors_naming_the_key():
    with pytest.raises(particula.InputError, match="initial.density"):
        particula.make_case(BLOB, **{"initial.density": "x - 0.5"})  # negative for x < 0.5
    with pytest.raises(particula.InputError, match="initial.vz"):
        particula.make_case(BLOB, initial__vz="1")


def wave_ic(path, n, ids=None, units=None, scale=1.0):
    """A 1D sound wave on n equal-mass particles in a box of length `scale`."""
    x = (np.arange(n) + 0.5) / n
    rho = 1 + 1e-2 * np.sin(2 * np.pi * x)
    u = (1 / 1.4 + 1e-2 * np.sin(2 * np.pi * x)) / (0.4 * rho)
    particula.write_ic(path, x * scale, rho / n * scale, u, velocity=1e-2 * np.sin(2 * np.pi * x),
                       ids=ids, box_size=scale, units=units)
    return x, rho / n, u


FILE_CASE = {"method": "sph", "initial.kind": "file", "time.end": 0.01}


def test_a_swift_ic_file_starts_a_run_with_its_particles_in_id_order(tmp_path):
    path = tmp_path / "wave.h5"
    n = 64
    shuffled = np.random.default_rng(1).permutation(n)
    x, m, u = wave_ic(path, n, ids=shuffled + 1)
    sim = particula.Simulation(particula.make_case(FILE_CASE, initial__file=str(path)))
    p = sim.particles
    assert sim.snapshot().dimension == 1 and len(p.mass) == n
    # Particle k of the file has ID shuffled[k] + 1: by ID the run holds x[argsort(shuffled)].
    order = np.argsort(shuffled)
    s = sim.snapshot()
    by_id = np.argsort(s.id)
    np.testing.assert_array_equal(s.position[by_id, 0], x[order])
    np.testing.assert_array_equal(s.mass[by_id], m[order])
    np.testing.assert_array_equal(s.internal_energy[by_id], u[order])
    sim.advance_to(0.01)
    assert sim.time == 0.01


def test_a_file_in_cgs_is_converted_to_the_case_units(tmp_path):
    # Written in cm, g, s (a box of 100 cm); read by a case in m, kg, s: a box of 1 m.
    path = tmp_path / "cgs.h5"
    x, m, u = wave_ic(path, 32, units={"length": 1.0, "mass": 1.0, "time": 1.0}, scale=100.0)
    case = particula.make_case(FILE_CASE, initial__file=str(path), units__length="m",
                               units__mass="kg", units__time="s")
    s = particula.Simulation(case).snapshot()
    assert s.box_size[0] == pytest.approx(1.0, rel=1e-15)
    np.testing.assert_allclose(s.position[np.argsort(s.id), 0], x, rtol=1e-14)
    np.testing.assert_allclose(s.mass[np.argsort(s.id)], m * 100 / 1000, rtol=1e-14)
    np.testing.assert_allclose(s.internal_energy[np.argsort(s.id)], u * 1e-4, rtol=1e-14)
    # A dimensionless case takes the numbers as they are.
    s = particula.Simulation(particula.make_case(FILE_CASE, initial__file=str(path))).snapshot()
    assert s.box_size[0] == 100.0


def test_missing_and_ill_formed_files_raise_input_errors(tmp_path):
    with pytest.raises(particula.InputError, match="no such file"):
        particula.Simulation(particula.make_case(FILE_CASE, initial__file=str(tmp_path / "no.h5")))
    bad = tmp_path / "bad.h5"
    bad.write_text("not HDF5")
    with pytest.raises(particula.InputError, match="not|cannot open"):
        particula.Simulation(particula.make_case(FILE_CASE, initial__file=str(bad)))
    with pytest.raises(particula.InputError, match="shape"):
        particula.write_ic(tmp_path / "x.h5", np.zeros((4, 1)), np.ones(3), np.ones(4),
                           box_size=1)


def test_a_run_from_its_own_initial_snapshot_is_the_same_run(tmp_path):
    sod = particula.load_case("sod", **{"particles.count": 64, "time.end": 0.02,
                                        "output.times": [0.02], "domain.lo": [0.0],
                                        "domain.hi": [1.0], "initial.x0": 0.5})
    first = particula.run(sod, output=tmp_path / "a", progress=False)
    again = particula.run(particula.make_case(
        {**FILE_CASE, "domain.boundary": "walls", "time.end": 0.02, "output.times": [0.02],
         "initial.file": str(tmp_path / "a" / "snapshot_0000.h5")}), progress=False)
    a, b = first.snapshot(-1), again.snapshot(-1)
    for name in ("position", "velocity", "density", "internal_energy", "smoothing_length"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
