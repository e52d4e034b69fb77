#pragma once
// The keys of the shallow_water method and the names of its choices.
#include "particula/integrators/runge_kutta.hpp"
#include "particula/io/keys.hpp"
#include "particula/methods/shallow_water/conservative.hpp"
#include "particula/methods/shallow_water/conservative_2d.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

const io::KeyTable &keys();
/// The keys of 2D runs only (domain.dimension = 2), part of keys().
std::vector<io::Key> keys_2d();
/// conservative.dam (2D dam breaks): "line", "circle".
const std::vector<std::string> &dam_names();
/// conservative.dissipation (2D): "riemann", "artificial_viscosity".
const io::EnumNames<Dissipation2D> &dissipation_2d_names();
const io::EnumNames<Boundary> &boundary_names();
const io::EnumNames<NeighbourMode> &neighbour_names();
/// shallow_water.scheme: "mls", "conservative".
const io::EnumNames<Scheme> &scheme_names();
/// conservative.limiter: "none", "minmod", "mc", "van_leer".
const io::EnumNames<Limiter> &limiter_names();
/// time.integrator: "rk4", "rk2" (Heun's method).
const io::EnumNames<integrators::Scheme> &integrator_names();
/// viscosity.model: "none" (false), "von_neumann_richtmyer" (true).
const io::EnumNames<bool> &viscosity_names();

} // namespace particula::shallow_water
