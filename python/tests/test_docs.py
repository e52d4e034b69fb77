"""docs/python.md's table of the [units] keys is the program's: the same keys, and every unit
it lists is accepted."""
import os
import pathlib
import subprocess

import pytest

import particula

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"


def documented_units():
    rows = {}
    for line in DOC.read_text().splitlines():
        if line.startswith("| `units."):
            cells = [c.strip() for c in line.strip("|").split("|")]
            rows[cells[0].strip("`")] = [v.strip() for v in cells[3].split(",")]
    return rows


def test_the_documented_unit_keys_are_the_programs():
    exe = os.environ.get("PARTICULA_EXE")
    if not exe:
        pytest.skip("PARTICULA_EXE not set")
    names = subprocess.run([exe, "keys", "--names"], check=True, capture_output=True,
                           text=True).stdout.split()
    assert sorted(documented_units()) == sorted(n for n in names if n.startswith("units."))


def test_every_documented_unit_is_accepted():
    rows = documented_units()
    physical = {"units.length": "cm", "units.mass": "g", "units.time": "s"}
    for key, values in rows.items():
        assert values[0] == "dimensionless"
        for v in values[1:]:
            case = particula.load_case("sod", **{**physical, key: v})
            assert case.units[key.split(".")[1]] == v
