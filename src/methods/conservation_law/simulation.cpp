#include "particula/methods/conservation_law/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/core/error_norms.hpp"
#include "particula/core/quadrature.hpp"
#include "particula/methods/conservation_law/keys.hpp"

namespace particula::conservation_law {

namespace {

SolverSettings complete(SolverSettings s, const exact::ScalarProblem &p) {
    s.flux = p.flux;
    s.lo = p.xmin;
    s.hi = p.xmax;
    auto side = [](exact::ScalarBoundary b) {
        switch (b) {
        case exact::ScalarBoundary::periodic:
            return Boundary::periodic;
        case exact::ScalarBoundary::inflow:
        case exact::ScalarBoundary::open:
            return Boundary::inflow;
        case exact::ScalarBoundary::outflow:
            break;
        }
        return Boundary::outflow;
    };
    s.left = side(p.left);
    s.right = side(p.right);
    s.left_value = p.left_value;
    s.right_value = p.right_value;
    return s;
}

ParticleSolver build(const exact::ScalarProblem &p, const SolverSettings &s, std::size_t count) {
    std::vector<Real> x, u;
    initial_particles(p, count, x, u);
    return ParticleSolver(complete(s, p), x, u);
}

} // namespace

void initial_particles(const exact::ScalarProblem &p, std::size_t count, std::vector<Real> &x,
                       std::vector<Real> &u) {
    x.clear();
    u.clear();
    const Real h = p.length() / Real(count);
    const std::size_t n = p.periodic() ? count : count + 1;
    // Jumps (two particles, the limits) and kinks of piecewise-linear data (one particle) get
    // particles of their own; the regular ones too close to them are left out.
    std::vector<std::pair<Real, bool>> marks;
    for (Real j : p.jumps) marks.emplace_back(j, true);
    for (Real k : p.kinks) marks.emplace_back(k, false);
    std::sort(marks.begin(), marks.end());
    std::size_t next = 0;
    auto place_mark = [&] {
        const auto [xm, jump] = marks[next++];
        if (!jump) {
            x.push_back(xm);
            u.push_back(p.u0(xm));
            return;
        }
        x.push_back(xm);
        u.push_back(p.left_limit(xm));
        x.push_back(xm);
        u.push_back(p.right_limit(xm));
    };
    for (std::size_t k = 0; k < n; ++k) {
        const Real xk = k + 1 == n && !p.periodic() ? p.xmax : p.xmin + Real(k) * h;
        while (next < marks.size() && marks[next].first <= xk + 1e-6 * h) place_mark();
        if (!x.empty() && std::abs(xk - x.back()) <= 1e-6 * h) continue;
        x.push_back(xk);
        u.push_back(p.u0(xk));
    }
    while (next < marks.size()) place_mark();
}

FieldError solution_error(const flux::Flux &flux, const std::vector<Node> &nodes,
                          const exact::ScalarProblem &p, Real t) {
    const std::vector<Real> shocks = p.exact_shocks(t);
    const Real max_piece = p.length() / 256;
    ErrorNorms norms("u");
    // The Gauss points of [l, r] cut into equal pieces of at most max_piece, where the
    // interpolant between the nodes a and b is the solution.
    auto add = [&](const Node &a, const Node &b, Real l, Real r) {
        const int parts = std::max(1, int(std::ceil((r - l) / max_piece)));
        const Real w = (r - l) / parts;
        for (int q = 0; q < parts; ++q) {
            const Real end = q + 1 == parts ? r : l + Real(q + 1) * w;
            for_each_gauss8_point(l + Real(q) * w, end, [&](Real x, Real weight) {
                norms.add(flux.interpolant(x, a.x, a.u, b.x, b.u) - p.exact(x, t), weight);
            });
        }
    };
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const Node a = nodes[k], b = nodes[k + 1];
        if (!(b.x > a.x)) continue;
        Real l = a.x;
        for (Real s : shocks) {
            if (s <= l || s >= b.x) continue;
            add(a, b, l, s);
            l = s;
        }
        add(a, b, l, b.x);
    }
    return norms.result();
}

