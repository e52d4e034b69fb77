#include "particula/methods/shallow_water/solver.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <omp.h>

#include "particula/core/error.hpp"
#include "particula/core/particle_check.hpp"
#include "particula/core/threads.hpp"
#include "particula/mls/neighbours.hpp"

namespace particula::shallow_water {

Solver::Solver(Options options, std::vector<Real> x, std::vector<Real> h, std::vector<Real> u,
               std::vector<Real> m, std::function<Real(Real)> bathymetry)
    : m_opt(options), m_x(std::move(x)), m_h(std::move(h)), m_u(std::move(u)), m_m(std::move(m)),
      m_bed(std::move(bathymetry)), m_rk(options.scheme) {
    m_work.push_back(Workspace{mls::Fitter<1>(m_opt.fit), {}, {}});
    const std::size_t n = m_x.size();
    if (m_h.size() != n || m_u.size() != n || m_m.size() != n)
        throw InputError("shallow water: x, h, u and m must have the same length");
    if (!(m_opt.hi > m_opt.lo)) throw InputError("shallow water: domain needs hi > lo");
    if (!(m_opt.gravity > 0)) throw InputError("shallow water: gravity must be positive");
    if (m_opt.stencil_count < m_work.front().fitter.min_neighbours() + 1)
        throw InputError(fmt::format("shallow water: an order {} fit needs at least {} "
                                     "neighbours per stencil, got {}",
                                     m_opt.fit.order, m_work.front().fitter.min_neighbours() + 1,
                                     m_opt.stencil_count));
    if (n < m_opt.stencil_count)
        throw InputError(fmt::format("shallow water: {} particles are fewer than the {} of one "
                                     "stencil",
                                     n, m_opt.stencil_count));
    if (!(m_opt.radius_factor > 1))
        throw InputError("shallow water: the radius factor must exceed 1");
    if (m_opt.neighbours == NeighbourMode::radius && !(m_opt.radius > 0))
        throw InputError("shallow water: radius neighbours need a positive radius");
    for (std::size_t i = 0; i < n; ++i) {
        if (!(m_h[i] >= 0) || !(m_m[i] > 0) || !std::isfinite(m_u[i]) || !std::isfinite(m_x[i]))
            throw InputError(fmt::format("shallow water: particle {} at x = {} has depth {}, "
                                         "mass {}, velocity {}: need depth >= 0, mass > 0",
                                         i + 1, m_x[i], m_h[i], m_m[i], m_u[i]));
        if (m_opt.boundary != Boundary::periodic && (m_x[i] < m_opt.lo || m_x[i] > m_opt.hi))
            throw InputError(fmt::format("shallow water: particle at x = {} lies outside the "
                                         "domain [{}, {}]",
                                         m_x[i], m_opt.lo, m_opt.hi));
    }
    m_id.resize(n);
    std::iota(m_id.begin(), m_id.end(), ParticleId(1));
    m_next_id = ParticleId(n + 1);
    apply_boundaries();
    sort_particles();
    // One evaluation up front: a degenerate neighbourhood in the initial data is reported
    // before the run starts.
    m_y.resize(3 * n);
    std::copy(m_x.begin(), m_x.end(), m_y.begin());
    std::copy(m_h.begin(), m_h.end(), m_y.begin() + std::ptrdiff_t(n));
    std::copy(m_u.begin(), m_u.end(), m_y.begin() + std::ptrdiff_t(2 * n));
    std::vector<Real> dydt(3 * n);
    rhs(m_y, dydt);
}

void Solver::build_extended(const std::vector<Real> &y) {
    const std::size_t n = y.size() / 3;
    const Real lo = m_opt.lo, hi = m_opt.hi, L = hi - lo;
    const bool periodic = m_opt.boundary == Boundary::periodic;
    auto wrap = [&](Real v) {
        if (!periodic) return v;
        Real s = v - lo;
        s -= L * std::floor(s / L);
        if (s >= L) s -= L;
        return lo + s;
    };
    m_order.resize(n);
    std::iota(m_order.begin(), m_order.end(), std::size_t(0));
    std::vector<Real> &xw = m_xw;
    xw.resize(n);
    for (std::size_t i = 0; i < n; ++i) xw[i] = wrap(y[i]);
    auto by_x = [&](std::size_t a, std::size_t b) { return xw[a] < xw[b]; };
    if (!std::is_sorted(m_order.begin(), m_order.end(), by_x))
        std::stable_sort(m_order.begin(), m_order.end(), by_x);

    // Number of ghosts per side: enough to complete any stencil near the boundary.
    std::size_t g = std::min(n, m_opt.stencil_count);
    if (m_opt.neighbours == NeighbourMode::radius) {
        std::size_t a = 1, b = 1;
        while (a < n && xw[m_order[a]] - xw[m_order[0]] <= m_opt.radius) ++a;
        while (b < n && xw[m_order[n - 1]] - xw[m_order[n - 1 - b]] <= m_opt.radius) ++b;
        g = std::min(n, std::max({g, a + 1, b + 1}));
    }
    std::size_t gl = 0, gr = 0;
    if (periodic) gl = gr = g;
    if (m_opt.boundary == Boundary::wall) {
        // A wall takes part only when the fluid touches it: closer than one stencil span.
        const Real span_l = xw[m_order[g - 1]] - xw[m_order[0]];
        const Real span_r = xw[m_order[n - 1]] - xw[m_order[n - g]];
        if (xw[m_order[0]] - lo <= span_l) gl = g;
        if (hi - xw[m_order[n - 1]] <= span_r) gr = g;
    }
    // A free end (an open boundary, a wall the fluid does not touch, a wet/dry front) gets one
    // dry ghost at the outer edge of the end particle, x_end +- (m/h)/2, with h = 0: the surface
    // fit then sees the drop to the bed (zero pressure at the front).  It enters the surface
    // fit only; u is fitted one-sided over the particles.
    const std::size_t dl = (!periodic && gl == 0) ? 1 : 0, dr = (!periodic && gr == 0) ? 1 : 0;
    const std::size_t ne = dl + gl + n + gr + dr;
    m_ex.resize(ne);
    m_eh.resize(ne);
    m_eu.resize(ne);
    m_eeta.resize(ne);
    m_esrc.resize(ne);
    m_edry.assign(ne, 0);
    m_epos.resize(n);
    std::vector<Real> sign(ne, 1);
    const std::size_t base = dl + gl;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = m_order[k], p = base + k;
        m_ex[p] = xw[i];
        m_esrc[p] = i;
        m_epos[i] = p;
    }
    for (std::size_t k = 0; k < gl; ++k) {
        const std::size_t p = dl + k;
        if (periodic) {
            const std::size_t i = m_order[n - gl + k];
            m_ex[p] = xw[i] - L;
            m_esrc[p] = i;
        } else {
            const std::size_t i = m_order[gl - 1 - k];
            m_ex[p] = 2 * lo - xw[i];
            m_esrc[p] = i;
            sign[p] = -1;
        }
    }
    for (std::size_t k = 0; k < gr; ++k) {
        const std::size_t p = base + n + k;
        if (periodic) {
            const std::size_t i = m_order[k];
            m_ex[p] = xw[i] + L;
            m_esrc[p] = i;
        } else {
            const std::size_t i = m_order[n - 1 - k];
            m_ex[p] = 2 * hi - xw[i];
            m_esrc[p] = i;
            sign[p] = -1;
        }
    }
    auto half_length = [&](std::size_t end, std::size_t inner) {
        const Real h = y[n + end];
        const Real gap = std::abs(xw[inner] - xw[end]);
        return h > 0 ? std::min(0.5 * m_m[end] / h, 4 * gap) : 0.5 * gap;
    };
    if (dl) {
        const std::size_t i = m_order[0];
        m_ex[0] = xw[i] - half_length(i, m_order[1]);
        m_esrc[0] = i;
        m_edry[0] = 1;
    }
    if (dr) {
        const std::size_t i = m_order[n - 1];
        m_ex[ne - 1] = xw[i] + half_length(i, m_order[n - 2]);
        m_esrc[ne - 1] = i;
        m_edry[ne - 1] = 1;
    }
    for (std::size_t p = 0; p < ne; ++p) {
        const std::size_t i = m_esrc[p];
        if (m_edry[p]) {
            m_eh[p] = 0;
            m_eu[p] = y[2 * n + i];
            m_eeta[p] = bed(m_ex[p]);
            continue;
        }
        m_eh[p] = y[n + i];
        m_eu[p] = sign[p] * y[2 * n + i];
        // Ghosts carry the surface of their source: a mirror or an image of the same fluid.
        m_eeta[p] = y[n + i] + bed(xw[i]);
    }
}

