// The 2D conservative shallow-water particles: smoothing lengths, kernel-sum depths, pair forces
// with mirror particles at walls, and the leapfrog step (see conservative_2d.hpp).
#include "particula/methods/shallow_water/conservative_2d.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/core/particle_check.hpp"
#include "particula/core/threads.hpp"
#include "particula/kernels/kernels.hpp"

namespace particula::shallow_water {

namespace {

using Kernel = kernels::WendlandC2<2>;
constexpr Real support = Kernel::support;
// A thread gets at least this many particles (about a millisecond of pair work).
constexpr std::size_t parallel_threshold = 1000;

/// The matrix of a mirror particle (a correction matrix or a velocity gradient, the velocity
/// reflected with the position): its source's, R M R (the off-diagonal entries change sign
/// when exactly one axis is reflected; bits 0 and 1 of flip).
Mat2 reflected(Mat2 m, unsigned char flip) {
    if ((flip & 3) == 1 || (flip & 3) == 2) {
        m.xy = -m.xy;
        m.yx = -m.yx;
    }
    return m;
}

Real minmod_2d(Real a, Real b) {
    if (a * b <= 0) return 0;
    return std::abs(a) < std::abs(b) ? a : b;
}

/// The inverse of the symmetric moment matrix M with its eigenvalues clamped to
//// [1/correction_limit, correction_limit]: where the neighbourhood is full, M differs from the
/// identity by the error of the lattice sums (1.2 % on a square lattice at eta = 1.6) and is
/// inverted exactly; where it is one-sided (at a wet/dry front M's normal eigenvalue is about
/// 1/2) the correction stays within 10 %.
constexpr Real correction_limit = 1.1;

Mat2 clamped_inverse(const Mat2 &M) {
    const auto clamp = [](Real lambda) {
        return 1 / std::clamp(lambda, 1 / correction_limit, correction_limit);
    };
    const Real mean = 0.5 * (M.xx + M.yy), half = 0.5 * (M.xx - M.yy);
    const Real d = std::sqrt(half * half + M.xy * M.xy);
    const Real k1 = clamp(mean + d), k2 = clamp(mean - d);
    if (!(d > 1e-12 * std::abs(mean))) return {k1, 0, 0, k1};
    // P1 = (M - lambda_2 I) / (2 d) projects on the first eigenvector, P2 = I - P1.
    const Mat2 P1{(half + d) / (2 * d), M.xy / (2 * d), M.xy / (2 * d), (d - half) / (2 * d)};
    return {k2 + (k1 - k2) * P1.xx, (k1 - k2) * P1.xy, (k1 - k2) * P1.yx, k2 + (k1 - k2) * P1.yy};
}

Box<2> make_box(const Options2D &o) {
    return Box<2>(o.lo, o.hi,
                  {o.boundary[0] == Boundary::periodic, o.boundary[1] == Boundary::periodic});
}

} // namespace

ConservativeSolver2D::ConservativeSolver2D(Options2D options, std::vector<Vec2> x,
                                           const std::vector<Real> &h0, std::vector<Vec2> v,
                                           Bed bed)
    : m_opt(options), m_box(make_box(options)), m_bed(std::move(bed)), m_x(std::move(x)),
      m_v(std::move(v)) {
    const std::size_t n = m_x.size();
    if (n < 4) throw InputError("the 2D shallow-water scheme needs at least 4 wet particles");
    if (h0.size() != n || m_v.size() != n)
        throw InputError("positions, depths and velocities must have the same length");
    if (!(m_opt.spacing > 0)) throw InputError("2D shallow water: the spacing must be positive");
    for (std::size_t i = 0; i < n; ++i)
        if (!(h0[i] > 0) || !std::isfinite(h0[i]))
            throw InputError(
                fmt::format("particle {}: initial depth {} must be positive", i, h0[i]));
    m_lmax = m_opt.eta * m_opt.spacing;
    m_lcap = 4 * m_lmax;
    m_l.assign(n, m_lmax);
    m_V.assign(n, 1);
    m_id.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_id[i] = ParticleId(i + 1);
    m_b.resize(n);
    m_buffer.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_buffer[i] = inside(i) ? 0 : 1;
    wrap_and_reflect();
    smoothing_and_depth();
    // The buffers beyond open sides continue the lattice: their particles take the area of a
    // full neighbourhood (the smallest inside; the outer columns of a buffer miss neighbours).
    Real a_full = std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0; i < n; ++i)
        if (inside(i)) a_full = std::min(a_full, m_a[i]);
    for (std::size_t i = 0; i < n; ++i) m_V[i] = (inside(i) ? m_a[i] : a_full) * h0[i];
    smoothing_and_depth();
    accelerations_now();
    check();
}

