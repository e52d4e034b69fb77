#!/usr/bin/env python3
"""Checks on run directories for the restart tests.

    run_files.py check DIR...       every file in each DIR is complete and readable
    run_files.py compare [--ignore-case] REF DIR...
                                    each DIR holds the same outputs as REF, bit for bit (apart from
                                    run metadata: run.json, checkpoints, the wall-clock column;
                                    --ignore-case: and the resolved case, case.toml)
"""
import json
import struct
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

MAGIC = b"particula checkpoint 1\n"
# Attributes that describe the process rather than the state (threads, build).
METADATA_GROUPS = {"Code"}


def fnv64_words(body: bytes) -> int:
    prime, h, mask = 1099511628211, 14695981039346656037, (1 << 64) - 1
    words = len(body) // 8
    for (w,) in struct.iter_unpack("<Q", body[: 8 * words]):
        h = ((h ^ w) * prime) & mask
    for b in body[8 * words:]:
        h = ((h ^ b) * prime) & mask
    return h


def check_checkpoint(path: Path) -> None:
    data = path.read_bytes()
    assert data.startswith(MAGIC), "no magic line"
    size, digest = struct.unpack("<QQ", data[-16:])
    body = data[len(MAGIC):-16]
    assert size == len(body), f"length {size} != {len(body)}"
    assert digest == fnv64_words(body), "checksum mismatch"


def check_h5(path: Path) -> None:
    with h5py.File(path, "r") as f:
        def read(name, obj):
            if isinstance(obj, h5py.Dataset):
                obj[()]  # Fletcher-32 is verified on read
            for v in obj.attrs.values():
                pass
        f.visititems(read)


def check_csv(path: Path) -> None:
    text = path.read_text()
    assert text.endswith("\n"), "no final newline"
    lines = text.splitlines()
    width = len(lines[0].split(","))
    for i, line in enumerate(lines[1:], 2):
        fields = line.split(",")
        assert len(fields) == width, f"line {i}: {len(fields)} fields, header {width}"
        [float(x) for x in fields]


def check_file(path: Path) -> None:
    name = path.name
    if name.startswith("checkpoint_"):
        check_checkpoint(path)
    elif path.suffix == ".h5":
        check_h5(path)
    elif path.suffix == ".csv":
        check_csv(path)
    elif path.suffix == ".vtu":
        data = path.read_bytes()  # XML with raw appended data: its frame must be whole
        assert data.startswith(b"<?xml") and data.endswith(b"</VTKFile>\n"), "cut short"
    elif path.suffix == ".pvd":
        ET.parse(path)
    elif path.suffix == ".json":
        json.loads(path.read_text())
    elif path.suffix == ".toml":
        tomllib.loads(path.read_text())
    elif name != ".lock":
        raise AssertionError("unexpected file")


def check(directory: Path) -> int:
    bad = 0
    if not directory.exists():
        return 0  # killed before the run made its directory
    for path in sorted(directory.iterdir()):
        if path.name.startswith(".") and path.name != ".lock":
            continue  # a temporary file of a write under way (removed by the next run)
        try:
            check_file(path)
        except Exception as e:  # noqa: BLE001 - any failure to read is the finding
            print(f"incomplete or unreadable: {path}: {e}")
            bad += 1
    return bad


def h5_items(path: Path) -> dict:
    items = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if name.split("/")[0] in METADATA_GROUPS:
                return
            if isinstance(obj, h5py.Dataset):
                items[name] = np.ascontiguousarray(obj[()]).tobytes()
            for k, v in obj.attrs.items():
                items[f"{name}@{k}"] = np.asarray(v).tobytes()
        f.visititems(visit)
        for k, v in f.attrs.items():
            items[f"@{k}"] = np.asarray(v).tobytes()
    return items


def without_wall(path: Path) -> list:
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    keep = [i for i, n in enumerate(header) if n != "wall_s"]
    return [",".join(line.split(",")[i] for i in keep) for line in lines]


def outputs(directory: Path) -> set:
    skip = {"run.json", ".lock"}
    return {p.name for p in directory.iterdir()
            if p.name not in skip and not p.name.startswith((".", "checkpoint_"))}


def compare(ref: Path, other: Path, ignore_case: bool = False) -> int:
    bad = 0
    a, b = outputs(ref), outputs(other)
    if ignore_case:
        a.discard("case.toml")
        b.discard("case.toml")
    for name in sorted(a ^ b):
        print(f"only in {'the reference' if name in a else other}: {name}")
        bad += 1
    for name in sorted(a & b):
        pa, pb = ref / name, other / name
        if pa.suffix == ".h5":
            ia, ib = h5_items(pa), h5_items(pb)
            if ignore_case:
                ia.pop("Parameters@case.toml", None)
                ib.pop("Parameters@case.toml", None)
            diff = sorted(k for k in ia.keys() | ib.keys() if ia.get(k) != ib.get(k))
            same = not diff
        elif name == "diagnostics.csv":
            same = without_wall(pa) == without_wall(pb)
            diff = ["rows"]
        else:
            same = pa.read_bytes() == pb.read_bytes()
            diff = ["bytes"]
        if not same:
            print(f"differs: {name}: {diff[:5]}")
            bad += 1
    return bad


def main() -> int:
    if sys.argv[1] == "check":
        bad = sum(check(Path(d)) > 0 for d in sys.argv[2:])
        print(f"{len(sys.argv) - 2} directories checked, {bad} with a file cut short or unreadable")
        return 1 if bad else 0
    if sys.argv[1] == "compare":
        ignore = sys.argv[2] == "--ignore-case"
        dirs = sys.argv[3:] if ignore else sys.argv[2:]
        equal = sum(compare(Path(dirs[0]), Path(d), ignore) == 0 for d in dirs[1:])
        print(f"{equal} of {len(dirs) - 1} runs equal to the reference bit for bit")
        return 0 if equal == len(dirs) - 1 else 1
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main())
