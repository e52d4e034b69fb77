"""Stepping from Python: Simulation.step, advance_to, and particles as zero-copy views."""
import numpy as np
import pytest

import particula
from conftest import small_case


def by_id(snapshot, field):
    order = np.argsort(snapshot.id)
    return snapshot.fields[field][order]


def test_changing_the_velocity_view_changes_the_next_step():
    a = particula.Simulation(small_case("sod"))
    b = particula.Simulation(small_case("sod"))
    assert a.particles.views
    dv = 0.1
    a.particles.velocity[:, 0] += dv  # writes into the solver's memory
    np.testing.assert_array_equal(a.particles.velocity[:, 0], b.particles.velocity[:, 0] + dv)
    dt_a, dt_b = a.step(), b.step()
    assert dt_a == dt_b
    # Kick-drift-kick: the drift moves every particle by (v + a dt/2) dt, so the change of
    # velocity shifts every position by dv dt (to round-off), before any force acts on it.
    shift = by_id(a.snapshot(), "position")[:, 0] - by_id(b.snapshot(), "position")[:, 0]
    np.testing.assert_allclose(shift, dv * dt_a, rtol=0, atol=1e-13)


def test_read_only_views_refuse_writes():
    sim = particula.Simulation(small_case("sod"))
    with pytest.raises(ValueError):
        sim.particles.density[0] = 2.0
    with pytest.raises(ValueError):
        sim.particles.position = 0.0


def test_advance_to_hits_the_time_exactly_and_matches_run():
    sim = particula.Simulation(small_case("sod"))
    n = sim.advance_to(0.025)  # the first output time of the run below
    assert sim.time == 0.025 and n == sim.steps > 0
    sim.advance_to(sim.t_end)
    ran = particula.run(small_case("sod"), progress=False)
    np.testing.assert_array_equal(sim.snapshot().density, ran.snapshot(-1).density)
    assert sim.errors() == ran.errors(-1)
    with pytest.raises(particula.InputError, match="time.end"):
        sim.step()


def test_a_method_without_views_gives_read_only_copies():
    sim = particula.Simulation(particula.load_case("burgers_shock", **{"particles.count": 40}))
    p = sim.particles
    assert not p.views and p.value.shape == (len(sim),)
    with pytest.raises(ValueError):
        p.value[0] = 1.0
    sim.step()
    assert sim.time > 0
