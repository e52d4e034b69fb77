#pragma once
// What the loops of the SPH engine share: when they run on several threads, the counters of
// the work they do, and two small helpers of the kernel arithmetic.
#include <array>
#include <cmath>
#include <cstddef>

#include "particula/core/threads.hpp"
#include "particula/core/types.hpp"

namespace particula::sph::engine {

/// A pair loop (density, forces) takes one thread per this many neighbour pairs: at some ten
/// nanoseconds a pair, about half a millisecond of work, so that a fork, a barrier and a
/// thread descheduled by other work on the machine cost little beside it, while the steps of
/// a few thousand active particles (individual time steps) still take two threads.
inline constexpr std::size_t pairs_per_thread = 50000;
/// The neighbours of a particle within the kernel support at the usual smoothing length
/// (h = 1.2 spacings, support 2 h): 2 * 2.4 in 1D, pi * 2.4^2 in 2D, 4/3 pi * 2.4^3 in 3D.
template <int D>
inline constexpr std::size_t typical_neighbours = D == 1 ? 5 : (D == 2 ? 18 : 58);
/// The loops with a few operations per particle (kicks, maxima, the EOS, reordering) take one
/// thread per this many particles (again about a millisecond of work each).
inline constexpr std::size_t light_per_thread = 131072;

/// Threads for a pair loop over n particles.
template <int D>
int pair_loop_threads(std::size_t n) {
    return loop_threads(n * typical_neighbours<D>, pairs_per_thread);
}
/// Threads for a light loop over n particles.
inline int light_loop_threads(std::size_t n) { return loop_threads(n, light_per_thread); }
/// The density loop gathers candidates within support * gather_factor * h, so that the h-rho
/// solve can grow h by this much without a new query (h is predicted, so it rarely needs to);
/// particles with h above gather_factor times the median go to the coarse grid, so that every
/// particle at or above the median finds its force neighbours among its density candidates.
inline constexpr Real gather_factor = 1.05;

/// h = eta (m / rho)^(1/D) of a density not summed (the continuity equation's) or the fixed h.
/// A density that is not positive and finite (a step too large for the continuity equation)
/// keeps the particle's h: the neighbour searches stay bounded, and the step's physical check
/// then stops the run naming the particle and its density.
inline Real h_of_density(bool fixed, Real h_fixed, Real eta, Real m, Real rho, Real h_now,
                         int dimension) {
    if (fixed) return h_fixed;
    if (!(rho > 0) || !std::isfinite(rho)) return h_now;
    return eta * std::pow(m / rho, Real(1) / Real(dimension));
}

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
    std::size_t active = 0;        ///< particles whose density and forces were computed
    int ghost_passes = 0;
    bool lists_rebuilt = false;      ///< the Verlet lists were built in this step
    bool lists_reused = false;       ///< the density loop walked Verlet lists built earlier
    std::size_t lists_refreshed = 0; ///< Verlet lists rebuilt one by one (individual steps)
    double search_seconds = 0;       ///< cell-list builds (and mirror particles)
    double density_seconds = 0;      ///< h-rho solve with div v, curl v
    double force_seconds = 0;        ///< pair loop for forces and energy rates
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
