#include "particula/exact/lax_oleinik_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "particula/core/quadrature.hpp"

namespace particula::exact {

namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

Real big_f(const flux::Flux &f, Real u) {
    const flux::Jet j = f.jet(u);
    return u * j[1] - j[0];
}

} // namespace

LaxOleinikEnvelope::LaxOleinikEnvelope(flux::Flux flux, std::function<Real(Real)> u0,
                                       const std::vector<DataPiece> &pieces, Real t, bool convex)
    : m_flux(std::move(flux)), m_u0(std::move(u0)), m_t(t), m_sigma(convex ? 1 : -1) {
    Real u_int = 0; // U0 at the start of the current piece
    m_b.reserve(pieces.size());
    for (const DataPiece &p : pieces) {
        Branch b{p, p.ya + t * m_flux.df(p.ua), p.yb + t * m_flux.df(p.ub),
                 u_int + t * big_f(m_flux, p.ua)};
        m_b.push_back(b);
        u_int += primitive(b, p.yb);
    }
    for (std::size_t q = 0; q < m_b.size(); ++q)
        if (m_b[q].xb > m_b[q].xa) add(q);
}

Real LaxOleinikEnvelope::data(const Branch &b, Real y) const {
    if (b.d.kind == DataPiece::Kind::smooth) return m_u0(y);
    if (y <= b.d.ya) return b.d.ua;
    if (y >= b.d.yb) return b.d.ub;
    return b.d.ua + (y - b.d.ya) / (b.d.yb - b.d.ya) * (b.d.ub - b.d.ua);
}

Real LaxOleinikEnvelope::primitive(const Branch &b, Real y) const {
    if (b.d.kind == DataPiece::Kind::jump || y <= b.d.ya) return 0;
    if (b.d.kind == DataPiece::Kind::linear)
        return (y - b.d.ya) * Real(0.5) * (b.d.ua + data(b, y));
    return integrate_gauss8(b.d.ya, y, [&](Real s) { return m_u0(s); });
}

Real LaxOleinikEnvelope::foot(const Branch &b, Real x) const {
    // x(y) = y + t f'(u0(y)) increases on the piece: safeguarded false position (Illinois).
    auto phi = [&](Real y) { return y + m_t * m_flux.df(data(b, y)) - x; };
    Real lo = b.d.ya, hi = b.d.yb, plo = b.xa - x, phi_hi = b.xb - x;
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 2 * eps * std::max(std::abs(lo), std::abs(hi)); ++it) {
        Real m = lo - plo * (hi - lo) / (phi_hi - plo);
        if (!(m > lo && m < hi) || it % 4 == 3) m = Real(0.5) * (lo + hi);
        if (m <= lo || m >= hi) break;
        const Real pm = phi(m);
        if (pm == 0) return m;
        if (pm < 0) {
            lo = m;
            plo = pm;
            if (side == -1) phi_hi *= Real(0.5);
            side = -1;
        } else {
            hi = m;
            phi_hi = pm;
            if (side == 1) plo *= Real(0.5);
            side = 1;
        }
    }
    return std::abs(plo) < std::abs(phi_hi) ? lo : hi;
}

LaxOleinikEnvelope::Point LaxOleinikEnvelope::at(const Branch &b, Real x) const {
    x = std::clamp(x, b.xa, b.xb);
    if (b.d.kind == DataPiece::Kind::jump) {
        // A fan from the jump: f'(u) = (x - y) / t, and G grows by the interpolant's area.
        const Real u = x <= b.xa   ? b.d.ua
                       : x >= b.xb ? b.d.ub
                                   : m_flux.inverse_speed((x - b.d.ya) / m_t, b.d.ua, b.d.ub);
        return {u, b.ga + (x - b.xa) * m_flux.average(b.d.ua, u)};
    }
    if (b.d.kind == DataPiece::Kind::linear && m_flux.quadratic()) {
        // x(y) is linear: u is linear in x and G quadratic, in closed form.
        const Real w = (x - b.xa) / (b.xb - b.xa);
        const Real u = x >= b.xb ? b.d.ub : b.d.ua + w * (b.d.ub - b.d.ua);
        return {u, b.ga + (x - b.xa) * Real(0.5) * (b.d.ua + u)};
    }
    const Real y = x <= b.xa ? b.d.ya : x >= b.xb ? b.d.yb : foot(b, x);
    const Real u = data(b, y);
    return {u, b.ga + primitive(b, y) + m_t * (big_f(m_flux, u) - big_f(m_flux, b.d.ua))};
}

