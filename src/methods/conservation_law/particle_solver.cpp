#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::conservation_law {

namespace {
constexpr Real eps = std::numeric_limits<Real>::epsilon();
} // namespace

Real area(const flux::Flux &flux, const std::vector<Node> &nodes) {
    Real s = 0;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
        if (nodes[k + 1].x != nodes[k].x)
            s += (nodes[k + 1].x - nodes[k].x) * flux.average(nodes[k].u, nodes[k + 1].u);
    return s;
}

ParticleSolver::ParticleSolver(SolverSettings settings, const std::vector<Real> &x,
                               const std::vector<Real> &u)
    : m_settings(std::move(settings)) {
    const SolverSettings &s = m_settings;
    if (!(s.hi > s.lo) || !std::isfinite(s.lo) || !std::isfinite(s.hi))
        throw InputError("conservation law: the domain needs lo < hi, both finite");
    if (!(s.d_max > 0) || !std::isfinite(s.d_max))
        throw InputError("conservation law: d_max must be finite and > 0");
    if ((s.left == Boundary::periodic) != (s.right == Boundary::periodic))
        throw InputError("conservation law: a periodic boundary must be periodic on both sides");
    if (x.size() != u.size()) throw InputError("conservation law: x and u differ in length");
    // Keep the outer two of any run of particles at one position (left and right limits).
    std::vector<Real> xs, us;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (!std::isfinite(x[k]) || !std::isfinite(u[k]))
            throw InputError(fmt::format("conservation law: initial particle {} is not finite "
                                         "(x = {}, u = {})",
                                         k, x[k], u[k]));
        if (k > 0 && x[k] < x[k - 1])
            throw InputError("conservation law: initial particles must be sorted by x");
        if (x[k] < s.lo || x[k] > s.hi || (periodic() && x[k] >= s.hi))
            throw InputError(fmt::format("conservation law: initial particle at x = {} lies "
                                         "outside the domain [{}, {}]",
                                         x[k], s.lo, s.hi));
        const bool mid = xs.size() >= 2 && xs[xs.size() - 1] == x[k] && xs[xs.size() - 2] == x[k];
        if (mid) {
            us.back() = u[k];
            continue;
        }
        xs.push_back(x[k]);
        us.push_back(u[k]);
    }
    if (xs.size() < (periodic() ? 4u : 2u))
        throw InputError("conservation law: too few particles (at least 4 periodic, 2 bounded)");

    Real umin = *std::min_element(us.begin(), us.end());
    Real umax = *std::max_element(us.begin(), us.end());
    if (s.left == Boundary::inflow) {
        umin = std::min(umin, s.left_value);
        umax = std::max(umax, s.left_value);
    }
    if (s.right == Boundary::inflow) {
        umin = std::min(umin, s.right_value);
        umax = std::max(umax, s.right_value);
    }
    flux::Curvature c = s.flux.curvature(umin, umax);
    if (c == flux::Curvature::mixed) {
        const std::vector<Real> infl = s.flux.inflections(umin, umax);
        if (infl.size() != 1)
            throw InputError(fmt::format(
                "conservation law: flux '{}' has {} inflection points on the data range [{}, "
                "{}]; the particle method handles one (inflection particles, Sect. 6 of "
                "Farjoun-Seibold); narrow the data range",
                s.flux.name(), infl.size(), umin, umax));
        m_ustar = infl.front();
        if (!(s.flux.d3f(m_ustar) < 0))
            throw InputError(fmt::format(
                "conservation law: flux '{}' has an inflection point at u = {} where f' has a "
                "minimum (f''' >= 0); inflection particles are implemented for a maximum of f' "
                "(f''' < 0, as Buckley-Leverett)",
                s.flux.name(), m_ustar));
        if (s.shocks != ShockTreatment::merge)
            throw InputError("conservation law: a flux with an inflection point on the data "
                             "range needs shocks = \"merge\"");
        if (s.source)
            throw InputError("conservation law: inflection particles are implemented without "
                             "source terms");
        auto opposite = [this](Real v, Real w) { return (v - m_ustar) * (w - m_ustar) < 0; };
        if ((s.left == Boundary::inflow && opposite(s.left_value, us.front())) ||
            (s.right == Boundary::inflow && opposite(s.right_value, us.back())))
            throw InputError("conservation law: an inflow value and the data next to it lie on "
                             "different sides of the inflection point of the flux");
        m_has_inflection = true;
        // Sect. 6: a particle at u* between any two neighbours on different sides of u*, at the
        // crossing of the piecewise linear data (at the jump itself for a jump).
        std::vector<Real> xi, ui;
        auto side = [this](Real v) { return v > m_ustar ? 1 : (v < m_ustar ? -1 : 0); };
        const std::size_t n = xs.size();
        for (std::size_t k = 0; k < n; ++k) {
            xi.push_back(xs[k]);
            ui.push_back(us[k]);
            const bool last = k + 1 == n;
            if (last && !periodic()) break;
            const Real x2 = last ? xs[0] + period() : xs[k + 1];
            const Real u2 = last ? us[0] : us[k + 1];
            if (side(us[k]) * side(u2) < 0) {
                const Real w = (m_ustar - us[k]) / (u2 - us[k]);
                const Real xc = xs[k] + w * (x2 - xs[k]);
                if (last && xc >= s.hi) {
                    xi.insert(xi.begin(), xc - period());
                    ui.insert(ui.begin(), m_ustar);
                } else {
                    xi.push_back(xc);
                    ui.push_back(m_ustar);
                }
            }
        }
        xs = std::move(xi);
        us = std::move(ui);
        c = s.flux.d2f(umin) > 0 ? flux::Curvature::convex : flux::Curvature::concave;
    }
    if (c == flux::Curvature::linear)
        throw InputError(fmt::format("conservation law: flux '{}' is linear on [{}, {}]",
                                     s.flux.name(), umin, umax));
    m_convex = c == flux::Curvature::convex;
    if (s.source) {
        if (!(s.dt > 0) || !std::isfinite(s.dt))
            throw InputError("conservation law: a source term needs a time step dt > 0");
        if (!(s.d_min >= 0) || !(s.d_min < s.d_max))
            throw InputError("conservation law: with a source, 0 <= d_min < d_max");
        if (s.shocks != ShockTreatment::merge)
            throw InputError("conservation law: a source term needs shocks = \"merge\"");
    }

    std::size_t prev = none;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const std::size_t i = new_slot();
        set_state(i, xs[k], us[k]);
        m_prev[i] = prev;
        if (prev != none)
            m_next[prev] = i;
        else
            m_head = i;
        prev = i;
    }
    m_tail = prev;
    if (periodic()) {
        m_next[m_tail] = m_head;
        m_prev[m_head] = m_tail;
    }
    for (const std::size_t i : chain_order()) schedule_pair(i);
    schedule_inflow();
}

