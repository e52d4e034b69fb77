#pragma once
// The check that stops a failed SPH run: the first quantity of a particle that is not finite
// by the name the error message gives it.
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/boundaries.hpp"
#include "engine/particles.hpp"
#include "particula/core/box.hpp"
#include "particula/core/particle_check.hpp"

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

/// What is wrong with particle i that is finite but not physical: a position beyond a wall of
/// the box, or a density that is not > 0 (for check_particles).  Empty for a good particle.
template <int D>
std::optional<ParticleFault> physical_fault(const Particles<D> &p, std::size_t i, const Box<D> &box,
                                            const Boundaries<D> &boundaries) {
    const Vec<D> &x = p.x[i];
    auto where = [&] {
        std::vector<Real> at;
        for (int a = 0; a < D; ++a) at.push_back(x[a]);
        return at;
    };
    for (int a = 0; a < D; ++a)
        if (boundaries.wall(a) && !between_walls(x[a], box.lo[a], box.hi[a]))
            return ParticleFault{p.id[i], where(), "", x[a], walls_rule(a, box.lo[a], box.hi[a])};
    if (!(p.rho[i] > 0)) return ParticleFault{p.id[i], where(), "density", p.rho[i], "must be > 0"};
    return std::nullopt;
}

} // namespace particula::sph::engine
