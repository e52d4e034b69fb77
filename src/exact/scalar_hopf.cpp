#include "particula/exact/scalar_hopf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::exact {

namespace {

// Grid intervals per domain length for smooth data: x(y) must be monotone on each, which holds
// for data varying on scales above a few grid intervals away from the folds (and the folds
// themselves are hidden behind the shocks).
constexpr int grid = 1024;
// Parts of each linear piece under a flux that is not quadratic (x(y) is then not linear).
constexpr int sub_pieces = 32;

} // namespace

Real piecewise_linear_value(const std::vector<std::pair<Real, Real>> &pts, Real x) {
    if (x <= pts.front().first) return pts.front().second;
    if (x >= pts.back().first) return pts.back().second;
    const auto it = std::upper_bound(pts.begin(), pts.end(), x,
                                     [](Real v, const auto &p) { return v < p.first; });
    const auto &a = *(it - 1), &b = *it;
    if (b.first == a.first) return b.second;
    return a.second + (x - a.first) / (b.first - a.first) * (b.second - a.second);
}

struct ScalarHopf::Cache {
    std::mutex mutex;
    Real t = std::numeric_limits<Real>::quiet_NaN();
    std::shared_ptr<const LaxOleinikEnvelope> envelope;
    std::size_t builds = 0;
};

ScalarHopf::ScalarHopf(flux::Flux flux, Real u_min, Real u_max, Real period, Real lo, Real hi)
    : m_flux(std::move(flux)), m_umin(u_min), m_umax(u_max), m_period(period), m_lo(lo),
      m_hi(period > 0 ? lo + period : hi), m_cache(std::make_shared<Cache>()) {
    if (!(u_max >= u_min) || !std::isfinite(u_min) || !std::isfinite(u_max))
        throw InputError("Lax-Oleinik solution: the data range must be finite");
    if (!(m_hi > m_lo)) throw InputError("Lax-Oleinik solution: the domain needs lo < hi");
    const flux::Curvature c = m_flux.curvature(u_min, u_max);
    if (c == flux::Curvature::mixed || c == flux::Curvature::kink)
        throw InputError(fmt::format("Lax-Oleinik solution: flux '{}' is neither convex nor "
                                     "concave on [{}, {}]",
                                     m_flux.name(), u_min, u_max));
    m_convex = c != flux::Curvature::concave;
    const Real a = m_flux.df(u_min), b = m_flux.df(u_max);
    m_cmin = std::min(a, b);
    m_cmax = std::max(a, b);
}

ScalarHopf::ScalarHopf(flux::Flux flux, std::function<Real(Real)> u0, Real u_min, Real u_max,
                       Real period, Real lo, Real hi)
    : ScalarHopf(std::move(flux), u_min, u_max, period, lo, hi) {
    m_u0 = std::move(u0);
}

ScalarHopf ScalarHopf::piecewise_linear(flux::Flux flux, std::vector<std::pair<Real, Real>> points,
                                        bool periodic) {
    if (points.size() < 2 || !(points.back().first > points.front().first))
        throw InputError("Lax-Oleinik solution: piecewise-linear data need two points or more "
                         "spanning an interval");
    Real umin = points.front().second, umax = umin;
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (k > 0 && points[k].first < points[k - 1].first)
            throw InputError("Lax-Oleinik solution: the points must be sorted by x");
        umin = std::min(umin, points[k].second);
        umax = std::max(umax, points[k].second);
    }
    const Real lo = points.front().first, hi = points.back().first;
    ScalarHopf h(std::move(flux), umin, umax, periodic ? hi - lo : 0, lo, hi);
    h.m_points = std::move(points);
    return h;
}

Real ScalarHopf::wrap(Real x) const {
    if (m_period > 0) x = x - m_period * std::floor((x - m_lo) / m_period);
    return x;
}

Real ScalarHopf::initial(Real y) const {
    y = wrap(y);
    return m_points.empty() ? m_u0(y) : piecewise_linear_value(m_points, y);
}

