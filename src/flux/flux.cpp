#include "particula/flux/flux.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>

#include "particula/core/error.hpp"
#include "particula/core/quadrature.hpp"

namespace particula::flux {

namespace {

int sign_of(Real v) { return (v > 0) - (v < 0); }

} // namespace

Flux::Flux(UserFlux flux, std::string text) : m_value(std::move(flux)), m_name(std::move(text)) {}

Flux Flux::user(std::function<Jet(Real)> jet, std::string text) {
    Flux flux(UserFlux{std::move(jet)}, std::move(text));
    // Quadratic if f''' vanishes and f'' is the same at sample points spread over [-4, 4].
    bool quadratic = true;
    const Real c = flux.jet(0)[2];
    for (int k = -8; k <= 8 && quadratic; ++k) {
        const Jet j = flux.jet(Real(k) * Real(0.5) + Real(0.1));
        quadratic = j[3] == 0 && j[2] == c;
    }
    flux.m_quadratic = quadratic && c != 0;
    return flux;
}

const std::vector<std::string> &Flux::names() {
    static const std::vector<std::string> list(AllFluxes::names.begin(), AllFluxes::names.end());
    return list;
}

Real Flux::average(Real u1, Real u2) const {
    if (m_quadratic || u1 == u2) return Real(0.5) * (u1 + u2);
    const Real d = u2 - u1;
    const Real m = Real(0.5) * (u1 + u2);
    Real a;
    if (std::abs(d) <= Real(1e-2) * (1 + std::abs(m))) {
        // Integral form a = m + int f''(m+s) s ds / int f''(m+s) ds: no cancellation.
        const Real half = Real(0.5) * d;
        Real num = 0, den = 0;
        for (std::size_t k = 0; k < 4; ++k) {
            const Real s = half * gauss8_nodes[k];
            const Real gp = d2f(m + s);
            const Real gm = d2f(m - s);
            num += gauss8_weights[k] * (gp - gm) * s;
            den += gauss8_weights[k] * (gp + gm);
        }
        a = den != 0 ? m + num / den : m;
    } else {
        const Jet j1 = jet(u1);
        const Jet j2 = jet(u2);
        const Real dc = j2[1] - j1[1];
        if (dc == 0) return m;
        a = ((j2[1] * u2 - j2[0]) - (j1[1] * u1 - j1[0])) / dc;
    }
    // Lemma 2 of the paper: a lies between u1 and u2; clamp the last rounding.
    return std::clamp(a, std::min(u1, u2), std::max(u1, u2));
}

Real Flux::inverse_speed(Real s, Real u1, Real u2) const {
    Real lo = std::min(u1, u2), hi = std::max(u1, u2);
    const Real clo = df(lo), chi = df(hi);
    if (clo == chi) return Real(0.5) * (lo + hi);
    if (m_quadratic) return std::clamp(lo + (s - clo) / (chi - clo) * (hi - lo), lo, hi);
    const bool increasing = chi > clo;
    if (increasing ? s <= clo : s >= clo) return lo;
    if (increasing ? s >= chi : s <= chi) return hi;
    // Newton on f'(v) = s, kept inside a bracket that bisection shrinks when Newton strays.
    Real v = lo + (s - clo) / (chi - clo) * (hi - lo);
    for (int it = 0; it < 200; ++it) {
        const Jet j = jet(v);
        const Real g = j[1] - s;
        if (g == 0) return v;
        if ((g > 0) == increasing)
            hi = v;
        else
            lo = v;
        Real next = j[2] != 0 ? v - g / j[2] : Real(0.5) * (lo + hi);
        if (!(next > lo && next < hi)) next = Real(0.5) * (lo + hi);
        if (std::abs(next - v) <= 2 * std::numeric_limits<Real>::epsilon() * std::abs(v) ||
            hi - lo <=
                2 * std::numeric_limits<Real>::epsilon() * std::max(std::abs(lo), std::abs(hi)))
            return next;
        v = next;
    }
    return v;
}

Real Flux::interpolant(Real x, Real x1, Real u1, Real x2, Real u2) const {
    if (u1 == u2 || x1 == x2) return u1;
    const Real lambda = (x - x1) / (x2 - x1);
    if (m_quadratic) return u1 + lambda * (u2 - u1);
    const Real c1 = df(u1), c2 = df(u2);
    return inverse_speed(c1 + lambda * (c2 - c1), u1, u2);
}

Real Flux::shock_speed(Real ul, Real ur) const {
    const Real d = ur - ul;
    const Real m = Real(0.5) * (ul + ur);
    if (m_quadratic) return df(m);
    if (std::abs(d) <= Real(1e-2) * (1 + std::abs(m))) {
        // Mean of f' over [uL, uR] by Gauss quadrature.
        const Real half = Real(0.5) * d;
        Real s = 0;
        for (std::size_t k = 0; k < 4; ++k) {
            const Real o = half * gauss8_nodes[k];
            s += gauss8_weights[k] * (df(m + o) + df(m - o));
        }
        return Real(0.5) * s;
    }
    return (f(ur) - f(ul)) / d;
}

std::vector<Real> Flux::critical_points(Real lo, Real hi) const {
    std::vector<Real> out;
    auto keep = [&](Real u) {
        if (u > lo && u < hi) out.push_back(u);
    };
    // A built-in flux knows where f' = 0; a user flux is sampled.
    const bool known = std::visit(
        [&](const auto &flux) {
            if constexpr (std::is_same_v<std::decay_t<decltype(flux)>, UserFlux>) {
                return false;
            } else {
                for (Real u : flux.critical) keep(u);
                return true;
            }
        },
        m_value);
    if (known) return out;
    constexpr int n = 64;
    Real a = lo, ga = df(lo);
    for (int k = 1; k <= n; ++k) {
        const Real b = lo + (hi - lo) * Real(k) / n;
        const Real gb = df(b);
        if (sign_of(ga) * sign_of(gb) < 0) {
            Real l = a, r = b, gl = ga;
            for (int it = 0; it < 200 && r - l > 0; ++it) {
                const Real c = Real(0.5) * (l + r);
                if (c <= l || c >= r) break;
                const Real gc = df(c);
                if (sign_of(gc) == sign_of(gl)) {
                    l = c;
                    gl = gc;
                } else {
                    r = c;
                }
            }
            keep(Real(0.5) * (l + r));
        } else if (gb == 0 && k < n) {
            keep(b);
        }
        a = b;
        ga = gb;
    }
    return out;
}

Real Flux::godunov(Real ul, Real ur) const {
    if (ul == ur) return f(ul);
    const Real lo = std::min(ul, ur), hi = std::max(ul, ur);
    const bool take_min = ul < ur;
    Real best = f(ul);
    auto consider = [&](Real u) {
        const Real v = f(u);
        best = take_min ? std::min(best, v) : std::max(best, v);
    };
    consider(ur);
    for (Real u : critical_points(lo, hi)) consider(u);
    return best;
}

Curvature Flux::curvature(Real lo, Real hi) const {
    constexpr int n = 65;
    bool pos = false, neg = false;
    for (int k = 0; k <= n; ++k) {
        const Real g = d2f(lo + (hi - lo) * Real(k) / n);
        pos = pos || g > 0;
        neg = neg || g < 0;
    }
    if (kink(lo, hi)) return Curvature::kink;
    if (pos && neg) return Curvature::mixed;
    if (pos) return Curvature::convex;
    if (neg) return Curvature::concave;
    return Curvature::linear;
}

std::optional<std::array<Real, 2>> Flux::kink(Real lo, Real hi) const {
    // Across a piece [a, b] the change of f' is the integral of f'' (Simpson's rule, exact for
    // a cubic f and within O((b - a)^4) of the change for a smooth one); a jump of f' that f''
    // does not account for is a kink (|u - c|, max(u, u^2), ...).
    constexpr int n = 65;
    Real scale = 0;
    for (int k = 0; k <= n; ++k)
        scale = std::max(scale, std::abs(df(lo + (hi - lo) * Real(k) / n)));
    for (int k = 0; k < n; ++k) {
        const Real a = lo + (hi - lo) * Real(k) / n, b = lo + (hi - lo) * Real(k + 1) / n;
        const Real change = df(b) - df(a);
        const Real simpson = (b - a) / 6 * (d2f(a) + 4 * d2f(Real(0.5) * (a + b)) + d2f(b));
        const Real tolerance =
            Real(0.1) * (std::abs(change) + std::abs(simpson)) + Real(1e-6) * scale;
        if (std::abs(change - simpson) > tolerance) return std::array<Real, 2>{a, b};
    }
    return std::nullopt;
}

std::vector<Real> Flux::inflections(Real lo, Real hi) const {
    constexpr int n = 64;
    std::vector<Real> out;
    Real a = lo;
    int sa = sign_of(d2f(lo));
    for (int k = 1; k <= n; ++k) {
        const Real b = lo + (hi - lo) * Real(k) / n;
        const int sb = sign_of(d2f(b));
        if (sb == 0) continue; // decide at the next sample with a sign
        if (sa != 0 && sa != sb) {
            Real l = a, r = b;
            for (int it = 0; it < 200; ++it) {
                const Real c = Real(0.5) * (l + r);
                if (c <= l || c >= r) break;
                const int sc = sign_of(d2f(c));
                if (sc == 0) {
                    l = r = c;
                    break;
                }
                if (sc == sa)
                    l = c;
                else
                    r = c;
            }
            out.push_back(Real(0.5) * (l + r));
        }
        a = b;
        sa = sb;
    }
    return out;
}

} // namespace particula::flux
