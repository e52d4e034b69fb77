#pragma once
// The exact solutions the SPH cases are compared with, as ExactSolution callbacks.
#include <array>

#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

/// Toro's exact Riemann solution along x (from particula::exact), sampled on [lo, hi].
ExactSolution riemann_exact(const Primitive &left, const Primitive &right, Real x0, Real gamma,
                            Real lo, Real hi);
/// The Sedov-Taylor blast (Kamm & Timmes) in `dim` dimensions, radial about `centre`; empty
/// where the exact module has no solution for the parameters.
ExactSolution sedov_exact(int dim, Real energy, Real rho, Real gamma, Real p0,
                          std::array<Real, 3> centre, Real r_max);
/// Noh (1987): a cold gas falling at `speed` onto the centre; shock at r = (gamma-1)/2 speed t,
/// post-shock density rho ((gamma+1)/(gamma-1))^dim at rest, pre-shock rho (1 + speed t/r)^(dim-1).
ExactSolution noh_exact(int dim, Real rho, Real speed, Real gamma, std::array<Real, 3> centre,
                        Real r_max);
/// The Gresho-Chan vortex (Gresho & Chan 1990, the set-up of Liska & Wendroff 2003): steady,
/// v_phi = 5r, 2 - 5r, 0 with the pressure balancing the centrifugal force.
ExactSolution gresho_exact(Real rho, Real p_offset, std::array<Real, 3> centre);

} // namespace particula::sph
