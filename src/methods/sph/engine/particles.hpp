#pragma once
// The SPH engine's particles: one structure of arrays whose columns are declared once, each
// with the roles that decide what happens to it when the particles are reordered by cell and
// when mirror particles (ghosts) are made and dropped.  Every such operation walks the list
// (for_each_column), as CompactNSearch applies one permutation to every registered array:
// a new column is one declaration here and is sorted and mirrored with the others.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/common.hpp"
#include "particula/core/error.hpp"
#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph::engine {

/// What the engine does with a column.
enum ColumnRole : unsigned {
    /// State carried from step to step: permuted with the particles when they are reordered.
    sorted = 1u << 0,
    /// Extended to the mirror particles as the image of its source (positions, velocities:
    /// the boundaries reflect them).
    mirrored = 1u << 1,
    /// Copied from the source particle when a mirror particle is made.
    ghost_on_make = 1u << 2,
    /// Copied from the source particle after the density loop (what the force loop reads).
    ghost_after_density = 1u << 3,
    /// Any of the ghost roles: the column is cut back to the real particles with the ghosts.
    ghosted = mirrored | ghost_on_make | ghost_after_density,
};

/// A per-particle array with its roles.
template <class T, unsigned Roles>
struct Column : std::vector<T> {
    static constexpr unsigned roles = Roles;
    using std::vector<T>::vector;
};

template <int D>
struct Particles {
    // Real particles occupy [0, n); mirror particles follow in the ghosted columns.
    Column<Vec<D>, sorted | mirrored> x;                ///< position
    Column<Vec<D>, sorted | mirrored> v;                ///< velocity (predicted in a step)
    Column<Real, sorted | ghost_on_make> m;             ///< mass
    Column<Real, sorted | ghost_after_density> e;       ///< specific internal energy
    Column<Real, sorted | ghost_after_density> h;       ///< smoothing length
    Column<ParticleId, sorted> id;                      ///< identifier, 1-based
    Column<Real, sorted> alpha;                         ///< viscosity parameter
    Column<Real, sorted | ghost_after_density> alpha_u; ///< conductivity parameter
    Column<Real, sorted> divv_old;                      ///< div v of the last step
    Column<Vec<D>, sorted> v_half;                      ///< velocity at the half step
    Column<Real, sorted> e_half;                        ///< energy at the half step
    Column<Real, sorted> rho_half;                      ///< density at the half step
    /// Density: by summation, or carried from step to step by the continuity equation.
    Column<Real, sorted | ghost_after_density> rho;
    // With individual steps an inactive particle keeps the rates and factors of its last
    // step, so these are sorted too (with one global step they are recomputed after a sort).
    Column<Real, sorted | ghost_after_density> omega; ///< grad-h factor
    Column<Real, ghost_after_density> p;              ///< pressure
    Column<Real, ghost_after_density> c;              ///< sound speed
    Column<Real, ghost_after_density> visc;           ///< alpha times Balsara factor
    Column<Vec<D>, sorted> a;                         ///< acceleration
    Column<Real, sorted> de;                          ///< de/dt
    Column<Real, 0> drho;                             ///< drho/dt (continuity equation)
    Column<Real, sorted> vsig;                        ///< largest signal velocity
    Column<Real, sorted> divv;                        ///< div v
    Column<Real, sorted> curlv;                       ///< |curl v|
    Column<Real, 0> lapu;                             ///< |lap u| for the conductivity
    // Individual time steps (time_bins.hpp): empty with one global step.
    Column<std::int32_t, sorted> bin;         ///< time-step bin: step = block / 2^bin
    Column<std::int64_t, sorted> tick_begin;  ///< start of the particle's step, in block ticks
    Column<std::int64_t, sorted> tick_length; ///< length of the particle's step, in ticks
    Column<std::uint8_t, sorted> active;      ///< 1 where the particle's step ends now

    /// Calls f(column) for every column above, in declaration order.
    template <class F>
    void for_each_column(F &&f) {
        f(x), f(v), f(m), f(e), f(h), f(id), f(alpha), f(alpha_u), f(divv_old), f(v_half),
            f(e_half), f(rho_half), f(rho), f(omega), f(p), f(c), f(visc), f(a), f(de), f(drho),
            f(vsig), f(divv), f(curlv), f(lapu), f(bin), f(tick_begin), f(tick_length), f(active);
    }
    static constexpr std::size_t column_count = 28;
};

// Every member is a column and every column is in the list: a column added to the struct
// but not to for_each_column fails here.
static_assert(sizeof(Particles<3>) == Particles<3>::column_count * sizeof(std::vector<Real>));

/// Roles of a column type.
template <class Col>
inline constexpr unsigned roles_of = std::remove_cvref_t<Col>::roles;

/// Moves the values of v into the column.
template <class T, unsigned Roles>
void adopt(Column<T, Roles> &col, std::vector<T> &&values) {
    static_cast<std::vector<T> &>(col) = std::move(values);
}

/// Reorders the real particles, new[i] = old[perm[i]], in every sorted column (the half-step
/// columns are empty before the first step and stay so).
template <int D>
void reorder(Particles<D> &p, const std::vector<std::size_t> &perm, int threads) {
    const std::size_t n = perm.size();
    p.for_each_column([&](auto &col) {
        if constexpr ((roles_of<decltype(col)> & sorted) != 0) {
            if (col.empty()) return;
            PARTICULA_ASSERT(col.size() == n);
            using T = typename std::remove_cvref_t<decltype(col)>::value_type;
            std::vector<T> out(n);
            const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(threads)
            for (std::ptrdiff_t i = 0; i < count; ++i)
                out[std::size_t(i)] = col[perm[std::size_t(i)]];
            col.swap(out);
        }
    });
}

/// Cuts every ghosted column back to the n real particles.
template <int D>
void drop_ghosts(Particles<D> &p, std::size_t n) {
    p.for_each_column([&](auto &col) {
        if constexpr ((roles_of<decltype(col)> & ghosted) != 0) col.resize(n);
    });
}

/// Sizes every column with role `Role` to the particles and mirror particles (as many as
/// positions): mirror particle g gets a copy of the entry of its real source[g].
template <unsigned Role, int D>
void copy_to_ghosts(Particles<D> &p, std::size_t n, const std::vector<std::size_t> &source) {
    const std::size_t total = p.x.size();
    PARTICULA_ASSERT(total == n || source.size() == total);
    p.for_each_column([&](auto &col) {
        if constexpr ((roles_of<decltype(col)> & Role) != 0) {
            col.resize(total);
            for (std::size_t g = n; g < total; ++g) col[g] = col[source[g]];
        }
    });
}

/// The largest h of the first `count` particles.
template <int D>
Real max_h(const Particles<D> &p, std::size_t count) {
    Real hmax = 0;
    const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel for schedule(static) reduction(max                                            \
                                                    : hmax) num_threads(light_loop_threads(count))
    for (std::ptrdiff_t i = 0; i < n; ++i) hmax = std::max(hmax, p.h[std::size_t(i)]);
    return hmax;
}

/// The median smoothing length of the n real particles, from at most 4096 evenly spaced ones
/// (it only sizes the cells and picks the large-h particles, so a sample will do).
template <int D>
Real median_h(const Particles<D> &p, std::size_t n) {
    const std::size_t stride = std::max<std::size_t>(1, n / 4096);
    std::vector<Real> hs;
    hs.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) hs.push_back(p.h[i]);
    auto mid = hs.begin() + std::ptrdiff_t(hs.size() / 2);
    std::nth_element(hs.begin(), mid, hs.end());
    return *mid;
}

} // namespace particula::sph::engine
