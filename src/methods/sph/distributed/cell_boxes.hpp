#pragma once
// A rank's region as a few boxes instead of one: the rank holds the particles of one range of
// Morton keys, and a range of keys is a union of Morton cells (every prefix of a key's bits is
// an axis-aligned box).  Cutting the range into the cells of the finest level at which it
// spans at most `max_cells` of them, and taking the bounding box of the rank's particles in
// each, follows an L-shaped or staircase piece of the curve closely, where its one bounding box
// reaches far past it (the top-level tree cells of SWIFT and Gadget serve the same purpose).
// Particles whose keys have left the range since the last balance get one box of their own.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "distributed/decomposition.hpp"
#include "particula/core/box.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph::distributed {

template <int D>
struct CellBox {
    Vec<D> lo{}, hi{};
    Real reach = 0; ///< the largest radius of its particles
};

/// Boxes covering x[0, n), whose keys mostly lie in [key_lo, key_hi) (key_hi exclusive; 0 for
/// the end of the curve), at most max_cells + 1 of them, none empty; each box's reach is the
/// largest radius[i] of its particles (a blast's hot, wide particles widen only their own box).
template <int D>
std::vector<CellBox<D>> cell_boxes(const std::vector<Vec<D>> &x, const std::vector<Real> &radius,
                                   std::size_t n, const Box<D> &box, std::uint64_t key_lo,
                                   std::uint64_t key_hi, std::size_t max_cells) {
    constexpr int bits = D * key_bits<D>;
    const std::uint64_t last = key_hi == 0 ? (std::uint64_t(1) << bits) - 1 : key_hi - 1;
    // The finest shift at which [key_lo, last] spans at most max_cells cells.
    int shift = 0;
    while (shift < bits && (last >> shift) - (key_lo >> shift) + 1 > max_cells) ++shift;
    const std::uint64_t first_cell = key_lo >> shift;
    const std::size_t cells = std::size_t((last >> shift) - first_cell + 1);
    constexpr Real inf = std::numeric_limits<Real>::infinity();
    std::vector<CellBox<D>> out(cells + 1);
    for (auto &b : out)
        for (int a = 0; a < D; ++a) {
            b.lo[a] = inf;
            b.hi[a] = -inf;
        }
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t key = morton_key<D>(x[i], box);
        const std::size_t c = key >= key_lo && key <= last
                                  ? std::size_t((key >> shift) - first_cell)
                                  : cells; // strayed out of the range: the last box
        for (int a = 0; a < D; ++a) {
            out[c].lo[a] = std::min(out[c].lo[a], x[i][a]);
            out[c].hi[a] = std::max(out[c].hi[a], x[i][a]);
        }
        out[c].reach = std::max(out[c].reach, radius[i]);
    }
    out.erase(std::remove_if(out.begin(), out.end(),
                             [](const CellBox<D> &b) { return !(b.lo[0] <= b.hi[0]); }),
              out.end());
    return out;
}

} // namespace particula::sph::distributed