std::size_t ParticleSolver::new_slot() {
    std::size_t i;
    if (!m_free.empty()) {
        i = m_free.back();
        m_free.pop_back();
    } else {
        i = m_X.size();
        m_X.push_back(0);
        m_u.push_back(0);
        m_c.push_back(0);
        m_next.push_back(none);
        m_prev.push_back(none);
        m_version.push_back(0);
        m_alive.push_back(0);
        m_shock.push_back(0);
        m_id.push_back(0);
    }
    m_next[i] = m_prev[i] = none;
    m_alive[i] = 1;
    m_shock[i] = 0;
    m_id[i] = m_next_id++;
    ++m_version[i];
    ++m_count;
    return i;
}

void ParticleSolver::set_state(std::size_t i, Real x, Real u) {
    m_u[i] = u;
    m_c[i] = m_settings.flux.df(u);
    m_X[i] = x - m_c[i] * m_t;
    touch(i);
}

void ParticleSolver::erase(std::size_t i) {
    const std::size_t p = m_prev[i], n = m_next[i];
    // A pair event stays valid while both particles keep their state and stay neighbours
    // (checked through m_next), so relinking touches nobody else.
    if (p != none) m_next[p] = n;
    if (n != none) m_prev[n] = p;
    if (i == m_head) m_head = n;
    if (i == m_tail) m_tail = p;
    m_alive[i] = 0;
    touch(i);
    m_free.push_back(i);
    --m_count;
}

