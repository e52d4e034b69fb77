#pragma once
// The characteristics method's entry point for the driver.  Reads the keys of keys.hpp
// (`particula keys characteristics` prints them).  See docs/methods/characteristics.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::characteristics {

std::unique_ptr<Simulation> make_characteristics(io::Config &cfg);

} // namespace particula::characteristics