void Solver::rhs(const std::vector<Real> &y, std::vector<Real> &dydt) {
    const std::size_t n = y.size() / 3;
    const Real g = m_opt.gravity;
    build_extended(y);
    dydt.resize(3 * n);
    m_ux.resize(n);
    m_etax.resize(n);
    const std::size_t ne = m_ex.size();
    // The fits are independent: threads share the particles, each with its own work arrays, and
    // every particle's result is the same whatever the thread count. A thread per
    // parallel_threshold fits (a millisecond or two of work) at most.
    const int threads = loop_threads(n, parallel_threshold);
    while (m_work.size() < std::size_t(threads))
        m_work.push_back(Workspace{mls::Fitter<1>(m_opt.fit), {}, {}});
    std::exception_ptr error;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t ii = 0; ii < std::ptrdiff_t(n); ++ii) {
        const auto i = std::size_t(ii);
        Workspace &ws = m_work[std::size_t(omp_get_thread_num())];
        try {
            const std::size_t p = m_epos[i];
            const mls::Window w =
                m_opt.neighbours == NeighbourMode::nearest
                    ? mls::nearest_window(m_ex, p, m_opt.stencil_count)
                    : mls::radius_window(m_ex, p, m_opt.radius, m_opt.stencil_count);
            fit_window(ws, w, p, i, y);
            const auto wg = ws.stencil.gradient(0);
            Real ux = 0, etax = 0;
            for (std::size_t k = 0; k < w.size(); ++k) {
                ux += wg[k] * m_eu[w.first + k];
                etax += wg[k] * m_eeta[w.first + k];
            }
            const bool dry_first = m_edry[w.first] != 0, dry_last = m_edry[w.last - 1] != 0;
            if (dry_first || dry_last) {
                // The velocity of the fluid ends at the front: fit it over the particles only.
                const mls::Window wu{w.first + (dry_first ? 1 : 0), w.last - (dry_last ? 1 : 0)};
                fit_window(ws, wu, p, i, y);
                const auto wu_g = ws.stencil.gradient(0);
                ux = 0;
                for (std::size_t k = 0; k < wu.size(); ++k) ux += wu_g[k] * m_eu[wu.first + k];
            }
            m_ux[i] = ux;
            m_etax[i] = etax;
            dydt[i] = y[2 * n + i];
            dydt[n + i] = -y[n + i] * ux;
            dydt[2 * n + i] = -g * etax;
        } catch (...) {
#pragma omp critical(shallow_water_rhs_error)
            if (!error) error = std::current_exception();
        }
    }
    if (error) std::rethrow_exception(error);
    if (m_opt.riemann_dissipation > 0) riemann_dissipation(y, dydt);
    if (!m_opt.viscosity) return;

    // Von Neumann-Richtmyer viscous pressure between neighbouring particles that approach
    // each other (du = u_right - u_left < 0):  Q = h_bar (C_q du^2 + C_l c_bar |du|),
    // u_left' -= Q / m_left, u_right' += Q / m_right.  Pairwise, so momentum is exact, and the
    // work Q du <= 0 only removes energy.  It acts on differences of neighbours, which an MLS
    // derivative does not see (a centred fit is blind to the odd-even mode).
    for (std::size_t p = 0; p + 1 < ne; ++p) {
        const Real du = m_eu[p + 1] - m_eu[p];
        if (!(du < 0)) continue;
        if (m_edry[p] || m_edry[p + 1]) continue;
        const std::size_t a = m_esrc[p], b = m_esrc[p + 1];
        const bool a_real = m_epos[a] == p, b_real = m_epos[b] == p + 1;
        if (!a_real && !b_real) continue;
        const Real hbar = 0.5 * (std::max(m_eh[p], Real(0)) + std::max(m_eh[p + 1], Real(0)));
        const Real cbar = std::sqrt(g * hbar);
        const Real Q =
            hbar * (m_opt.viscosity_quadratic * du * du - m_opt.viscosity_linear * cbar * du);
        if (a_real) dydt[2 * n + a] -= Q / m_m[a];
        if (b_real) dydt[2 * n + b] += Q / m_m[b];
    }
}

