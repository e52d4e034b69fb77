// The shock_particles treatment: colliding particles become one shock particle that carries a
// left and a right state and moves with the Rankine-Hugoniot speed; particles that reach it
// are absorbed, two that meet merge, and one whose jump vanishes turns ordinary.
//
// A shock particle S keeps the characteristics (X, u) of the last particle absorbed on each side
// (the ghosts gl, gr, which lie beyond the shock).  Left of S the solution is the similarity
// interpolant IL between the left end A (the left neighbour, or the right ghost of a shock
// neighbour) and gl, right of S the interpolant IR between gr and the right end B.  With
// W(x) = int_x^{x_gl} IL + int_{x_gr}^x IR, the area between A and B is exact, as it is between
// two characteristics (eq. 8 of Farjoun-Seibold), exactly when W(x_S) grows at the rate
// F(u_gl) - F(u_gr), F = u f' - f.  So x_S(t) is the root of W(x) = w0 + rate (t - t0), which
// W monotone in x (dW/dx = IR - IL, the jump) makes unique; its derivative is the
// Rankine-Hugoniot condition.  Across an inflection point the ghost of a shock born at the
// inflection particle is that particle, so IL is the centred fan and the root cuts it at the
// tangency point of Oleinik's condition.  An absorption, a merge or an insertion rebases w0 so that
// the solution does not change.  Events of a pair with a shock particle (reaching it, or the gap
// reaching d_max) are found by doubling the time step from now until the gap leaves (0, d_max),
// then bisection to adjacent doubles.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace particula::conservation_law {

ParticleSolver::Characteristic ParticleSolver::left_end(std::size_t i) const {
    const std::size_t p = m_prev[i];
    Characteristic a = is_shock(p) ? m_sp[p].right : characteristic(p);
    if (periodic() && i == m_head) a.X -= period();
    return a;
}

ParticleSolver::Characteristic ParticleSolver::right_end(std::size_t i) const {
    const std::size_t q = m_next[i];
    Characteristic b = is_shock(q) ? m_sp[q].left : characteristic(q);
    if (wraps(i)) b.X += period();
    return b;
}

Real ParticleSolver::shock_area(std::size_t i, Real x, Real t) const {
    const flux::Flux &f = m_settings.flux;
    const ShockParticle &s = m_sp[i];
    const Characteristic a = left_end(i), b = right_end(i);
    const Real xa = a.at(t), xl = s.left.at(t), xr = s.right.at(t), xb = b.at(t);
    const Real ul = f.interpolant(x, xa, a.u, xl, s.left.u);
    const Real ur = f.interpolant(x, xr, s.right.u, xb, b.u);
    return (xl - x) * f.average(ul, s.left.u) + (x - xr) * f.average(s.right.u, ur);
}

Real ParticleSolver::jump_sign(std::size_t i, Real x, Real t) const {
    // One curvature on the data: a shock is compressive only with IL > IR (convex) or IL < IR
    // (concave).  Across an inflection point both occur (Oleinik: the chord lies below the
    // flux for IL < IR, above it for IL > IR), and the states at x tell which.
    if (!m_has_inflection) return m_convex ? 1 : -1;
    const flux::Flux &f = m_settings.flux;
    const ShockParticle &s = m_sp[i];
    const Characteristic a = left_end(i), b = right_end(i);
    const Real ul = f.interpolant(x, a.at(t), a.u, s.left.at(t), s.left.u);
    const Real ur = f.interpolant(x, s.right.at(t), s.right.u, b.at(t), b.u);
    return ul >= ur ? 1 : -1;
}

Real ParticleSolver::shock_position(std::size_t i, Real t) const {
    const ShockParticle &s = m_sp[i];
    const Real lo0 = std::max(left_end(i).at(t), s.right.at(t));
    const Real hi0 = std::min(right_end(i).at(t), s.left.at(t));
    if (!(hi0 > lo0)) return lo0;
    // sigma (W - target) decreases in x: dW/dx = IR - IL, the jump across the shock.
    const Real sigma = jump_sign(i, Real(0.5) * (lo0 + hi0), t), goal = s.target(t);
    auto g = [&](Real x) { return sigma * (shock_area(i, x, t) - goal); };
    Real lo = lo0, hi = hi0, glo = g(lo0), ghi = g(hi0);
    if (glo <= 0) return lo0;
    if (ghi >= 0) return hi0;
    // W is smooth and monotone: false position with the Illinois halving, to adjacent doubles.
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        Real m = lo + glo * (hi - lo) / (glo - ghi);
        if (!(m > lo && m < hi)) m = Real(0.5) * (lo + hi);
        if (m <= lo || m >= hi) break;
        const Real gm = g(m);
        if (gm == 0) return m;
        if (gm > 0) {
            lo = m;
            glo = gm;
            if (side == 1) ghi *= Real(0.5);
            side = 1;
        } else {
            hi = m;
            ghi = gm;
            if (side == -1) glo *= Real(0.5);
            side = -1;
        }
        if (hi - lo <=
            4 * std::numeric_limits<Real>::epsilon() * std::max(std::abs(lo), std::abs(hi)))
            break;
    }
    return std::abs(glo) < std::abs(ghi) ? lo : hi;
}

