"""SPH: Sod's shock tube, run from Python, stepped by hand, and opened in yt.

1. particula.run: errors against Toro's exact solution fall as the particles are doubled.
2. particula.Simulation: the particles are the solver's own memory; a velocity added to every
   particle moves those in the uniform states by exactly that velocity times t.
3. particula.to_yt: the snapshot as a yt dataset.
Run: python3 examples/sph.py
"""
import math

import numpy as np

import particula
from _common import quick, table

end = {"time.end": 0.05, "output.times": [0.05]}
counts = [100, 200] if quick() else [100, 200, 400, 800]
rows = []
for n in counts:
    r = particula.run(particula.load_case("sod", **{"particles.count": n, **end}),
                      progress=False)
    rows.append((n, r.errors(-1)["rho"]["L1"]))
orders = [math.log2(a[1] / b[1]) for a, b in zip(rows, rows[1:])]
table([(n, e, o) for (n, e), o in zip(rows, [float("nan")] + orders)],
      ["particles", "L1(rho)", "order"])
assert all(o > 0.5 for o in orders), orders  # shocks and contacts: at most first order

# A few steps by hand, with a velocity added to every particle.
sim = particula.Simulation(particula.load_case("sod", **{"particles.count": 100, **end}))
x0 = sim.snapshot()
sim.particles.velocity[:, 0] += 0.25
taken = sim.advance_to(0.001)
print(f"{taken} steps to t = {sim.time}")
x1 = sim.snapshot()
shift = x1.position[np.argsort(x1.id), 0] - x0.position[np.argsort(x0.id), 0]
print("mean displacement:", shift.mean(), "(0.25 * t =", 0.25 * sim.time, ")")
assert abs(np.median(shift) - 0.25 * sim.time) < 1e-3 * 0.25 * sim.time + 1e-6

ds = particula.to_yt(r.snapshot(-1))
print(ds, "with", len(ds.all_data()["io", "density"]), "particles")
