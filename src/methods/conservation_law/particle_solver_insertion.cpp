// Particle insertion and removal: a particle on the interpolant in the middle of a gap that has
// spread to d_max (insertion in rarefactions), the boundary value at an inflow boundary, and the
// removal of particles that have left a bounded domain.
#include "particula/methods/conservation_law/particle_solver.hpp"

namespace particula::conservation_law {

void ParticleSolver::split(std::size_t i) {
    const std::size_t j = m_next[i];
    if (is_shock(i) || is_shock(j)) return shock_split(i);
    const Real xi = pos(i), xj = pos_next(i);
    const Real ui = m_u[i], uj = m_u[j];
    // Midpoint in x, mean of f': a point of the interpolant (Sect. 3), so the solution, its
    // area and its total variation are unchanged.
    Real um;
    if (m_settings.flux.quadratic())
        um = Real(0.5) * (ui + uj);
    else
        um = m_settings.flux.inverse_speed(Real(0.5) * (m_c[i] + m_c[j]), ui, uj);
    const std::size_t k = insert_after(i, Real(0.5) * (xi + xj), um);
    ++m_counters.insertions;
    schedule_pair(i);
    schedule_pair(k);
}

void ParticleSolver::inflow_left() {
    const std::size_t f = m_head;
    const Real xf = pos(f);
    const std::size_t k = insert_first(m_settings.lo, m_settings.left_value);
    m_added_area += (xf - m_settings.lo) * m_settings.flux.average(m_u[k], m_u[f]);
    ++m_counters.insertions;
    schedule_pair(k);
    schedule_inflow();
}

void ParticleSolver::inflow_right() {
    const std::size_t l = m_tail;
    const Real xl = pos(l);
    const std::size_t k = insert_after(l, m_settings.hi, m_settings.right_value);
    m_added_area += (m_settings.hi - xl) * m_settings.flux.average(m_u[l], m_u[k]);
    ++m_counters.insertions;
    schedule_pair(l);
    schedule_inflow();
}

void ParticleSolver::prune_ends() {
    if (periodic()) return;
    const flux::Flux &f = m_settings.flux;
    bool changed = false;
    while (m_count > 2) {
        const std::size_t a = m_head, b = m_next[a];
        if (!(pos(b) < m_settings.lo)) break;
        m_removed_area += (pos(b) - pos(a)) * f.average(m_u[a], u_left(b));
        if (is_shock(b)) end_shock(b, u_right(b));
        erase(a);
        ++m_counters.removals;
        changed = true;
    }
    while (m_count > 2) {
        const std::size_t b = m_tail, a = m_prev[b];
        if (!(pos(a) > m_settings.hi)) break;
        m_removed_area += (pos(b) - pos(a)) * f.average(u_right(a), m_u[b]);
        if (is_shock(a)) end_shock(a, u_left(a));
        erase(b);
        ++m_counters.removals;
        changed = true;
    }
    if (changed) schedule_inflow();
}

void ParticleSolver::end_shock(std::size_t i, Real u) {
    // A shock particle that has left the domain becomes the end particle with its inner state:
    // that point of the inner interpolant moves on its characteristic (Lemma 14), so the
    // solution inside is unchanged; the jump and what lies beyond it leave with the area
    // counted by the caller.
    const Real x = pos(i);
    m_kind[i] = 0;
    m_shock[i] = 0;
    set_state(i, x, u);
    if (has_prev(i)) schedule_pair(m_prev[i]);
    schedule_pair(i);
}

} // namespace particula::conservation_law