Real ParticleSolver::shock_x(std::size_t i) const {
    if (m_sx_epoch[i] != m_epoch || m_sx_t[i] != m_t) {
        m_sx[i] = shock_position(i, m_t);
        m_sx_t[i] = m_t;
        m_sx_epoch[i] = m_epoch;
    }
    return m_sx[i];
}

Real ParticleSolver::u_left(std::size_t i) const {
    if (!is_shock(i)) return m_u[i];
    const Characteristic a = left_end(i), g = m_sp[i].left;
    return m_settings.flux.interpolant(pos(i), a.at(m_t), a.u, g.at(m_t), g.u);
}

Real ParticleSolver::u_right(std::size_t i) const {
    if (!is_shock(i)) return m_u[i];
    const Characteristic g = m_sp[i].right, b = right_end(i);
    return m_settings.flux.interpolant(pos(i), g.at(m_t), g.u, b.at(m_t), b.u);
}

void ParticleSolver::schedule_shock_pair(std::size_t i) {
    const std::size_t j = m_next[i];
    const Real shift = wraps(i) ? period() : 0, d_max = m_settings.d_max;
    auto gap = [&](Real t) { return pos_at(j, t) + shift - pos_at(i, t); };
    // A shock held at the end of its bracket by a neighbour touches it up to the rounding of
    // the two positions (across the periodic seam they are computed in different frames).
    const Real tol = 8 * std::numeric_limits<Real>::epsilon() *
                     (1 + std::abs(m_settings.lo) + std::abs(m_settings.hi) + shift);
    auto emerged = [&](Real t) { return emerged_side(i, t) != 0 || emerged_side(j, t) != 0; };
    auto happened = [&](Real t) {
        const Real g = gap(t);
        return g <= tol || g >= d_max || emerged(t);
    };
    auto push = [&](Real t) {
        const EventKind kind =
            gap(t) <= tol || emerged(t) ? EventKind::collision : EventKind::insert;
        m_queue.push({t, kind, i, j, m_version[i], m_version[j]});
    };
    // Double the step from a fraction of the time to cross d_max at the fastest speed.
    Real speed = 1;
    for (const std::size_t k : {i, j}) {
        speed = std::max(speed, std::abs(m_c[k]));
        if (is_shock(k))
            speed = std::max({speed, std::abs(m_sp[k].left.c), std::abs(m_sp[k].right.c)});
    }
    Real lo = m_t, dt = Real(1e-3) * d_max / speed;
    // A pair that starts at one point and separates (the fan at the back of a shock born at
    // an inflection particle) has no collision now.
    if (happened(m_t) && (gap(m_t) > tol || happened(m_t + dt))) return push(m_t);
    for (int k = 0; k < 80; ++k, dt *= 2) {
        const Real hi = m_t + dt;
        if (!happened(hi)) {
            lo = hi;
            continue;
        }
        Real a = lo, b = hi;
        for (int it = 0; it < 200; ++it) {
            const Real m = Real(0.5) * (a + b);
            if (m <= a || m >= b) break;
            if (happened(m))
                b = m;
            else
                a = m;
        }
        return push(b);
    }
}

void ParticleSolver::create_shock(std::size_t i) {
    // i and next(i) meet: one shock particle in i's slot, the two as its ghosts.
    const std::size_t j = m_next[i];
    ShockParticle s;
    s.left = characteristic(i);
    s.right = right_end(i);
    restart_shock(s, 0);
    m_sp[i] = s;
    m_kind[i] = 1;
    m_shock[i] = 1;
    touch(i);
    erase(j);
    ++m_counters.merges;
    settle_shock(i);
}

void ParticleSolver::restart_shock(ShockParticle &s, Real w) const {
    // W's rate is F(left) - F(right), F(c) = u c - f(u) of each ghost (constant between events).
    auto big_f = [&](const Characteristic &c) { return c.u * c.c - m_settings.flux.f(c.u); };
    s.w0 = w;
    s.t0 = m_t;
    s.rate = big_f(s.left) - big_f(s.right);
}

