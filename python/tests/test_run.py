"""particula.cases, load_case and run: the run in memory is the run the program writes."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import particula
from conftest import small_case


def test_cases_lists_the_built_in_cases():
    names = particula.cases()
    assert "sod" in names and "dam_break_wet" in names
    assert names == sorted(names)


def test_a_bad_case_raises_input_error_with_the_programs_message():
    with pytest.raises(particula.InputError, match="no such built-in case"):
        particula.load_case("no_such_case")
    with pytest.raises(particula.InputError, match="particles.cuont"):
        particula.load_case("sod", **{"particles.cuont": 10})
    with pytest.raises(particula.InputError, match="time.end"):
        particula.load_case("sod", time__end=-1.0)
    assert issubclass(particula.InputError, ValueError)


def test_overrides_reach_the_resolved_case():
    case = particula.load_case("sod", particles__count=50, time__end=0.01, output__times=[0.01])
    assert case.particles > 50 and "count = 50" in case.toml
    assert case.method == "sph" and case.dimension == 1
    assert case.units["system"] == "dimensionless"


def test_run_gives_snapshots_errors_exact_and_diagnostics(sod_run):
    r = sod_run
    assert r.snapshots[0] == 0.0 and r.snapshots[-1] == pytest.approx(0.05, abs=0)
    e = r.errors(-1)
    assert set(e) >= {"rho", "vx", "p", "e"}
    assert all(np.isfinite(v["L1"]) and 0 < v["L1"] <= v["L2"] <= v["Linf"] for v in e.values())
    ex = r.exact(-1)
    assert set(ex) >= {"x", "rho", "p"} and len(ex["x"]) > 100
    d = r.diagnostics
    assert d.dtype.names[:2] == ("time", "step")
    # SPH keeps every particle's mass: the total is conserved to round-off.
    assert np.all(np.abs(d["mass"] - d["mass"][0]) <= 1e-14 * d["mass"][0])


def test_the_snapshots_in_memory_are_the_files_written(sod_run):
    mem = sod_run.snapshot(-1)
    f = particula.read(os.path.join(sod_run.output, f"snapshot_{len(sod_run.snapshots) - 1:04d}.h5"))
    assert f.time == mem.time and f.step == mem.step and len(f) == len(mem)
    for name in mem.fields:
        if name != "position":
            np.testing.assert_array_equal(f.fields[name], mem.fields[name])
    # Stored relative to the box origin and shifted back: equal to round-off.
    np.testing.assert_allclose(f.position, mem.position, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(mem["x"], mem.position[:, 0])
    np.testing.assert_array_equal(mem["rho"], mem.density)


def test_the_python_run_is_the_programs_run(sod_run, tmp_path):
    particula_exe = os.environ.get("PARTICULA_EXE")
    if not particula_exe:
        pytest.skip("PARTICULA_EXE not set")
    sets = sum((["--set", s] for s in sod_run.case.override_strings()), [])
    subprocess.run([particula_exe, "run", "sod", *sets, "--output", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    cli = particula.read(tmp_path / "cli" / f"snapshot_{len(sod_run.snapshots) - 1:04d}.h5")
    np.testing.assert_array_equal(cli.density, sod_run.snapshot(-1).density)


def test_read_of_a_missing_or_foreign_file_raises_io_error(tmp_path):
    with pytest.raises(particula.IoError, match="no such file"):
        particula.read(tmp_path / "nothing.h5")
    (tmp_path / "text.h5").write_text("not hdf5")
    with pytest.raises(particula.IoError, match="not an HDF5 file"):
        particula.read(tmp_path / "text.h5")


CTRL_C_SCRIPT = """
import sys, particula
try:
    particula.run(particula.load_case("sod", **{"particles.count": 4000, "time.end": 50.0}),
                  output=sys.argv[1], progress=False)
except KeyboardInterrupt as e:
    print("interrupted:", e)
    sys.exit(130)
"""


def test_ctrl_c_stops_a_run_cleanly(tmp_path):
    proc = subprocess.Popen([sys.executable, "-c", CTRL_C_SCRIPT, str(tmp_path / "run")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    run_json = tmp_path / "run" / "run.json"
    deadline = time.time() + 60
    while not run_json.exists() and time.time() < deadline:
        time.sleep(0.1)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, (out, err)
    assert "interrupted: particula: interrupted at t =" in out
    assert '"interrupted"' in run_json.read_text()


def test_the_gresho_exact_curve_is_the_azimuthal_velocity():
    # Gresho & Chan's vortex: v_phi = 5r, 2 - 5r, 0 (peak 1 at r = 0.2); no exact energy column.
    case = particula.load_case("gresho_2d", **{"particles.count": 16, "time.end": 0.01,
                                               "output.times": [0.01]})
    r = particula.run(case, progress=False)
    ex = r.exact(-1)
    assert "vphi" in ex and "v" not in ex and "e" not in ex
    i = np.argmax(ex["vphi"])
    assert ex["vphi"][i] == pytest.approx(1.0, abs=1e-3) and ex["r"][i] == pytest.approx(0.2, abs=1e-3)
    assert "vphi" in r.errors(-1)


def test_resume_continues_a_run_as_the_uninterrupted_run(tmp_path):
    # A run to 0.05, extended to 0.1 by resume, ends with the particles of a run to 0.1 that
    # stops at 0.05 too (an output there), bit for bit.
    sets = {"particles.count": 100}
    full = particula.run(particula.load_case("sod", **sets, **{"time.end": 0.1,
                                                               "output.times": [0.05, 0.1]}),
                         progress=False)
    short = particula.run(particula.load_case("sod", **sets, **{"time.end": 0.05,
                                                                "output.times": [0.05]}),
                          output=tmp_path / "r", progress=False)
    assert short.snapshots[-1] == 0.05
    done = particula.resume(tmp_path / "r", progress=False)
    assert done.complete and len(done.snapshots) == 0
    more = particula.resume(tmp_path / "r", set={"time.end": 0.1}, progress=False)
    assert not more.complete
    assert more.checkpoint.endswith(".state")
    assert more.snapshots[-1] == 0.1
    for a, b in [(more.snapshot(-1).position, full.snapshot(-1).position),
                 (more.snapshot(-1)["rho"], full.snapshot(-1)["rho"])]:
        assert a.tobytes() == b.tobytes()
    with pytest.raises(particula.InputError, match="keeps its case"):
        particula.resume(tmp_path / "r", set={"particles.count": 50}, progress=False)
    with pytest.raises(particula.InputError):
        particula.resume(tmp_path / "nothing_here", progress=False)
