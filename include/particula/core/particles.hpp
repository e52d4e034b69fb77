#pragma once
// Particle storage as a structure of arrays: one contiguous array per field.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/vec.hpp"

namespace particula {

/// The fields every method shares.  Methods keep extra per-particle state in their own
/// arrays of the same length and reorder them with the same permutation.
template <int D>
struct Particles {
    std::vector<Vec<D>> x;      ///< positions
    std::vector<Vec<D>> v;      ///< velocities
    std::vector<Real> m;        ///< masses (or weights)
    std::vector<ParticleId> id; ///< stable identifiers, 1-based

    std::size_t size() const { return x.size(); }

    void resize(std::size_t n) {
        x.resize(n);
        v.resize(n);
        m.resize(n);
        const std::size_t old = id.size();
        id.resize(n);
        for (std::size_t i = old; i < n; ++i) id[i] = ParticleId(i + 1);
    }

    /// Apply a permutation (new[i] = old[perm[i]]) to every column.
    void reorder(const std::vector<std::size_t> &perm) {
        apply_permutation(x, perm);
        apply_permutation(v, perm);
        apply_permutation(m, perm);
        apply_permutation(id, perm);
    }

    template <class T>
    static void apply_permutation(std::vector<T> &column, const std::vector<std::size_t> &perm) {
        if (column.empty()) return;
        PARTICULA_ASSERT(column.size() == perm.size());
        std::vector<T> out(column.size());
        for (std::size_t i = 0; i < perm.size(); ++i) out[i] = column[perm[i]];
        column.swap(out);
    }
};

} // namespace particula