void ParticleSolver::absorb(std::size_t i) {
    const flux::Flux &f = m_settings.flux;
    const std::size_t j = m_next[i];
    const bool from_left = is_shock(j);
    const std::size_t s = from_left ? j : i, p = from_left ? i : j;
    if (!periodic() && (p == m_head || p == m_tail)) {
        // The shock reaches the end of a bounded chain: it leaves the domain.
        m_removed_area += from_left ? (pos(s) - pos(p)) * f.average(m_u[p], u_left(s))
                                    : (pos(p) - pos(s)) * f.average(u_right(s), m_u[p]);
        end_shock(s, from_left ? u_right(s) : u_left(s));
        erase(p);
        ++m_counters.removals;
        schedule_inflow();
        return;
    }
    ShockParticle &sp = m_sp[s];
    Real w = sp.target(m_t);
    if (from_left) {
        // The left interpolant's area over [x_p, x_gl] leaves W; p becomes the left ghost.
        const Characteristic a = left_end(s);
        w -= (sp.left.at(m_t) - a.at(m_t)) * f.average(a.u, sp.left.u);
        sp.absorbed_left.push_back(sp.left);
        sp.left = a;
    } else {
        const Characteristic b = right_end(s);
        w -= (b.at(m_t) - sp.right.at(m_t)) * f.average(sp.right.u, b.u);
        sp.absorbed_right.push_back(sp.right);
        sp.right = b;
    }
    restart_shock(sp, w);
    touch(s);
    erase(p);
    ++m_counters.removals;
    settle_shock(s);
}

void ParticleSolver::merge_shocks(std::size_t i) {
    // Two shock particles meet: one with the outer ghosts; W adds up, less the area of the
    // interpolant between them (the right ghost of i to the left ghost of j).
    const flux::Flux &f = m_settings.flux;
    const std::size_t j = m_next[i];
    ShockParticle &a = m_sp[i];
    const Characteristic gl = right_end(i); // j's left ghost in i's frame
    Characteristic gr = m_sp[j].right;
    if (wraps(i)) gr.X += period();
    const Real w = a.target(m_t) + m_sp[j].target(m_t) -
                   (gl.at(m_t) - a.right.at(m_t)) * f.average(a.right.u, gl.u);
    a.right = gr;
    // The characteristics absorbed between the two shocks are gone; j's outer ones stay.
    a.absorbed_right = std::move(m_sp[j].absorbed_right);
    if (wraps(i))
        for (Characteristic &c : a.absorbed_right) c.X += period();
    restart_shock(a, w);
    touch(i);
    erase(j);
    ++m_counters.merges;
    settle_shock(i);
}

void ParticleSolver::settle_shock(std::size_t i) {
    const Real ul = u_left(i), ur = u_right(i);
    if (std::abs(ul - ur) <=
        8 * std::numeric_limits<Real>::epsilon() * (1 + std::abs(ul) + std::abs(ur))) {
        // The jump has vanished: an ordinary particle on the solution.
        const Real x = pos(i);
        m_kind[i] = 0;
        m_shock[i] = 0;
        ++m_counters.vanished;
        set_state(i, x, Real(0.5) * (ul + ur));
    }
    // The pairs whose events depend on i: its own two, and the outer pair of a shock
    // neighbour, whose interpolant ends at i.
    touch(i);
    if (has_prev(i)) {
        const std::size_t p = m_prev[i];
        if (is_shock(p) && p != i) {
            touch(p);
            if (has_prev(p)) schedule_pair(m_prev[p]);
        }
        schedule_pair(p);
    }
    if (has_next(i)) {
        const std::size_t q = m_next[i];
        if (is_shock(q) && q != i) {
            touch(q);
            schedule_pair(q);
        }
    }
    schedule_pair(i);
    if (i == m_head || i == m_tail) schedule_inflow();
}

void ParticleSolver::shock_collide(std::size_t i) {
    const std::size_t j = m_next[i];
    for (const std::size_t k : {i, j})
        if (emerged_side(k, m_t) != 0) return shed(k);
    if (m_count <= (periodic() ? 4u : 2u)) return;
    if (!is_shock(i) && !is_shock(j))
        create_shock(i);
    else if (is_shock(i) && is_shock(j))
        merge_shocks(i);
    else
        absorb(i);
}

void ParticleSolver::shock_split(std::size_t i) {
    // A particle on the interpolant in the middle of the gap after i (which the shock keeps).
    const std::size_t j = m_next[i];
    const Characteristic a = is_shock(i) ? m_sp[i].right : characteristic(i);
    Characteristic b = is_shock(j) ? m_sp[j].left : characteristic(j);
    if (wraps(i)) b.X += period();
    const Real xm = Real(0.5) * (pos(i) + pos_next(i));
    const Real um = m_settings.flux.interpolant(xm, a.at(m_t), a.u, b.at(m_t), b.u);
    insert_after(i, xm, um);
    ++m_counters.insertions;
    settle_shock(is_shock(i) ? i : j);
}

} // namespace particula::conservation_law
