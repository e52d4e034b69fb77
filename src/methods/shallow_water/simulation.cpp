#include "particula/methods/shallow_water/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "particula/core/error_norms.hpp"

namespace particula::shallow_water {

Curve exact_curve(const ExactSolution &exact, Real lo, Real hi, Real t) {
    Curve c{"exact", Table({"x", "depth", "vx"})};
    const int samples = 2001;
    for (int k = 0; k < samples; ++k) {
        const Real x = lo + (hi - lo) * Real(k) / (samples - 1);
        const auto e = exact(x, t);
        c.table.add_row({x, e.depth, e.velocity});
    }
    return c;
}

std::vector<FieldError> particle_errors(const ExactSolution &exact, Real t,
                                        const std::vector<Real> &x, const std::vector<Real> &h,
                                        const std::vector<Real> &u, const std::vector<Real> &d) {
    ErrorNorms eh("depth"), eu("u");
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto e = exact(x[i], t);
        eh.add(h[i] - e.depth, d[i]);
        eu.add(u[i] - e.velocity, d[i]);
    }
    return {eh.result(), eu.result()};
}

Snapshot particle_snapshot(Real t, Real lo, Real hi, bool periodic, const std::vector<Real> &x,
                           const std::vector<Real> &h, const std::vector<Real> &u,
                           const std::vector<Real> &m, const std::vector<ParticleId> &ids,
                           const std::function<Real(Real)> &bed) {
    Snapshot snap;
    snap.time = t;
    snap.dimension = 1;
    snap.box_lo = {lo, 0, 0};
    snap.box_size = {hi - lo, 0, 0};
    snap.periodic = {periodic, false, false};
    const std::size_t n = x.size();
    snap.coordinates.resize(n);
    snap.velocities.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        snap.coordinates[i] = {x[i], 0, 0};
        snap.velocities[i] = {u[i], 0, 0};
    }
    snap.ids = ids;
    snap.add(fields::depths, h);
    snap.add(fields::masses, m); // h times length
    std::vector<Real> b(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = bed(x[i]);
    snap.add(fields::bed_elevations, std::move(b));
    return snap;
}

Snapshot ShallowWaterSimulation::snapshot() const {
    const Solver &s = m_solver;
    const Options &o = s.options();
    Snapshot snap =
        particle_snapshot(s.time(), o.lo, o.hi, o.boundary == Boundary::periodic, s.x(), s.h(),
                          s.u(), s.m(), s.ids(), [&s](Real x) { return s.bed(x); });
    if (m_exact) snap.curves.push_back(exact_curve(m_exact, o.lo, o.hi, s.time()));
    snap.scheme = m_scheme;
    return snap;
}

std::vector<FieldError> ShallowWaterSimulation::errors() const {
    if (!m_exact) return {};
    const Solver &s = m_solver;
    return particle_errors(m_exact, s.time(), s.x(), s.h(), s.u(), s.voronoi_lengths());
}

} // namespace particula::shallow_water