ConservationLawSimulation::ConservationLawSimulation(exact::ScalarProblem problem,
                                                     SolverSettings settings, std::size_t count)
    : m_problem(std::move(problem)), m_solver(build(m_problem, settings, count)) {}

Real ConservationLawSimulation::step(Real t_stop) {
    const Real before = m_solver.time();
    // Several events may share one instant (a jump merges at t = 0): go on until time moves.
    while (m_solver.time() <= before && before < t_stop) m_solver.advance(t_stop);
    if (!std::isfinite(m_solver.time()))
        throw RunError(fmt::format("conservation law: non-finite event time after t = {}", before));
    return m_solver.time() - before;
}

Snapshot ConservationLawSimulation::snapshot() const {
    Snapshot s;
    s.time = m_solver.time();
    s.dimension = 1;
    s.box_lo = {m_problem.xmin, 0, 0};
    s.box_size = {m_problem.length(), 0, 0};
    s.periodic = {m_problem.periodic(), false, false};
    const ParticleSolver::Particles p = m_solver.particles();
    const flux::Flux &f = m_problem.flux;
    s.coordinates.reserve(p.x.size());
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        s.coordinates.push_back({p.x[i], 0, 0});
        s.velocities.push_back({f.df(p.u[i]), 0, 0});
    }
    s.ids = p.id;
    s.add(fields::conserved_values, p.u);
    s.add(fields::shock_flags, p.shock);
    s.scheme = {{"Method", "Farjoun-Seibold conservative particle method"},
                {"Flux", f.name()},
                {"Shocks", shock_names().name(m_solver.settings().shocks)}};

    const std::vector<Node> rec = m_solver.reconstruction();
    Curve interp{"interpolant", Table({"x", "u"})};
    const int sub = f.quadratic() || rec.size() > 20000 ? 1 : 8;
    for (std::size_t k = 0; k < rec.size(); ++k) {
        interp.table.add_row({rec[k].x, rec[k].u});
        if (k + 1 < rec.size() && rec[k + 1].x > rec[k].x)
            for (int q = 1; q < sub; ++q) {
                const Real x = rec[k].x + (rec[k + 1].x - rec[k].x) * Real(q) / sub;
                interp.table.add_row(
                    {x, f.interpolant(x, rec[k].x, rec[k].u, rec[k + 1].x, rec[k + 1].u)});
            }
    }
    s.curves.push_back(std::move(interp));

    if (m_problem.has_exact()) {
        const Real t = m_solver.time();
        std::vector<Real> xs;
        const int n = 2000;
        for (int k = 0; k <= n; ++k) xs.push_back(m_problem.xmin + m_problem.length() * k / n);
        const Real d = 1e-9 * m_problem.length();
        for (Real sx : m_problem.exact_shocks(t)) {
            xs.push_back(sx - d);
            xs.push_back(sx + d);
        }
        std::sort(xs.begin(), xs.end());
        Curve ex{"exact", Table({"x", "u"})};
        for (Real x : xs) ex.table.add_row({x, m_problem.exact(x, t)});
        s.curves.push_back(std::move(ex));
    }
    return s;
}

std::vector<Total> ConservationLawSimulation::totals() const {
    std::vector<Total> t;
    if (m_problem.periodic()) {
        t.push_back({"mass", m_solver.chain_area()});
    } else {
        t.push_back({"mass", area(m_problem.flux, m_solver.reconstruction())});
        // The particles' area corrected by what left or entered: constant to round-off.
        t.push_back({"mass_balance", m_solver.conserved_area()});
    }
    t.push_back({"total_variation", m_solver.total_variation()});
    return t;
}

std::vector<FieldError> ConservationLawSimulation::errors() const {
    if (!m_problem.has_exact()) return {};
    return {solution_error(m_problem.flux, m_solver.reconstruction(), m_problem, m_solver.time())};
}

} // namespace particula::conservation_law
