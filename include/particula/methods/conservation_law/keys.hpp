#pragma once
// The keys of the conservation_law method (the scalar-problem keys included) and the names of
// its choices.
#include "particula/io/keys.hpp"
#include "particula/methods/conservation_law/particle_solver.hpp"

namespace particula::conservation_law {

const io::KeyTable &keys();
const io::EnumNames<ShockTreatment> &shock_names();

} // namespace particula::conservation_law
