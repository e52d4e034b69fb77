#pragma once
// The characteristics method's entry point for the driver.  Keys: velocity.v, velocity.dv
// (optional), initial.rho, domain.xmin, domain.xmax, domain.periodic, particles.count, time.dt or
// time.steps, time.integrator.  See docs/methods/characteristics.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::characteristics {

std::unique_ptr<Simulation> make_characteristics(io::Config &cfg);

} // namespace particula::characteristics
