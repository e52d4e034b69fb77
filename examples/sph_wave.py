"""SPH: a sound wave given as expressions of x, y, z, against its exact linear solution.

The case is written in Python with initial.kind = "expression": density 1 + A sin(2 pi x),
velocity A sin(2 pi x) and pressure 1/gamma + A sin(2 pi x) (sound speed 1), a wave running
to +x in a periodic box, in 2D and 3D.  The density perturbation about its mean is compared
with A sin(2 pi (x - t)) at t = 0.5: the L1 error, relative to A, falls as h^1.4 to h^1.8 with
the quintic kernel (with the cubic one the lattice's zeroth-order error keeps it near 5 %); A = 1e-5 keeps
the error of the linear solution itself (of order A) below the levels' errors.  The
viscosity is off: the flow is smooth.
Run: python3 examples/sph_wave.py
"""
import math
import os
import tempfile

import numpy as np

import particula
from _common import quick, table

A = 1e-5
K = 2 * math.pi
CASE = """method = "sph"
description = "A sound wave along x, as expressions"
[domain]
dimension = {dimension}
lo = {lo}
hi = {hi}
[initial]
kind = "expression"
density = "1 + {A} * sin(2 * pi * x)"
vx = "{A} * sin(2 * pi * x)"
pressure = "1/1.4 + {A} * sin(2 * pi * x)"
[particles]
count = 32
[sph]
kernel = "quintic"
viscosity.alpha = 0
[time]
end = 0.5
"""


def case_file(folder, dimension):
    """The wave in a box one wavelength long and 1/4 across (at least 8 particles across)."""
    path = os.path.join(folder, f"wave_{dimension}d.toml")
    hi = [1.0] + [0.25] * (dimension - 1)
    with open(path, "w") as f:
        f.write(CASE.format(dimension=dimension, lo=[0.0] * dimension, hi=hi, A=A))
    return path


def error(path, count):
    """L1 of the density perturbation against the linear solution, relative to A."""
    s = particula.run(particula.load_case(path, particles__count=count),
                      progress=False).snapshot(-1)
    x = s.position[:, 0]
    exact = A * np.sin(K * (x - s.time))
    return float(np.mean(np.abs(s.density - s.density.mean() - exact)) / A)


with tempfile.TemporaryDirectory() as folder:
    levels = {2: [32, 64] if quick() else [32, 64, 128], 3: [32] if quick() else [32, 64]}
    for dimension, counts in levels.items():
        path = case_file(folder, dimension)
        errors = [error(path, n) for n in counts]
        orders = [math.log2(a / b) for a, b in zip(errors, errors[1:])]
        print(f"{dimension}D sound wave, quintic kernel, t = 0.5")
        table([(n, e, o) for n, e, o in zip(counts, errors, [float("nan")] + orders)],
              ["particles/x", "L1(drho)/A", "order"])
        assert errors[0] < 0.05, errors  # a few per cent at 32 particles per wavelength
        assert all(o > 1.3 for o in orders), orders  # between first and second order
