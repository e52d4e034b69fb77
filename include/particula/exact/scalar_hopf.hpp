#pragma once
// The entropy solution of u_t + f(u)_x = 0 with f convex (or concave) on the data range by the
// Lax-Oleinik (Hopf) formula: u(x, t) = u0(y*), where the foot y* minimises U0(y) + t L((x - y)/t),
// U0 = int u0 and L the Legendre transform of f (maximises for a concave f).  Evaluated at each
// time as the envelope of the characteristic chain (exact/lax_oleinik_envelope.hpp), built once
// per time and cached, so that a value costs a binary search and one root on one piece.
//  - Piecewise-linear data (any primitive that is piecewise quadratic, jumps allowed): the pieces
//    are the data's own, so under a quadratic flux (Burgers, traffic) every value and shock is a
//    closed form (shock positions: roots found to round-off).  Under another convex flux each
//    linear piece is cut in `sub_pieces` parts on which x(y) is taken monotone.
//  - Smooth data given as a function: pieces of a grid of `grid` intervals per length L; values
//    are exact roots on a piece, and the only sampling assumption is that x(y) is monotone on
//    each grid interval (a kink of u0 between grid points is smoothed over).
// Evans, Partial Differential Equations, Sect. 3.4.
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/exact/lax_oleinik_envelope.hpp"
#include "particula/flux/flux.hpp"

namespace particula::exact {

/// The piecewise-linear function through `points` (sorted by x; at a jump the right limit),
/// constant beyond the first and last point.
Real piecewise_linear_value(const std::vector<std::pair<Real, Real>> &points, Real x);

class ScalarHopf {
public:
    /// Smooth `u0` with values in [u_min, u_max]; `period` > 0 makes u0 periodic with that
    /// period (it is wrapped into [lo, lo + period)).  Non-periodic data are evaluated where the
    /// feet of [lo, hi] lie.  Throws InputError if f is neither convex nor concave there.
    ScalarHopf(flux::Flux flux, std::function<Real(Real)> u0, Real u_min, Real u_max,
               Real period = 0, Real lo = 0, Real hi = 1);

    /// Piecewise-linear data through `points` (x increasing; two points at one x make a jump),
    /// on [lo, hi] with lo = first x and hi = last x.  Periodic: the data repeat with period
    /// hi - lo (a jump at the period's ends if the end values differ); otherwise the end values
    /// continue outside.  Throws InputError as above.
    static ScalarHopf piecewise_linear(flux::Flux flux, std::vector<std::pair<Real, Real>> points,
                                       bool periodic);

    Real value(Real x, Real t) const;
    /// Shock positions in [a, b] at time t.
    std::vector<Real> shocks(Real t, Real a, Real b) const;

    /// The number of envelopes built so far (one per distinct time asked for).
    std::size_t builds() const;

private:
    ScalarHopf(flux::Flux flux, Real u_min, Real u_max, Real period, Real lo, Real hi);
    Real initial(Real y) const;
    std::vector<DataPiece> pieces(Real t) const;
    std::vector<DataPiece> grid_pieces(Real ya, Real yb) const;
    std::vector<DataPiece> linear_pieces(Real ya, Real yb) const;
    const LaxOleinikEnvelope &envelope(Real t) const;
    Real wrap(Real x) const;

    struct Cache;
    flux::Flux m_flux;
    std::function<Real(Real)> m_u0;
    std::vector<std::pair<Real, Real>> m_points; ///< piecewise-linear data, else empty
    Real m_umin, m_umax, m_period, m_lo, m_hi;
    Real m_cmin = 0, m_cmax = 0;
    bool m_convex = true;
    std::shared_ptr<Cache> m_cache;
};

} // namespace particula::exact
