#include "particula/exact/euler_riemann.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::exact {

namespace {

struct Branch {
    Real f;
    Real df;
};

// Toro (4.6)-(4.7) for one side.  A cold side (pK = 0) only ever meets p >= pK, the shock branch.
Branch side_function(Real p, const EulerState &s, Real c, Real g) {
    if (p > s.p || s.p <= 0) {
        const Real a = 2 / ((g + 1) * s.rho);
        const Real b = (g - 1) / (g + 1) * s.p;
        const Real q = std::sqrt(a / (p + b));
        return {(p - s.p) * q, q * (1 - (p - s.p) / (2 * (b + p)))};
    }
    const Real ratio = p / s.p;
    return {2 * c / (g - 1) * (std::pow(ratio, (g - 1) / (2 * g)) - 1),
            std::pow(ratio, -(g + 1) / (2 * g)) / (s.rho * c)};
}

// Toro's adaptive initial guess (§9.5.1): the primitive-variable guess where it is safe, else
// the two-rarefaction or two-shock approximation.
Real initial_guess(const EulerState &l, const EulerState &r, Real cl, Real cr, Real g) {
    const Real ppv =
        std::max<Real>(0, (l.p + r.p) / 2 - (r.u - l.u) * (l.rho + r.rho) * (cl + cr) / 8);
    const Real pmin = std::min(l.p, r.p), pmax = std::max(l.p, r.p);
    if (pmin > 0 && pmax / pmin <= 2 && ppv >= pmin && ppv <= pmax) return ppv;
    if (ppv < pmin && pmin > 0) {
        const Real z = (g - 1) / (2 * g);
        const Real num = cl + cr - (g - 1) / 2 * (r.u - l.u);
        const Real den = cl / std::pow(l.p, z) + cr / std::pow(r.p, z);
        return std::pow(num / den, 1 / z);
    }
    const Real p0 = std::max<Real>(ppv, 1e-12 * std::max<Real>(pmax, 1));
    const Real gl = std::sqrt(2 / ((g + 1) * l.rho) / ((g - 1) / (g + 1) * l.p + p0));
    const Real gr = std::sqrt(2 / ((g + 1) * r.rho) / ((g - 1) / (g + 1) * r.p + p0));
    return std::max<Real>((gl * l.p + gr * r.p - (r.u - l.u)) / (gl + gr), 0);
}

void check_state(const EulerState &s, const char *side) {
    if (!std::isfinite(s.rho) || !std::isfinite(s.u) || !std::isfinite(s.p) || s.rho < 0 || s.p < 0)
        throw InputError(fmt::format("Euler Riemann problem: the {} state (rho = {}, u = {}, p = "
                                     "{}) must be finite with rho >= 0 and p >= 0",
                                     side, s.rho, s.u, s.p));
    if (s.rho == 0 && s.p != 0)
        throw InputError(fmt::format("Euler Riemann problem: the {} state has p = {} but no "
                                     "density; a vacuum needs rho = p = 0",
                                     side, s.p));
}

} // namespace

