#pragma once
// The finite-volume reference for scalar conservation laws (method "finite_volume").  Reads the
// keys of keys.hpp (the scalar-problem keys, particles.count as the number of cells,
// finite_volume.limiter, time.cfl); `particula keys finite_volume` prints them.
// See docs/methods/conservation_law.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::finite_volume {

std::unique_ptr<Simulation> make_finite_volume(io::Config &cfg);

} // namespace particula::finite_volume