void ConservativeSolver2D::add_ghosts() {
    const std::size_t n = m_x.size();
    m_ex.assign(m_x.begin(), m_x.end());
    m_ev.assign(m_v.begin(), m_v.end());
    m_src.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_src[i] = i;
    m_flip.assign(n, 0);
    const Real reach = 1.5 * support * m_lmax;
    for (std::size_t i = 0; i < n; ++i) {
        // Per axis the mirror positions within reach of a wall (none, lo side, hi side).
        std::array<std::array<Real, 3>, 2> pos{};
        std::array<int, 2> count{1, 1};
        for (int a = 0; a < 2; ++a) {
            const auto ua = std::size_t(a);
            pos[ua][0] = m_x[i][a];
            if (m_opt.boundary[ua] != Boundary::wall) continue;
            if (m_x[i][a] - m_opt.lo[a] < reach)
                pos[ua][std::size_t(count[ua]++)] = 2 * m_opt.lo[a] - m_x[i][a];
            if (m_opt.hi[a] - m_x[i][a] < reach)
                pos[ua][std::size_t(count[ua]++)] = 2 * m_opt.hi[a] - m_x[i][a];
        }
        for (int p = 0; p < count[0]; ++p)
            for (int q = 0; q < count[1]; ++q) {
                if (p == 0 && q == 0) continue;
                m_ex.push_back({pos[0][std::size_t(p)], pos[1][std::size_t(q)]});
                Vec2 w = m_v[i];
                if (p > 0) w[0] = -w[0];
                if (q > 0) w[1] = -w[1];
                m_ev.push_back(w);
                m_src.push_back(i);
                m_flip.push_back(static_cast<unsigned char>((p > 0 ? 1 : 0) | (q > 0 ? 2 : 0)));
            }
    }
}

Real ConservativeSolver2D::solve_smoothing(std::size_t i, std::vector<Real> &r2) const {
    // l^2 n(l) = sigma sum_k f(r_k / l) = eta^2: increasing in l, solved by Newton kept inside
    // a bracket (bisection when a step leaves it).
    const Real target = m_opt.eta * m_opt.eta / Kernel::sigma();
    Real l = m_l[i], lo = 0, hi = std::numeric_limits<Real>::infinity();
    Real radius = 0;
    for (int it = 0; it < 100; ++it) {
        if (support * l > radius) {
            radius = 1.3 * support * l;
            r2.clear();
            m_cells.for_each_neighbour(
                m_x[i], radius, [&](std::size_t, const Vec2 &, Real d2) { r2.push_back(d2); });
        }
        Real s = 0, ds = 0;
        for (const Real d2 : r2) {
            const Real q = std::sqrt(d2) / l;
            s += Kernel::f(q);
            ds -= q * Kernel::df(q) / l;
        }
        const Real g = s - target;
        if (g < 0)
            lo = l;
        else
            hi = l;
        const Real cap = inside(i) ? m_lcap : m_opt.eta * m_opt.spacing;
        if (l >= cap && g < 0) return cap;
        Real next = ds > 0 ? l - g / ds : 1.5 * l;
        if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 1.5 * l;
        next = std::min(next, cap);
        const bool done = std::abs(next - l) <= 1e-14 * l;
        l = next;
        if (done) return l;
    }
    throw RunError(fmt::format("2D shallow water: the smoothing length of particle {} did not "
                               "converge at t = {}",
                               m_id[i], m_t));
}