std::size_t ParticleSolver::insert_after(std::size_t i, Real x, Real u) {
    const std::size_t n = m_next[i];
    const std::size_t k = new_slot();
    set_state(k, x, u);
    m_prev[k] = i;
    m_next[k] = n;
    m_next[i] = k;
    if (n != none) m_prev[n] = k;
    if (i == m_tail) m_tail = k;
    return k;
}

void ParticleSolver::schedule_pair(std::size_t i) {
    if (m_settings.source || !has_next(i)) return;
    const std::size_t j = m_next[i];
    if (j == i) return;
    const Real gap0 = m_X[j] + (wraps(i) ? period() : 0) - m_X[i];
    const Real ci = m_c[i], cj = m_c[j];
    if (ci > cj) {
        if (m_settings.shocks != ShockTreatment::merge) return;
        const Real t = gap0 / (ci - cj);
        m_queue.push({std::max(t, m_t), EventKind::merge, i, j, m_version[i], m_version[j]});
    } else if (cj > ci) {
        const Real t = (m_settings.d_max - gap0) / (cj - ci);
        m_queue.push({std::max(t, m_t), EventKind::insert, i, j, m_version[i], m_version[j]});
    }
}

void ParticleSolver::schedule_inflow() {
    if (m_settings.source) return;
    if (m_settings.left == Boundary::inflow && m_head != none && m_c[m_head] > 0) {
        const Real t = (m_settings.lo + m_settings.d_max - m_X[m_head]) / m_c[m_head];
        m_queue.push({std::max(t, m_t), EventKind::inflow_left, m_head, m_head, m_version[m_head],
                      m_version[m_head]});
    }
    if (m_settings.right == Boundary::inflow && m_tail != none && m_c[m_tail] < 0) {
        const Real t = (m_settings.hi - m_settings.d_max - m_X[m_tail]) / m_c[m_tail];
        m_queue.push({std::max(t, m_t), EventKind::inflow_right, m_tail, m_tail, m_version[m_tail],
                      m_version[m_tail]});
    }
}

bool ParticleSolver::valid(const Event &e) const {
    if (!m_alive[e.i] || m_version[e.i] != e.vi) return false;
    switch (e.kind) {
    case EventKind::insert:
    case EventKind::merge:
        return m_alive[e.j] && m_version[e.j] == e.vj && m_next[e.i] == e.j;
    case EventKind::inflow_left:
        return e.i == m_head;
    case EventKind::inflow_right:
        return e.i == m_tail;
    }
    return false;
}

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
    // Management: merge pairs closer than d_min (or crossed), split gaps wider than d_max.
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
        const std::size_t first = m_head;
        const std::size_t k = new_slot();
        set_state(k, st.lo, st.left_value);
        m_next[k] = first;
        m_prev[first] = k;
        m_head = k;
        ++m_counters.insertions;
    }
    if (st.right == Boundary::inflow && m_c[m_tail] < 0 && st.hi - pos(m_tail) > st.d_max) {
        insert_after(m_tail, st.hi, st.right_value);
        ++m_counters.insertions;
    }
    prune_ends();
    ++m_counters.events;
    return m_t - t0;
}

Real ParticleSolver::advance(Real t_stop) {
    if (m_settings.source) return source_step(t_stop);
    const Real t0 = m_t;
    bool processed = false;
    while (!m_queue.empty()) {
        const Event e = m_queue.top();
        if (!valid(e)) {
            m_queue.pop();
            continue;
        }
        if (e.time > t_stop || (processed && e.time > m_t)) break;
        m_queue.pop();
        move_to(std::max(m_t, e.time));
        process(e);
        processed = true;
        ++m_counters.events;
    }
    if (!processed) move_to(std::max(m_t, t_stop));
    prune_ends();
    return m_t - t0;
}

void ParticleSolver::move_to(Real t) {
    if (!periodic() && t > m_t) {
        // Eq. (8): the area between two characteristic particles changes at the rate
        // [u f'(u) - f(u)] of their values; the end particles keep theirs between events.
        auto big_f = [this](std::size_t i) { return m_u[i] * m_c[i] - m_settings.flux.f(m_u[i]); };
        m_end_flux += (big_f(m_tail) - big_f(m_head)) * (t - m_t);
    }
    m_t = t;
}

