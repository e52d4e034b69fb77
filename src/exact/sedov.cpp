#include "particula/exact/sedov.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::exact {

namespace {

using Profile = Sedov::Profile;

// Logarithms of Kamm & Timmes' x1..x4 at V = v0 + exp(s); x2 = b (c V - 1) = b c (V - v0)
// because c v0 = 1, which is what keeps the centre free of cancellation.
struct At {
    Real dv, v, l1, l2, l3, l4;
};

At at(const Profile &P, Real s) {
    At r;
    r.dv = std::exp(s);
    r.v = P.v0 + r.dv;
    r.l1 = std::log(P.a * r.v);
    r.l2 = P.ln_bc + s;
    r.l3 = std::log(P.d * (1 - P.e * r.v));
    r.l4 = std::log(P.b * (1 - Real(P.j + 2) * r.v / 2));
    return r;
}

Real ln_lambda(const Profile &P, const At &x) { return -P.a0 * x.l1 - P.a2 * x.l2 - P.a1 * x.l3; }

// d ln(lambda) / ds = (V - v0) d ln(lambda)/dV.
Real dln_lambda_ds(const Profile &P, const At &x) {
    return -P.a0 * x.dv / x.v - P.a2 + P.a1 * P.e * x.dv / (1 - P.e * x.v);
}

// log1p(e x)/e, and its limit x at e = 0.
Real log1p_ratio(Real x, Real e) { return e == 0 ? x : std::log1p(e * x) / e; }

// u/u2, rho/rho2, p/p2 at the point x (omega = 0).  Kamm & Timmes' exponents a4 and a5 carry
// 1/denom3, denom3 = j (2 - gamma); their combination a4 l3 + a5 l4 is rewritten as
// j (k1 l3 + 2 (l3 - l4)/denom3) with k1 = (xg2 a1 - 2)/denom3 in closed form and
// (l3 - l4)/denom3 from log1p, which is finite and accurate through gamma = 2.
SedovPoint profiles(const Profile &P, const At &x) {
    const Real ll = ln_lambda(P, x);
    const Real l34 = log1p_ratio(-2 / P.dd, P.denom3) +
                     log1p_ratio(x.v / (2 * (1 - Real(P.j + 2) * x.v / 2)), P.denom3);
    const Real a45 = P.j * (P.k1 * x.l3 + 2 * l34); // a4 l3 + a5 l4
    SedovPoint w;
    w.u = std::exp(x.l1 + ll);
    w.rho = std::exp(P.a3 * x.l2 + a45);
    w.p = std::exp(P.a0 * P.j * x.l1 + a45 - 2 * P.a1 * x.l3 + x.l4);
    return w;
}

// Gauss-Legendre, 10 points on [-1, 1] (positive half).
constexpr std::array<Real, 5> kGlX{0.14887433898163122, 0.43339539412924721, 0.67940956829902444,
                                   0.86506336668898454, 0.97390652851717174};
constexpr std::array<Real, 5> kGlW{0.29552422471475298, 0.26926671930999652, 0.21908636251598201,
                                   0.14945134915058036, 0.066671344308688069};

// ln(lambda) ~ -a2 s + c0 as s -> -inf (V -> v0).
Real asymptote_c0(const Profile &P) {
    return -P.a0 * std::log(P.a * P.v0) - P.a2 * P.ln_bc - P.a1 * std::log(P.d * (1 - P.e * P.v0));
}

// The s at which ln(lambda) = target (< 0): a bracket from the asymptote, then Newton kept in
// the bracket (ln lambda is increasing in s).
Real solve_s(const Profile &P, Real target) {
    const Real slope = -P.a2; // > 0
    Real hi = P.s_max;
    Real lo = std::min((target - asymptote_c0(P)) / slope, hi) - 1;
    for (int k = 0; ln_lambda(P, at(P, lo)) > target; ++k) {
        lo -= Real(2) * (1 + std::abs(lo - hi));
        if (k > 60) throw RunError("Sedov solution: no bracket for the similarity variable");
    }
    Real s = std::clamp((target - asymptote_c0(P)) / slope, lo, hi);
    for (int it = 0; it < 200; ++it) {
        const At x = at(P, s);
        const Real f = ln_lambda(P, x) - target;
        if (f < 0)
            lo = s;
        else
            hi = s;
        Real next = s - f / dln_lambda_ds(P, x);
        if (!(next > lo && next < hi)) next = (lo + hi) / 2;
        const Real change = std::abs(next - s);
        s = next;
        if (change <= 1e-15 * (1 + std::abs(s)) || hi - lo <= 1e-15 * (1 + std::abs(s))) break;
    }
    return s;
}

Real sigma(int j) {
    if (j == 1) return 1; // Kamm & Timmes' one-sided planar convention
    if (j == 2) return 2 * std::numbers::pi;
    return 4 * std::numbers::pi;
}

// alpha = sigma_j int_0^1 [ b/2 g V^2 lambda^(j+1) + 8 h lambda^(j-1) / (g+ g- xg2^2) ] dlambda,
// taken over s with dlambda = lambda (d ln lambda / ds) ds.
Real energy_integral(const Profile &P) {
    const int j = P.j;
    const Real g = P.g, gm = g - 1, gp = g + 1, xg2 = Real(j + 2);
    auto integrand = [&](Real s) {
        const At x = at(P, s);
        const Real lam = std::exp(ln_lambda(P, x));
        const SedovPoint w = profiles(P, x);
        const Real lj = std::pow(lam, j);
        const Real kin = P.b / 2 * w.rho * x.v * x.v * lj * lam * lam;
        const Real th = 8 * w.p * lj / (gp * gm * xg2 * xg2);
        return (kin + th) * dln_lambda_ds(P, x);
    };
    // Lower end where lambda^j < e^-40: the rest of the integral is below round-off.
    Real s_min = (-40 / Real(j) - asymptote_c0(P)) / (-P.a2) - 5;
    while (ln_lambda(P, at(P, s_min)) > -40 / Real(j)) s_min -= 10;
    auto composite = [&](int n) {
        const Real hw = (P.s_max - s_min) / (2 * n);
        Real sum = 0;
        for (int k = 0; k < n; ++k) {
            const Real m = s_min + (2 * k + 1) * hw;
            for (std::size_t i = 0; i < kGlX.size(); ++i)
                sum += kGlW[i] * (integrand(m - hw * kGlX[i]) + integrand(m + hw * kGlX[i]));
        }
        return sum * hw;
    };
    Real prev = composite(8);
    for (int n = 16; n <= (1 << 16); n *= 2) {
        const Real cur = composite(n);
        if (std::abs(cur - prev) <= 1e-13 * std::abs(cur)) return sigma(j) * cur;
        prev = cur;
    }
    throw RunError(fmt::format("Sedov solution: the energy integral did not converge (j = {}, "
                               "gamma = {})",
                               j, g));
}

Profile make_profile(int j, Real g) {
    Profile P;
    P.j = j;
    P.g = g;
    const Real gm = g - 1, gp = g + 1, xg2 = Real(j + 2);
    const Real denom2 = 2 * gm + j;
    const Real denom3 = j * (2 - g);
    P.v0 = 2 / (xg2 * g);
    P.v2 = 4 / (xg2 * gp);
    P.a0 = 2 / xg2;
    P.a2 = -gm / denom2;
    P.a1 = xg2 * g / (2 + j * gm) * (2 * (j * (2 - g)) / (g * xg2 * xg2) - P.a2);
    P.a3 = j / denom2;
    P.denom3 = denom3;
    // k1 = (xg2 a1 - 2)/denom3, with the factor gamma - 2 = -denom3/j divided out by hand.
    P.k1 = (2 - ((j * j + 4) * gm + 4 * j) / (j * denom2)) / (2 + j * gm);
    P.dd = j * (3 - g) + 2 * gm; // d/b = 1 - 2 denom3/dd
    P.a = xg2 * gp / 4;
    P.b = gp / gm;
    P.c = xg2 * g / 2;
    P.d = xg2 * gp / (xg2 * gp - 2 * (2 + j * gm));
    P.e = (2 + j * gm) / 2;
    P.ln_bc = std::log(P.b * P.c);
    P.s_max = std::log(P.v2 - P.v0);
    P.alpha = energy_integral(P);
    return P;
}

} // namespace