void ConservativeSolver2D::smoothing_and_depth() {
    const std::size_t n = m_x.size();
    add_ghosts();
    m_cells.build(std::span<const Vec2>(m_ex), m_box, support * m_lmax);
    m_a.resize(n);
    m_h.resize(n);
    const int threads = loop_threads(n, parallel_threshold);
    std::exception_ptr error;
#pragma omp parallel num_threads(threads)
    {
        std::vector<Real> r2;
#pragma omp for schedule(static)
        for (std::ptrdiff_t ii = 0; ii < std::ptrdiff_t(n); ++ii) {
            const auto i = std::size_t(ii);
            try {
                m_l[i] = solve_smoothing(i, r2);
            } catch (...) {
#pragma omp critical
                error = std::current_exception();
            }
            m_a[i] = m_l[i] * m_l[i] / (m_opt.eta * m_opt.eta);
        }
    }
    if (error) std::rethrow_exception(error);
    m_lmax = *std::max_element(m_l.begin(), m_l.end());
    m_L.resize(n);
    m_Dv.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t ii = 0; ii < std::ptrdiff_t(n); ++ii) depth_and_gradients(std::size_t(ii));
}

void ConservativeSolver2D::depth_and_gradients(std::size_t i) {
    // The depth h_i = sum_j V_j W_ij; the moment matrix M = -sum_j a_j d d^T F_ij (d = x_j - x_i,
    // grad_i W_ij = -F_ij d), whose inverse L corrects the kernel gradient so that
    // sum_j a_j (f_j - f_i) L grad W_ij is exact for a linear f; and that gradient of the
    // velocity, dv_a/dx_b.
    const Real l = m_l[i];
    Real h = 0;
    Mat2 M, D;
    m_cells.for_each_neighbour(m_x[i], support * l, [&](std::size_t j, const Vec2 &dx, Real d2) {
        const std::size_t s = m_src[j];
        const Real r = std::sqrt(d2);
        h += m_V[s] * Kernel::w(r, l);
        const Real F = m_a[s] * Kernel::grad_factor(r, l);
        M.xx -= F * dx[0] * dx[0];
        M.xy -= F * dx[0] * dx[1];
        M.yy -= F * dx[1] * dx[1];
        const Vec2 dv = m_ev[j] - m_v[i];
        D.xx += F * dv[0] * dx[0];
        D.xy += F * dv[0] * dx[1];
        D.yx += F * dv[1] * dx[0];
        D.yy += F * dv[1] * dx[1];
    });
    m_h[i] = h;
    M.yx = M.xy;
    const Mat2 L = m_opt.correct_gradients ? clamped_inverse(M) : Mat2{1, 0, 0, 1};
    m_L[i] = L;
    // D above is sum a (v_j - v_i) (grad_i W)^T = Dv M for a linear v: Dv = D L.
    m_Dv[i] = {D.xx * L.xx + D.xy * L.yx, D.xx * L.xy + D.xy * L.yy, D.yx * L.xx + D.yy * L.yx,
               D.yx * L.xy + D.yy * L.yy};
}

Real ConservativeSolver2D::riemann_viscosity(std::size_t i, std::size_t j, const Vec2 &dx,
                                             Real r) const {
    // The normal velocities of the two sides reconstructed linearly to the pair's midpoint, each
    // slope limited by the pair's difference (minmod), and the acoustic Riemann solver's
    // pressure on the jump left between them, C_i C_j [u] / (C_i + C_j) with C = h c; as a
    // viscosity Pi = 2 p / (h_i h_j), the form the pressure term takes for a Riemann pressure
    // (P_i/h_i^2 + P_j/h_j^2 -> 2 P*/(h_i h_j)).  Smooth flow leaves jumps of order r^2 |v''| r.
    const std::size_t s = m_src[j];
    const Vec2 e = (-1 / r) * dx;
    const Real wi = dot(m_v[i], e), wj = dot(m_ev[j], e), delta = wj - wi;
    const Mat2 Dj = reflected(m_Dv[s], m_flip[j]);
    const Real si = r * dot(e, m_Dv[i] * e), sj = r * dot(e, Dj * e);
    const Real jump = delta - 0.5 * (minmod_2d(si, delta) + minmod_2d(sj, delta));
    if (jump >= 0) return 0;
    const Real g = m_opt.gravity, hi = m_h[i], hj = m_h[s];
    const Real Ci = hi * std::sqrt(g * hi), Cj = hj * std::sqrt(g * hj);
    return -2 * Ci * Cj * jump / ((Ci + Cj) * hi * hj);
}

