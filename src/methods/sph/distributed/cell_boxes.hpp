#pragma once
// A rank's region as a few boxes instead of one: the rank holds the particles of one range of
// Morton keys, and a range of keys is a union of Morton cells (every prefix of a key's bits is
// an axis-aligned box).  Cutting the range into the cells of the finest level at which it
// spans at most `max_cells` of them, and taking the bounding box of the rank's particles in
// each, follows an L-shaped or staircase piece of the curve closely, where its one bounding box
// reaches far past it (the top-level tree cells of SWIFT and Gadget serve the same purpose).
// Particles whose keys have left the range since the last balance get one box of their own.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "distributed/decomposition.hpp"
#include "distributed/halo.hpp"
#include "particula/core/box.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph::distributed {

/// Boxes covering x[0, n), whose keys mostly lie in [key_lo, key_hi) (key_hi exclusive; 0 for
/// the end of the curve), at most max_cells + 1 of them, none empty; each box's reach is the
/// largest radius[i] of its particles (a blast's hot, wide particles widen only their own box).
/// cell[i] is the box that holds particle i.
template <int D>
std::vector<Region<D>> cell_boxes(const std::vector<Vec<D>> &x, const std::vector<Real> &radius,
                                  std::size_t n, const Box<D> &box, std::uint64_t key_lo,
                                  std::uint64_t key_hi, std::size_t max_cells,
                                  std::vector<std::size_t> *cell = nullptr) {
    constexpr int bits = D * key_bits<D>;
    constexpr std::uint64_t top = (std::uint64_t(1) << bits) - 1;
    const std::uint64_t last = key_hi == 0 ? top : std::min(key_hi - 1, top);
    // The finest shift at which [key_lo, last] spans at most max_cells cells (none if empty).
    int shift = 0;
    std::size_t cells = 0;
    if (key_lo <= last) {
        while (shift < bits && (last >> shift) - (key_lo >> shift) + 1 > max_cells) ++shift;
        cells = std::size_t((last >> shift) - (key_lo >> shift) + 1);
    }
    constexpr Real inf = std::numeric_limits<Real>::infinity();
    std::vector<Region<D>> out(cells + 1);
    for (auto &b : out)
        for (int a = 0; a < D; ++a) {
            b.lo[a] = inf;
            b.hi[a] = -inf;
        }
    std::vector<std::size_t> at(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t key = morton_key<D>(x[i], box);
        const std::size_t c = key >= key_lo && key <= last
                                  ? std::size_t((key >> shift) - (key_lo >> shift))
                                  : cells; // strayed out of the range: the last box
        Region<D> &b = out[c];
        for (int a = 0; a < D; ++a) {
            b.lo[a] = std::min(b.lo[a], x[i][a]);
            b.hi[a] = std::max(b.hi[a], x[i][a]);
        }
        b.reach = std::max(b.reach, radius[i]);
        b.occupied = 1;
        at[i] = c;
    }
    // Drop the empty boxes, renumbering the particles' boxes.
    std::vector<std::size_t> renumber(out.size());
    std::size_t kept = 0;
    for (std::size_t c = 0; c < out.size(); ++c) {
        renumber[c] = kept;
        if (out[c].occupied != 0) out[kept++] = out[c];
    }
    out.resize(kept);
    if (cell) {
        cell->resize(n);
        for (std::size_t i = 0; i < n; ++i) (*cell)[i] = renumber[at[i]];
    }
    return out;
}

} // namespace particula::sph::distributed
