#pragma once
// The per-step check of a particle state that is finite but not physical: a particle outside
// the walls that bound its domain, a depth or a density of the wrong sign.  Each method family
// describes what is wrong with one particle (`ParticleFault`); check_particles finds the first
// such particle and stops the run there with a RunError naming it, so that the driver writes
// the last good state (the failed-run path, as for a non-finite value).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula {

/// What is wrong with one particle.
struct ParticleFault {
    std::uint64_t id = 0;       ///< the particle's ID
    std::vector<Real> position; ///< its coordinates (1, 2 or 3)
    std::string_view what;      ///< the quantity ("depth", "density"; empty for a position)
    Real value = 0;             ///< its value (the coordinate out of bounds for a position)
    std::string rule; ///< what it breaks ("x is outside the walls [-1, 2]", "must be >= 0")
};

/// Whether lo <= x <= hi: a coordinate between two walls (the closed interval: a particle may
/// rest on a wall).
inline bool between_walls(Real x, Real lo, Real hi) { return x >= lo && x <= hi; }

/// The rule that coordinate `axis` (0, 1, 2: x, y, z) outside [lo, hi] breaks, for
/// ParticleFault::rule.
inline std::string walls_rule(int axis, Real lo, Real hi) {
    return fmt::format("{} is outside the walls [{}, {}]", "xyz"[axis % 3], lo, hi);
}

/// Calls fault(i) for i = 0 .. n-1 (a std::optional<ParticleFault>, empty for a good particle)
/// and throws RunError for the first particle with a fault: "METHOD: particle ID at x = X:
/// WHAT = VALUE, RULE, at step STEP, t = T" (a position fault: "... at x = X: RULE, ...").  The
/// lowest index, so that the message does not depend on the thread count.
template <class Fault>
void check_particles(std::string_view method, std::size_t n, std::size_t step, Real t,
                     Fault &&fault) {
    for (std::size_t i = 0; i < n; ++i) {
        const std::optional<ParticleFault> f = fault(i);
        if (!f) continue;
        std::string at = fmt::format("x = {}", f->position.at(0));
        for (std::size_t a = 1; a < f->position.size() && a < 3; ++a)
            at += fmt::format(", {} = {}", "xyz"[a], f -> position[a]);
        const std::string value =
            f->what.empty() ? "" : fmt::format("{} = {}, ", f->what, f->value);
        throw RunError(fmt::format("{}: particle {} at {}: {}{}, at step {}, t = {}", method, f->id,
                                   at, value, f->rule, step, t));
    }
}

} // namespace particula
