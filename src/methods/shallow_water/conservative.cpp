#include "particula/methods/shallow_water/conservative.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::shallow_water {

namespace {

Real limited(Limiter l, Real a, Real b) {
    if (!(a * b > 0)) return 0;
    const Real s = a > 0 ? 1 : -1;
    switch (l) {
    case Limiter::none:
        return 0;
    case Limiter::minmod:
        return s * std::min(std::abs(a), std::abs(b));
    case Limiter::mc:
        return s * std::min({2 * std::abs(a), 2 * std::abs(b), 0.5 * std::abs(a + b)});
    case Limiter::van_leer:
        return 2 * a * b / (a + b);
    }
    return 0;
}

/// Velocity u* and pressure p* = g h*^2/2 at an interface between the states (hl, ul) and
/// (hr, ur): the Lagrangian acoustic solution, corrected once with the bore impedance
/// sqrt(g h_K h* (h_K + h*)/2) on each side that it compresses (h* > h_K).
std::pair<Real, Real> riemann(Real g, Real hl, Real ul, Real hr, Real ur) {
    const Real pl = 0.5 * g * hl * hl, pr = 0.5 * g * hr * hr;
    Real cl = hl * std::sqrt(g * hl), cr = hr * std::sqrt(g * hr);
    if (!(cl + cr > 0)) return {0.5 * (ul + ur), 0};
    Real inv = 1 / (cl + cr);
    Real ps = (cr * pl + cl * pr + cl * cr * (ul - ur)) * inv;
    if (ps > pl || ps > pr) { // h* > h_K on a side: a bore there
        const Real hs = std::sqrt(2 * ps / g);
        if (ps > pl) cl = std::sqrt(0.5 * g * hl * hs * (hl + hs));
        if (ps > pr) cr = std::sqrt(0.5 * g * hr * hs * (hr + hs));
        inv = 1 / (cl + cr);
        ps = (cr * pl + cl * pr + cl * cr * (ul - ur)) * inv;
    }
    const Real us = (cl * ul + cr * ur + pl - pr) * inv;
    return {us, std::max(ps, Real(0))};
}

} // namespace

ConservativeSolver::ConservativeSolver(ConservativeOptions options, std::vector<Real> X,
                                       std::vector<Real> V, std::vector<Real> u,
                                       std::function<Real(Real)> bathymetry)
    : m_opt(options), m_X(std::move(X)), m_V(std::move(V)), m_u(std::move(u)),
      m_bed(std::move(bathymetry)) {
    const std::size_t n = m_V.size();
    if (n < 2 || m_X.size() != n + 1 || m_u.size() != n)
        throw InputError("shallow water: need n >= 2 particles with n + 1 interfaces, n volumes "
                         "and n velocities");
    if (!(m_opt.hi > m_opt.lo)) throw InputError("shallow water: domain needs hi > lo");
    if (!(m_opt.gravity > 0)) throw InputError("shallow water: gravity must be positive");
    for (std::size_t j = 0; j < n; ++j)
        if (!(m_X[j + 1] > m_X[j]) || !(m_V[j] > 0) || !std::isfinite(m_u[j]))
            throw InputError(fmt::format("shallow water: particle {} on [{}, {}] has volume {} "
                                         "and velocity {}: need increasing interfaces, volume > 0",
                                         j + 1, m_X[j], m_X[j + 1], m_V[j], m_u[j]));
    if (m_X.front() < m_opt.lo || m_X.back() > m_opt.hi)
        throw InputError(fmt::format("shallow water: the water [{}, {}] lies outside the domain "
                                     "[{}, {}]",
                                     m_X.front(), m_X.back(), m_opt.lo, m_opt.hi));
    const bool at_lo = m_X.front() == m_opt.lo, at_hi = m_X.back() == m_opt.hi;
    const End edge = m_opt.boundary == Boundary::open ? End::open : End::wall;
    if (m_opt.boundary == Boundary::periodic) {
        if (!at_lo || !at_hi)
            throw InputError("shallow water: a periodic domain must be filled with water");
        m_left = m_right = End::periodic;
    } else {
        m_left = at_lo ? edge : End::free;
        m_right = at_hi ? edge : End::free;
    }
    m_id.resize(n);
    std::iota(m_id.begin(), m_id.end(), ParticleId(1));
    m_next_id = ParticleId(n + 1);
    if (m_opt.split_front != 0 && !(m_opt.split_front > 1))
        throw InputError("shallow water: the front split ratio must be 0 (off) or exceed 1");
    rates(m_X, m_u, m_r0); // a bad initial state is reported before the run
    check(m_X, m_u);
}

