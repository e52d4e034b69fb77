#!/usr/bin/env python3
"""The key tables of docs/methods/*.md list exactly the keys `particula keys METHOD --names` reads.

A doc's key table is the Markdown table under its "## Keys" (or "## Case keys") heading; every
key is written in backquotes in the first column.  A doc may cover several methods (the scalar
conservation-law doc covers the particle method and the finite-volume reference): its table must
hold the union of their keys.  The driver's keys (`particula keys --names`) may appear too.
"""
import re
import subprocess
import sys
from pathlib import Path

DOCS = {
    "characteristics.md": ["characteristics"],
    "conservation_law.md": ["conservation_law", "finite_volume"],
    "shallow_water.md": ["shallow_water"],
    "sph.md": ["sph"],
}
KEY = re.compile(r"`([a-z_][a-z0-9_]*(?:\.[a-z0-9_]+)*)`")


def documented_keys(text):
    keys, inside = set(), False
    for line in text.splitlines():
        if line.startswith("## "):
            inside = re.match(r"## (Case )?[Kk]eys\b", line) is not None
            continue
        if inside and line.startswith("|") and not line.startswith("|---"):
            first = line.split("|")[1]
            keys.update(KEY.findall(first))
    keys.discard("key")
    return keys


def key_names(particula, *method):
    out = subprocess.run([particula, "keys", *method, "--names"], check=True,
                         capture_output=True, text=True).stdout
    return set(out.split())


def main():
    particula, root = sys.argv[1], Path(sys.argv[2])
    listed = subprocess.run([particula, "keys"], check=True, capture_output=True,
                            text=True).stdout
    methods = re.findall(r"^  ([a-z_]+) ", listed, re.MULTILINE)
    failures = 0
    covered = {m for ms in DOCS.values() for m in ms}
    for m in methods:
        if m not in covered:
            print(f"FAIL method {m} has no key table in docs/methods")
            failures += 1
    driver = key_names(particula)
    for doc, ms in DOCS.items():
        documented = documented_keys((root / "docs" / "methods" / doc).read_text())
        if not documented:
            print(f"FAIL {doc}: no key table under '## Keys'")
            failures += 1
            continue
        read = set().union(*(key_names(particula, m) for m in ms))
        for k in sorted(read - documented):
            print(f"FAIL {doc}: key {k} of {'/'.join(ms)} is not documented")
            failures += 1
        for k in sorted(documented - read - driver):
            print(f"FAIL {doc}: documented key {k} is not a key of {'/'.join(ms)}")
            failures += 1
        print(f"{'ok  ' if not failures else '    '} {doc}: {len(documented)} keys")
    print(f"{failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