void ConservativeSolver2D::accelerations_now() {
    const std::size_t n = m_x.size();
    const Real g = m_opt.gravity;
    m_acc.assign(n, {0, 0});
    m_fwall.assign(n, {0, 0});
    m_fbed.assign(n, {0, 0});
    m_vsig.assign(n, 0);
    m_buffer.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_buffer[i] = inside(i) ? 0 : 1;
    const int threads = loop_threads(n, parallel_threshold);
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t ii = 0; ii < std::ptrdiff_t(n); ++ii) {
        const auto i = std::size_t(ii);
        const Real li = m_l[i], hi = m_h[i], ci = std::sqrt(g * hi), bi = m_b[i];
        const Mat2 &Li = m_L[i];
        Vec2 inner{0, 0}, wall{0, 0}, bedf{0, 0};
        Real vsig = 2 * ci;
        const bool in_buffer = !inside(i);
        m_cells.for_each_neighbour(
            m_x[i], support * m_lmax, [&](std::size_t j, const Vec2 &dx, Real d2) {
                if (j == i || d2 <= 0) return;
                const std::size_t s = m_src[j];
                const Real r = std::sqrt(d2), lj = m_l[s];
                const Vec2 G = Li * (Kernel::grad_factor(r, li) * dx) +
                               reflected(m_L[s], m_flip[j]) * (Kernel::grad_factor(r, lj) * dx);
                const Real hj = m_h[s], cj = std::sqrt(g * hj);
                const Real vdx = dot(m_v[i] - m_ev[j], dx);
                Real pair = 0.5 * g * m_V[s];
                const Real bed_pair = 0.5 * g * m_a[s] * (m_b[s] - bi);
                if (vdx < 0) {
                    if (m_opt.dissipation == Dissipation2D::riemann) {
                        pair += 0.5 * m_V[s] * riemann_viscosity(i, j, dx, r);
                    } else {
                        const Real lb = 0.5 * (li + lj);
                        const Real mu = lb * vdx / (d2 + 0.01 * lb * lb);
                        const Real cb = 0.5 * (ci + cj);
                        pair += 0.5 * m_V[s] * (-m_opt.alpha * cb * mu + m_opt.beta * mu * mu) /
                                (0.5 * (hi + hj));
                    }
                    vsig = std::max(vsig, ci + cj - 3 * vdx / r);
                } else {
                    vsig = std::max(vsig, ci + cj);
                }
                (j < n && !m_buffer[s] ? inner : wall) -= pair * G;
                bedf -= bed_pair * G;
            });
        // A buffer particle beyond an open side feels no force (its velocity is set in
        // extrapolate_buffers); it pushes on the water inside as the water beyond would.
        if (in_buffer) inner = wall = bedf = {0, 0};
        m_acc[i] = inner + wall + bedf;
        m_fwall[i] = m_V[i] * wall;
        m_fbed[i] = m_V[i] * bedf;
        m_vsig[i] = vsig;
    }
    m_wall_force = {0, 0};
    m_bed_force = {0, 0};
    for (std::size_t i = 0; i < n; ++i) {
        m_wall_force += m_fwall[i];
        m_bed_force += m_fbed[i];
    }
}

bool ConservativeSolver2D::inside(std::size_t i) const {
    for (int a = 0; a < 2; ++a)
        if (m_opt.boundary[std::size_t(a)] == Boundary::open &&
            !(m_x[i][a] >= m_opt.lo[a] && m_x[i][a] <= m_opt.hi[a]))
            return false;
    return true;
}