void ConservativeSolver::reconstruct(const std::vector<Real> &X, const std::vector<Real> &u) {
    const std::size_t n = m_V.size();
    const Real L = m_opt.hi - m_opt.lo;
    const bool periodic = m_left == End::periodic;
    const Real g = m_opt.gravity, tiny = std::numeric_limits<Real>::min();
    m_bx.resize(n + 1), m_bc.resize(n), m_h.resize(n), m_hm.resize(n), m_hp.resize(n);
    m_um.resize(n), m_up.resize(n);
    auto wrapped = [&](Real x) {
        return periodic ? m_opt.lo + (x - m_opt.lo) - L * std::floor((x - m_opt.lo) / L) : x;
    };
    auto centre = [&](std::size_t j) { return 0.5 * (X[j] + X[j + 1]); };
    for (std::size_t k = 0; k <= n; ++k) m_bx[k] = m_bed ? m_bed(wrapped(X[k])) : 0;
    for (std::size_t j = 0; j < n; ++j) {
        m_h[j] = m_V[j] / (X[j + 1] - X[j]);
        m_bc[j] = m_bed ? m_bed(wrapped(centre(j))) : 0;
    }
    auto eta = [&](std::size_t j) { return m_h[j] + m_bc[j]; };
    for (std::size_t j = 0; j < n; ++j) {
        const Real len = X[j + 1] - X[j], c = centre(j), e = eta(j);
        Real se = 0, su = 0;
        // Neighbour values (surface, velocity, centre) on each side; none at a free or open end.
        Real el = 0, ul = 0, cl = 0, er = 0, ur = 0, cr = 0;
        bool has_l = j > 0, has_r = j + 1 < n;
        if (has_l)
            el = eta(j - 1), ul = u[j - 1], cl = centre(j - 1);
        else if (m_left == End::periodic)
            el = eta(n - 1), ul = u[n - 1], cl = centre(n - 1) - L;
        else if (m_left == End::wall)
            el = e, ul = -u[j], cl = 2 * X[0] - c;
        has_l = has_l || m_left == End::periodic || m_left == End::wall;
        if (has_r)
            er = eta(j + 1), ur = u[j + 1], cr = centre(j + 1);
        else if (m_right == End::periodic)
            er = eta(0), ur = u[0], cr = centre(0) + L;
        else if (m_right == End::wall)
            er = e, ur = -u[j], cr = 2 * X[n] - c;
        has_r = has_r || m_right == End::periodic || m_right == End::wall;
        if (m_opt.limiter == Limiter::none) {
        } else if (has_l && has_r) {
            // Limited in the characteristic variables dw = du +- (g/c) d(eta) of the particle
            // (the linearised Riemann invariants), which keeps a bore free of overshoots.
            const Real k = std::sqrt(g / std::max(m_h[j], tiny)); // g / c
            const Real del = (e - el) / (c - cl), der = (er - e) / (cr - c);
            const Real dul = (u[j] - ul) / (c - cl), dur = (ur - u[j]) / (cr - c);
            const Real wp = limited(m_opt.limiter, dul + k * del, dur + k * der);
            const Real wm = limited(m_opt.limiter, dul - k * del, dur - k * der);
            su = 0.5 * (wp + wm);
            se = 0.5 * (wp - wm) / k;
        } else if (has_l != has_r) {
            // The particle at a free or open end: the one-sided slopes (at a front, the
            // velocity extrapolated to the tip, where the depth vanishes).
            se = has_l ? (e - el) / (c - cl) : (er - e) / (cr - c);
            su = has_l ? (u[j] - ul) / (c - cl) : (ur - u[j]) / (cr - c);
        }
        // Face depths: the reconstructed surface less the bed there, never negative.
        m_hm[j] = std::max(e - 0.5 * se * len - m_bx[j], Real(0));
        m_hp[j] = std::max(e + 0.5 * se * len - m_bx[j + 1], Real(0));
        m_um[j] = u[j] - 0.5 * su * len, m_up[j] = u[j] + 0.5 * su * len;
    }
}

