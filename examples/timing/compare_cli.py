"""The cost of the Python layer: Sod (the default case) run by the program, by particula.run
writing the same run directory, and by particula.run in memory only, side by side, five times
each in turn; medians.  Run: PYTHONPATH=build/release/python python3
examples/timing/compare_cli.py build/release/particula"""
import statistics
import subprocess
import sys
import tempfile
import time

import particula


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


exe = sys.argv[1]
cli, files, memory = [], [], []
for _ in range(5):
    with tempfile.TemporaryDirectory() as d:
        cli.append(timed(lambda: subprocess.run([exe, "run", "sod", "--output", d + "/a"],
                                                check=True, capture_output=True)))
        files.append(timed(lambda: particula.run("sod", output=d + "/b", progress=False)))
        memory.append(timed(lambda: particula.run("sod", progress=False)))
print(f"particula run sod: {statistics.median(cli):.3f} s")
print(f"particula.run('sod', output=...): {statistics.median(files):.3f} s")
print(f"particula.run('sod') in memory: {statistics.median(memory):.3f} s")