void ConservativeSolver2D::remove_outflow() {
    // The water that crossed an open side since the last step, out (+) or in (-): what
    // totals() counts changes by exactly that.
    for (std::size_t i = 0; i < std::min(m_buffer.size(), m_x.size()); ++i) {
        const bool in = inside(i);
        if (in == !m_buffer[i]) continue;
        const Real sign = in ? -1 : 1;
        m_outflow_volume += sign * m_V[i];
        m_outflow_momentum += (sign * m_V[i]) * m_v[i];
    }
    // Particles beyond the far edge of an open side's buffer are dropped.
    const Real w = m_opt.buffer;
    const auto outside = [this, w](std::size_t i) {
        for (int a = 0; a < 2; ++a)
            if (m_opt.boundary[std::size_t(a)] == Boundary::open &&
                !(m_x[i][a] >= m_opt.lo[a] - w && m_x[i][a] <= m_opt.hi[a] + w))
                return true;
        return false;
    };
    std::size_t k = 0;
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        if (outside(i)) continue;
        if (k != i) {
            m_x[k] = m_x[i], m_v[k] = m_v[i], m_acc[k] = m_acc[i], m_id[k] = m_id[i];
            m_buffer[k] = m_buffer[i];
            for (const auto &col : scalar_columns(*this)) (*col.second)[k] = (*col.second)[i];
        }
        ++k;
    }
    if (k == m_x.size()) return;
    m_x.resize(k), m_v.resize(k), m_acc.resize(k), m_id.resize(k), m_buffer.resize(k);
    for (const auto &col : scalar_columns(*this)) col.second->resize(k);
}

void ConservativeSolver2D::extrapolate_buffers() {
    // Zero normal gradients across an open side: a buffer particle takes the velocity and the
    // depth (its volume: depth times its area) of the water at its mirror image inside, the
    // Shepard means of the inside particles around it.
    const std::size_t n = m_x.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!m_buffer[i]) continue;
        Vec2 p = m_x[i];
        for (int a = 0; a < 2; ++a) {
            if (m_opt.boundary[std::size_t(a)] != Boundary::open) continue;
            if (p[a] < m_opt.lo[a]) p[a] = 2 * m_opt.lo[a] - p[a];
            if (p[a] > m_opt.hi[a]) p[a] = 2 * m_opt.hi[a] - p[a];
        }
        const Real l = m_l[i];
        Real w = 0, h = 0;
        Vec2 v{0, 0};
        m_cells.for_each_neighbour(p, support * l, [&](std::size_t j, const Vec2 &, Real d2) {
            const std::size_t s = m_src[j];
            if (m_buffer[s]) return;
            const Real k = m_a[s] * Kernel::w(std::sqrt(d2), l);
            w += k;
            h += k * m_h[s];
            v += k * (j < n ? m_v[j] : m_ev[j]);
        });
        if (!(w > 0)) continue;
        m_v[i] = (1 / w) * v;
        m_V[i] = m_a[i] * h / w;
    }
}

void ConservativeSolver2D::feed_inflow() {
    // A buffer particle that has crossed into the water leaves a copy of itself one buffer
    // width behind it, so that a buffer whose particles move inwards (an inflow) stays filled.
    const std::size_t n = m_x.size();
    ParticleId next = 0;
    for (std::size_t i = 0; i < n; ++i) next = std::max(next, m_id[i]);
    for (std::size_t i = 0; i < n; ++i) {
        if (!m_buffer[i] || !inside(i)) continue;
        Vec2 x = m_x[i];
        for (int a = 0; a < 2; ++a) {
            if (m_opt.boundary[std::size_t(a)] != Boundary::open) continue;
            const bool near_lo = x[a] - m_opt.lo[a] < m_opt.hi[a] - x[a];
            if (near_lo && m_v[i][a] > 0) x[a] -= m_opt.buffer;
            if (!near_lo && m_v[i][a] < 0) x[a] += m_opt.buffer;
        }
        if (x == m_x[i]) continue;
        m_x.push_back(x);
        m_v.push_back(m_v[i]);
        m_acc.push_back({0, 0});
        m_id.push_back(++next);
        for (const auto &col : scalar_columns(*this)) col.second->push_back((*col.second)[i]);
        m_buffer.push_back(1);
    }
}

void ConservativeSolver2D::wrap_and_reflect() {
    feed_inflow();
    remove_outflow();
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        for (int a = 0; a < 2; ++a) {
            if (m_opt.boundary[std::size_t(a)] != Boundary::wall) continue;
            Real &xa = m_x[i][a];
            if (xa < m_opt.lo[a] || xa > m_opt.hi[a]) {
                // A particle that crossed a wall is reflected; the wall takes the momentum.
                xa = xa < m_opt.lo[a] ? 2 * m_opt.lo[a] - xa : 2 * m_opt.hi[a] - xa;
                m_wall_impulse[a] -= 2 * m_V[i] * m_v[i][a];
                m_v[i][a] = -m_v[i][a];
            }
        }
        m_x[i] = m_box.wrap(m_x[i]);
        m_b[i] = bed(m_x[i]);
    }
}