void ConservativeSolver::rates(const std::vector<Real> &X, const std::vector<Real> &u, Rates &out,
                               bool with_dt) {
    const std::size_t n = m_V.size();
    const Real g = m_opt.gravity;
    reconstruct(X, u);
    out.dX.resize(n + 1);
    out.du.resize(n);
    std::vector<Real> &p = m_p;
    p.resize(n + 1);
    for (std::size_t k = 1; k < n; ++k) {
        const auto [us, ps] = riemann(g, m_hp[k - 1], m_up[k - 1], m_hm[k], m_um[k]);
        out.dX[k] = us, p[k] = ps;
    }
    // The two ends.
    const Real hl = m_hm[0], ulf = m_um[0], hr = m_hp[n - 1], urf = m_up[n - 1];
    switch (m_left) {
    case End::periodic: {
        const auto [us, ps] = riemann(g, hr, urf, hl, ulf);
        out.dX[0] = out.dX[n] = us, p[0] = p[n] = ps;
        break;
    }
    case End::wall:
        out.dX[0] = 0, p[0] = riemann(g, hl, -ulf, hl, ulf).second;
        break;
    case End::open:
        out.dX[0] = ulf, p[0] = 0.5 * g * hl * hl;
        break;
    case End::free:
        out.dX[0] = ulf - 2 * std::sqrt(g * hl), p[0] = 0;
        break;
    }
    switch (m_right) {
    case End::periodic:
        break;
    case End::wall:
        out.dX[n] = 0, p[n] = riemann(g, hr, urf, hr, -urf).second;
        break;
    case End::open:
        out.dX[n] = urf, p[n] = 0.5 * g * hr * hr;
        break;
    case End::free:
        out.dX[n] = urf + 2 * std::sqrt(g * hr), p[n] = 0;
        break;
    }
    out.wall_force = m_left == End::periodic ? 0 : p[0] - p[n];
    out.bed_force = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const Real bedf = 0.5 * g * (m_hm[j] + m_hp[j]) * (m_bx[j] - m_bx[j + 1]);
        out.du[j] = (p[j] - p[j + 1] + bedf) / m_V[j];
        out.bed_force += bedf;
    }
    Real dt = std::numeric_limits<Real>::infinity();
    for (std::size_t j = 0; with_dt && j < n; ++j) {
        // A wave crosses the segment at c relative to the water, and the segment must not close.
        const Real len = X[j + 1] - X[j];
        const Real c = std::sqrt(g * std::max({m_h[j], m_hm[j], m_hp[j]}));
        const Real speed = c + std::max(Real(0), out.dX[j] - out.dX[j + 1]);
        if (speed > 0) dt = std::min(dt, m_opt.cfl * len / speed);
    }
    out.max_dt = dt;
}

