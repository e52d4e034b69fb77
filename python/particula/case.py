"""Cases: the built-in ones, and case files with overrides (``--set section.key=value``)."""
import os

from . import _particula


def cases():
    """The names of the built-in cases, sorted."""
    folder = _particula.cases_dir()
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".toml"))


def _resolve_path(name_or_path):
    """A case file: a path to one, or a built-in case name (as the program resolves it)."""
    path = os.fspath(name_or_path)
    if os.path.isfile(path):
        return path
    if not path.endswith(".toml") and os.path.dirname(path) == "":
        built_in = os.path.join(_particula.cases_dir(), path + ".toml")
        if os.path.isfile(built_in):
            return built_in
        raise _particula.InputError(
            f"{path}: no such built-in case or file (see 'particula list')")
    raise _particula.InputError(f"{path}: no such file")


def _toml_value(value):
    """A Python value as the TOML text of an override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise _particula.InputError(f"cannot give {value!r} as a case value")


class Case:
    """A case file with overrides, validated: ``name``, ``method``, ``description``,
    ``particles``, ``dimension``, ``units`` and the resolved configuration ``toml``."""

    def __init__(self, path, overrides=None):
        self.path = path
        self.name = os.path.splitext(os.path.basename(path))[0]
        self.overrides = dict(overrides or {})
        info = _particula.resolve(self.path, self.override_strings())
        self.name = info["name"]
        self.method = info["method"]
        self.description = info["description"]
        self.particles = info["particles"]
        self.dimension = info["dimension"]
        self.units = info["units"]
        self.toml = info["case_toml"]

    def override_strings(self):
        """The overrides as the program's ``--set`` arguments."""
        return [f"{k}={_toml_value(v)}" for k, v in self.overrides.items()]

    def with_overrides(self, **overrides):
        """The same case with more overrides (``section__key`` stands for ``section.key``)."""
        return Case(self.path, {**self.overrides, **_dotted(overrides)})

    def __repr__(self):
        return (f"Case({self.name!r}, method={self.method!r}, particles={self.particles}, "
                f"overrides={self.overrides!r})")


def _dotted(overrides):
    return {k.replace("__", "."): v for k, v in overrides.items()}


def load_case(name_or_path, **overrides):
    """A built-in case or a case file, with keys overridden: ``load_case("sod",
    **{"particles.count": 200})`` or ``load_case("sod", particles__count=200)``.  Raises
    ``InputError`` with the program's message for a bad case or override."""
    if isinstance(name_or_path, Case):
        return name_or_path.with_overrides(**overrides)
    return Case(_resolve_path(name_or_path), _dotted(overrides))


def as_case(case):
    """A Case from a Case, a case name or a path."""
    return case if isinstance(case, Case) else load_case(case)
