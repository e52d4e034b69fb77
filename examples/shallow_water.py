"""Shallow water: Stoker's wet-bed dam break (depths 10 m | 5 m) with Lagrangian particles and
moving-least-squares derivatives, against the exact solution of particula.exact.stoker.

The case is in metres and seconds ([units]): to_yt labels the axes in m.  The depth error is
dominated by the smeared bore, so it falls about like 1/N.
Run: python3 examples/shallow_water.py
"""
import math

import numpy as np

import particula
from _common import quick, table

counts = [100, 200] if quick() else [100, 200, 400]
rows = []
for n in counts:
    r = particula.run(particula.load_case("dam_break_wet", **{"particles.count": n}),
                      progress=False)
    s = r.snapshot(-1)
    ex = particula.exact.stoker((10.0, 0.0), (5.0, 0.0), 9.81, s["x"], s.time, x0=1000.0)
    rows.append((n, float(np.mean(np.abs(s.height - ex["depth"])))))
orders = [math.log2(a[1] / b[1]) for a, b in zip(rows, rows[1:])]
table([(n, e, o) for (n, e), o in zip(rows, [float("nan")] + orders)],
      ["particles", "mean |h-h_ex|", "order"])
assert all(o > 0.6 for o in orders), orders
print("units:", s.units["system"])
assert s.units["length"] == "m"