void ParticleSolver::process(const Event &e) {
    switch (e.kind) {
    case EventKind::insert:
        split(e.i);
        break;
    case EventKind::merge:
        merge(e.i);
        break;
    case EventKind::inflow_left: {
        const std::size_t f = m_head;
        const Real xf = pos(f);
        const std::size_t k = new_slot();
        set_state(k, m_settings.lo, m_settings.left_value);
        m_next[k] = f;
        m_prev[f] = k;
        m_head = k;
        m_added_area += (xf - m_settings.lo) * m_settings.flux.average(m_u[k], m_u[f]);
        ++m_counters.insertions;
        schedule_pair(k);
        schedule_inflow();
        break;
    }
    case EventKind::inflow_right: {
        const std::size_t l = m_tail;
        const Real xl = pos(l);
        const std::size_t k = insert_after(l, m_settings.hi, m_settings.right_value);
        m_added_area += (m_settings.hi - xl) * m_settings.flux.average(m_u[l], m_u[k]);
        ++m_counters.insertions;
        schedule_pair(l);
        schedule_inflow();
        break;
    }
    }
}

void ParticleSolver::split(std::size_t i) {
    const std::size_t j = m_next[i];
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
    if (m_has_inflection && (is_inflection(i) || is_inflection(m_next[i]))) {
        if (!is_inflection(i))
            throw RunError(fmt::format("conservation law: at t = {} an inflection particle was "
                                       "overtaken, impossible for f''' < 0 at u*",
                                       m_t));
        inflection_merge(i);
        return;
    }
    {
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
        return;
    }
}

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

void ParticleSolver::prune_ends() {
    if (periodic()) return;
    const flux::Flux &f = m_settings.flux;
    bool changed = false;
    while (m_count > 2) {
        const std::size_t a = m_head, b = m_next[a];
        if (!(pos(b) < m_settings.lo)) break;
        m_removed_area += (pos(b) - pos(a)) * f.average(m_u[a], m_u[b]);
        erase(a);
        ++m_counters.removals;
        changed = true;
    }
    while (m_count > 2) {
        const std::size_t b = m_tail, a = m_prev[b];
        if (!(pos(a) > m_settings.hi)) break;
        m_removed_area += (pos(b) - pos(a)) * f.average(m_u[a], m_u[b]);
        erase(b);
        ++m_counters.removals;
        changed = true;
    }
    if (changed) schedule_inflow();
}

std::vector<std::size_t> ParticleSolver::chain_order() const {
    std::vector<std::size_t> order;
    order.reserve(m_count);
    for (std::size_t i = m_head;;) {
        order.push_back(i);
        i = m_next[i];
        if (i == none || i == m_head) break;
    }
    return order;
}

Real ParticleSolver::chain_area() const {
    const flux::Flux &f = m_settings.flux;
    Real s = 0;
    for (std::size_t i = m_head;;) {
        if (!has_next(i)) break;
        const std::size_t j = m_next[i];
        s += (pos_next(i) - pos(i)) * f.average(m_u[i], m_u[j]);
        i = j;
        if (i == m_head) break;
    }
    return s;
}

Real ParticleSolver::total_variation() const {
    Real s = 0;
    for (std::size_t i = m_head;;) {
        if (!has_next(i)) break;
        const std::size_t j = m_next[i];
        s += std::abs(m_u[j] - m_u[i]);
        i = j;
        if (i == m_head) break;
    }
    return s;
}

void ParticleSolver::chain(std::vector<Node> &nodes, std::vector<char> &flags) const {
    nodes.clear();
    flags.clear();
    std::vector<Node> ring;
    std::vector<char> ring_flags;
    ring.reserve(m_count);
    for (std::size_t i = m_head;;) {
        ring.push_back({pos(i), m_u[i]});
        ring_flags.push_back(m_shock[i]);
        i = m_next[i];
        if (i == none || i == m_head) break;
    }
    if (!periodic()) {
        nodes = std::move(ring);
        flags = std::move(ring_flags);
        return;
    }
    const Real L = period();
    const Real shift = L * std::floor((ring.front().x - m_settings.lo) / L);
    nodes.reserve(3 * ring.size() + 1);
    for (int k = -1; k <= 1; ++k) {
        for (std::size_t r = 0; r < ring.size(); ++r) {
            nodes.push_back({ring[r].x - shift + Real(k) * L, ring[r].u});
            flags.push_back(ring_flags[r]);
        }
    }
    nodes.push_back({ring.front().x - shift + 2 * L, ring.front().u});
    flags.push_back(ring_flags.front());
}

