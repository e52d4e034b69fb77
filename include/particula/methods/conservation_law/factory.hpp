#pragma once
// The conservative particle method's entry point for the driver (method "conservation_law").
// Reads the keys of keys.hpp (the scalar-problem keys, particles.count, conservation_law.*,
// source.g); `particula keys conservation_law` prints them.  See docs/methods/conservation_law.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::conservation_law {

std::unique_ptr<Simulation> make_conservation_law(io::Config &cfg);

} // namespace particula::conservation_law