Real LaxOleinikEnvelope::d(std::size_t q, std::size_t p, Real x) const {
    return m_sigma * (at(m_b[q], x).g - at(m_b[p], x).g);
}

Real LaxOleinikEnvelope::crossing(std::size_t q, std::size_t p, Real l, Real r) const {
    // d(l) > 0 >= d(r); d decreases (a later branch has the smaller speed at the same x).
    for (int it = 0; it < 200; ++it) {
        const Real m = Real(0.5) * (l + r);
        if (m <= l || m >= r) break;
        if (d(q, p, m) > 0)
            l = m;
        else
            r = m;
    }
    return Real(0.5) * (l + r);
}

bool LaxOleinikEnvelope::hidden_left(std::size_t q) {
    // The spans that start at or beyond q's end: q (a later piece) takes over at qb if it lies
    // below the envelope there, and then those spans are no minimisers (the foot is monotone,
    // so later pieces cover that region); if it lies above, q is hidden altogether.
    const Real qb = m_b[q].xb;
    const auto k = std::lower_bound(m_env.begin(), m_env.end(), qb,
                                    [](const Span &s, Real v) { return s.xa < v; });
    if (k == m_env.begin()) {
        m_env.clear();
        return false;
    }
    const Span &e = *(k - 1);
    if (e.xb > qb && d(q, e.branch, qb) > 0) return true;
    m_env.erase(k, m_env.end());
    return false;
}

void LaxOleinikEnvelope::add(std::size_t q) {
    const Real qa = m_b[q].xa, qb = m_b[q].xb;
    if (!m_env.empty() && m_env.back().xa >= qb && hidden_left(q)) return;
    while (!m_env.empty()) {
        Span &p = m_env.back();
        if (qa >= p.xb) break; // q starts where the envelope ends
        const Real l = std::max(p.xa, qa), r = std::min(p.xb, qb);
        if (d(q, p.branch, r) > 0) {
            // q lies above the envelope over the whole overlap: seen only beyond it.
            if (qb > p.xb) m_env.push_back({q, p.xb, qb});
            return;
        }
        if (d(q, p.branch, l) <= 0) {
            if (p.xa >= qa) { // q lies below all of p
                m_env.pop_back();
                continue;
            }
            p.xb = qa;
            break;
        }
        const Real xs = crossing(q, p.branch, l, r);
        p.xb = xs;
        m_env.push_back({q, xs, qb});
        return;
    }
    m_env.push_back({q, m_env.empty() ? qa : std::max(qa, m_env.back().xb), qb});
}

Real LaxOleinikEnvelope::value(Real x) const {
    if (m_env.empty()) return std::numeric_limits<Real>::quiet_NaN();
    auto it = std::lower_bound(m_env.begin(), m_env.end(), x,
                               [](const Span &s, Real v) { return s.xb < v; });
    if (it == m_env.end()) --it;
    return at(m_b[it->branch], std::max(x, it->xa)).u;
}

bool LaxOleinikEnvelope::joined(const Span &a, const Span &b) const {
    return b.branch == a.branch + 1 && a.xb == m_b[a.branch].xb && b.xa == m_b[b.branch].xa;
}

std::vector<Real> LaxOleinikEnvelope::shocks() const {
    std::vector<Real> out;
    for (std::size_t k = 0; k + 1 < m_env.size(); ++k) {
        const Span &a = m_env[k], &b = m_env[k + 1];
        if (joined(a, b)) continue;
        if (at(m_b[a.branch], a.xb).u != at(m_b[b.branch], b.xa).u) out.push_back(b.xa);
    }
    return out;
}

} // namespace particula::exact
