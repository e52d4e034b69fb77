#include "exact_solutions.hpp"

#include <cmath>

#include "particula/exact/euler_riemann.hpp"
#include "particula/exact/sedov.hpp"

namespace particula::sph {

namespace {

/// A radial profile about `centre` on [0, r_max]; the caller sets `at`.
ExactSolution radial(std::array<Real, 3> centre, Real r_max, ExactSolution::Velocity velocity) {
    ExactSolution ex;
    ex.geometry = ExactSolution::Geometry::radial;
    ex.velocity = velocity;
    ex.centre = centre;
    ex.lo = 0;
    ex.hi = r_max;
    return ex;
}

} // namespace

ExactSolution riemann_exact(const Primitive &left, const Primitive &right, Real x0, Real gamma,
                            Real lo, Real hi) {
    ExactSolution ex;
    ex.lo = lo;
    ex.hi = hi;
    const exact::EulerRiemann solver({left.rho, left.v, left.p}, {right.rho, right.v, right.p},
                                     gamma, x0);
    ex.at = [solver](Real x, Real t) {
        const exact::EulerPoint s = solver.sample(x, t);
        return ExactState{s.rho, s.u, s.p, s.e};
    };
    return ex;
}

ExactSolution sedov_exact(int dim, Real energy, Real rho, Real gamma, Real p0,
                          std::array<Real, 3> centre, Real r_max) {
    ExactSolution ex = radial(centre, r_max, ExactSolution::Velocity::radial);
    if (dim == 3 && gamma >= 7) return ex; // no standard-case solution
    const exact::Sedov solver(dim, gamma, energy, rho, p0);
    ex.at = [solver](Real r, Real t) {
        const exact::SedovPoint s = solver.sample(r, t);
        return ExactState{s.rho, s.u, s.p, s.e};
    };
    return ex;
}

ExactSolution noh_exact(int dim, Real rho, Real speed, Real gamma, std::array<Real, 3> centre,
                        Real r_max) {
    ExactSolution ex = radial(centre, r_max, ExactSolution::Velocity::radial);
    ex.at = [=](Real r, Real t) {
        ExactState s;
        const Real rs = Real(0.5) * (gamma - 1) * speed * t;
        if (r < rs) {
            s.rho = rho * std::pow((gamma + 1) / (gamma - 1), Real(dim));
            s.v = 0;
            s.e = Real(0.5) * speed * speed;
            s.p = (gamma - 1) * s.rho * s.e;
        } else {
            s.rho = r > 0 ? rho * std::pow(1 + speed * t / r, Real(dim - 1)) : rho;
            s.v = -speed;
            s.p = 0;
            s.e = 0;
        }
        return s;
    };
    return ex;
}

ExactSolution gresho_exact(Real rho, Real p_offset, std::array<Real, 3> centre) {
    ExactSolution ex = radial(centre, 0.5, ExactSolution::Velocity::azimuthal);
    ex.has_energy = false;
    ex.at = [=](Real r, Real) {
        ExactState s;
        s.rho = rho;
        if (r < 0.2) {
            s.v = 5 * r;
            s.p = 5 + 12.5 * r * r;
        } else if (r < 0.4) {
            s.v = 2 - 5 * r;
            s.p = 9 + 12.5 * r * r - 20 * r + 4 * std::log(r / 0.2);
        } else {
            s.v = 0;
            s.p = 3 + 4 * std::log(2.0);
        }
        s.p = rho * s.p + p_offset; // dp/dr = rho v^2/r for any rho
        return s;
    };
    return ex;
}

} // namespace particula::sph
