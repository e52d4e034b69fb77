#pragma once
// Exact solutions of scalar conservation laws u_t + f(u)_x = 0 in 1D.
//
// Riemann problems: the entropy solution is self-similar, u(x, t) = w((x - x0)/t).  For uL < uR
// it follows the lower convex hull of f over [uL, uR], for uL > uR the upper concave hull over
// [uR, uL] (Oleinik's construction; LeVeque, Finite Volume Methods for Hyperbolic Problems,
// Sect. 16.1): where the hull touches f there is a rarefaction fan, where it is a chord a shock
// moving with the chord's slope.  Any flux that is piecewise convex or concave on the data range
// is handled: inflection points (Buckley-Leverett has one, a double well two) and kinks where f'
// jumps (|u - c|).  The hull is found on a dense sampling of the convex pieces, then each
// chord's ends are moved to where the chord touches f (bisection on the tangency condition) so
// that shock states and speeds hold to round-off; at a kink in a fan u stays at the kink while
// x/t passes the jump of f'.
#include <vector>

#include "particula/core/types.hpp"
#include "particula/flux/flux.hpp"

namespace particula::exact {

/// One wave of a scalar Riemann solution: a shock (speed_from == speed_to) or a fan whose
/// characteristic speed f'(u) runs from speed_from to speed_to while u runs from u_from to u_to.
struct ScalarWave {
    bool shock = false;
    Real u_from = 0;
    Real u_to = 0;
    Real speed_from = 0;
    Real speed_to = 0;
};

class ScalarRiemann {
public:
    /// Throws InputError for non-finite data or a flux whose curvature changes sign between
    /// samples (more often than the 64-sample search for inflection points can separate).
    ScalarRiemann(flux::Flux flux, Real ul, Real ur, Real x0 = 0);

    /// w(xi) with xi = (x - x0)/t; at a shock the right state.
    Real sample(Real xi) const;
    /// u(x, t); for t <= 0 the initial data.
    Real value(Real x, Real t) const;
    /// Positions of the shocks at time t, left to right.
    std::vector<Real> shocks(Real t) const;
    /// The waves, ordered by speed.
    const std::vector<ScalarWave> &waves() const { return m_waves; }

    Real left() const { return m_ul; }
    Real right() const { return m_ur; }

private:
    flux::Flux m_flux;
    Real m_ul, m_ur, m_x0;
    std::vector<ScalarWave> m_waves;
};

} // namespace particula::exact