namespace {
Real minmod(Real a, Real b) { return a * b <= 0 ? 0 : (std::abs(a) < std::abs(b) ? a : b); }
/// The TVD bound of the Riemann dissipation acts where neighbours' velocities differ by more
/// than this times c: at a bore at every resolution, in smooth flow not once the particles
/// resolve it (the simple wave from N = 100 on: bitwise the same as without the bound).
constexpr Real tvd_switch = 0.02;
} // namespace

void Solver::riemann_dissipation(const std::vector<Real> &y, std::vector<Real> &dydt) const {
    // Between neighbours a, b the acoustic Riemann solver (impedance h c) adds to the mean
    // pressure p_d = -(h c / 2) [u] and to the mean interface velocity u_d = -(g / 2c) [eta],
    // [.] the jump at the midpoint left by the linear reconstructions of each side with its MLS
    // slope, limited by the neighbour difference (minmod).  In smooth flow the jumps are of the
    // order of s^2 times the curvature; at a bore they are the jump itself.  p_d pushes the pair
    // apart (momentum exact); u_d moves the face between them, which changes the lengths D and
    // so the depth labels, h' = -(h / D) (u_d,right - u_d,left).  A lake at rest has no jumps.
    const std::size_t n = y.size() / 3, ne = m_ex.size();
    const Real g = m_opt.gravity, kappa = m_opt.riemann_dissipation;
    const bool periodic = m_opt.boundary == Boundary::periodic;
    auto slope = [&](std::size_t p, bool of_u) {
        const std::size_t i = m_esrc[p];
        const bool mirror = !periodic && m_epos[i] != p;
        return of_u ? m_ux[i] : (mirror ? -m_etax[i] : m_etax[i]);
    };
    // The rise of particle p's reconstruction over the gap s to its neighbour: its MLS slope
    // times s, limited by the difference d to that neighbour; at a sharp jump (`tvd`) the
    // velocity's also by twice the difference to the particle q on its other side (van Leer's
    // MC bound): behind a bore, where that side is flat, the velocity jump is left whole.
    auto rise = [&](std::size_t p, std::size_t q, Real s, Real d, bool of_u, bool tvd) {
        const Real r = minmod(slope(p, of_u) * s, d);
        if (!tvd || q >= ne || m_edry[q]) return r;
        return minmod(r, 2 * (m_eu[p] - m_eu[q]) * s / std::abs(m_ex[p] - m_ex[q]));
    };
    auto length = [&](std::size_t p) {
        if (p > 0 && p + 1 < ne && !m_edry[p - 1] && !m_edry[p + 1])
            return 0.5 * (m_ex[p + 1] - m_ex[p - 1]);
        const std::size_t i = m_esrc[p];
        return y[n + i] > 0 ? m_m[i] / y[n + i] : std::numeric_limits<Real>::infinity();
    };
    for (std::size_t p = 0; p + 1 < ne; ++p) {
        if (m_edry[p] || m_edry[p + 1]) continue;
        const std::size_t a = m_esrc[p], b = m_esrc[p + 1];
        const bool a_real = m_epos[a] == p, b_real = m_epos[b] == p + 1;
        if (!a_real && !b_real) continue;
        const Real hbar = 0.5 * (std::max(m_eh[p], Real(0)) + std::max(m_eh[p + 1], Real(0)));
        if (!(hbar > 0)) continue;
        const Real cbar = std::sqrt(g * hbar), s = m_ex[p + 1] - m_ex[p];
        const Real du = m_eu[p + 1] - m_eu[p], deta = m_eeta[p + 1] - m_eeta[p];
        // A sharp jump: the pair's velocities differ by more than tvd_switch c (in smooth flow du
        // is of order s u_x and falls below it as the particles refine; at a bore it does not).
        const bool tvd = m_opt.riemann_tvd && std::abs(du) > tvd_switch * cbar;
        const Real ju =
            du - 0.5 * (rise(p, p - 1, s, du, true, tvd) + rise(p + 1, p + 2, s, du, true, tvd));
        const Real jeta = deta - 0.5 * (rise(p, p - 1, s, deta, false, false) +
                                        rise(p + 1, p + 2, s, deta, false, false));
        const Real pd = -kappa * 0.5 * hbar * cbar * ju;
        const Real ud = -kappa * 0.5 * g / cbar * jeta;
        if (a_real) {
            dydt[2 * n + a] -= pd / m_m[a];
            dydt[n + a] -= y[n + a] / length(p) * ud;
        }
        if (b_real) {
            dydt[2 * n + b] += pd / m_m[b];
            dydt[n + b] += y[n + b] / length(p + 1) * ud;
        }
    }
}