std::vector<Node> ParticleSolver::merge_reconstruction() const {
    const flux::Flux &f = m_settings.flux;
    std::vector<Node> nodes;
    std::vector<char> flags;
    chain(nodes, flags);
    std::vector<Node> out;
    out.reserve(nodes.size() + nodes.size() / 4);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        if (flags[k] && k > 0 && k + 1 < nodes.size()) {
            // Shock location (Sect. 5): replace (x2, u2) by a jump from u1 to u3 at the x that
            // keeps the area over [x1, x3].
            const Node l = out.back(), m = nodes[k], r = nodes[k + 1];
            if (f.df(l.u) > f.df(r.u) && l.u != r.u && l.x <= m.x && m.x <= r.x) {
                const Real a =
                    (m.x - l.x) * f.average(l.u, m.u) + (r.x - m.x) * f.average(m.u, r.u);
                const Real xs = (a + l.x * l.u - r.x * r.u) / (l.u - r.u);
                if (xs >= l.x && xs <= r.x) {
                    out.push_back({xs, l.u});
                    out.push_back({xs, r.u});
                    continue;
                }
            }
        }
        out.push_back(nodes[k]);
    }
    return out;
}

std::vector<Node> ParticleSolver::track_reconstruction() const {
    const flux::Flux &f = m_settings.flux;
    std::vector<Node> nodes;
    std::vector<char> flags;
    chain(nodes, flags);
    const std::size_t n = nodes.size();
    // G along the chain: the cumulative signed area (Lax-Oleinik functional at the nodes).
    std::vector<Real> G(n, 0);
    for (std::size_t k = 0; k + 1 < n; ++k)
        G[k + 1] = G[k] + (nodes[k + 1].x - nodes[k].x) * f.average(nodes[k].u, nodes[k + 1].u);
    const Real sigma = m_convex ? 1 : -1; // concave flux: the upper envelope
    auto value = [&](std::size_t s, Real x) {
        return f.interpolant(x, nodes[s].x, nodes[s].u, nodes[s + 1].x, nodes[s + 1].u);
    };
    auto gfun = [&](std::size_t s, Real x) {
        return sigma * (G[s] + (x - nodes[s].x) * f.average(nodes[s].u, value(s, x)));
    };
    struct Piece {
        std::size_t seg;
        Real xa, xb;
    };
    std::vector<Piece> env;
    auto bisect = [&](std::size_t s, std::size_t e, Real l, Real r) {
        // d(l) > 0 >= d(r), d = G_s - G_e.
        for (int it = 0; it < 200; ++it) {
            const Real m = Real(0.5) * (l + r);
            if (m <= l || m >= r) break;
            if (gfun(s, m) - gfun(e, m) > 0)
                l = m;
            else
                r = m;
        }
        return Real(0.5) * (l + r);
    };
    for (std::size_t s = 0; s + 1 < n; ++s) {
        const Real x0 = nodes[s].x, x1 = nodes[s + 1].x;
        if (!(x1 > x0)) continue; // backward or vertical: a hidden branch or a jump
        if (env.empty() || x0 >= env.back().xb) {
            env.push_back({s, env.empty() ? x0 : std::max(x0, env.back().xb), x1});
            continue;
        }
        const Real end = env.back().xb;
        const Real xe = std::min(x1, end);
        std::size_t pe = env.size() - 1;
        while (pe > 0 && env[pe].xa > xe) --pe;
        if (gfun(s, xe) - gfun(env[pe].seg, xe) > 0) {
            // Above the envelope all along the overlap: hidden there.
            if (x1 > end) env.push_back({s, end, x1});
            continue;
        }
        env.resize(pe + 1);
        env.back().xb = xe;
        Real xs = x0;
        while (!env.empty()) {
            Piece &p = env.back();
            const Real left = std::max(p.xa, x0);
            if (gfun(s, left) - gfun(p.seg, left) <= 0) {
                if (p.xa > x0) {
                    env.pop_back();
                    continue;
                }
                p.xb = x0;
                xs = x0;
                break;
            }
            xs = bisect(s, p.seg, left, p.xb);
            p.xb = xs;
            break;
        }
        while (!env.empty() && env.back().xb <= env.back().xa && env.back().xa >= xs)
            env.pop_back();
        env.push_back({s, xs, x1});
    }
    std::vector<Node> out;
    out.reserve(2 * env.size());
    for (const Piece &p : env) {
        if (!(p.xb >= p.xa)) continue;
        const Node a{p.xa, value(p.seg, p.xa)}, b{p.xb, value(p.seg, p.xb)};
        if (out.empty() || out.back().x != a.x || out.back().u != a.u) out.push_back(a);
        out.push_back(b);
    }
    return out;
}

