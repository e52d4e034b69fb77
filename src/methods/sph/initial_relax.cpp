// A glass-like distribution of points (particles.lattice = "relaxed"): the points of a cubic
// lattice, displaced at random by up to 0.4 of the spacing and then relaxed by a short-range
// repulsion, the way glass initial conditions are made for SPH (White 1996, "Formation and
// evolution of galaxies", Les Houches; Diehl et al. 2015, PASA 32, e048): no lattice
// directions, and every point with about the same volume.  The random numbers come from the
// point's index (splitmix64), so the glass is the same on every run and for any thread count.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "initial_sources.hpp"
#include "particula/neighbours/cell_list.hpp"

namespace particula::sph {

namespace {

/// A uniform number in [-1, 1) from an integer (splitmix64, Steele, Lea & Flood 2014).
Real uniform(std::uint64_t k) {
    std::uint64_t z = k + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return Real(z >> 11) * (Real(2) / Real(std::uint64_t(1) << 53)) - 1;
}

/// Keep a point inside the box: wrapped on periodic axes, reflected off the others.
template <int D>
Vec<D> inside(const Box<D> &box, Vec<D> x) {
    x = box.wrap(x);
    for (int a = 0; a < D; ++a) {
        if (box.periodic[std::size_t(a)]) continue;
        if (x[a] < box.lo[a]) x[a] = 2 * box.lo[a] - x[a];
        if (x[a] >= box.hi[a]) x[a] = 2 * box.hi[a] - x[a];
        x[a] = std::min(std::max(x[a], box.lo[a]), std::nextafter(box.hi[a], box.lo[a]));
    }
    return x;
}

/// The repulsion on a point at separation dx (|dx| = r < reach) of another: (1 - r/reach)^2
/// along dx / r.
template <int D>
void push(Vec<D> &force, const Vec<D> &dx, Real r, Real reach) {
    if (!(r > 0)) return;
    const Real s = 1 - r / reach;
    force += (s * s / r) * dx;
}

} // namespace

template <int D>
std::vector<Vec<D>> relaxed_points(const Box<D> &box, Real spacing, int iterations) {
    std::vector<Vec<D>> x = lattice<D>(box.lo, box.hi, spacing, Lattice::cubic);
    const std::size_t n = x.size();
    const Real d = std::pow(box.volume() / Real(n), Real(1) / Real(D));
    for (std::size_t i = 0; i < n; ++i) {
        for (int a = 0; a < D; ++a) x[i][a] += Real(0.4) * d * uniform(std::uint64_t(D * i + a));
        x[i] = inside(box, x[i]);
    }
    const Real reach = 2 * d; // about the first two shells of neighbours
    std::vector<Vec<D>> force(n);
    neighbours::CellList<D> cells;
    for (int it = 0; it < iterations; ++it) {
        cells.build(std::span<const Vec<D>>(x), box, reach);
        for (std::size_t i = 0; i < n; ++i) {
            Vec<D> f{};
            cells.for_each_neighbour(x[i], reach, [&](std::size_t, const Vec<D> &dx, Real r2) {
                push(f, dx, std::sqrt(r2), reach);
            });
            // Behind a wall, the mirror images of the points push as the points do (the
            // images near x_i are the points near its own image, reflected).
            for (int a = 0; a < D; ++a) {
                if (box.periodic[std::size_t(a)]) continue;
                for (const Real wall : {box.lo[a], box.hi[a]}) {
                    if (!(std::abs(x[i][a] - wall) < reach)) continue;
                    Vec<D> image = x[i];
                    image[a] = 2 * wall - x[i][a];
                    cells.for_each_neighbour(image, reach, [&](std::size_t, Vec<D> s, Real r2) {
                        s[a] = -s[a];
                        push(f, s, std::sqrt(r2), reach);
                    });
                }
            }
            force[i] = f;
        }
        // Steps of at most a tenth of the spacing, shrinking as the glass settles.
        const Real step = Real(0.1) * d * (1 - Real(it) / Real(iterations));
        for (std::size_t i = 0; i < n; ++i) {
            const Real f = norm(force[i]);
            if (f > 0) x[i] = inside(box, x[i] + (step * std::min(f, Real(1)) / f) * force[i]);
        }
    }
    return x;
}

template std::vector<Vec<1>> relaxed_points<1>(const Box<1> &, Real, int);
template std::vector<Vec<2>> relaxed_points<2>(const Box<2> &, Real, int);
template std::vector<Vec<3>> relaxed_points<3>(const Box<3> &, Real, int);

} // namespace particula::sph