void Solver::fit_window(Workspace &ws, const mls::Window &w, std::size_t p, std::size_t i,
                        const std::vector<Real> &y) const {
    ws.off.resize(w.size());
    Real dmax = 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
        ws.off[k][0] = m_ex[w.first + k] - m_ex[p];
        dmax = std::max(dmax, std::abs(ws.off[k][0]));
    }
    try {
        ws.fitter.fit(ws.off, m_opt.radius_factor * dmax, ws.stencil);
    } catch (const mls::DegenerateNeighbourhood &e) {
        throw RunError(fmt::format("shallow water: particle {} at x = {} (t = {}): {}",
                                   m_id.size() * 3 == y.size() ? m_id[i] : i + 1, y[i], m_t,
                                   e.what()));
    }
}

Real Solver::stable_dt() const {
    if (m_opt.dt > 0) return m_opt.dt;
    const std::size_t n = m_x.size();
    const Real L = m_opt.hi - m_opt.lo;
    const bool periodic = m_opt.boundary == Boundary::periodic;
    Real dt = std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        Real s = std::numeric_limits<Real>::infinity();
        if (i > 0) s = std::min(s, m_x[i] - m_x[i - 1]);
        if (i + 1 < n) s = std::min(s, m_x[i + 1] - m_x[i]);
        if (periodic && (i == 0 || i + 1 == n)) s = std::min(s, m_x[0] + L - m_x[n - 1]);
        s = std::max(s, Real(0));
        const Real c = std::sqrt(m_opt.gravity * m_h[i]);
        Real speed = c + std::abs(m_u[i]);
        if (m_opt.viscosity) {
            // The viscous pressure acts like a diffusion with nu ~ (C_l c + C_q |du|) s.
            Real du = 0;
            if (i > 0) du = std::max(du, m_u[i - 1] - m_u[i]);
            if (i + 1 < n) du = std::max(du, m_u[i] - m_u[i + 1]);
            speed += 2 * (m_opt.viscosity_linear * c + m_opt.viscosity_quadratic * du);
        }
        if (speed > 0) dt = std::min(dt, m_opt.cfl * s / speed);
    }
    if (!(dt > 0))
        throw RunError(fmt::format("shallow water: time step collapsed to {} at t = {} (two "
                                   "particles at the same position?)",
                                   dt, m_t));
    return dt;
}

