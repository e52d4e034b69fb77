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

// The slope limiters without branches (selects the compiler turns into vector blends), so that
// the reconstruction loop vectorises.
template <Limiter L>
Real limited(Real a, Real b) {
    if constexpr (L == Limiter::minmod) {
        return a * b > 0 ? std::copysign(std::min(std::abs(a), std::abs(b)), a) : Real(0);
    } else if constexpr (L == Limiter::mc) {
        const Real m = std::min(std::min(2 * std::abs(a), 2 * std::abs(b)), 0.5 * std::abs(a + b));
        return a * b > 0 ? std::copysign(m, a) : Real(0);
    } else if constexpr (L == Limiter::van_leer) {
        return a * b > 0 ? 2 * a * b / (a + b) : Real(0);
    } else {
        return 0;
    }
}

/// The face states of n particles: surface E, velocity U and centre C at j + 1 (a ghost at each
/// end), depth h, interfaces x, bed bx at the interfaces; limited in the characteristic
/// variables dw = du +- (g/c) d(eta) of the particle (the linearised Riemann invariants), which
/// keeps a bore free of overshoots.  Restrict pointers: the loop vectorises.
template <Limiter L>
void faces(std::size_t n, Real g, const Real *__restrict E, const Real *__restrict U,
           const Real *__restrict C, const Real *__restrict h, const Real *__restrict x,
           const Real *__restrict bx, Real *__restrict hm, Real *__restrict hp, Real *__restrict um,
           Real *__restrict up) {
    const Real tiny = std::numeric_limits<Real>::min();
    for (std::size_t j = 0; j < n; ++j) {
        const Real len = x[j + 1] - x[j], e = E[j + 1], u = U[j + 1];
        Real se = 0, su = 0;
        if constexpr (L != Limiter::none) {
            const Real k = std::sqrt(g / std::max(h[j], tiny)); // g / c
            const Real dl = C[j + 1] - C[j], dr = C[j + 2] - C[j + 1];
            const Real del = (e - E[j]) / dl, der = (E[j + 2] - e) / dr;
            const Real dul = (u - U[j]) / dl, dur = (U[j + 2] - u) / dr;
            const Real wp = limited<L>(dul + k * del, dur + k * der);
            const Real wm = limited<L>(dul - k * del, dur - k * der);
            su = 0.5 * (wp + wm);
            se = 0.5 * (wp - wm) / k;
        }
        // Face depths: the reconstructed surface less the bed there, never negative.
        hm[j] = std::max(e - 0.5 * se * len - bx[j], Real(0));
        hp[j] = std::max(e + 0.5 * se * len - bx[j + 1], Real(0));
        um[j] = u - 0.5 * su * len, up[j] = u + 0.5 * su * len;
    }
}

/// Velocity u* and pressure p* = g h*^2/2 at an interface between the states (hl, ul) and
/// (hr, ur): the Lagrangian acoustic solution, corrected once with the bore impedance
/// sqrt(g h_K h* (h_K + h*)/2) on each side that it compresses (h* > h_K).  Both passes are
/// computed and the result selected, without branches, so that the loop over the interfaces
/// vectorises; where no side is compressed the second pass repeats the first exactly.
[[gnu::always_inline]] inline void riemann(Real g, Real hl, Real ul, Real hr, Real ur, Real &us,
                                           Real &ps) {
    const Real pl = 0.5 * g * hl * hl, pr = 0.5 * g * hr * hr;
    const Real al = hl * std::sqrt(g * hl), ar = hr * std::sqrt(g * hr);
    const Real p1 = (ar * pl + al * pr + al * ar * (ul - ur)) * (1 / (al + ar));
    const Real hs = std::sqrt(2 * std::max(p1, Real(0)) / g);
    const Real cl = p1 > pl ? std::sqrt(0.5 * g * hl * hs * (hl + hs)) : al;
    const Real cr = p1 > pr ? std::sqrt(0.5 * g * hr * hs * (hr + hs)) : ar;
    const Real inv = 1 / (cl + cr);
    const Real p2 = (cr * pl + cl * pr + cl * cr * (ul - ur)) * inv;
    const bool wet = al + ar > 0;
    us = wet ? (cl * ul + cr * ur + pl - pr) * inv : 0.5 * (ul + ur);
    ps = wet ? std::max(p2, Real(0)) : Real(0);
}

