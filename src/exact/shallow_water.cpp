#include "particula/exact/shallow_water.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "particula/core/error.hpp"

namespace particula::exact {

namespace {

/// Toro's depth function f_K(h) and its derivative: rarefaction for h <= h_K, bore above.
struct DepthFunction {
    Real hk, ck, g;
    Real f(Real h) const {
        if (h <= hk) return 2 * (std::sqrt(g * h) - ck);
        return (h - hk) * std::sqrt(0.5 * g * (h + hk) / (h * hk));
    }
    Real df(Real h) const {
        if (h <= hk) return g / std::sqrt(g * h);
        const Real F = std::sqrt(0.5 * g * (h + hk) / (h * hk));
        return F - (h - hk) * g / (4 * h * h * F);
    }
};

} // namespace

ShallowWaterRiemann::ShallowWaterRiemann(ShallowWaterState left, ShallowWaterState right, Real g,
                                         Real x0)
    : m_left(left), m_right(right), m_g(g), m_x0(x0) {
    if (!(g > 0)) throw InputError("shallow-water Riemann problem: gravity must be positive");
    if (!(left.depth >= 0) || !(right.depth >= 0))
        throw InputError("shallow-water Riemann problem: depths must be >= 0");
    const Real cl = std::sqrt(g * left.depth), cr = std::sqrt(g * right.depth);
    const Real ul = left.velocity, ur = right.velocity;
    if (left.depth == 0 && right.depth == 0) {
        m_left_head = m_left_tail = m_right_tail = m_right_head = 0;
        return;
    }
    if (right.depth == 0) { // left rarefaction into a dry bed
        m_left_head = ul - cl;
        m_left_tail = m_right_tail = m_right_head = ul + 2 * cl;
        return;
    }
    if (left.depth == 0) { // right rarefaction into a dry bed
        m_left_head = m_left_tail = m_right_tail = ur - 2 * cr;
        m_right_head = ur + cr;
        return;
    }
    if (2 * (cl + cr) <= ur - ul) { // a dry region opens between two rarefactions
        m_left_head = ul - cl;
        m_left_tail = ul + 2 * cl;
        m_right_tail = ur - 2 * cr;
        m_right_head = ur + cr;
        return;
    }
    const DepthFunction fl{left.depth, cl, g}, fr{right.depth, cr, g};
    auto F = [&](Real h) { return fl.f(h) + fr.f(h) + ur - ul; };
    // F increases with h; bracket the root and run safeguarded Newton from the
    // two-rarefaction guess.
    Real lo = 0, hi = std::max(left.depth, right.depth);
    while (F(hi) < 0) hi *= 2;
    const Real c2r = 0.5 * (cl + cr) - 0.25 * (ur - ul);
    Real h = std::clamp(c2r * c2r / g, 0.5 * hi * 1e-8, hi);
    for (int it = 0; it < 200; ++it) {
        const Real fh = F(h);
        if (fh < 0)
            lo = h;
        else
            hi = h;
        Real next = h - fh / (fl.df(h) + fr.df(h));
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - h) <= 1e-15 * h) {
            h = next;
            break;
        }
        h = next;
    }
    m_star.depth = h;
    m_star.velocity = 0.5 * (ul + ur) + 0.5 * (fr.f(h) - fl.f(h));
    const Real cs = std::sqrt(g * h);
    m_left_bore = h > left.depth;
    m_right_bore = h > right.depth;
    if (m_left_bore) {
        const Real q = std::sqrt(0.5 * (h + left.depth) * h / (left.depth * left.depth));
        m_left_head = m_left_tail = ul - cl * q;
    } else {
        m_left_head = ul - cl;
        m_left_tail = m_star.velocity - cs;
    }
    if (m_right_bore) {
        const Real q = std::sqrt(0.5 * (h + right.depth) * h / (right.depth * right.depth));
        m_right_head = m_right_tail = ur + cr * q;
    } else {
        m_right_tail = m_star.velocity + cs;
        m_right_head = ur + cr;
    }
}

ShallowWaterState ShallowWaterRiemann::sample_xi(Real xi) const {
    const Real g = m_g;
    const Real cl = std::sqrt(g * m_left.depth), cr = std::sqrt(g * m_right.depth);
    auto left_fan = [&](Real s) {
        const Real c = (m_left.velocity + 2 * cl - s) / 3;
        return ShallowWaterState{c * c / g, (m_left.velocity + 2 * cl + 2 * s) / 3};
    };
    auto right_fan = [&](Real s) {
        const Real c = (-m_right.velocity + 2 * cr + s) / 3;
        return ShallowWaterState{c * c / g, (m_right.velocity - 2 * cr + 2 * s) / 3};
    };
    if (m_left.depth == 0 && m_right.depth == 0) return {};
    if (xi < m_left_head) return m_left;
    if (xi < m_left_tail) return left_fan(xi); // never taken for a bore (head == tail)
    if (xi <= m_right_tail) {
        // middle: the star state, or dry where the waves have separated
        if (m_left.depth == 0 || m_right.depth == 0 || m_star.depth == 0) return {};
        return m_star;
    }
    if (xi <= m_right_head) return right_fan(xi);
    return m_right;
}

