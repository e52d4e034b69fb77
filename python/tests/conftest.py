"""Shared pieces of the Python tests: small runs of built-in cases."""
import pytest

import particula

# Cases made small enough for the default test suite (seconds each).
SMALL = {
    "sod": {"particles.count": 100, "time.end": 0.05, "output.times": [0.025, 0.05]},
    "sedov_2d": {"particles.count": 16, "time.end": 0.005, "output.times": [0.005]},
    "sedov_3d": {"particles.count": 10, "time.end": 0.005, "output.times": [0.005]},
    "dam_break_wet": {"particles.count": 100, "time.end": 5.0, "output.times": [5.0]},
}


def small_case(name, **more):
    return particula.load_case(name, **{**SMALL[name], **more})


@pytest.fixture(scope="session")
def sod_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("sod")
    return particula.run(small_case("sod"), output=out / "run", progress=False)
