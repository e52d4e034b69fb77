"""Running a case to its end: particula.run(case) -> Run."""
import os

import numpy as np

from . import _particula
from .case import as_case
from .snapshot import Snapshot


class Run:
    """A completed run: ``snapshots`` (the output times), ``snapshot(i)``, ``exact(i)``,
    ``errors(i)``, ``diagnostics`` (a structured array: time, step and the totals at each
    output), ``case`` and, when written, ``output`` (the run directory)."""

    def __init__(self, case, data, output):
        self.case = case
        self.output = output
        self.method = data["method"]
        self.units = data["units"]
        self.steps = data["steps"]
        self.wall_seconds = data["wall_seconds"]
        self.interrupted = data["interrupted"]
        self._snapshots = [Snapshot(s, self.units) for s in data["snapshots"]]
        self._outputs = data["outputs"]
        self.snapshots = np.array([s.time for s in self._snapshots])

    def snapshot(self, i):
        """Output number i (negative counts from the end) as a Snapshot."""
        return self._snapshots[i]

    def exact(self, i):
        """The exact solution at output i as {column: array} (the curve the plots draw:
        "x" or "r" and the fields); None where the case has none."""
        return self._snapshots[i].curves.get("exact")

    def errors(self, i):
        """Errors at output i against the exact solution: {field: {"L1", "L2", "Linf"}}."""
        return self._outputs[i]["errors"]

    @property
    def diagnostics(self):
        names = []
        for o in self._outputs:
            names += [k for k in o["totals"] if k not in names]
        dtype = [("time", "f8"), ("step", "i8")] + [(n, "f8") for n in names]
        rows = [tuple([o["time"], o["step"]] + [o["totals"].get(n, np.nan) for n in names])
                for o in self._outputs]
        return np.array(rows, dtype=dtype)

    def __repr__(self):
        return (f"Run({self.case.name!r}, {self.method}, {len(self.snapshots)} snapshots, "
                f"{self.steps} steps)")


def run(case, output=None, threads=None, progress=True):
    """Run `case` (a Case, a built-in case name or a case file) to its end.  With `output` the
    run directory is written as by ``particula run --output``; the snapshots are kept in memory
    either way.  Ctrl-C stops the run cleanly (the state reached is written) and raises
    KeyboardInterrupt; a bad case raises InputError, a failed run RunError."""
    case = as_case(case)
    out = os.fspath(output) if output is not None else ""
    data = _particula.run_case(case.path, case.override_strings(), out, int(threads or 0),
                               bool(progress))
    result = Run(case, data, out or None)
    if result.interrupted:
        where = f"; the state reached is in {out}" if out else ""
        raise KeyboardInterrupt(
            f"particula: interrupted at t = {result.snapshots[-1]:.6g}{where}")
    return result


def resume(run_dir, set=None, threads=None, progress=True):
    """Continue the run in `run_dir` from its newest valid checkpoint, as ``particula resume``
    does (an older one when the newest is damaged: ``notes`` says so): the run goes on to its
    end, in the same directory, and is the uninterrupted run bit for bit.  `set` may only
    extend a finished run, ``{"time.end": T}``; any other key raises InputError, as does a
    directory without a valid checkpoint.  The Run returned holds the outputs written by this
    part (none for a complete run: ``complete`` is then True)."""
    run_dir = os.fspath(run_dir)
    overrides = [f"{k}={v}" for k, v in (set or {}).items()]
    data = _particula.resume_run(run_dir, overrides, int(threads or 0), bool(progress))
    result = Run(as_case(os.path.join(run_dir, "case.toml")), data, run_dir)
    result.checkpoint = data["checkpoint"]
    result.notes = list(data["notes"])
    result.complete = bool(data["complete"])
    if result.interrupted:
        raise KeyboardInterrupt(
            f"particula: interrupted; the state reached is in {run_dir}, resume it again")
    return result