Real Solver::step(Real t_stop) {
    Real dt = stable_dt();
    const bool last = m_t + dt >= t_stop;
    if (last) dt = t_stop - m_t;
    advance(dt);
    if (last) m_t = t_stop;
    return dt;
}

Real Solver::advance(Real dt) {
    const std::size_t n = m_x.size();
    m_y.resize(3 * n);
    std::copy(m_x.begin(), m_x.end(), m_y.begin());
    std::copy(m_h.begin(), m_h.end(), m_y.begin() + std::ptrdiff_t(n));
    std::copy(m_u.begin(), m_u.end(), m_y.begin() + std::ptrdiff_t(2 * n));
    m_rk.step([this](Real, const std::vector<Real> &y, std::vector<Real> &f) { rhs(y, f); }, m_t,
              m_y, dt);
    std::copy(m_y.begin(), m_y.begin() + std::ptrdiff_t(n), m_x.begin());
    std::copy(m_y.begin() + std::ptrdiff_t(n), m_y.begin() + std::ptrdiff_t(2 * n), m_h.begin());
    std::copy(m_y.begin() + std::ptrdiff_t(2 * n), m_y.end(), m_u.begin());
    m_t += dt;
    ++m_steps;
    // The ODE keeps h > 0 (h' = -h u_x); a large step at a front may not.
    for (auto &v : m_h) v = std::max(v, Real(0));
    check_finite();
    apply_boundaries();
    check_particles(
        "shallow water", m_x.size(), m_steps, m_t,
        [this](std::size_t i) -> std::optional<ParticleFault> {
            const ParticleId id = m_id.empty() ? ParticleId(i + 1) : m_id[i];
            if (m_opt.boundary == Boundary::wall && !between_walls(m_x[i], m_opt.lo, m_opt.hi))
                return ParticleFault{id, {m_x[i]}, "", m_x[i], walls_rule(0, m_opt.lo, m_opt.hi)};
            if (!(m_h[i] >= 0)) return ParticleFault{id, {m_x[i]}, "depth", m_h[i], "must be >= 0"};
            return std::nullopt;
        });
    sort_particles();
    if (m_opt.min_gap > 0) merge_close();
    if (m_opt.max_gap > 0) insert_into_gaps();
    return dt;
}