Real ConservativeSolver2D::step(Real t_stop) {
    const std::size_t n = m_x.size();
    const bool open = m_opt.boundary[0] == Boundary::open || m_opt.boundary[1] == Boundary::open;
    Real dt = m_opt.dt;
    if (!(dt > 0)) {
        dt = std::numeric_limits<Real>::infinity();
        for (std::size_t i = 0; i < n; ++i) dt = std::min(dt, m_opt.cfl * m_l[i] / m_vsig[i]);
    }
    const bool last = dt >= t_stop - m_t;
    if (last) dt = t_stop - m_t;
    if (!(dt > 0)) return 0;
    const Real half = 0.5 * dt;
    for (std::size_t i = 0; i < n; ++i) m_v[i] += half * m_acc[i];
    m_wall_impulse += half * m_wall_force;
    m_bed_impulse += half * m_bed_force;
    for (std::size_t i = 0; i < n; ++i) m_x[i] += dt * m_v[i];
    wrap_and_reflect();
    smoothing_and_depth();
    accelerations_now();
    for (std::size_t i = 0; i < m_x.size(); ++i) m_v[i] += half * m_acc[i];
    m_wall_impulse += half * m_wall_force;
    m_bed_impulse += half * m_bed_force;
    if (open) extrapolate_buffers();
    m_t = last ? t_stop : m_t + dt;
    ++m_steps;
    check();
    return dt;
}

void ConservativeSolver2D::check() const {
    for (std::size_t i = 0; i < m_x.size(); ++i)
        if (!std::isfinite(m_x[i][0]) || !std::isfinite(m_x[i][1]) || !std::isfinite(m_v[i][0]) ||
            !std::isfinite(m_v[i][1]) || !std::isfinite(m_h[i]))
            throw RunError(fmt::format("2D shallow water: particle {} has a non-finite state at "
                                       "t = {} (x = ({}, {}), v = ({}, {}), h = {})",
                                       m_id[i], m_t, m_x[i][0], m_x[i][1], m_v[i][0], m_v[i][1],
                                       m_h[i]));
    check_particles("2D shallow water", m_x.size(), m_steps, m_t,
                    [this](std::size_t i) -> std::optional<ParticleFault> {
                        const auto at = [&] { return std::vector<Real>{m_x[i][0], m_x[i][1]}; };
                        for (int a = 0; a < 2; ++a)
                            if (m_opt.boundary[std::size_t(a)] == Boundary::wall &&
                                !between_walls(m_x[i][a], m_opt.lo[a], m_opt.hi[a]))
                                return ParticleFault{m_id[i], at(), "", m_x[i][a],
                                                     walls_rule(a, m_opt.lo[a], m_opt.hi[a])};
                        if (!(m_h[i] > 0))
                            return ParticleFault{m_id[i], at(), "depth", m_h[i], "must be > 0"};
                        return std::nullopt;
                    });
}

Totals2D ConservativeSolver2D::totals() const {
    Totals2D t;
    const Real g = m_opt.gravity;
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        if (!inside(i)) continue;
        t.mass += m_V[i];
        t.momentum += m_V[i] * m_v[i];
        t.energy += m_V[i] * (0.5 * norm2(m_v[i]) + 0.5 * g * m_h[i] + g * m_b[i]);
    }
    return t;
}

Real ConservativeSolver2D::depth_integral() const {
    Real s = 0;
    for (std::size_t i = 0; i < m_x.size(); ++i) s += m_h[i] * m_a[i];
    return s;
}

Real ConservativeSolver2D::scatter_depth(const Vec2 &p) const {
    Real h = 0;
    m_cells.for_each_neighbour(p, support * m_lmax, [&](std::size_t j, const Vec2 &, Real d2) {
        const std::size_t s = m_src[j];
        h += m_V[s] * Kernel::w(std::sqrt(d2), m_l[s]);
    });
    return h;
}

} // namespace particula::shallow_water