Real ConservativeSolver::step(Real t_stop) {
    const std::size_t n = m_V.size();
    rates(m_X, m_u, m_r0);
    Real dt = m_opt.dt > 0 ? m_opt.dt : m_r0.max_dt;
    if (!(dt > 0) || !std::isfinite(dt))
        throw RunError(fmt::format("shallow water: time step collapsed to {} at t = {}", dt, m_t));
    const bool last = m_t + dt >= t_stop;
    if (last) dt = t_stop - m_t;
    m_X1.resize(n + 1);
    std::vector<Real> &u1 = m_u1;
    u1.resize(n);
    for (std::size_t k = 0; k <= n; ++k) m_X1[k] = m_X[k] + dt * m_r0.dX[k];
    for (std::size_t j = 0; j < n; ++j) u1[j] = m_u[j] + dt * m_r0.du[j];
    check(m_X1, u1);
    rates(m_X1, u1, m_r1, false);
    for (std::size_t k = 0; k <= n; ++k) m_X[k] = 0.5 * (m_X[k] + m_X1[k] + dt * m_r1.dX[k]);
    for (std::size_t j = 0; j < n; ++j) m_u[j] = 0.5 * (m_u[j] + u1[j] + dt * m_r1.du[j]);
    m_wall_impulse += 0.5 * dt * (m_r0.wall_force + m_r1.wall_force);
    m_bed_impulse += 0.5 * dt * (m_r0.bed_force + m_r1.bed_force);
    if (m_left == End::periodic) m_X[n] = m_X[0] + (m_opt.hi - m_opt.lo);
    check(m_X, m_u);
    m_t = last ? t_stop : m_t + dt;
    ++m_steps;
    // A front that reaches a wall stays there; water that leaves an open end is removed.
    if (m_opt.boundary == Boundary::wall) {
        if (m_left == End::free && m_X[0] <= m_opt.lo) m_X[0] = m_opt.lo, m_left = End::wall;
        if (m_right == End::free && m_X[n] >= m_opt.hi) m_X[n] = m_opt.hi, m_right = End::wall;
    }
    if (m_opt.boundary == Boundary::open) remove_outflow();
    if (m_opt.split_front > 0) split_fronts();
    return dt;
}

void ConservativeSolver::split_fronts() {
    // The particle at a front carries the thin tip of the water and stretches with it; when it
    // is longer than split_front times its neighbour it becomes two, each with the volume and
    // the momentum of its half of the linear reconstruction (faces h_-, h_+ and u_-, u_+):
    // volumes (3 h_- + h_+) len/8 and (h_- + 3 h_+) len/8, velocities u -+ delta with
    // V_in delta_in = V_out delta_out, so that mass and momentum are unchanged.
    auto len = [&](std::size_t j) { return m_X[j + 1] - m_X[j]; };
    auto too_long = [&](bool right) {
        const std::size_t n = m_V.size();
        return right ? m_right == End::free && len(n - 1) > m_opt.split_front * len(n - 2)
                     : m_left == End::free && len(0) > m_opt.split_front * len(1);
    };
    for (bool right : {true, false}) {
        while (too_long(right)) {
            reconstruct(m_X, m_u);
            const std::size_t j = right ? m_V.size() - 1 : 0;
            const Real l = len(j), hm = m_hm[j], hp = m_hp[j];
            if (!(hm + hp > 0)) break;
            const Real v_lo = (3 * hm + hp) / (4 * (hm + hp)) * m_V[j], v_hi = m_V[j] - v_lo;
            const Real d_hi = 0.25 * (m_up[j] - m_um[j]), d_lo = -d_hi * v_hi / v_lo;
            if (!(v_lo > 0) || !(v_hi > 0)) break;
            m_X.insert(m_X.begin() + std::ptrdiff_t(j + 1), m_X[j] + 0.5 * l);
            const Real u = m_u[j];
            m_V[j] = v_hi, m_u[j] = u + d_hi;
            m_V.insert(m_V.begin() + std::ptrdiff_t(j), v_lo);
            m_u.insert(m_u.begin() + std::ptrdiff_t(j), u + d_lo);
            m_id.insert(m_id.begin() + std::ptrdiff_t(right ? j : j + 1), m_next_id++);
            ++m_split;
        }
    }
}

