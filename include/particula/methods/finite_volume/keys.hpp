#pragma once
// The keys of the finite_volume method (the scalar-problem keys included) and the names of its
// limiters.
#include "particula/io/keys.hpp"
#include "particula/methods/finite_volume/solver.hpp"

namespace particula::finite_volume {

const io::KeyTable &keys();
const io::EnumNames<Limiter> &limiter_names();

} // namespace particula::finite_volume