EulerRiemann::EulerRiemann(EulerState left, EulerState right, Real gamma, Real x0, Real tolerance)
    : m_l(left), m_r(right), m_gamma(gamma), m_x0(x0) {
    if (!(gamma > 1) || !std::isfinite(gamma))
        throw InputError(fmt::format("Euler Riemann problem: gamma = {} must be > 1", gamma));
    if (!std::isfinite(x0)) throw InputError("Euler Riemann problem: x0 must be finite");
    if (!(tolerance > 0)) throw InputError("Euler Riemann problem: the tolerance must be > 0");
    check_state(left, "left");
    check_state(right, "right");
    if (left.rho == 0 && right.rho == 0)
        throw InputError(
            "Euler Riemann problem: both states are vacuum; there is nothing to solve");
    const Real g = gamma;
    m_cl = left.rho > 0 ? std::sqrt(g * left.p / left.rho) : 0;
    m_cr = right.rho > 0 ? std::sqrt(g * right.p / right.rho) : 0;
    const Real g1 = 2 / (g - 1);

    // Toro §4.6: vacuum on one side, or generated between two rarefactions.
    if (right.rho == 0) {
        m_vacuum = true;
        m_left_head = left.u - m_cl;
        m_left_tail = left.u + g1 * m_cl;
        m_right_tail = m_right_head = m_u_star = m_left_tail;
        return;
    }
    if (left.rho == 0) {
        m_vacuum = true;
        m_right_head = right.u + m_cr;
        m_right_tail = right.u - g1 * m_cr;
        m_left_head = m_left_tail = m_u_star = m_right_tail;
        return;
    }
    const Real du = right.u - left.u;
    if (g1 * (m_cl + m_cr) <= du) {
        m_vacuum = true;
        m_left_head = left.u - m_cl;
        m_left_tail = left.u + g1 * m_cl;
        m_right_tail = right.u - g1 * m_cr;
        m_right_head = right.u + m_cr;
        m_u_star = (m_left_tail + m_right_tail) / 2;
        return;
    }

    // Newton on f(p) = 0, kept inside a bracket [lo, hi] with f(lo) < 0 < f(hi) and bisecting
    // whenever a step would leave it: f is increasing and concave, f(0) < 0 without vacuum.
    Real lo = 0, hi = std::max({left.p, right.p, Real(1e-300)});
    while (pressure_function(hi) <= 0) hi *= 2;
    Real p = std::clamp(initial_guess(left, right, m_cl, m_cr, g), lo, hi);
    if (!(p > 0)) p = hi / 2;
    bool converged = false;
    for (m_iterations = 1; m_iterations <= 300; ++m_iterations) {
        const Branch bl = side_function(p, left, m_cl, g);
        const Branch br = side_function(p, right, m_cr, g);
        const Real f = bl.f + br.f + du;
        if (f < 0)
            lo = p;
        else
            hi = p;
        Real next = p - f / (bl.df + br.df);
        if (!(next > lo && next < hi)) next = (lo + hi) / 2;
        const Real change = 2 * std::abs(next - p) / (next + p);
        p = next;
        if (change < tolerance || hi - lo <= 4 * 1e-16 * hi) {
            converged = true;
            break;
        }
    }
    if (!converged)
        throw RunError(fmt::format("Euler Riemann problem: Newton for p* did not converge (last "
                                   "p = {})",
                                   p));
    m_p_star = p;
    const Branch bl = side_function(p, left, m_cl, g);
    const Branch br = side_function(p, right, m_cr, g);
    m_u_star = (left.u + right.u) / 2 + (br.f - bl.f) / 2;

    const Real gr = (g - 1) / (g + 1), z = (g - 1) / (2 * g);
    if (p > left.p) {
        m_left_wave = EulerWave::shock;
        m_rho_star_l = left.rho * (p + gr * left.p) / (gr * p + left.p);
        m_left_head = m_left_tail =
            left.u - std::sqrt(((g + 1) * p + (g - 1) * left.p) / (2 * left.rho));
    } else {
        m_left_wave = EulerWave::rarefaction;
        m_rho_star_l = left.rho * std::pow(p / left.p, 1 / g);
        m_left_head = left.u - m_cl;
        m_left_tail = m_u_star - m_cl * std::pow(p / left.p, z);
    }
    if (p > right.p) {
        m_right_wave = EulerWave::shock;
        m_rho_star_r = right.rho * (p + gr * right.p) / (gr * p + right.p);
        m_right_head = m_right_tail =
            right.u + std::sqrt(((g + 1) * p + (g - 1) * right.p) / (2 * right.rho));
    } else {
        m_right_wave = EulerWave::rarefaction;
        m_rho_star_r = right.rho * std::pow(p / right.p, 1 / g);
        m_right_head = right.u + m_cr;
        m_right_tail = m_u_star + m_cr * std::pow(p / right.p, z);
    }
}

Real EulerRiemann::pressure_function(Real p) const {
    return side_function(p, m_l, m_cl, m_gamma).f + side_function(p, m_r, m_cr, m_gamma).f +
           (m_r.u - m_l.u);
}

EulerPoint EulerRiemann::point(Real rho, Real u, Real p) const {
    return {rho, u, p, rho > 0 ? p / ((m_gamma - 1) * rho) : 0};
}

EulerPoint EulerRiemann::left_fan(Real xi) const {
    const Real g = m_gamma;
    const Real b = 2 / (g + 1) + (g - 1) / ((g + 1) * m_cl) * (m_l.u - xi);
    return point(m_l.rho * std::pow(b, 2 / (g - 1)),
                 2 / (g + 1) * (m_cl + (g - 1) / 2 * m_l.u + xi),
                 m_l.p * std::pow(b, 2 * g / (g - 1)));
}

EulerPoint EulerRiemann::right_fan(Real xi) const {
    const Real g = m_gamma;
    const Real b = 2 / (g + 1) - (g - 1) / ((g + 1) * m_cr) * (m_r.u - xi);
    return point(m_r.rho * std::pow(b, 2 / (g - 1)),
                 2 / (g + 1) * (-m_cr + (g - 1) / 2 * m_r.u + xi),
                 m_r.p * std::pow(b, 2 * g / (g - 1)));
}

EulerPoint EulerRiemann::sample_xi(Real xi) const {
    if (m_vacuum) {
        // Left gas up to its vacuum front, right gas from its front on, vacuum between.
        if (m_l.rho > 0 && xi < m_left_tail) {
            if (xi < m_left_head) return point(m_l.rho, m_l.u, m_l.p);
            return left_fan(xi);
        }
        if (m_r.rho > 0 && xi >= m_right_tail) {
            if (xi >= m_right_head) return point(m_r.rho, m_r.u, m_r.p);
            return right_fan(xi);
        }
        return {0, 0, 0, 0};
    }
    if (xi <= m_u_star) {
        if (xi < m_left_head) return point(m_l.rho, m_l.u, m_l.p);
        if (m_left_wave == EulerWave::shock || xi >= m_left_tail)
            return point(m_rho_star_l, m_u_star, m_p_star);
        return left_fan(xi);
    }
    if (xi > m_right_head) return point(m_r.rho, m_r.u, m_r.p);
    if (m_right_wave == EulerWave::shock || xi <= m_right_tail)
        return point(m_rho_star_r, m_u_star, m_p_star);
    return right_fan(xi);
}

EulerPoint EulerRiemann::sample(Real x, Real t) const {
    if (t <= 0) {
        const EulerState &s = x < m_x0 ? m_l : m_r;
        return point(s.rho, s.u, s.p);
    }
    return sample_xi((x - m_x0) / t);
}

} // namespace particula::exact
