#pragma once
// The finite-volume reference for scalar conservation laws (method "finite_volume").  Reads the
// scalar case keys of exact/scalar_problem.hpp plus particles.count (the number of cells),
// finite_volume.limiter ("minmod" default, "mc", "none" for first-order Godunov), time.cfl
// (default 0.9; 0.45 with "mc", whose slopes need it to stay second order).
// See docs/methods/conservation_law.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::finite_volume {

std::unique_ptr<Simulation> make_finite_volume(io::Config &cfg);

} // namespace particula::finite_volume