std::vector<DataPiece> ScalarHopf::grid_pieces(Real ya, Real yb) const {
    const Real h = (m_hi - m_lo) / grid;
    const auto k0 = static_cast<long>(std::floor((ya - m_lo) / h));
    const auto k1 = static_cast<long>(std::ceil((yb - m_lo) / h));
    std::vector<DataPiece> out;
    out.reserve(std::size_t(k1 - k0));
    for (long k = k0; k < k1; ++k) {
        const Real a = m_lo + Real(k) * h, b = m_lo + Real(k + 1) * h;
        out.push_back({DataPiece::Kind::smooth, a, b, initial(a), initial(b)});
    }
    return out;
}

std::vector<DataPiece> ScalarHopf::linear_pieces(Real ya, Real yb) const {
    std::vector<DataPiece> out;
    const int parts = m_flux.quadratic() ? 1 : sub_pieces;
    auto segment = [&](Real xa, Real ua, Real xb, Real ub) {
        if (xa == xb) {
            if (ua != ub) out.push_back({DataPiece::Kind::jump, xa, xa, ua, ub});
            return;
        }
        for (int q = 0; q < parts; ++q) {
            const Real wa = Real(q) / parts, wb = Real(q + 1) / parts;
            out.push_back({DataPiece::Kind::linear, q == 0 ? xa : xa + wa * (xb - xa),
                           q + 1 == parts ? xb : xa + wb * (xb - xa), ua + wa * (ub - ua),
                           q + 1 == parts ? ub : ua + wb * (ub - ua)});
        }
    };
    const auto &p = m_points;
    if (m_period > 0) {
        const auto m0 = static_cast<long>(std::floor((ya - m_lo) / m_period));
        const auto m1 = static_cast<long>(std::floor((yb - m_lo) / m_period));
        for (long m = m0; m <= m1; ++m) {
            const Real s = Real(m) * m_period;
            if (m > m0)
                segment(p.back().first + s, p.back().second, p.front().first + s, p.front().second);
            for (std::size_t k = 0; k + 1 < p.size(); ++k)
                segment(p[k].first + s, p[k].second, p[k + 1].first + s, p[k + 1].second);
        }
        return out;
    }
    const Real margin = m_hi - m_lo;
    segment(std::min(ya, m_lo) - margin, p.front().second, p.front().first, p.front().second);
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
        segment(p[k].first, p[k].second, p[k + 1].first, p[k + 1].second);
    segment(p.back().first, p.back().second, std::max(yb, m_hi) + margin, p.back().second);
    return out;
}

std::vector<DataPiece> ScalarHopf::pieces(Real t) const {
    // The feet of [lo, hi] at time t, with a margin.
    const Real margin = Real(0.02) * (m_hi - m_lo) + Real(0.01) * t * (m_cmax - m_cmin);
    const Real ya = m_lo - t * m_cmax - margin, yb = m_hi - t * m_cmin + margin;
    return m_points.empty() ? grid_pieces(ya, yb) : linear_pieces(ya, yb);
}

const LaxOleinikEnvelope &ScalarHopf::envelope(Real t) const {
    // Only called with the cache's mutex held.
    Cache &c = *m_cache;
    if (!(c.t == t)) {
        auto u0 = [this](Real y) { return initial(y); };
        c.envelope = std::make_shared<const LaxOleinikEnvelope>(m_flux, u0, pieces(t), t, m_convex);
        c.t = t;
        ++c.builds;
    }
    return *c.envelope;
}

Real ScalarHopf::value(Real x, Real t) const {
    if (t <= 0) return initial(x);
    const std::lock_guard<std::mutex> lock(m_cache->mutex);
    return envelope(t).value(m_period > 0 ? wrap(x) : x);
}

std::vector<Real> ScalarHopf::shocks(Real t, Real a, Real b) const {
    std::vector<Real> out;
    if (t <= 0) return out;
    std::vector<Real> all;
    {
        const std::lock_guard<std::mutex> lock(m_cache->mutex);
        all = envelope(t).shocks();
    }
    for (Real s : all) {
        if (m_period > 0) {
            if (s < m_lo || s >= m_hi) continue; // the envelope reaches a little beyond
            // Every periodic image of s inside [a, b].
            for (Real v = s - m_period * std::ceil((s - a) / m_period); v <= b; v += m_period)
                if (v >= a) out.push_back(v);
        } else if (s >= a && s <= b) {
            out.push_back(s);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::size_t ScalarHopf::builds() const {
    const std::lock_guard<std::mutex> lock(m_cache->mutex);
    return m_cache->builds;
}

} // namespace particula::exact
