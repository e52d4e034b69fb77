// Shock particles through tangency.  Across an inflection point Oleinik's condition allows a
// shock that moves with the characteristics on one side (the speed equals f' of the state
// there).  When such a shock changes strength it can speed up past the characteristics it
// absorbed on that side: they come out behind it again, as the rarefaction the tangent shock
// sheds.  A shock particle keeps the ghosts it absorbed in order, so the ghost that comes back
// becomes an ordinary particle on its own characteristic again (it carries the solution there),
// and the characteristic absorbed before it takes its place as the ghost.  This is absorption
// run backwards: W gains back the area of the interpolant between the two ghosts, the position
// of the shock is continuous through the event, and the area stays exact.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::conservation_law {

int ParticleSolver::emerged_side(std::size_t i, Real t) const {
    // W's bracket ends at a ghost; the root lies beyond it when the ghost has come back through
    // the shock.  Only across an inflection point: with one curvature the Lax condition keeps
    // every ghost beyond its shock.
    const ShockParticle &s = m_sp[i];
    if (!m_has_inflection || !is_shock(i) || !(t > s.t0)) return 0;
    const Real xa = left_end(i).at(t), xb = right_end(i).at(t);
    const Real xl = s.left.at(t), xr = s.right.at(t);
    if (!(std::min(xb, xl) > std::max(xa, xr))) return 0;
    const Real goal = s.target(t);
    auto g = [&](Real x) { return jump_sign(i, x, t) * (shock_area(i, x, t) - goal); };
    if (xl < xb && g(xl) > 0) return -1;
    if (xr > xa && g(xr) < 0) return 1;
    return 0;
}

void ParticleSolver::shed(std::size_t i) {
    const flux::Flux &f = m_settings.flux;
    const int side = emerged_side(i, m_t);
    ShockParticle &s = m_sp[i];
    std::vector<Characteristic> &stack = side < 0 ? s.absorbed_left : s.absorbed_right;
    if (stack.empty())
        throw RunError(fmt::format(
            "conservation law: at t = {} the shock particle at x = {} became tangent to the "
            "characteristic it was born from, across the inflection point u = {} of flux '{}'",
            m_t, pos(i), m_ustar, f.name()));
    const Characteristic back = side < 0 ? s.left : s.right; // the ghost that came back
    const Characteristic ghost = stack.back();
    stack.pop_back();
    const Real xb = back.at(m_t), xg = ghost.at(m_t);
    Real w = s.target(m_t);
    if (side < 0) {
        w += (xg - xb) * f.average(back.u, ghost.u);
        s.left = ghost;
    } else {
        w += (xb - xg) * f.average(ghost.u, back.u);
        s.right = ghost;
    }
    restart_shock(s, w);
    touch(i);
    // The ghost is stored in i's frame; the new particle takes its neighbour's frame.
    std::size_t k;
    if (side > 0) {
        k = insert_after(i, xb, back.u);
        m_X[k] = back.X;
    } else if (has_prev(i)) {
        const std::size_t p = m_prev[i];
        k = insert_after(p, xb, back.u);
        m_X[k] = back.X + (periodic() && i == m_head ? period() : 0);
    } else {
        k = insert_first(xb, back.u);
        m_X[k] = back.X;
    }
    ++m_counters.shed;
    settle_shock(i);
    if (side < 0 && has_prev(k)) schedule_pair(m_prev[k]);
    if (side > 0) schedule_pair(k);
}

} // namespace particula::conservation_law
