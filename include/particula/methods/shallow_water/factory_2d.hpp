#pragma once
// The 2D part of the shallow-water case reader (domain.dimension = 2).
#include <cstddef>
#include <memory>
#include <string>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"
#include "particula/io/keys.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

/// What the 1D reader has read already: gravity, the x range and its boundary, the particles
/// across x, and initial.kind.
struct Plane {
    Real gravity = 9.81;
    Real lo = 0, hi = 1;
    Boundary boundary = Boundary::wall;
    std::size_t count = 0;
    std::string kind;
};

std::unique_ptr<Simulation> make_shallow_water_2d(io::Config &cfg, io::KeyReader &r,
                                                  const Plane &p);

} // namespace particula::shallow_water
