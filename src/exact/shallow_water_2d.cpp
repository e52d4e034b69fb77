#include "particula/exact/shallow_water_2d.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <vector>

#include "particula/core/error.hpp"

namespace particula::exact {

ThackerPlanar2D::ThackerPlanar2D(Real R, Real z0, Real zeta, Real g)
    : m_R(R), m_z0(z0), m_zeta(zeta), m_w(std::sqrt(2 * g * z0) / R) {
    if (!(R > 0) || !(z0 > 0) || !(g > 0))
        throw InputError("Thacker's paraboloid: R, z0 and g must be positive");
}

Real ThackerPlanar2D::period() const { return 2 * std::numbers::pi / m_w; }

Real ThackerPlanar2D::bed(Real x, Real y) const { return m_z0 * (x * x + y * y) / (m_R * m_R); }

ShallowWaterState2D ThackerPlanar2D::sample(Real x, Real y, Real t) const {
    const Real c = std::cos(m_w * t), s = std::sin(m_w * t);
    const Real eta =
        m_z0 + 2 * m_zeta * (m_z0 / m_R) * ((x / m_R) * c - (y / m_R) * s - m_zeta / (2 * m_R));
    return {std::max(eta - bed(x, y), Real(0)), -m_zeta * m_w * s, -m_zeta * m_w * c};
}

namespace {

Real mc_slope(Real a, Real b) {
    if (a * b <= 0) return 0;
    const Real s = a > 0 ? 1 : -1;
    return s * std::min({2 * std::abs(a), 2 * std::abs(b), 0.5 * std::abs(a + b)});
}

} // namespace

/// The finite-volume state: cell averages of h and h u on annuli of width dr, at time t.
struct RadialDamBreak::Cache {
    Real r0, h_in, h_out, g, dr;
    std::size_t n;
    Real t = 0;
    std::vector<Real> h, q, h1, q1, dh, dq;
    std::mutex mutex;

    void reset() {
        t = 0;
        h.assign(n, 0);
        q.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) h[i] = (Real(i) + 0.5) * dr < r0 ? h_in : h_out;
    }

    /// d/dt of the cell averages (h, h u) of state (H, Q); returns the largest wave speed.
    Real rates(const std::vector<Real> &H, const std::vector<Real> &Q) {
        std::vector<Real> su(n), sh(n);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t l = i == 0 ? 0 : i - 1, r = std::min(i + 1, n - 1);
            sh[i] = 0.5 * mc_slope(H[i] - H[l], H[r] - H[i]);
            const Real ui = Q[i] / H[i];
            // At the centre u is odd in r: the mirror cell has velocity -u.
            const Real ul = i == 0 ? -ui : Q[l] / H[l];
            su[i] = 0.5 * mc_slope(ui - ul, Q[r] / H[r] - ui);
        }
        dh.assign(n, 0);
        dq.assign(n, 0);
        Real smax = 0;
        for (std::size_t f = 1; f <= n; ++f) { // face f between cells f - 1 and f
            const std::size_t a = f - 1, b = std::min(f, n - 1);
            const Real hl = H[a] + sh[a], ul = Q[a] / H[a] + su[a];
            const Real hr = f < n ? H[b] - sh[b] : hl, ur = f < n ? Q[b] / H[b] - su[b] : ul;
            const Real cl = std::sqrt(g * hl), cr = std::sqrt(g * hr);
            const Real sl = std::min(ul - cl, ur - cr), sr = std::max(ul + cl, ur + cr);
            smax = std::max({smax, std::abs(sl), std::abs(sr)});
            const Real fl0 = hl * ul, fl1 = hl * ul * ul + 0.5 * g * hl * hl;
            const Real fr0 = hr * ur, fr1 = hr * ur * ur + 0.5 * g * hr * hr;
            Real f0, f1;
            if (sl >= 0)
                f0 = fl0, f1 = fl1;
            else if (sr <= 0)
                f0 = fr0, f1 = fr1;
            else {
                f0 = (sr * fl0 - sl * fr0 + sl * sr * (hr - hl)) / (sr - sl);
                f1 = (sr * fl1 - sl * fr1 + sl * sr * (hr * ur - hl * ul)) / (sr - sl);
            }
            const Real rf = Real(f) * dr;
            dh[a] -= rf * f0;
            dq[a] -= rf * f1;
            if (f < n) dh[b] += rf * f0, dq[b] += rf * f1;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const Real area = 0.5 * dr * dr * (2 * Real(i) + 1); // (r+^2 - r-^2)/2
            dq[i] += 0.5 * g * H[i] * H[i] * dr;
            dh[i] /= area;
            dq[i] /= area;
        }
        return smax;
    }

    void advance(Real t_end) {
        while (t < t_end) {
            const Real smax = rates(h, q);
            const Real dt = std::min(0.4 * dr / smax, t_end - t);
            h1.resize(n), q1.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                h1[i] = h[i] + dt * dh[i], q1[i] = q[i] + dt * dq[i];
            rates(h1, q1);
            for (std::size_t i = 0; i < n; ++i) {
                h[i] = 0.5 * (h[i] + h1[i] + dt * dh[i]);
                q[i] = 0.5 * (q[i] + q1[i] + dt * dq[i]);
            }
            t = dt == t_end - t ? t_end : t + dt;
        }
    }
};

RadialDamBreak::RadialDamBreak(Real r0, Real h_in, Real h_out, Real g, Real r_max,
                               std::size_t cells)
    : m_cache(std::make_shared<Cache>()) {
    if (!(r0 > 0) || !(r_max > r0) || !(h_in > 0) || !(h_out > 0) || !(g > 0) || cells < 10)
        throw InputError("radial dam break: needs 0 < r0 < r_max, positive depths and g");
    Cache &c = *m_cache;
    c.r0 = r0, c.h_in = h_in, c.h_out = h_out, c.g = g;
    c.n = cells;
    c.dr = r_max / Real(cells);
    c.reset();
}

ShallowWaterState RadialDamBreak::sample(Real r, Real t) const {
    Cache &c = *m_cache;
    std::lock_guard lock(c.mutex);
    if (t < c.t) c.reset();
    c.advance(t);
    const Real s = std::clamp(r / c.dr - 0.5, Real(0), Real(c.n - 1));
    const auto i = std::min(std::size_t(s), c.n - 2);
    const Real w = s - Real(i);
    const Real h = (1 - w) * c.h[i] + w * c.h[i + 1];
    const Real q = (1 - w) * c.q[i] + w * c.q[i + 1];
    return {h, q / h};
}

} // namespace particula::exact