void Solver::check_finite() const {
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        const char *field = !std::isfinite(m_x[i])   ? "position"
                            : !std::isfinite(m_h[i]) ? "depth"
                            : !std::isfinite(m_u[i]) ? "velocity"
                                                     : nullptr;
        if (field)
            throw RunError(fmt::format("shallow water: particle {} has a non-finite {} at t = {} "
                                       "(try a smaller time.cfl or viscosity)",
                                       m_id[i], field, m_t));
    }
}

void Solver::apply_boundaries() {
    const Real lo = m_opt.lo, hi = m_opt.hi, L = hi - lo;
    switch (m_opt.boundary) {
    case Boundary::periodic:
        for (auto &v : m_x) {
            Real s = v - lo;
            s -= L * std::floor(s / L);
            if (s >= L) s -= L;
            v = lo + s;
        }
        return;
    case Boundary::wall:
        for (std::size_t i = 0; i < m_x.size(); ++i) {
            if (m_x[i] < lo) m_x[i] = 2 * lo - m_x[i], m_u[i] = -m_u[i];
            if (m_x[i] > hi) m_x[i] = 2 * hi - m_x[i], m_u[i] = -m_u[i];
        }
        return;
    case Boundary::open: {
        std::size_t k = 0;
        for (std::size_t i = 0; i < m_x.size(); ++i) {
            if (m_x[i] < lo || m_x[i] > hi) {
                m_outflow += m_m[i];
                continue;
            }
            m_x[k] = m_x[i], m_h[k] = m_h[i], m_u[k] = m_u[i], m_m[k] = m_m[i];
            if (!m_id.empty()) m_id[k] = m_id[i];
            ++k;
        }
        m_x.resize(k), m_h.resize(k), m_u.resize(k), m_m.resize(k);
        if (!m_id.empty()) m_id.resize(k);
        if (k < m_opt.stencil_count)
            throw RunError(fmt::format("shallow water: only {} particles left in the domain at "
                                       "t = {}",
                                       k, m_t));
        return;
    }
    }
}

