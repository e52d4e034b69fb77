#pragma once
// What the loops of the SPH engine share: when they run on several threads, the counters of
// the work they do, and two small helpers of the kernel arithmetic.
#include <array>
#include <cmath>
#include <cstddef>

#include "particula/core/types.hpp"

namespace particula::sph::engine {

/// Below this many particles the pair loops run on one thread (the fork costs more).
inline constexpr std::size_t parallel_threshold = 1024;
/// The same for the loops with a few operations per particle (kicks, maxima, the EOS).
inline constexpr std::size_t light_threshold = 16384;
/// The density loop gathers candidates within support * gather_factor * h, so that the h-rho
/// solve can grow h by this much without a new query (h is predicted, so it rarely needs to);
/// particles with h above gather_factor times the median go to the coarse grid, so that every
/// particle at or above the median finds its force neighbours among its density candidates.
inline constexpr Real gather_factor = 1.05;

/// How the density loop finds rho and h: the h-rho solve with the summation density; the
/// summation at given h (one fixed h); or given h with drho/dt of the continuity equation
/// (rho is then the evolved one, left as it is).
enum class DensityMode { adaptive, summation_at_h, continuity };

/// Counters of the work done in the last step, for benchmarks.
struct StepStats {
    std::size_t density_pairs = 0;
    std::size_t force_pairs = 0;
    std::size_t h_iterations = 0;
    std::size_t force_queries = 0; ///< particles whose force loop needed a new cell-list query
    int ghost_passes = 0;
    bool lists_rebuilt = false; ///< the Verlet lists were built in this step
    bool lists_reused = false;  ///< the density loop walked Verlet lists built earlier
    double search_seconds = 0;  ///< cell-list builds (and mirror particles)
    double density_seconds = 0; ///< h-rho solve with div v, curl v
    double force_seconds = 0;   ///< pair loop for forces and energy rates
};

/// x^D by multiplication.
template <int D>
inline Real pow_d(Real x) {
    Real y = x;
    for (int a = 1; a < D; ++a) y *= x;
    return y;
}

/// |curl v| from its three components in D dimensions (0 in 1D, the z component in 2D).
template <int D>
inline Real curl_norm(const std::array<Real, 3> &c) {
    if constexpr (D == 1)
        return 0;
    else if constexpr (D == 2)
        return std::abs(c[2]);
    else
        return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

} // namespace particula::sph::engine
