#pragma once
// The shallow-water method's entry point for the driver.  Keys (docs/methods/shallow_water.md):
// physics.gravity; domain.lo, domain.hi, domain.boundary; particles.count,
// particles.insert_gap, particles.merge_gap; initial.kind (expression, lake_at_rest,
// dam_break, simple_wave, thacker) with its keys; bathymetry; mls.*; time.integrator,
// time.cfl, time.dt; viscosity.*.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::shallow_water {

std::unique_ptr<Simulation> make_shallow_water(io::Config &cfg);

} // namespace particula::shallow_water