void Solver::sort_particles() {
    const std::size_t n = m_x.size();
    if (std::is_sorted(m_x.begin(), m_x.end())) return;
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), std::size_t(0));
    std::stable_sort(perm.begin(), perm.end(),
                     [&](std::size_t a, std::size_t b) { return m_x[a] < m_x[b]; });
    auto apply = [&](auto &col) {
        if (col.size() != n) return;
        auto out = col;
        for (std::size_t i = 0; i < n; ++i) out[i] = col[perm[i]];
        col.swap(out);
    };
    apply(m_x), apply(m_h), apply(m_u), apply(m_m), apply(m_id);
}

void Solver::merge_close() {
    // Merge neighbours closer than min_gap: the pair's mass and momentum go to one particle
    // at their centre of mass, whose depth keeps the pair's total length m/h.
    const std::size_t n = m_x.size();
    std::vector<Real> x, h, u, m;
    std::vector<ParticleId> id;
    x.reserve(n), h.reserve(n), u.reserve(n), m.reserve(n), id.reserve(n);
    std::size_t i = 0;
    while (i < n) {
        if (i + 1 < n && m_x[i + 1] - m_x[i] < m_opt.min_gap) {
            const Real ma = m_m[i], mb = m_m[i + 1], mt = ma + mb;
            x.push_back((ma * m_x[i] + mb * m_x[i + 1]) / mt);
            u.push_back((ma * m_u[i] + mb * m_u[i + 1]) / mt);
            h.push_back(m_h[i] > 0 && m_h[i + 1] > 0 ? mt / (ma / m_h[i] + mb / m_h[i + 1])
                                                     : (ma * m_h[i] + mb * m_h[i + 1]) / mt);
            m.push_back(mt);
            id.push_back(std::min(m_id[i], m_id[i + 1]));
            ++m_merged;
            i += 2;
        } else {
            x.push_back(m_x[i]), h.push_back(m_h[i]), u.push_back(m_u[i]), m.push_back(m_m[i]);
            id.push_back(m_id[i]);
            ++i;
        }
    }
    if (x.size() == n) return;
    if (x.size() < m_opt.stencil_count)
        throw RunError(
            fmt::format("shallow water: merging left {} particles at t = {}", x.size(), m_t));
    m_x.swap(x), m_h.swap(h), m_u.swap(u), m_m.swap(m), m_id.swap(id);
}

