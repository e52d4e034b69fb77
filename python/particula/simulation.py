"""Stepping a case from Python: Simulation(case).step(), .advance_to(t), .particles."""
from . import _particula
from .case import as_case
from .snapshot import Snapshot, python_name


class Particles:
    """The particles' state as NumPy arrays (``position``, ``velocity``, ``mass``,
    ``density``, ``internal_energy``, ``pressure``, ``smoothing_length``, ...).  Where the
    method offers views (SPH) they are the method's own memory, valid until the next step:
    writing into a writable one (``velocity``) changes what the next step starts from.  Other
    methods give read-only copies of the current snapshot."""

    def __init__(self, arrays, views):
        self.__dict__["_arrays"] = arrays
        self.__dict__["views"] = views  # True: zero-copy views of the method's memory

    def __getattr__(self, name):
        arrays = self.__dict__["_arrays"]
        if name in arrays:
            return arrays[name]
        raise AttributeError(f"no particle field {name!r} (fields: {', '.join(sorted(arrays))})")

    def __setattr__(self, name, value):
        arrays = self.__dict__["_arrays"]
        if name not in arrays:
            raise AttributeError(f"no particle field {name!r}")
        arrays[name][...] = value  # in place: raises where the array is read-only

    def __dir__(self):
        return sorted(self.__dict__["_arrays"])


class Simulation:
    """A case prepared to be stepped: ``step()`` (one step or event, not past time.end or
    t_stop), ``advance_to(t)`` (hits t exactly; Ctrl-C raises KeyboardInterrupt), ``time``,
    ``particles``, ``snapshot()``, ``errors()``, ``totals()``."""

    def __init__(self, case):
        self.case = as_case(case)
        self._sim = _particula.Simulation(self.case.path, self.case.override_strings())

    time = property(lambda self: self._sim.time)
    t_end = property(lambda self: self._sim.t_end)
    steps = property(lambda self: self._sim.steps)
    dimension = property(lambda self: self._sim.dimension)
    method = property(lambda self: self._sim.method)
    units = property(lambda self: self._sim.units)

    def __len__(self):
        return self._sim.particle_count

    def step(self, t_stop=None):
        """One step (or event) not past t_stop (default time.end); the time advanced."""
        return self._sim.step(t_stop)

    def advance_to(self, t):
        """Step until time t exactly; the number of steps taken."""
        return self._sim.advance_to(t)

    @property
    def particles(self):
        views = self._sim.views()
        if views:
            return Particles({python_name(k): v for k, v in views.items()}, True)
        snap = self.snapshot()
        arrays = dict(snap.fields)
        for a in arrays.values():
            a.setflags(write=False)
        return Particles(arrays, False)

    def snapshot(self):
        return Snapshot(self._sim.snapshot(), self._sim.units)

    def errors(self):
        return self._sim.errors()

    def totals(self):
        return self._sim.totals()

    def __repr__(self):
        return (f"Simulation({self.case.name!r}, {self.method}, t={self.time:.6g}, "
                f"{len(self)} particles)")