std::vector<Node> ParticleSolver::clip(const std::vector<Node> &nodes) const {
    const flux::Flux &f = m_settings.flux;
    const Real lo = m_settings.lo, hi = m_settings.hi;
    std::vector<Node> out;
    if (nodes.empty()) return out;
    auto push = [&](Node n) {
        if (out.empty() || out.back().x != n.x || out.back().u != n.u) out.push_back(n);
    };
    if (nodes.front().x >= lo) push({lo, nodes.front().u});
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const Node a = nodes[k], b = nodes[k + 1];
        if (b.x < lo) continue;
        if (a.x > hi) break;
        push(a.x < lo ? Node{lo, f.interpolant(lo, a.x, a.u, b.x, b.u)} : a);
        push(b.x > hi ? Node{hi, f.interpolant(hi, a.x, a.u, b.x, b.u)} : b);
    }
    if (nodes.back().x <= hi) push({hi, nodes.back().u});
    return out;
}

std::vector<Node> ParticleSolver::reconstruction() const {
    return clip(m_settings.shocks == ShockTreatment::merge ? merge_reconstruction()
                                                           : track_reconstruction());
}

ParticleSolver::Particles ParticleSolver::particles() const {
    Particles out;
    const std::vector<std::size_t> order = chain_order();
    std::vector<Real> hidden(order.size(), 0);
    if (m_settings.shocks == ShockTreatment::track) {
        // Overtaken particles lie above (convex) the reconstructed solution's primitive; a
        // particle is visible when the reconstruction passes through it.
        const std::vector<Node> rec = reconstruction();
        for (std::size_t r = 0; r < order.size(); ++r) {
            Real x = pos(order[r]);
            if (periodic()) x -= period() * std::floor((x - m_settings.lo) / period());
            const auto it = std::lower_bound(rec.begin(), rec.end(), x,
                                             [](const Node &n, Real v) { return n.x < v; });
            bool on = false;
            for (auto jt = it; jt != rec.end() && jt->x == x && !on; ++jt)
                on = jt->u == m_u[order[r]];
            if (!on && it != rec.begin() && it != rec.end()) {
                const auto a = *(it - 1), b = *it;
                const Real v = m_settings.flux.interpolant(x, a.x, a.u, b.x, b.u);
                on = std::abs(v - m_u[order[r]]) <= 1e-9 * (1 + std::abs(v));
            }
            hidden[r] = on ? 0 : 1;
        }
    }
    for (std::size_t r = 0; r < order.size(); ++r) {
        const std::size_t i = order[r];
        Real x = pos(i);
        if (periodic()) {
            x -= period() * std::floor((x - m_settings.lo) / period());
            if (x >= m_settings.hi) x = m_settings.lo;
        }
        out.x.push_back(x);
        out.u.push_back(m_u[i]);
        out.shock.push_back(m_settings.shocks == ShockTreatment::merge ? Real(m_shock[i])
                                                                       : hidden[r]);
        out.id.push_back(m_id[i]);
    }
    if (periodic()) {
        // Rotate so that positions increase from lo.
        std::vector<std::size_t> idx(out.x.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::stable_sort(idx.begin(), idx.end(),
                         [&](std::size_t a, std::size_t b) { return out.x[a] < out.x[b]; });
        Particles sorted;
        for (std::size_t k : idx) {
            sorted.x.push_back(out.x[k]);
            sorted.u.push_back(out.u[k]);
            sorted.shock.push_back(out.shock[k]);
            sorted.id.push_back(out.id[k]);
        }
        return sorted;
    }
    return out;
}

} // namespace particula::conservation_law
