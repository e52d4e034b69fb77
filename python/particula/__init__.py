"""particula from Python: run cases, step simulations, read snapshots, exact solutions.

    import particula
    r = particula.run("sod")            # a built-in case, a case file, or particula.load_case(...)
    r.errors(-1)                        # {"rho": {"L1": ..., "L2": ..., "Linf": ...}, ...}
    s = r.snapshot(-1)                  # NumPy arrays: s.position, s.density, s["rho"], ...
    sim = particula.Simulation(particula.load_case("sod", **{"particles.count": 200}))
    sim.particles.velocity[:] *= 0.5    # the method's own memory (SPH); the next step starts there
    sim.advance_to(0.1)
    ds = particula.to_yt(s)             # a yt dataset in the case's units (1D, 2D, 3D)
    case = particula.make_case({"method": "sph", "initial.kind": "expression", ...})
    particula.write_ic("ic.h5", pos, m, u, box_size=1)   # for initial.kind = "file"

Errors raise InputError (a bad case or argument), IoError (a file) or RunError (a run that
failed), with the messages of the particula program.
"""
import os as _os

from . import _particula
from ._particula import Error, InputError, IoError, RunError, __version__, exact, kernels, sph
from .case import Case, cases, load_case
from .initial import make_case, write_ic
from .run import Run, resume, run
from .simulation import Particles, Simulation
from .snapshot import Snapshot, read
from .yt_dataset import to_yt

# Installed by cmake --install: the cases are in <prefix>/share/particula/cases, four levels
# above <prefix>/lib/python3.X/dist-packages/particula.
_installed_cases = _os.path.join(_os.path.dirname(__file__), *[_os.pardir] * 4, "share",
                                 "particula", "cases")
if "PARTICULA_CASES_DIR" not in _os.environ and _os.path.isdir(_installed_cases):
    _os.environ["PARTICULA_CASES_DIR"] = _os.path.normpath(_installed_cases)


def methods():
    """The methods, as (name, summary) pairs."""
    return _particula.methods()


__all__ = ["Case", "Error", "InputError", "IoError", "Particles", "Run", "RunError",
           "Simulation", "Snapshot", "cases", "exact", "kernels", "load_case", "make_case",
           "methods", "read", "resume", "run", "sph", "to_yt", "write_ic", "__version__"]
