"""Units in snapshots (SWIFT's /Units and per-dataset conversion factors), read back and
through to_yt in the declared units."""
import h5py
import numpy as np
import pytest

import particula
from conftest import small_case

CGS = "Conversion factor to CGS (not including cosmological corrections)"


def run_to(tmp_path, name, **more):
    r = particula.run(small_case(name, **more), output=tmp_path / name, progress=False)
    return r, tmp_path / name / f"snapshot_{len(r.snapshots) - 1:04d}.h5"


def test_shallow_water_snapshots_are_in_metres_and_seconds(tmp_path):
    r, path = run_to(tmp_path, "dam_break_wet")
    with h5py.File(path) as f:
        assert f["Header"].attrs["UnitSystem"] == b"m kg s"
        assert f["Units"].attrs["Unit length in cgs (U_L)"][0] == 100.0
        assert f["Units"].attrs["Unit mass in cgs (U_M)"][0] == 1000.0
        assert f["Units"].attrs["Unit time in cgs (U_t)"][0] == 1.0
        assert sorted(f["Units"].attrs) == sorted(
            ["Unit mass in cgs (U_M)", "Unit length in cgs (U_L)", "Unit time in cgs (U_t)",
             "Unit current in cgs (U_I)", "Unit temperature in cgs (U_T)"])
        part = f["PartType0"]
        assert part["Coordinates"].attrs[CGS][0] == 100.0
        assert part["Velocities"].attrs[CGS][0] == 100.0
        assert part["Heights"].attrs[CGS][0] == 100.0
        assert part["Heights"].attrs["Expression for physical CGS units"] == b"U_L  [ cm ]"
    ds = particula.to_yt(path)
    assert float(ds.length_unit.to("m")) == pytest.approx(1.0, rel=1e-15)
    ad = ds.all_data()
    x = ad["io", "particle_position_x"]
    assert str(x.to("m").units) == "m"
    np.testing.assert_allclose(x.to("m").d, r.snapshot(-1)["x"], rtol=1e-14)
    depth = ad["io", "height"]
    np.testing.assert_allclose(depth.to("m").d, r.snapshot(-1).height, rtol=1e-14)
    assert ds.parameters["unit_system"] == "m kg s"


def test_a_dimensionless_case_says_so(tmp_path):
    _, path = run_to(tmp_path, "sod")
    s = particula.read(path)
    assert s.units["system"] == "dimensionless"
    with h5py.File(path) as f:
        assert f["Header"].attrs["UnitSystem"] == b"dimensionless"
        assert f["PartType0"]["Densities"].attrs[CGS][0] == 1.0
    ds = particula.to_yt(s)
    assert ds.parameters["unit_system"] == "dimensionless"


def test_densities_convert_with_the_powers_of_their_units(tmp_path):
    # kg/m^3 = 1e3 g / 1e6 cm^3 = 1e-3 g/cm^3; J/kg = m^2/s^2 = 1e4 cm^2/s^2.
    _, path = run_to(tmp_path, "sod", **{"units.length": "m", "units.mass": "kg",
                                         "units.time": "s"})
    with h5py.File(path) as f:
        part = f["PartType0"]
        assert part["Densities"].attrs[CGS][0] == pytest.approx(1e-3, rel=1e-15)
        assert part["InternalEnergies"].attrs[CGS][0] == pytest.approx(1e4, rel=1e-15)
        assert part["Pressures"].attrs[CGS][0] == pytest.approx(10.0, rel=1e-15)
        assert part["Densities"].attrs["Expression for physical CGS units"] == \
            b"U_M U_L^-3  [ g cm^-3 ]"
    ds = particula.to_yt(path)
    rho = ds.all_data()["io", "density"]
    np.testing.assert_allclose(rho.to("kg/m**3").d, particula.read(path).density, rtol=1e-14)


def test_units_all_physical_or_all_dimensionless():
    with pytest.raises(particula.InputError, match="units.length"):
        particula.load_case("sod", **{"units.length": "m"})
    with pytest.raises(particula.InputError, match="allowed"):
        particula.load_case("sod", **{"units.length": "furlong"})
