#pragma once
// The finite-volume reference for scalar conservation laws (method "finite_volume").  Reads the
// scalar case keys of exact/scalar_problem.hpp plus particles.count (the number of cells),
// time.cfl (default 0.9), finite_volume.limiter ("mc" default, "minmod", "none" for first-order
// Godunov).  See docs/methods/conservation_law.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::finite_volume {

std::unique_ptr<Simulation> make_finite_volume(io::Config &cfg);

} // namespace particula::finite_volume