void ConservativeSolver::remove_outflow() {
    std::size_t first = 0, last = m_V.size();
    while (first < last && 0.5 * (m_X[first] + m_X[first + 1]) < m_opt.lo) ++first;
    while (last > first && 0.5 * (m_X[last - 1] + m_X[last]) > m_opt.hi) --last;
    if (first == 0 && last == m_V.size()) return;
    if (last - first < 2)
        throw RunError(fmt::format("shallow water: fewer than 2 particles left at t = {}", m_t));
    for (std::size_t j = 0; j < first; ++j) m_outflow += m_V[j];
    for (std::size_t j = last; j < m_V.size(); ++j) m_outflow += m_V[j];
    auto keep = [&](auto &v, std::size_t extra) {
        v.erase(v.begin() + std::ptrdiff_t(last + extra), v.end());
        v.erase(v.begin(), v.begin() + std::ptrdiff_t(first));
    };
    keep(m_X, 1), keep(m_V, 0), keep(m_u, 0), keep(m_id, 0);
}

void ConservativeSolver::check(const std::vector<Real> &X, const std::vector<Real> &u) const {
    for (std::size_t j = 0; j < u.size(); ++j) {
        if (!std::isfinite(u[j]) || !std::isfinite(X[j]))
            throw RunError(fmt::format("shallow water: particle {} has a non-finite state at "
                                       "t = {} (try a smaller time.cfl)",
                                       m_id[j], m_t));
        if (!(X[j + 1] > X[j]))
            throw RunError(fmt::format("shallow water: the segment of particle {} closed at "
                                       "t = {} (try a smaller time.cfl)",
                                       m_id[j], m_t));
    }
}

std::vector<Real> ConservativeSolver::centres() const {
    const Real L = m_opt.hi - m_opt.lo;
    std::vector<Real> c(m_V.size());
    for (std::size_t j = 0; j < c.size(); ++j) {
        c[j] = 0.5 * (m_X[j] + m_X[j + 1]);
        if (m_left == End::periodic)
            c[j] = m_opt.lo + (c[j] - m_opt.lo) - L * std::floor((c[j] - m_opt.lo) / L);
    }
    return c;
}

std::vector<Real> ConservativeSolver::lengths() const {
    std::vector<Real> d(m_V.size());
    for (std::size_t j = 0; j < d.size(); ++j) d[j] = m_X[j + 1] - m_X[j];
    return d;
}

std::vector<Real> ConservativeSolver::depths() const {
    std::vector<Real> h(m_V.size());
    for (std::size_t j = 0; j < h.size(); ++j) h[j] = m_V[j] / (m_X[j + 1] - m_X[j]);
    return h;
}

Totals ConservativeSolver::totals() const {
    Totals t;
    const Real g = m_opt.gravity;
    const auto h = depths();
    const auto c = centres();
    for (std::size_t j = 0; j < m_V.size(); ++j) {
        t.mass += m_V[j];
        t.momentum += m_V[j] * m_u[j];
        t.energy += m_V[j] * (0.5 * m_u[j] * m_u[j] + 0.5 * g * h[j] + g * bed(c[j]));
    }
    return t;
}

Real ConservativeSolver::depth_integral() const {
    Real s = 0;
    for (std::size_t j = 0; j < m_V.size(); ++j)
        s += m_V[j] / (m_X[j + 1] - m_X[j]) * (m_X[j + 1] - m_X[j]);
    return s;
}

ConservativeParticles conservative_particles(Real a, Real b, std::size_t n,
                                             const std::function<Real(Real)> &depth,
                                             const std::function<Real(Real)> &velocity) {
    if (n < 2 || !(b > a)) throw InputError("shallow water: need n >= 2 particles on [a, b]");
    ConservativeParticles p;
    const Real dx = (b - a) / Real(n);
    p.X.push_back(a);
    for (std::size_t i = 0; i < n; ++i) {
        const Real xl = a + Real(i) * dx, xr = i + 1 == n ? b : a + Real(i + 1) * dx;
        const Real c = 0.5 * (xl + xr);
        p.X.push_back(xr);
        p.V.push_back(depth(c) * (xr - xl));
        p.u.push_back(velocity ? velocity(c) : 0);
    }
    return p;
}

} // namespace particula::shallow_water