std::pair<Real, Real> riemann(Real g, Real hl, Real ul, Real hr, Real ur) {
    Real us = 0, ps = 0;
    riemann(g, hl, ul, hr, ur, us, ps);
    return {us, ps};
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
    m_bx.resize(n + 1), m_bc.resize(n), m_h.resize(n), m_hm.resize(n), m_hp.resize(n);
    m_um.resize(n), m_up.resize(n);
    // Surface, velocity and centre of every particle at j + 1, with a ghost at each end: the
    // periodic image, the wall's mirror, or (a free or open end) a copy that the one-sided
    // slopes below replace.
    m_E.resize(n + 2), m_U.resize(n + 2), m_C.resize(n + 2);
    if (m_bed) {
        auto wrapped = [&](Real x) {
            return periodic ? m_opt.lo + (x - m_opt.lo) - L * std::floor((x - m_opt.lo) / L) : x;
        };
        for (std::size_t k = 0; k <= n; ++k) m_bx[k] = m_bed(wrapped(X[k]));
        for (std::size_t j = 0; j < n; ++j) m_bc[j] = m_bed(wrapped(0.5 * (X[j] + X[j + 1])));
    } else {
        std::fill(m_bx.begin(), m_bx.end(), Real(0));
        std::fill(m_bc.begin(), m_bc.end(), Real(0));
    }
    for (std::size_t j = 0; j < n; ++j) {
        m_h[j] = m_V[j] / (X[j + 1] - X[j]);
        m_E[j + 1] = m_h[j] + m_bc[j], m_U[j + 1] = u[j], m_C[j + 1] = 0.5 * (X[j] + X[j + 1]);
    }
    if (periodic) {
        m_E[0] = m_E[n], m_U[0] = u[n - 1], m_C[0] = m_C[n] - L;
        m_E[n + 1] = m_E[1], m_U[n + 1] = u[0], m_C[n + 1] = m_C[1] + L;
    } else {
        const bool wl = m_left == End::wall, wr = m_right == End::wall;
        m_E[0] = m_E[1], m_U[0] = wl ? -u[0] : u[0], m_C[0] = 2 * X[0] - m_C[1];
        m_E[n + 1] = m_E[n], m_U[n + 1] = wr ? -u[n - 1] : u[n - 1];
        m_C[n + 1] = 2 * X[n] - m_C[n];
    }
    auto run = [&](auto kernel) {
        kernel(n, m_opt.gravity, m_E.data(), m_U.data(), m_C.data(), m_h.data(), X.data(),
               m_bx.data(), m_hm.data(), m_hp.data(), m_um.data(), m_up.data());
    };
    switch (m_opt.limiter) {
    case Limiter::none:
        run(faces<Limiter::none>);
        return;
    case Limiter::minmod:
        run(faces<Limiter::minmod>);
        break;
    case Limiter::mc:
        run(faces<Limiter::mc>);
        break;
    case Limiter::van_leer:
        run(faces<Limiter::van_leer>);
        break;
    }
    // The particle at a free or open end: the one-sided slopes (at a front, the velocity
    // extrapolated to the tip, where the depth vanishes).
    auto one_sided = [&](std::size_t j, std::size_t i) {
        const Real len = X[j + 1] - X[j], dc = m_C[i + 1] - m_C[j + 1];
        const Real se = (m_E[i + 1] - m_E[j + 1]) / dc, su = (u[i] - u[j]) / dc;
        set_faces(j, len, m_E[j + 1], u[j], se, su);
    };
    if (m_left == End::free || m_left == End::open) one_sided(0, 1);
    if (m_right == End::free || m_right == End::open) one_sided(n - 1, n - 2);
}

void ConservativeSolver::set_faces(std::size_t j, Real len, Real e, Real u, Real se, Real su) {
    m_hm[j] = std::max(e - 0.5 * se * len - m_bx[j], Real(0));
    m_hp[j] = std::max(e + 0.5 * se * len - m_bx[j + 1], Real(0));
    m_um[j] = u - 0.5 * su * len, m_up[j] = u + 0.5 * su * len;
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
    {
        const Real *hp = m_hp.data(), *up = m_up.data(), *hm = m_hm.data(), *um = m_um.data();
        Real *dX = out.dX.data(), *pk = p.data();
        for (std::size_t k = 1; k < n; ++k)
            riemann(g, hp[k - 1], up[k - 1], hm[k], um[k], dX[k], pk[k]);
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
    if (m_bed) {
        for (std::size_t j = 0; j < n; ++j) {
            const Real bedf = 0.5 * g * (m_hm[j] + m_hp[j]) * (m_bx[j] - m_bx[j + 1]);
            out.du[j] = (p[j] - p[j + 1] + bedf) / m_V[j];
            out.bed_force += bedf;
        }
    } else {
        for (std::size_t j = 0; j < n; ++j) out.du[j] = (p[j] - p[j + 1]) / m_V[j];
    }
    const Real inf = std::numeric_limits<Real>::infinity();
    Real dt = inf;
    if (with_dt) {
        // A wave crosses the segment at c relative to the water, and the segment must not close.
        // Each particle's step first (a loop that vectorises), then their minimum.
        m_dt.resize(n);
        const Real *x = X.data(), *h = m_h.data(), *hm = m_hm.data(), *hp = m_hp.data();
        const Real *dX = out.dX.data(), cfl = m_opt.cfl;
        Real *cand = m_dt.data();
        for (std::size_t j = 0; j < n; ++j) {
            const Real c = std::sqrt(g * std::max(std::max(h[j], hm[j]), hp[j]));
            const Real speed = c + std::max(Real(0), dX[j] - dX[j + 1]);
            cand[j] = speed > 0 ? cfl * (x[j + 1] - x[j]) / speed : inf;
        }
        for (std::size_t j = 0; j < n; ++j) dt = std::min(dt, cand[j]);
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
    // One pass without branches (it vectorises); the particle is looked for only when it fails.
    const Real big = std::numeric_limits<Real>::max();
    int ok = 1;
    for (std::size_t j = 0; j < u.size(); ++j)
        ok &= int(std::abs(u[j]) <= big) & int(std::abs(X[j]) <= big) & int(X[j + 1] > X[j]);
    if (ok) return;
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
