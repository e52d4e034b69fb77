#pragma once
// Which particles a rank needs from the others: each rank's region is the bounding box of its
// particles with a reach (the largest gather radius of its density loop); a particle goes to
// every other rank whose region it lies within the larger of that reach and its own kernel
// support, the nearest periodic image counting on periodic axes.  Mirror particles at walls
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
    Real occupied = 0; ///< 1 when the rank holds particles, else 0
};

/// The bounding box of x[0, n) with the reach.
template <int D>
Region<D> region_of(const std::vector<Vec<D>> &x, std::size_t n, Real reach) {
    Region<D> r;
    r.reach = reach;
    if (n == 0) return r;
    r.occupied = 1;
    r.lo = r.hi = x[0];
    for (std::size_t i = 1; i < n; ++i)
        for (int a = 0; a < D; ++a) {
            r.lo[a] = std::min(r.lo[a], x[i][a]);
            r.hi[a] = std::max(r.hi[a], x[i][a]);
        }
    return r;
}

/// Every rank's region (collective).
template <int D>
std::vector<Region<D>> all_regions(const Region<D> &mine) {
    static_assert(sizeof(Region<D>) == (2 * D + 2) * sizeof(Real));
    std::vector<Region<D>> all(static_cast<std::size_t>(world_size()));
    MPI_Allgather(&mine, int(sizeof(Region<D>)), MPI_BYTE, all.data(), int(sizeof(Region<D>)),
                  MPI_BYTE, MPI_COMM_WORLD);
    return all;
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
