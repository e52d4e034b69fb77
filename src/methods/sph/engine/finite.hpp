#pragma once
// The check that stops a failed SPH run: the first quantity of a particle that is not finite
// by the name the error message gives it.
#include <cmath>
#include <cstddef>

#include "engine/particles.hpp"

namespace particula::sph::engine {

/// The name of particle i's first bad quantity (position, velocity, internal energy, density,
/// smoothing length, pressure), or nullptr when all are finite.  The signs and the walls are
/// checked after it (Solver::physical_fault).
template <int D>
const char *bad_field(const Particles<D> &p, std::size_t i) {
    for (int a = 0; a < D; ++a) {
        if (!std::isfinite(p.x[i][a])) return "position";
        if (!std::isfinite(p.v[i][a])) return "velocity";
    }
    if (!std::isfinite(p.e[i])) return "internal energy";
    if (!std::isfinite(p.rho[i])) return "density";
    if (!std::isfinite(p.h[i])) return "smoothing length";
    if (!std::isfinite(p.p[i])) return "pressure";
    return nullptr;
}

} // namespace particula::sph::engine
