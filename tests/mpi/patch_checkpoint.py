#!/usr/bin/env python3
"""Injects a fault into a checkpoint of a distributed run, for the tests.

patch_checkpoint.py CHECKPOINT RANK RECORD OWN COMPONENT VALUE: in the part of rank RANK,
sets component COMPONENT (a double) of the entry of the rank's own particle number OWN (its
place in the arrays, which hold the halo too, is element OWN of `mpi.own_slot`) of the record
RECORD to VALUE, and writes the length and checksum again, so that the checkpoint reads back as a valid one whose state
is no longer physical.  Layout (io/state.hpp): records of name length (4 bytes), name, element
size (4), count (8) and the elements; a checkpoint is a magic line, the records, their length
and 64-bit FNV-1a checksum (over 8-byte words).
"""
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "cli"))
from run_files import MAGIC, fnv64_words  # noqa: E402  (the checkpoint's layout, once)


def records(body: bytes):
    """(name, element size, count, offset of the elements) of each record."""
    pos = 0
    while pos < len(body):
        (length,) = struct.unpack_from("<I", body, pos)
        name = body[pos + 4: pos + 4 + length].decode()
        size, count = struct.unpack_from("<IQ", body, pos + 4 + length)
        start = pos + 16 + length
        yield name, size, count, start
        pos = start + size * count


def main():
    path, rank, record, index, component, value = sys.argv[1:7]
    rank, own, component, value = int(rank), int(index), int(component), float(value)
    data = bytearray(Path(path).read_bytes())
    assert data.startswith(MAGIC), "not a checkpoint"
    body = bytearray(data[len(MAGIC):-16])
    parts = [(start, count) for name, _, count, start in records(bytes(body))
             if name == "distributed.rank_state"]
    assert rank < len(parts), f"the checkpoint holds {len(parts)} ranks' parts"
    start, count = parts[rank]
    part = bytearray(body[start: start + count])
    slots = {name: (size, n, at) for name, size, n, at in records(bytes(part))}
    size, n, at = slots["mpi.own_slot"]
    assert own < n, f"rank {rank} holds {n} particles"
    (index,) = struct.unpack_from("<Q", part, at + 8 * own)
    for name, size, n, at in records(bytes(part)):
        if name == record:
            assert index < n and (component + 1) * 8 <= size, f"{record} has {n} x {size} bytes"
            struct.pack_into("<d", part, at + index * size + component * 8, value)
            break
    else:
        sys.exit(f"no record {record} in the part of rank {rank}")
    body[start: start + count] = part
    Path(path).write_bytes(MAGIC + bytes(body) + struct.pack("<QQ", len(body), fnv64_words(bytes(body))))


if __name__ == "__main__":
    main()
