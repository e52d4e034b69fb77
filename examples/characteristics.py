"""Characteristics: rho_t + (v(x) rho)_x = 0 with particles moving on the characteristics.

The particles' positions and masses are exact up to the time integrator, so halving time.dt
divides the error of RK4 by about 2^4 = 16.  Run: python3 examples/characteristics.py
"""
import math

import particula
from _common import quick, table

dts = [1 / 8, 1 / 16] if quick() else [1 / 8, 1 / 16, 1 / 32, 1 / 64]
rows = []
for dt in dts:
    r = particula.run(particula.load_case("continuity_sine", **{"time.dt": dt}), progress=False)
    rows.append((dt, r.errors(-1)["rho"]["L1"]))
orders = [math.log2(a[1] / b[1]) for a, b in zip(rows, rows[1:])]
table([(dt, e, o) for (dt, e), o in zip(rows, [float("nan")] + orders)],
      ["time.dt", "L1(rho)", "order"])
# RK4: fourth order (the first levels may sit a little below the asymptotic value).
assert all(o > 3.5 for o in orders), orders