Sedov::Sedov(int j, Real gamma, Real energy, Real rho0, Real p_ambient)
    : m_j(j), m_gamma(gamma), m_energy(energy), m_rho0(rho0), m_p_ambient(p_ambient) {
    if (j < 1 || j > 3)
        throw InputError(fmt::format("Sedov solution: geometry j = {} must be 1 (planar), 2 "
                                     "(cylindrical) or 3 (spherical)",
                                     j));
    if (!(gamma > 1) || !std::isfinite(gamma))
        throw InputError(fmt::format("Sedov solution: gamma = {} must be > 1", gamma));
    // v2 < v* (the standard case) holds for every gamma in 1D and 2D and for gamma < 7 in 3D.
    if (j == 3 && gamma >= 7 - 1e-4)
        throw InputError(fmt::format("Sedov solution: gamma = {} >= 7 in spherical geometry is "
                                     "the singular or vacuum case, which is not implemented; "
                                     "use gamma < 7",
                                     gamma));
    if (!(energy > 0) || !std::isfinite(energy))
        throw InputError(fmt::format("Sedov solution: the energy {} must be > 0", energy));
    if (!(rho0 > 0) || !std::isfinite(rho0))
        throw InputError(fmt::format("Sedov solution: the density {} must be > 0", rho0));
    if (!(p_ambient >= 0) || !std::isfinite(p_ambient))
        throw InputError(
            fmt::format("Sedov solution: the ambient pressure {} must be >= 0", p_ambient));
    m_profile = make_profile(j, gamma);
    m_alpha = m_profile.alpha;
    const Real alpha_total = j == 1 ? 2 * m_alpha : m_alpha;
    m_xi0 = std::pow(alpha_total, -Real(1) / Real(j + 2));
}

