#include "particula/methods/shallow_water/simulation_2d.hpp"

#include "particula/core/error_norms.hpp"

namespace particula::shallow_water {

Snapshot ConservativeSimulation2D::snapshot() const {
    const ConservativeSolver2D &s = m_solver;
    const Options2D &o = s.options();
    Snapshot snap;
    snap.time = s.time();
    snap.dimension = 2;
    snap.box_lo = {o.lo[0], o.lo[1], 0};
    snap.box_size = {o.hi[0] - o.lo[0], o.hi[1] - o.lo[1], 0};
    snap.periodic = {o.boundary[0] == Boundary::periodic, o.boundary[1] == Boundary::periodic,
                     false};
    const std::size_t n = s.size();
    snap.coordinates.resize(n);
    snap.velocities.resize(n);
    std::vector<Real> b(n);
    for (std::size_t i = 0; i < n; ++i) {
        snap.coordinates[i] = {s.x()[i][0], s.x()[i][1], 0};
        snap.velocities[i] = {s.v()[i][0], s.v()[i][1], 0};
        b[i] = s.bed(s.x()[i]);
    }
    snap.ids = s.ids();
    snap.add(fields::depths, s.depths());
    snap.add(fields::masses, s.volumes());
    snap.add(fields::bed_elevations, std::move(b));
    snap.add(fields::smoothing_lengths, s.smoothing());
    if (m_exact.curve) snap.curves.push_back(m_exact.curve(s.time()));
    snap.scheme = m_scheme;
    return snap;
}

std::vector<Total> ConservativeSimulation2D::totals() const {
    const Totals2D t = m_solver.totals();
    return {{"mass", t.mass},
            {"momentum_x", t.momentum[0]},
            {"momentum_y", t.momentum[1]},
            {"energy", t.energy}};
}

std::vector<FieldError> ConservativeSimulation2D::errors() const {
    if (!m_exact.sample) return {};
    const ConservativeSolver2D &s = m_solver;
    ErrorNorms eh("depth"), eu("u"), ev("v");
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!s.inside(i)) continue;
        const Vec2 &x = s.x()[i];
        const auto e = m_exact.sample(x[0], x[1], s.time());
        eh.add(s.depths()[i] - e.depth, s.areas()[i]);
        eu.add(s.v()[i][0] - e.u, s.areas()[i]);
        ev.add(s.v()[i][1] - e.v, s.areas()[i]);
    }
    return {eh.result(), eu.result(), ev.result()};
}

} // namespace particula::shallow_water
