"""Units in snapshots (SWIFT's /Units and per-dataset conversion factors) and to_yt in 1D,
2D and 3D with the declared units."""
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


@pytest.mark.parametrize("name,dim", [("sod", 1), ("sedov_2d", 2), ("sedov_3d", 3)])
def test_to_yt_opens_1d_2d_and_3d(tmp_path, name, dim):
    r, path = run_to(tmp_path, name)
    s = r.snapshot(-1)
    ds = particula.to_yt(s)
    assert ds.parameters["dimensionality"] == dim
    ad = ds.all_data()
    assert len(ad["io", "particle_mass"]) == len(s)
    assert float(ad["io", "particle_mass"].sum()) == pytest.approx(s.mass.sum(), rel=1e-14)
    pos = np.stack([ad["io", f"particle_position_{a}"].d for a in "xyz"], axis=1)
    lo, hi = ds.domain_left_edge.d, ds.domain_right_edge.d
    assert np.all(pos >= lo) and np.all(pos <= hi)
    np.testing.assert_allclose(np.sort(pos[:, 0]), np.sort(s.position[:, 0]), rtol=0,
                               atol=1e-15)
    if dim == 3:
        # yt's SPH machinery: density by its kernel from masses and smoothing lengths.
        assert ("io", "smoothing_length") in ds.field_list
    # The file gives the same dataset as the snapshot in memory.
    ds2 = particula.to_yt(path)
    np.testing.assert_array_equal(ds2.all_data()["io", "density"].d,
                                  ad["io", "density"].d)


def test_yts_swift_reader_takes_the_units_of_a_3d_snapshot(tmp_path):
    import yt

    _, path = run_to(tmp_path, "sedov_3d", **{"units.length": "km", "units.mass": "kg",
                                              "units.time": "s"})
    ds = yt.load(str(path))
    assert type(ds).__name__ == "SwiftDataset"
    assert float(ds.length_unit.to("cm")) == pytest.approx(1e5, rel=1e-15)
    assert float(ds.mass_unit.to("g")) == pytest.approx(1e3, rel=1e-15)
    width = ds.domain_width.to("km").d
    np.testing.assert_allclose(width, particula.read(path).box_size, rtol=1e-14)