Real Sedov::shock_radius(Real t) const {
    if (t <= 0) return 0;
    return m_xi0 * std::pow(m_energy * t * t / m_rho0, Real(1) / Real(m_j + 2));
}

Real Sedov::shock_speed(Real t) const {
    if (t <= 0) return std::numeric_limits<Real>::infinity();
    return Real(2) / Real(m_j + 2) * shock_radius(t) / t;
}

SedovPoint Sedov::similarity(Real lambda) const {
    if (lambda >= 1) return SedovPoint{1, 1, 1, 0};
    // At the centre s = -inf: exp gives V = v0 and the profiles their limits (u = rho = 0).
    const Real s =
        lambda > 0 ? solve_s(m_profile, std::log(lambda)) : -std::numeric_limits<Real>::infinity();
    return profiles(m_profile, at(m_profile, s));
}

SedovPoint Sedov::sample(Real r, Real t) const {
    const Real gm = m_gamma - 1, gp = m_gamma + 1;
    const SedovPoint ambient{m_rho0, 0, m_p_ambient, m_p_ambient / (gm * m_rho0)};
    if (t <= 0) return ambient;
    const Real r2 = shock_radius(t);
    const Real lambda = std::abs(r) / r2;
    if (lambda >= 1) return ambient;
    const Real us = shock_speed(t);
    const SedovPoint w = similarity(lambda);
    SedovPoint out;
    out.rho = m_rho0 * gp / gm * w.rho;
    out.u = 2 * us / gp * w.u;
    out.p = 2 * m_rho0 * us * us / gp * w.p;
    out.e = out.rho > 0 ? out.p / (gm * out.rho) : std::numeric_limits<Real>::infinity();
    return out;
}

} // namespace particula::exact
