"""Conservation law: Burgers' equation with Farjoun-Seibold particles (Farjoun & Seibold 2009,
"An exactly conservative particle method for one dimensional scalar conservation laws").

Particles carry values and move with the characteristic speed f'(u); where they would cross,
they merge and keep the area under the interpolant, so the total changes only by what flows in
at the boundary, f(u_left) - f(u_right) = 1/2 per unit time here, to round-off, and the shock
stays sharp.  Run: python3 examples/conservation_law.py
"""
import numpy as np

import particula
from _common import quick, table

case = particula.load_case("burgers_shock", **{"particles.count": 50 if quick() else 400})
r = particula.run(case, progress=False)
d = r.diagnostics
inflow = 0.5 * 1.0**2 - 0.5 * 0.0**2  # f(u) = u^2/2, u_left = 1, u_right = 0
expected = d["mass"][0] + inflow * d["time"]
table([(float(t), float(m), float(m - x)) for t, m, x in zip(d["time"], d["mass"], expected)],
      ["time", "total", "total - balance"])
assert np.all(np.abs(d["mass"] - expected) <= 1e-14 * np.abs(expected)), d["mass"] - expected
e = r.errors(-1)["u"]
print("L1 error against the exact solution:", e["L1"])
assert e["L1"] < 1e-12  # piecewise linear data: the method is exact up to round-off
