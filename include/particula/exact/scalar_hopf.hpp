#pragma once
// The entropy solution of u_t + f(u)_x = 0 with f convex (or concave) on the data range and
// smooth initial data u0, by the Lax-Oleinik (Hopf) formula: u(x, t) = u0(y*), where the foot y*
// minimises U0(y) + t L((x - y)/t), U0 = int u0 and L the Legendre transform of f (maximises for
// a concave f).  The minimiser is a root of y + t f'(u0(y)) = x (a characteristic through x),
// where the functional equals U0(y) + t F(u0(y)) with F(u) = u f'(u) - f(u); so the roots are
// found by sampling and bisection and compared by that value, U0 differences by Gauss
// quadrature.  Evans, Partial Differential Equations, Sect. 3.4.
#include <functional>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/flux/flux.hpp"

namespace particula::exact {

class ScalarHopf {
public:
    /// `u0` smooth with values in [u_min, u_max]; `period` > 0 makes u0 periodic with that
    /// period (u0 is then called with any real argument and must itself be periodic or is wrapped
    /// into [lo, lo + period)).  Throws InputError if f is neither convex nor concave there.
    ScalarHopf(flux::Flux flux, std::function<Real(Real)> u0, Real u_min, Real u_max,
               Real period = 0, Real lo = 0);

    Real value(Real x, Real t) const;
    /// Shock positions in [a, b] at time t, found by scanning the foot on `samples` points and
    /// bisecting each jump to round-off.
    std::vector<Real> shocks(Real t, Real a, Real b, int samples = 2000) const;

private:
    Real initial(Real y) const;
    /// The foot y* of the characteristic that reaches x at time t.
    Real foot(Real x, Real t) const;
    Real integral(Real a, Real b) const;

    flux::Flux m_flux;
    std::function<Real(Real)> m_u0;
    Real m_umin, m_umax, m_period, m_lo;
    Real m_cmin, m_cmax;
    bool m_convex;
};

} // namespace particula::exact
