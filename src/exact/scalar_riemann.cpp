#include "particula/exact/scalar_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::exact {

namespace {

struct HullPiece {
    Real lo, hi;
    bool chord; ///< a straight segment of the hull (a shock); otherwise the hull is h itself
};

// Bisection of a nondecreasing function g on [a, b]: the point where it changes sign, to
// round-off; a or b where g has one sign on the whole interval.
template <class G>
Real bisect(G g, Real a, Real b) {
    if (g(a) >= 0) return a;
    if (g(b) < 0) return b;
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

Real ulp_scale(Real lo, Real hi) {
    return 64 * std::numeric_limits<Real>::epsilon() *
           std::max({Real(1), std::abs(lo), std::abs(hi)});
}

// The points in (a, b) where f' jumps (|u - c| at c), each narrowed to round-off by the
// Simpson test of Flux::kink on ever finer pieces; a piece that stops failing the test before
// it reaches round-off is a steep but smooth f'' and no kink.
std::vector<Real> kinks(const flux::Flux &flux, Real a, Real b) {
    constexpr std::size_t max_kinks = 64;
    std::vector<Real> out;
    Real from = a;
    while (from < b) {
        const auto piece = flux.kink(from, b);
        if (!piece) break;
        Real lo = (*piece)[0], hi = (*piece)[1];
        bool found = false;
        for (int it = 0; it < 64; ++it) {
            if (hi - lo <= ulp_scale(lo, hi)) {
                found = true;
                break;
            }
            const auto finer = flux.kink(lo, hi);
            if (!finer) break;
            lo = (*finer)[0];
            hi = (*finer)[1];
        }
        if (found) out.push_back(Real(0.5) * (lo + hi));
        if (out.size() > max_kinks)
            throw InputError(fmt::format("exact Riemann solution: flux '{}' has more than {} "
                                         "kinks between {} and {}",
                                         flux.name(), max_kinks, a, b));
        from = hi;
    }
    return out;
}

enum class Shape { convex, other };

// Pieces of [a, b] between inflection points and kinks, each convex or not (concave or
// linear) for h = sigma f.
struct Pieces {
    std::vector<Real> ends; ///< a, the breakpoints, b
    std::vector<Shape> shape;
};

Pieces split(const flux::Flux &flux, Real sigma, Real a, Real b) {
    std::vector<Real> cuts = flux.inflections(a, b);
    const std::vector<Real> k = kinks(flux, a, b);
    cuts.insert(cuts.end(), k.begin(), k.end());
    std::sort(cuts.begin(), cuts.end());
    Pieces p;
    p.ends.push_back(a);
    for (Real c : cuts)
        if (c > p.ends.back() + ulp_scale(c, p.ends.back()) && c < b - ulp_scale(c, b))
            p.ends.push_back(c);
    p.ends.push_back(b);
    for (std::size_t i = 0; i + 1 < p.ends.size(); ++i) {
        constexpr int probes = 16;
        bool pos = false, neg = false;
        for (int q = 1; q < probes; ++q) {
            const Real u = p.ends[i] + (p.ends[i + 1] - p.ends[i]) * Real(q) / probes;
            const Real c = sigma * flux.d2f(u);
            pos = pos || c > 0;
            neg = neg || c < 0;
        }
        if (pos && neg)
            throw InputError(fmt::format(
                "exact Riemann solution: flux '{}' changes curvature more often between {} and "
                "{} than its inflection points found on 64 samples say",
                flux.name(), p.ends[i], p.ends[i + 1]));
        p.shape.push_back(pos ? Shape::convex : Shape::other);
    }
    return p;
}

// The sampled lower hull: h sampled densely on every convex piece and at the ends of the
// others (a concave or linear piece lies on or above its chord), and the lower convex hull of
// those points (Andrew's monotone chain).  Returns the hull's vertices as indices into u.
struct Samples {
    std::vector<Real> u, h;
    std::vector<int> piece; ///< for interval [u_k, u_k+1]: its convex piece, or -1
};

Samples sample(const flux::Flux &flux, Real sigma, const Pieces &p) {
    constexpr int per_piece = 256;
    Samples s;
    auto add = [&](Real u) {
        s.u.push_back(u);
        s.h.push_back(sigma * flux.f(u));
    };
    add(p.ends.front());
    for (std::size_t i = 0; i + 1 < p.ends.size(); ++i) {
        const bool convex = p.shape[i] == Shape::convex;
        const int n = convex ? per_piece : 1;
        for (int k = 1; k <= n; ++k) {
            add(k == n ? p.ends[i + 1] : p.ends[i] + (p.ends[i + 1] - p.ends[i]) * Real(k) / n);
            s.piece.push_back(convex ? int(i) : -1);
        }
    }
    return s;
}

std::vector<std::size_t> hull_vertices(const Samples &s) {
    std::vector<std::size_t> v;
    for (std::size_t k = 0; k < s.u.size(); ++k) {
        while (v.size() >= 2) {
            const std::size_t o = v[v.size() - 2], m = v.back();
            const Real cross =
                (s.u[m] - s.u[o]) * (s.h[k] - s.h[o]) - (s.h[m] - s.h[o]) * (s.u[k] - s.u[o]);
            if (cross > 0) break;
            v.pop_back();
        }
        v.push_back(k);
    }
    return v;
}

// Lower convex hull of h = sigma f on [a, b], for any number of inflection points and kinks.
// Where the sampled hull follows a convex piece it is h itself; its chords are moved to where
// they touch h (the tangency condition h'(t) (q - t) = h(q) - h(t), by bisection; a chord
// touching at both ends by alternating the two), so that the shocks' states and speeds hold
// to round-off, not to the sampling.
std::vector<HullPiece> lower_hull(const flux::Flux &flux, Real sigma, Real a, Real b) {
    const Pieces p = split(flux, sigma, a, b);
    const Samples s = sample(flux, sigma, p);
    const std::vector<std::size_t> v = hull_vertices(s);
    auto h = [&](Real u) { return sigma * flux.f(u); };
    auto dh = [&](Real u) { return sigma * flux.df(u); };

    // Edges of the sampled hull: curves (inside one convex piece) and chords.
    std::vector<Real> at(v.size());
    std::vector<bool> chord(v.size() - 1);
    for (std::size_t e = 0; e < v.size(); ++e) at[e] = s.u[v[e]];
    for (std::size_t e = 0; e + 1 < v.size(); ++e) {
        const int first = s.piece[v[e]];
        bool curve = first >= 0;
        for (std::size_t k = v[e]; curve && k < v[e + 1]; ++k) curve = s.piece[k] == first;
        chord[e] = !curve;
    }
    // A chord's end at a vertex that a convex piece holds is moved to where it touches h in
    // that piece; ends at a, b and at concave kinks stay.
    auto touch = [&](Real u, Real other, bool left) {
        Real best = u, shift = std::numeric_limits<Real>::infinity();
        for (std::size_t i = 0; i < p.shape.size(); ++i) {
            const Real lo = p.ends[i], hi = p.ends[i + 1];
            if (p.shape[i] != Shape::convex || u < lo || u > hi) continue;
            if (left ? lo >= other : hi <= other) continue;
            const Real t =
                left ? bisect([&](Real w) { return dh(w) * (other - w) - (h(other) - h(w)); }, lo,
                              std::min(hi, other))
                     : bisect([&](Real w) { return dh(w) * (w - other) - (h(w) - h(other)); },
                              std::max(lo, other), hi);
            if (std::abs(t - u) < shift) {
                shift = std::abs(t - u);
                best = t;
            }
        }
        return best;
    };
    for (int sweep = 0; sweep < 100; ++sweep) {
        Real moved = 0;
        for (std::size_t e = 0; e + 1 < v.size(); ++e) {
            if (!chord[e]) continue;
            const Real l = touch(at[e], at[e + 1], true);
            const Real r = touch(at[e + 1], l, false);
            moved = std::max({moved, std::abs(l - at[e]), std::abs(r - at[e + 1])});
            at[e] = l;
            at[e + 1] = r;
        }
        if (moved <= ulp_scale(a, b)) break;
    }
    // The pieces, curves split at the breakpoints (the waves' speeds jump at a kink) and
    // merged within one convex piece.
    std::vector<HullPiece> out;
    auto push = [&](Real lo, Real hi, bool is_chord) {
        if (!(hi > lo)) return;
        if (!out.empty() && !is_chord && !out.back().chord && out.back().hi == lo) {
            const auto next = std::upper_bound(p.ends.begin(), p.ends.end(), out.back().lo);
            if (next == p.ends.end() || *next >= hi) {
                out.back().hi = hi;
                return;
            }
        }
        out.push_back({lo, hi, is_chord});
    };
    for (std::size_t e = 0; e + 1 < v.size(); ++e) {
        if (chord[e]) {
            push(at[e], at[e + 1], true);
            continue;
        }
        Real lo = at[e];
        for (Real c : p.ends)
            if (c > lo && c < at[e + 1]) {
                push(lo, c, false);
                lo = c;
            }
        push(lo, at[e + 1], false);
    }
    return out;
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
