#pragma once
// Which particles a rank needs from the others: each rank's region is a few boxes, the
// bounding boxes of its particles in the Morton cells of its key range (cell_boxes.hpp), each
// with a reach (the largest gather radius of its density loop there); a particle goes to every
// other rank one of whose boxes it lies within the larger of that box's reach and its own
// kernel support, the nearest periodic image counting on periodic axes.  Mirror particles at walls
// are made by each rank from its particles and halo (a mirror image is never nearer to a
// particle than its source on the same side of the wall), so walls need nothing more.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <mpi.h>

#include "distributed/comm.hpp"
#include "particula/core/box.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph::distributed {

template <int D>
struct Region {
    Vec<D> lo{}, hi{};
    Real reach = 0;
    Real occupied = 0; ///< 1 when it holds particles, else 0
};

/// Every rank's regions (collective): its count, then the regions themselves.
template <int D>
std::vector<std::vector<Region<D>>> all_regions(const std::vector<Region<D>> &mine) {
    static_assert(sizeof(Region<D>) == (2 * D + 2) * sizeof(Real));
    const auto ranks = static_cast<std::size_t>(world_size());
    const int bytes = int(sizeof(Region<D>));
    std::vector<int> count(ranks), offset(ranks + 1, 0);
    const int n = int(mine.size()) * bytes;
    MPI_Allgather(&n, 1, MPI_INT, count.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (std::size_t r = 0; r < ranks; ++r) offset[r + 1] = offset[r] + count[r];
    std::vector<Region<D>> flat(std::size_t(offset[ranks] / bytes));
    MPI_Allgatherv(mine.data(), n, MPI_BYTE, flat.data(), count.data(), offset.data(), MPI_BYTE,
                   MPI_COMM_WORLD);
    std::vector<std::vector<Region<D>>> all(ranks);
    for (std::size_t r = 0; r < ranks; ++r)
        all[r].assign(flat.begin() + offset[r] / bytes, flat.begin() + offset[r + 1] / bytes);
    return all;
}

/// The box enclosing regions (none empty), with their largest reach.
template <int D>
Region<D> enclosing(const std::vector<Region<D>> &regions) {
    Region<D> e = regions.front();
    for (const Region<D> &b : regions) {
        for (int a = 0; a < D; ++a) {
            e.lo[a] = std::min(e.lo[a], b.lo[a]);
            e.hi[a] = std::max(e.hi[a], b.hi[a]);
        }
        e.reach = std::max(e.reach, b.reach);
    }
    return e;
}

/// Squared distance from x to the region's box, through the nearest image on periodic axes.
template <int D>
Real distance2(const Vec<D> &x, const Region<D> &r, const Box<D> &box) {
    Real d2 = 0;
    for (int a = 0; a < D; ++a) {
        auto gap = [&](Real y) { return std::max({Real(0), r.lo[a] - y, y - r.hi[a]}); };
        Real g = gap(x[a]);
        if (box.periodic[std::size_t(a)])
            g = std::min({g, gap(x[a] + box.length(a)), gap(x[a] - box.length(a))});
        d2 += g * g;
    }
    return d2;
}

/// Squared distance between the boxes of two regions, through the nearest image on periodic
/// axes: no point of a's box is nearer to b's (the same differences, rounded alike).
template <int D>
Real distance2(const Region<D> &a, const Region<D> &b, const Box<D> &box) {
    Real d2 = 0;
    for (int k = 0; k < D; ++k) {
        auto gap = [&](Real shift) {
            return std::max({Real(0), b.lo[k] - (a.hi[k] + shift), (a.lo[k] + shift) - b.hi[k]});
        };
        Real g = gap(0);
        if (box.periodic[std::size_t(k)])
            g = std::min({g, gap(box.length(k)), gap(-box.length(k))});
        d2 += g * g;
    }
    return d2;
}

} // namespace particula::sph::distributed
