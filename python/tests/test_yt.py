"""to_yt in 1D, 2D and 3D, and yt's own SWIFT reader on a 3D snapshot in declared units."""
import numpy as np
import pytest

import particula
from conftest import small_case


def run_to(tmp_path, name, **more):
    r = particula.run(small_case(name, **more), output=tmp_path / name, progress=False)
    return r, tmp_path / name / f"snapshot_{len(r.snapshots) - 1:04d}.h5"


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
