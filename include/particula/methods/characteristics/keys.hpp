#pragma once
// The keys of the characteristics method and the names of its integrators.
#include "particula/integrators/runge_kutta.hpp"
#include "particula/io/keys.hpp"

namespace particula::characteristics {

const io::KeyTable &keys();
/// time.integrator: "rk4", "rk2" (the explicit midpoint rule).
const io::EnumNames<integrators::Scheme> &integrator_names();

} // namespace particula::characteristics
