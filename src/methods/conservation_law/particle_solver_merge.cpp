// The merge of two colliding particles into one shock particle that keeps the area over its
// neighbours (eq. 16 of Farjoun-Seibold), and the root finding for its value.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace particula::conservation_law {

namespace {
constexpr Real eps = std::numeric_limits<Real>::epsilon();
} // namespace

Real ParticleSolver::solve_merge(Real xp, Real up, bool with_p, Real xm, Real xq, Real uq,
                                 bool with_q, Real area_, Real ui, Real uj) const {
    const flux::Flux &f = m_settings.flux;
    const Real wl = with_p ? xm - xp : 0;
    const Real wr = with_q ? xq - xm : 0;
    if (wl + wr <= 0) return Real(0.5) * (ui + uj);
    if (f.quadratic()) {
        // Eq. (16) with a = arithmetic mean (Remark 20).
        return (2 * area_ - wl * (with_p ? up : 0) - wr * (with_q ? uq : 0)) / (wl + wr);
    }
    auto g = [&](Real v) {
        return (with_p ? wl * f.average(up, v) : 0) + (with_q ? wr * f.average(v, uq) : 0) - area_;
    };
    // Lemma 3: the left side increases with v and the root lies between u2 and u3.
    Real lo = std::min(ui, uj), hi = std::max(ui, uj);
    Real glo = g(lo), ghi = g(hi);
    if (glo > 0 || ghi < 0) {
        for (Real v : {up, uq}) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        glo = g(lo);
        ghi = g(hi);
        if (glo > 0) return lo;
        if (ghi < 0) return hi;
    }
    for (int it = 0; it < 200; ++it) {
        // False position with a bisection every third step keeps the bracket shrinking.
        Real m = (it % 3 == 2 || ghi == glo) ? Real(0.5) * (lo + hi)
                                             : lo - glo * (hi - lo) / (ghi - glo);
        if (!(m > lo && m < hi)) m = Real(0.5) * (lo + hi);
        if (m <= lo || m >= hi) break;
        const Real gm = g(m);
        if (gm == 0) return m;
        if (gm < 0) {
            lo = m;
            glo = gm;
        } else {
            hi = m;
            ghi = gm;
        }
        if (hi - lo <= 2 * eps * std::max(std::abs(lo), std::abs(hi))) break;
    }
    return std::abs(glo) < std::abs(ghi) ? lo : hi;
}

void ParticleSolver::merge(std::size_t i) {
    if (m_count <= (periodic() ? 4u : 2u)) return;
    const flux::Flux &f = m_settings.flux;
    const std::size_t j = m_next[i];
    const bool with_p = has_prev(i);
    const bool with_q = has_next(j);
    const std::size_t p = with_p ? m_prev[i] : none;
    const std::size_t q = with_q ? m_next[j] : none;
    const Real xi = pos(i), xj = pos_next(i);
    const Real xm = Real(0.5) * (xi + xj);
    const Real xp = with_p ? pos_prev(i) : xm;
    const Real xq = with_q ? pos_next(j) + (xj - pos(j)) : xm;
    const Real up = with_p ? m_u[p] : 0, uq = with_q ? m_u[q] : 0;
    const Real ui = m_u[i], uj = m_u[j];
    Real a = (xj - xi) * f.average(ui, uj);
    if (with_p) a += (xi - xp) * f.average(up, ui);
    if (with_q) a += (xq - xj) * f.average(uj, uq);
    const Real v = solve_merge(xp, up, with_p, xm, xq, uq, with_q, a, ui, uj);
    // Lemma 3: for x2 = x3 the area-conserving value lies between the colliding values, so
    // the merge creates no new extremum (TVD) and the shock stays compressive.  Count the
    // exceptions (three or more particles at one point); area wins over the bound.
    if (v < std::min(ui, uj) || v > std::max(ui, uj)) ++m_counters.out_of_range;
    set_state(i, xm, v);
    m_shock[i] = 1;
    erase(j);
    ++m_counters.merges;
    if (has_prev(i)) schedule_pair(m_prev[i]);
    schedule_pair(i);
    if (i == m_head || i == m_tail) schedule_inflow();
}

} // namespace particula::conservation_law
