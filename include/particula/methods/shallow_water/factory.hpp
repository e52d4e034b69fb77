#pragma once
// The shallow-water method's entry point for the driver.  Reads the keys of keys.hpp
// (`particula keys shallow_water` prints them; docs/methods/shallow_water.md).
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::shallow_water {

std::unique_ptr<Simulation> make_shallow_water(io::Config &cfg);

} // namespace particula::shallow_water
