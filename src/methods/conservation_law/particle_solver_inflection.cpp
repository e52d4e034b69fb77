// The special merge of Sect. 6 (Theorem 29) of Farjoun-Seibold when an inflection particle,
// carrying the inflection point u* of the flux, collides with its neighbour.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::conservation_law {

void ParticleSolver::inflection_merge(std::size_t I) {
    // Sect. 6, Theorem 29, mirrored for f'''(u*) < 0: the inflection particle I is the fastest
    // and runs into K = next(I).  Neighbours p2 < a < I = K < n1 (a and p2 on the side of u*
    // opposite to K).  In order: (1) remove K and move I left until the area over [a, n1] is
    // kept, if I stays right of a; (2) remove K and move a and I together left (a jump a | I,
    // a rarefaction since I is faster), if they stay right of p2; (3) remove a, put I on p2
    // (again a rarefaction jump) and change u_K so that the area over [p2, n1] is kept.
    const flux::Flux &f = m_settings.flux;
    const std::size_t K = m_next[I];
    if (!has_prev(I) || !has_next(K) || !has_prev(m_prev[I]))
        throw RunError(fmt::format("conservation law: at t = {} the inflection particle reached "
                                   "the end of the chain; widen the domain",
                                   m_t));
    const std::size_t a = m_prev[I], n1 = m_next[K], p2 = m_prev[a];
    const Real xI = pos(I), xK = pos_next(I);
    const Real offK = pos(K) - xK;
    const Real xn1 = pos_next(K) - offK;
    const Real xa = pos_prev(I);
    const Real offa = pos(a) - xa;
    const Real xp2 = pos_prev(a) - offa;
    const Real us = m_ustar, ua = m_u[a], uK = m_u[K], un1 = m_u[n1], up2 = m_u[p2];
    const Real A1 = f.average(ua, us), A2 = f.average(us, un1), B1 = f.average(up2, ua);
    const Real area_an1 =
        (xI - xa) * A1 + (xK - xI) * f.average(us, uK) + (xn1 - xK) * f.average(uK, un1);
    auto finish = [&](int which) {
        m_shock[I] = 1;
        ++m_counters.merges;
        ++m_counters.inflection_merges[which];
        const std::size_t p = m_prev[I];
        if (has_prev(p)) schedule_pair(m_prev[p]);
        schedule_pair(p);
        schedule_pair(I);
        if (has_next(I)) schedule_pair(m_next[I]);
    };
    // (1) area (y - xa) A1 + (xn1 - y) A2 over [a, n1], linear in y.
    if (A1 != A2) {
        const Real y = (area_an1 + xa * A1 - xn1 * A2) / (A1 - A2);
        if (y >= xa && y <= xn1) {
            erase(K);
            set_state(I, y, us);
            finish(0);
            return;
        }
    }
    // (2) area (y - xp2) B1 + (xn1 - y) A2 over [p2, n1].
    const Real area_p2n1 = area_an1 + (xa - xp2) * B1;
    if (B1 != A2) {
        const Real y = (area_p2n1 + xp2 * B1 - xn1 * A2) / (B1 - A2);
        if (y >= xp2 && y <= xa) {
            erase(K);
            set_state(a, y + offa, ua);
            set_state(I, y, us);
            finish(1);
            return;
        }
    }
    // (3) area (xK - xp2) a(u*, v) + (xn1 - xK) a(v, un1) over [p2, n1], monotone in v.
    const Real v = solve_merge(xp2, us, true, xK, xn1, un1, true, area_p2n1, uK, us);
    erase(a);
    set_state(I, xp2, us);
    set_state(K, xK + offK, v);
    finish(2);
}

} // namespace particula::conservation_law
