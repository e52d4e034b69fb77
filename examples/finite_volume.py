"""Finite volumes (Godunov, MUSCL, SSP-RK2): the reference for the particle methods, here on
the Buckley-Leverett equation, whose solution has a shock followed by a rarefaction.

With discontinuities the L1 error falls about like 1/N.  Run: python3 examples/finite_volume.py
"""
import math

import particula
from _common import quick, table

counts = [100, 200] if quick() else [100, 200, 400, 800]
rows = []
for n in counts:
    r = particula.run(particula.load_case("buckley_leverett_fv", **{"particles.count": n}),
                      progress=False)
    rows.append((n, r.errors(-1)["u"]["L1"]))
orders = [math.log2(a[1] / b[1]) for a, b in zip(rows, rows[1:])]
table([(n, e, o) for (n, e), o in zip(rows, [float("nan")] + orders)], ["cells", "L1(u)", "order"])
# At most first order with a shock (Harten, Hyman & Lax 1976); measured 0.74 to 0.92 here.
assert all(o > 0.6 for o in orders), orders
