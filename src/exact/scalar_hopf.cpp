#include "particula/exact/scalar_hopf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/core/quadrature.hpp"

namespace particula::exact {

namespace {

// Samples of the characteristic equation per foot search; enough to see every fold of data
// varying on scales above 1/100 of the foot range.
constexpr int foot_samples = 400;

} // namespace

ScalarHopf::ScalarHopf(flux::Flux flux, std::function<Real(Real)> u0, Real u_min, Real u_max,
                       Real period, Real lo)
    : m_flux(std::move(flux)), m_u0(std::move(u0)), m_umin(u_min), m_umax(u_max), m_period(period),
      m_lo(lo) {
    if (!(u_max >= u_min) || !std::isfinite(u_min) || !std::isfinite(u_max))
        throw InputError("Lax-Oleinik solution: the data range must be finite");
    const flux::Curvature c = m_flux.curvature(u_min, u_max);
    if (c == flux::Curvature::mixed)
        throw InputError(fmt::format("Lax-Oleinik solution: flux '{}' is neither convex nor "
                                     "concave on [{}, {}]",
                                     m_flux.name(), u_min, u_max));
    m_convex = c != flux::Curvature::concave;
    const Real a = m_flux.df(u_min), b = m_flux.df(u_max);
    m_cmin = std::min(a, b);
    m_cmax = std::max(a, b);
}

Real ScalarHopf::initial(Real y) const {
    if (m_period > 0) y = y - m_period * std::floor((y - m_lo) / m_period);
    return m_u0(y);
}

Real ScalarHopf::integral(Real a, Real b) const {
    if (a == b) return 0;
    const int panels = std::max(1, int(std::ceil(std::abs(b - a) / Real(0.01))));
    const Real h = (b - a) / panels;
    Real s = 0;
    for (int p = 0; p < panels; ++p) {
        const Real m = a + (Real(p) + Real(0.5)) * h;
        for (std::size_t k = 0; k < 4; ++k) {
            const Real o = Real(0.5) * h * gauss8_nodes[k];
            s += gauss8_weights[k] * (initial(m - o) + initial(m + o));
        }
    }
    return Real(0.5) * h * s;
}

Real ScalarHopf::foot(Real x, Real t) const {
    // The data range is sampled, so widen the foot range a little beyond its speeds.
    const Real margin = Real(0.05) * t * (m_cmax - m_cmin) + Real(1e-9) * (1 + std::abs(x));
    const Real ya = x - t * m_cmax - margin, yb = x - t * m_cmin + margin;
    auto phi = [&](Real y) { return y + t * m_flux.df(initial(y)) - x; };
    if (yb - ya <= 0) return ya;
    std::vector<Real> roots;
    Real a = ya, pa = phi(ya);
    if (pa >= 0) roots.push_back(ya);
    for (int k = 1; k <= foot_samples; ++k) {
        const Real b = ya + (yb - ya) * Real(k) / foot_samples;
        const Real pb = phi(b);
        if (pa < 0 && pb >= 0) {
            Real l = a, r = b;
            for (int it = 0; it < 200; ++it) {
                const Real m = Real(0.5) * (l + r);
                if (m <= l || m >= r) break;
                if (phi(m) < 0)
                    l = m;
                else
                    r = m;
            }
            roots.push_back(Real(0.5) * (l + r));
        } else if (pa > 0 && pb <= 0) {
            // A decreasing crossing lies on the middle, multivalued branch: never the minimiser.
        }
        a = b;
        pa = pb;
    }
    if (roots.empty()) return Real(0.5) * (ya + yb);
    if (roots.size() == 1) return roots.front();
    // Compare U0(y) + t F(u0(y)) at the roots; U0 relative to the first root.
    Real best_y = roots.front();
    Real best = 0, acc = 0;
    auto big_f = [&](Real u) {
        const flux::Jet j = m_flux.jet(u);
        return u * j[1] - j[0];
    };
    best = t * big_f(initial(best_y));
    for (std::size_t k = 1; k < roots.size(); ++k) {
        acc += integral(roots[k - 1], roots[k]);
        const Real g = acc + t * big_f(initial(roots[k]));
        if (m_convex ? g < best : g > best) {
            best = g;
            best_y = roots[k];
        }
    }
    return best_y;
}

Real ScalarHopf::value(Real x, Real t) const {
    if (t <= 0) return initial(x);
    return initial(foot(x, t));
}

std::vector<Real> ScalarHopf::shocks(Real t, Real a, Real b, int samples) const {
    std::vector<Real> out;
    if (t <= 0 || samples < 2) return out;
    const Real dx = (b - a) / samples;
    // A smooth foot moves by dx / (1 + t f'' u0') per step; a jump of many steps is a shock.
    Real xl = a, yl = foot(a, t);
    for (int k = 1; k <= samples; ++k) {
        const Real xr = a + dx * k;
        const Real yr = foot(xr, t);
        if (yr - yl > 50 * dx + Real(1e-9) * (1 + std::abs(yl))) {
            Real l = xl, r = xr, fl = yl, fr = yr;
            for (int it = 0; it < 200; ++it) {
                const Real m = Real(0.5) * (l + r);
                if (m <= l || m >= r) break;
                const Real fm = foot(m, t);
                if (fm - fl < fr - fm) {
                    l = m;
                    fl = fm;
                } else {
                    r = m;
                    fr = fm;
                }
            }
            if (fr - fl > 10 * dx) out.push_back(Real(0.5) * (l + r));
        }
        xl = xr;
        yl = yr;
    }
    return out;
}

} // namespace particula::exact
