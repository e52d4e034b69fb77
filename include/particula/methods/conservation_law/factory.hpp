#pragma once
// The conservative particle method's entry point for the driver (method "conservation_law").
// Reads the scalar case keys of exact/scalar_problem.hpp plus particles.count and
// conservation_law.shocks ("merge" | "track"), conservation_law.d_max (insertion distance in
// units of the initial spacing, default 4/3).  See docs/methods/conservation_law.md.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"

namespace particula::conservation_law {

std::unique_ptr<Simulation> make_conservation_law(io::Config &cfg);

} // namespace particula::conservation_law
