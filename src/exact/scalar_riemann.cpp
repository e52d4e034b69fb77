#include "particula/exact/scalar_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::exact {

namespace {

struct HullPiece {
    Real lo, hi;
    bool chord; ///< a straight segment of the hull (a shock); otherwise the hull is f itself
};

// Bisection of a monotone function g on [a, b] with g(a) < 0 <= g(b), to round-off.
template <class G>
Real bisect(G g, Real a, Real b) {
    for (int it = 0; it < 200; ++it) {
        const Real m = Real(0.5) * (a + b);
        if (m <= a || m >= b) break;
        if (g(m) < 0)
            a = m;
        else
            b = m;
    }
    return Real(0.5) * (a + b);
}

// Lower convex hull of h = sigma f on [a, b], for h with at most one inflection point there.
std::vector<HullPiece> lower_hull(const flux::Flux &flux, Real sigma, Real a, Real b) {
    auto h = [&](Real u) { return sigma * flux.f(u); };
    auto dh = [&](Real u) { return sigma * flux.df(u); };
    const auto infl = flux.inflections(a, b);
    if (infl.size() > 1)
        throw InputError(fmt::format("exact Riemann solution: flux '{}' has {} inflection points "
                                     "between {} and {}; at most one is supported",
                                     flux.name(), infl.size(), a, b));
    if (infl.empty()) {
        const flux::Curvature c = flux.curvature(a, b);
        const bool convex =
            sigma > 0 ? c != flux::Curvature::concave : c != flux::Curvature::convex;
        return {{a, b, !convex}};
    }
    const Real us = infl.front();
    const Real probe = sigma * flux.d2f(Real(0.5) * (a + us));
    if (probe > 0) {
        // Convex then concave: f up to the tangency point t, then a chord to b.
        auto g = [&](Real t) { return dh(t) * (b - t) - (h(b) - h(t)); };
        if (g(a) >= 0) return {{a, b, true}};
        const Real t = bisect(g, a, us);
        return {{a, t, false}, {t, b, true}};
    }
    // Concave then convex: a chord from a to the tangency point t, then f.
    auto g = [&](Real t) { return dh(t) * (t - a) - (h(t) - h(a)); };
    if (g(b) <= 0) return {{a, b, true}};
    const Real t = bisect(g, us, b);
    return {{a, t, true}, {t, b, false}};
}

} // namespace

ScalarRiemann::ScalarRiemann(flux::Flux flux, Real ul, Real ur, Real x0)
    : m_flux(std::move(flux)), m_ul(ul), m_ur(ur), m_x0(x0) {
    if (!std::isfinite(ul) || !std::isfinite(ur) || !std::isfinite(x0))
        throw InputError("exact Riemann solution: states and position must be finite");
    if (ul == ur) return;
    auto add = [&](bool chord, Real from, Real to) {
        ScalarWave w;
        w.shock = chord;
        w.u_from = from;
        w.u_to = to;
        if (chord) {
            w.speed_from = w.speed_to = m_flux.shock_speed(from, to);
        } else {
            w.speed_from = m_flux.df(from);
            w.speed_to = m_flux.df(to);
        }
        m_waves.push_back(w);
    };
    if (ul < ur) {
        for (const HullPiece &p : lower_hull(m_flux, 1, ul, ur)) add(p.chord, p.lo, p.hi);
    } else {
        const auto pieces = lower_hull(m_flux, -1, ur, ul);
        for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) add(it->chord, it->hi, it->lo);
    }
}

Real ScalarRiemann::sample(Real xi) const {
    for (const ScalarWave &w : m_waves) {
        if (w.shock) {
            if (xi < w.speed_from) return w.u_from;
            continue;
        }
        if (xi < w.speed_from) return w.u_from;
        if (xi <= w.speed_to) return m_flux.inverse_speed(xi, w.u_from, w.u_to);
    }
    return m_ur;
}

Real ScalarRiemann::value(Real x, Real t) const {
    if (t <= 0) return x < m_x0 ? m_ul : m_ur;
    return sample((x - m_x0) / t);
}

std::vector<Real> ScalarRiemann::shocks(Real t) const {
    std::vector<Real> out;
    for (const ScalarWave &w : m_waves)
        if (w.shock) out.push_back(m_x0 + w.speed_from * std::max(t, Real(0)));
    return out;
}

} // namespace particula::exact
