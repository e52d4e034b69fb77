#include "particula/methods/shallow_water/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "particula/core/error_norms.hpp"

namespace particula::shallow_water {

ShallowWaterSimulation::ShallowWaterSimulation(
    Solver solver, ExactSolution exact, std::vector<std::pair<std::string, std::string>> scheme)
    : m_solver(std::move(solver)), m_exact(std::move(exact)), m_scheme(std::move(scheme)) {}

Snapshot ShallowWaterSimulation::snapshot() const {
    const Solver &s = m_solver;
    const Options &o = s.options();
    Snapshot snap;
    snap.time = s.time();
    snap.dimension = 1;
    snap.box_lo = {o.lo, 0, 0};
    snap.box_size = {o.hi - o.lo, 0, 0};
    snap.periodic = {o.boundary == Boundary::periodic, false, false};
    const std::size_t n = s.size();
    snap.coordinates.resize(n);
    snap.velocities.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        snap.coordinates[i] = {s.x()[i], 0, 0};
        snap.velocities[i] = {s.u()[i], 0, 0};
    }
    snap.ids = s.ids();
    snap.add(fields::depths, s.h());
    snap.add(fields::masses, s.m()); // h times length
    std::vector<Real> bed(n);
    for (std::size_t i = 0; i < n; ++i) bed[i] = s.bed(s.x()[i]);
    snap.add(fields::bed_elevations, std::move(bed));
    if (m_exact) {
        Curve c{"exact", Table({"x", "depth", "vx"})};
        const int samples = 2001;
        for (int k = 0; k < samples; ++k) {
            const Real x = o.lo + (o.hi - o.lo) * Real(k) / (samples - 1);
            const auto e = m_exact(x, s.time());
            c.table.add_row({x, e.depth, e.velocity});
        }
        snap.curves.push_back(std::move(c));
    }
    snap.scheme = m_scheme;
    return snap;
}

std::vector<Total> ShallowWaterSimulation::totals() const {
    const Totals t = m_solver.totals();
    return {{"mass", t.mass}, {"momentum", t.momentum}, {"energy", t.energy}};
}

std::vector<FieldError> ShallowWaterSimulation::errors() const {
    if (!m_exact) return {};
    const Solver &s = m_solver;
    const auto d = s.voronoi_lengths();
    ErrorNorms eh("depth"), eu("u");
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto e = m_exact(s.x()[i], s.time());
        eh.add(s.h()[i] - e.depth, d[i]);
        eu.add(s.u()[i] - e.velocity, d[i]);
    }
    return {eh.result(), eu.result()};
}

} // namespace particula::shallow_water
