#pragma once
// Exact and reference solutions of the 2D shallow-water equations
//     h_t + div(h v) = 0,    v_t + (v . grad) v + g grad(h + b) = 0:
// Thacker's planar oscillation in a paraboloid (W. C. Thacker, J. Fluid Mech. 107 (1981) 499),
// and the circular dam break, radially symmetric, from a converged 1D finite-volume solution in
// the radius computed here.
#include <cstddef>
#include <memory>

#include "particula/core/types.hpp"
#include "particula/exact/shallow_water.hpp"

namespace particula::exact {

struct ShallowWaterState2D {
    Real depth = 0;
    Real u = 0, v = 0;
};

/// Bed b = z0 (x^2 + y^2)/R^2 (centred at the origin); the water is a tilted plane
/// eta = z0 + 2 zeta (z0/R)[(x/R) cos(w t) - (y/R) sin(w t) - zeta/(2R)] that moves rigidly with
/// velocity (u, v) = (-zeta w sin(w t), -zeta w cos(w t)), w = sqrt(2 g z0)/R; depth
/// max(eta - b, 0).  The shoreline is a circle of radius R whose centre circles the origin at
/// distance zeta.
class ThackerPlanar2D {
public:
    ThackerPlanar2D(Real R, Real z0, Real zeta, Real g);
    Real omega() const { return m_w; }
    Real period() const;
    Real bed(Real x, Real y) const;
    ShallowWaterState2D sample(Real x, Real y, Real t) const;

private:
    Real m_R, m_z0, m_zeta, m_w;
};

/// A circular dam of radius r0: depth h_in inside, h_out outside (> 0), water at rest, flat bed.
/// The solution depends on r and t only; sample() solves the radially symmetric equations
///     (r h)_t + (r h u)_r = 0,    (r h u)_t + (r (h u^2 + g h^2/2))_r = g h^2/2
/// on `cells` annuli over [0, r_max] by finite volumes (HLL fluxes, MC-limited linear
/// reconstruction of h and u, SSP-RK2, a transmissive outer end), advancing a cached solution to
/// the time asked (restarting when asked for an earlier one).  Copies share the cache.
class RadialDamBreak {
public:
    RadialDamBreak(Real r0, Real h_in, Real h_out, Real g, Real r_max, std::size_t cells = 4000);
    /// Depth and radial velocity at radius r (linear between cell centres).
    ShallowWaterState sample(Real r, Real t) const;

private:
    struct Cache;
    std::shared_ptr<Cache> m_cache;
};

} // namespace particula::exact