ShallowWaterState ShallowWaterRiemann::sample(Real x, Real t) const {
    if (t <= 0) return x < m_x0 ? m_left : m_right;
    return sample_xi((x - m_x0) / t);
}

SimpleWave::SimpleWave(std::function<Real(Real)> h0, std::function<Real(Real)> dh0, Real g, Real H)
    : m_h0(std::move(h0)), m_dh0(std::move(dh0)), m_g(g), m_cbar(std::sqrt(g * H)) {
    if (!(g > 0) || !(H > 0)) throw InputError("simple wave: g and H must be positive");
}

Real SimpleWave::initial_velocity(Real x) const { return 2 * (std::sqrt(m_g * m_h0(x)) - m_cbar); }

Real SimpleWave::breaking_time(Real lo, Real hi) const {
    // -3 c0' sampled finely, then refined by golden-section search around the best sample.
    auto slope = [&](Real x) { return -3 * std::sqrt(m_g) * m_dh0(x) / (2 * std::sqrt(m_h0(x))); };
    const int n = 20000;
    Real best = -std::numeric_limits<Real>::infinity(), xb = lo;
    for (int i = 0; i <= n; ++i) {
        const Real x = lo + (hi - lo) * Real(i) / n;
        const Real s = slope(x);
        if (s > best) best = s, xb = x;
    }
    Real a = std::max(lo, xb - (hi - lo) / n), b = std::min(hi, xb + (hi - lo) / n);
    const Real gr = 0.5 * (std::sqrt(5.0) - 1);
    for (int it = 0; it < 100; ++it) {
        const Real c = b - gr * (b - a), d = a + gr * (b - a);
        if (slope(c) > slope(d))
            b = d;
        else
            a = c;
    }
    best = std::max(best, slope(0.5 * (a + b)));
    return best > 0 ? 1 / best : std::numeric_limits<Real>::infinity();
}

Real SimpleWave::foot(Real x, Real t) const {
    auto c0 = [&](Real s) { return std::sqrt(m_g * m_h0(s)); };
    auto F = [&](Real s) { return s + (3 * c0(s) - 2 * m_cbar) * t - x; };
    auto dF = [&](Real s) {
        return 1 + 3 * t * std::sqrt(m_g) * m_dh0(s) / (2 * std::sqrt(m_h0(s)));
    };
    Real xi = x - (3 * c0(x) - 2 * m_cbar) * t;
    // F is increasing before breaking: Newton, with a bisection bracket as a safeguard.
    Real lo = xi, hi = xi, step = 1e-3 * (1 + std::abs(xi));
    while (F(lo) > 0) lo -= step, step *= 2;
    step = 1e-3 * (1 + std::abs(xi));
    while (F(hi) < 0) hi += step, step *= 2;
    xi = std::clamp(xi, lo, hi);
    for (int it = 0; it < 200; ++it) {
        const Real f = F(xi);
        if (f == 0) break;
        if (f < 0)
            lo = xi;
        else
            hi = xi;
        const Real d = dF(xi);
        Real next = d > 0 ? xi - f / d : 0.5 * (lo + hi);
        if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - xi) <= 1e-15 * (1 + std::abs(xi))) {
            xi = next;
            break;
        }
        xi = next;
    }
    return xi;
}

ShallowWaterState SimpleWave::sample(Real x, Real t) const {
    const Real h = m_h0(foot(x, t));
    return {h, 2 * (std::sqrt(m_g * h) - m_cbar)};
}

ThackerBowl::ThackerBowl(Real a, Real h0, Real B, Real g)
    : m_a(a), m_h0(h0), m_B(B), m_g(g), m_omega(std::sqrt(2 * g * h0) / a) {
    if (!(a > 0) || !(h0 > 0) || !(g > 0))
        throw InputError("Thacker bowl: a, h0 and g must be positive");
}

Real ThackerBowl::period() const { return 2 * std::acos(-1.0) / m_omega; }

Real ThackerBowl::displacement(Real t) const { return m_B / m_omega * (1 - std::cos(m_omega * t)); }

std::pair<Real, Real> ThackerBowl::shorelines(Real t) const {
    const Real shift = m_B / m_omega * std::cos(m_omega * t);
    return {-m_a - shift, m_a - shift};
}

ShallowWaterState ThackerBowl::sample(Real x, Real t) const {
    const Real s = x + m_B / m_omega * std::cos(m_omega * t);
    const Real h = m_h0 - m_h0 / (m_a * m_a) * s * s;
    if (h <= 0) return {};
    return {h, m_B * std::sin(m_omega * t)};
}

} // namespace particula::exact
