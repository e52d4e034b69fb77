#pragma once
// The SPH method's entry point for the driver: reads a case through the key table of keys.hpp
// (`particula keys sph` prints it) and builds the run.  See docs/methods/sph.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::sph {

std::unique_ptr<Simulation> make_sph(io::Config &cfg);

} // namespace particula::sph