void Solver::insert_into_gaps() {
    // A gap wider than max_gap gets a particle at its midpoint: it takes a quarter of each
    // neighbour's mass with that mass's velocity (so mass and momentum are unchanged), and its
    // depth is the MLS value there, clipped to the neighbours' range.
    const std::size_t n = m_x.size();
    bool any = false;
    for (std::size_t i = 0; i + 1 < n && !any; ++i) any = m_x[i + 1] - m_x[i] > m_opt.max_gap;
    if (!any) return;
    std::vector<Real> x, h, u, m;
    std::vector<ParticleId> id;
    const std::vector<Real> xs = m_x;
    for (std::size_t i = 0; i < n; ++i) {
        const bool gap = i + 1 < n && m_x[i + 1] - m_x[i] > m_opt.max_gap;
        Real mi = m_m[i];
        if (i > 0 && xs[i] - xs[i - 1] > m_opt.max_gap) mi -= 0.25 * m_m[i];
        if (gap) mi -= 0.25 * m_m[i];
        x.push_back(m_x[i]), h.push_back(m_h[i]), u.push_back(m_u[i]), m.push_back(mi);
        id.push_back(m_id[i]);
        if (!gap) continue;
        const Real ma = 0.25 * m_m[i], mb = 0.25 * m_m[i + 1];
        const Real mid = 0.5 * (m_x[i] + m_x[i + 1]);
        const mls::Window w = mls::nearest_window(xs, i, m_opt.stencil_count);
        Workspace &ws = m_work.front();
        ws.off.resize(w.size());
        Real dmax = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
            ws.off[k][0] = xs[w.first + k] - mid;
            dmax = std::max(dmax, std::abs(ws.off[k][0]));
        }
        Real hn = 0.5 * (m_h[i] + m_h[i + 1]);
        try {
            ws.fitter.fit(ws.off, m_opt.radius_factor * dmax, ws.stencil);
            hn = 0;
            const auto wv = ws.stencil.value();
            for (std::size_t k = 0; k < w.size(); ++k) hn += wv[k] * m_h[w.first + k];
            hn = std::clamp(hn, std::min(m_h[i], m_h[i + 1]), std::max(m_h[i], m_h[i + 1]));
        } catch (const mls::DegenerateNeighbourhood &) {
            // keep the average of the two neighbours
        }
        x.push_back(mid);
        h.push_back(hn);
        u.push_back((ma * m_u[i] + mb * m_u[i + 1]) / (ma + mb));
        m.push_back(ma + mb);
        id.push_back(m_next_id++);
        ++m_inserted;
    }
    m_x.swap(x), m_h.swap(h), m_u.swap(u), m_m.swap(m), m_id.swap(id);
}

Totals Solver::totals() const {
    Totals t;
    const Real g = m_opt.gravity;
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        t.mass += m_m[i];
        t.momentum += m_m[i] * m_u[i];
        t.energy += m_m[i] * (0.5 * m_u[i] * m_u[i] + 0.5 * g * m_h[i] + g * bed(m_x[i]));
    }
    return t;
}

std::vector<Real> Solver::voronoi_lengths() const {
    const std::size_t n = m_x.size();
    std::vector<Real> d(n, 0);
    if (n == 0) return d;
    if (n == 1) return {m_opt.hi - m_opt.lo};
    for (std::size_t i = 1; i + 1 < n; ++i) d[i] = 0.5 * (m_x[i + 1] - m_x[i - 1]);
    const Real first = m_x[1] - m_x[0], last = m_x[n - 1] - m_x[n - 2];
    switch (m_opt.boundary) {
    case Boundary::periodic: {
        const Real wrap = m_x[0] + (m_opt.hi - m_opt.lo) - m_x[n - 1];
        d[0] = 0.5 * (first + wrap);
        d[n - 1] = 0.5 * (last + wrap);
        break;
    }
    case Boundary::wall:
    case Boundary::open: {
        // At a wall touched by the fluid the particle reaches the wall; elsewhere (an open end,
        // a front) its outer half gap mirrors the inner one.
        const Real wl = m_x[0] - m_opt.lo, wr = m_opt.hi - m_x[n - 1];
        const bool wall = m_opt.boundary == Boundary::wall;
        d[0] = 0.5 * first + (wall && wl <= first ? wl : 0.5 * first);
        d[n - 1] = 0.5 * last + (wall && wr <= last ? wr : 0.5 * last);
        break;
    }
    }
    return d;
}

InitialParticles uniform_particles(Real a, Real b, std::size_t n,
                                   const std::function<Real(Real)> &depth,
                                   const std::function<Real(Real)> &velocity) {
    if (n == 0 || !(b > a))
        throw InputError("shallow water: need n > 0 particles on [a, b], b > a");
    InitialParticles p;
    const Real dx = (b - a) / Real(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Real x = a + (Real(i) + 0.5) * dx;
        const Real h = depth(x);
        p.x.push_back(x);
        p.h.push_back(h);
        p.u.push_back(velocity ? velocity(x) : 0);
        p.m.push_back(h * dx);
    }
    return p;
}

} // namespace particula::shallow_water
