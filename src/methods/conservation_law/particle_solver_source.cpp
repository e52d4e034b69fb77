// Balance laws u_t + f(u)_x = g(x, u) (Sect. 7 of Farjoun-Seibold): instead of events, fixed
// RK4 steps of the characteristic ODE x' = f'(u), u' = g(x, u) for every particle, then the
// particle management (merge below d_min, split above d_max, inflow values at the boundaries).
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::conservation_law {

Real ParticleSolver::source_step(Real t_stop) {
    const Real t0 = m_t;
    const SolverSettings &st = m_settings;
    Real h = std::min(st.dt, t_stop - m_t);
    if (!(h > 0)) return 0;
    if (t_stop - (m_t + h) < 1e-9 * st.dt) h = t_stop - m_t;
    const flux::Flux &f = st.flux;
    const std::vector<std::size_t> order = chain_order();
    std::vector<Real> xn(order.size()), un(order.size());
    for (std::size_t r = 0; r < order.size(); ++r) {
        const std::size_t i = order[r];
        // Classical RK4 on x' = f'(u), u' = g(x, u).
        const Real x = pos(i), u = m_u[i];
        const Real k1x = f.df(u), k1u = st.source(x, u);
        const Real k2x = f.df(u + 0.5 * h * k1u),
                   k2u = st.source(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
        const Real k3x = f.df(u + 0.5 * h * k2u),
                   k3u = st.source(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
        const Real k4x = f.df(u + h * k3u), k4u = st.source(x + h * k3x, u + h * k3u);
        xn[r] = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        un[r] = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (!std::isfinite(xn[r]) || !std::isfinite(un[r]))
            throw RunError(fmt::format("conservation law: particle {} became non-finite at t = {} "
                                       "(x = {}, u = {})",
                                       m_id[i], m_t + h, xn[r], un[r]));
    }
    m_t = t0 + h == t_stop || t_stop - (t0 + h) < 1e-12 * st.dt ? t_stop : t0 + h;
    for (std::size_t r = 0; r < order.size(); ++r) set_state(order[r], xn[r], un[r]);
    manage_gaps();
    prune_ends();
    ++m_counters.events;
    return m_t - t0;
}

void ParticleSolver::manage_gaps() {
    const SolverSettings &st = m_settings;
    // Merge pairs closer than d_min (or crossed), split gaps wider than d_max.
    std::size_t i = m_head, visited = 0;
    const std::size_t limit = 4 * m_count + 16;
    while (i != none && has_next(i) && visited++ < limit) {
        const Real gap = pos_next(i) - pos(i);
        const std::size_t before = m_count;
        if (gap < st.d_min) {
            merge(i);
            if (m_count < before) continue;
        } else if (gap > st.d_max) {
            split(i);
            continue;
        }
        i = m_next[i];
        if (i == m_head) break;
    }
    if (st.left == Boundary::inflow && m_c[m_head] > 0 && pos(m_head) - st.lo > st.d_max) {
        insert_first(st.lo, st.left_value);
        ++m_counters.insertions;
    }
    if (st.right == Boundary::inflow && m_c[m_tail] < 0 && st.hi - pos(m_tail) > st.d_max) {
        insert_after(m_tail, st.hi, st.right_value);
        ++m_counters.insertions;
    }
}

} // namespace particula::conservation_law
