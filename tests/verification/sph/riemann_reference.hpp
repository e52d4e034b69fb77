#pragma once
// A compact exact Riemann solver (Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", ch. 4) used only by these tests as an independent reference.
#include <cmath>
#include <stdexcept>

#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/settings.hpp"

namespace sph_test {

using particula::Real;
using particula::sph::ExactState;
using particula::sph::Primitive;

struct RiemannReference {
    Primitive l, r;
    Real g;
    Real cl, cr, ps, us;

    RiemannReference(Primitive left, Primitive right, Real gamma) : l(left), r(right), g(gamma) {
        cl = std::sqrt(g * l.p / l.rho);
        cr = std::sqrt(g * r.p / r.rho);
        Real p =
            std::max(1e-10, 0.5 * (l.p + r.p) - 0.125 * (r.v - l.v) * (l.rho + r.rho) * (cl + cr));
        for (int it = 0; it < 100; ++it) {
            Real fl, dl, fr, dr;
            f(p, l, cl, fl, dl);
            f(p, r, cr, fr, dr);
            const Real pn = std::max(1e-14, p - (fl + fr + r.v - l.v) / (dl + dr));
            const bool done = 2 * std::abs(pn - p) / (pn + p) < 1e-14;
            p = pn;
            if (done) break;
        }
        ps = p;
        Real fl, dl, fr, dr;
        f(ps, l, cl, fl, dl);
        f(ps, r, cr, fr, dr);
        us = 0.5 * (l.v + r.v) + 0.5 * (fr - fl);
    }

    void f(Real p, const Primitive &k, Real c, Real &fk, Real &dk) const {
        if (p > k.p) {
            const Real A = 2 / ((g + 1) * k.rho), B = (g - 1) / (g + 1) * k.p;
            const Real q = std::sqrt(A / (p + B));
            fk = (p - k.p) * q;
            dk = q * (1 - 0.5 * (p - k.p) / (B + p));
        } else {
            fk = 2 * c / (g - 1) * (std::pow(p / k.p, (g - 1) / (2 * g)) - 1);
            dk = 1 / (k.rho * c) * std::pow(p / k.p, -(g + 1) / (2 * g));
        }
    }

    ExactState sample(Real xi) const {
        const Real G = (g - 1) / (g + 1);
        Real rho, u, p;
        if (xi <= us) {
            if (ps > l.p) {
                const Real sl =
                    l.v - cl * std::sqrt((g + 1) / (2 * g) * ps / l.p + (g - 1) / (2 * g));
                if (xi < sl)
                    rho = l.rho, u = l.v, p = l.p;
                else
                    rho = l.rho * (ps / l.p + G) / (G * ps / l.p + 1), u = us, p = ps;
            } else {
                const Real csl = cl * std::pow(ps / l.p, (g - 1) / (2 * g));
                if (xi < l.v - cl)
                    rho = l.rho, u = l.v, p = l.p;
                else if (xi > us - csl)
                    rho = l.rho * std::pow(ps / l.p, 1 / g), u = us, p = ps;
                else {
                    const Real b = 2 / (g + 1) + (g - 1) / ((g + 1) * cl) * (l.v - xi);
                    rho = l.rho * std::pow(b, 2 / (g - 1));
                    u = 2 / (g + 1) * (cl + (g - 1) / 2 * l.v + xi);
                    p = l.p * std::pow(b, 2 * g / (g - 1));
                }
            }
        } else {
            if (ps > r.p) {
                const Real sr =
                    r.v + cr * std::sqrt((g + 1) / (2 * g) * ps / r.p + (g - 1) / (2 * g));
                if (xi > sr)
                    rho = r.rho, u = r.v, p = r.p;
                else
                    rho = r.rho * (ps / r.p + G) / (G * ps / r.p + 1), u = us, p = ps;
            } else {
                const Real csr = cr * std::pow(ps / r.p, (g - 1) / (2 * g));
                if (xi > r.v + cr)
                    rho = r.rho, u = r.v, p = r.p;
                else if (xi < us + csr)
                    rho = r.rho * std::pow(ps / r.p, 1 / g), u = us, p = ps;
                else {
                    const Real b = 2 / (g + 1) - (g - 1) / ((g + 1) * cr) * (r.v - xi);
                    rho = r.rho * std::pow(b, 2 / (g - 1));
                    u = 2 / (g + 1) * (-cr + (g - 1) / 2 * r.v + xi);
                    p = r.p * std::pow(b, 2 * g / (g - 1));
                }
            }
        }
        return {rho, u, p, p / ((g - 1) * rho)};
    }
};

/// The reference as the method's ExactSolution along x.
inline particula::sph::ExactSolution riemann_solution(Primitive l, Primitive r, Real gamma, Real x0,
                                                      Real lo, Real hi) {
    particula::sph::ExactSolution ex;
    ex.lo = lo;
    ex.hi = hi;
    const RiemannReference ref(l, r, gamma);
    ex.at = [ref, x0](Real x, Real t) {
        if (t <= 0) return x < x0 ? ref.sample(-1e300) : ref.sample(1e300);
        return ref.sample((x - x0) / t);
    };
    return ex;
}

} // namespace sph_test
