// The cell list must return exactly the brute-force neighbour sets, with the same separations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using namespace particula::neighbours;

namespace {

template <int D>
using Hits = std::vector<std::pair<std::size_t, Vec<D>>>;

template <int D>
Hits<D> sorted(Hits<D> h) {
    std::sort(h.begin(), h.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    return h;
}

template <int D>
void expect_same(const CellList<D> &cl, std::span<const Vec<D>> x, const Box<D> &box,
                 const Vec<D> &xi, Real radius, const char *what) {
    Hits<D> got, want;
    cl.for_each_neighbour(xi, radius,
                          [&](std::size_t j, const Vec<D> &dx) { got.emplace_back(j, dx); });
    brute_force_neighbours<D>(x, box, xi, radius,
                              [&](std::size_t j, const Vec<D> &dx) { want.emplace_back(j, dx); });
    got = sorted<D>(got);
    want = sorted<D>(want);
    ASSERT_EQ(got.size(), want.size()) << what << " radius " << radius;
    for (std::size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(got[k].first, want[k].first) << what;
        // Same formula on the same numbers: bitwise equal separations.
        EXPECT_EQ(got[k].second, want[k].second) << what;
    }
}

template <int D>
Vec<D> random_point(std::mt19937_64 &rng, const Box<D> &box, Real spill) {
    Vec<D> p;
    for (int a = 0; a < D; ++a) {
        std::uniform_real_distribution<Real> u(box.lo[a] - spill * box.length(a),
                                               box.hi[a] + spill * box.length(a));
        p[a] = u(rng);
    }
    return p;
}

// Random points in random boxes, every combination of periodic axes, cell sizes from a tenth of
// the box to more than the box, a different radius for every query (as with a varying h).
template <int D>
void random_study(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> u01(0, 1);
    CellList<D> cl;
    for (int trial = 0; trial < 40; ++trial) {
        Vec<D> lo, hi;
        std::array<bool, D> per{};
        for (int a = 0; a < D; ++a) {
            lo[a] = -2 + 4 * u01(rng);
            hi[a] = lo[a] + 0.3 + 3 * u01(rng);
            per[std::size_t(a)] = ((trial >> a) & 1) != 0;
        }
        const Box<D> box(lo, hi, per);
        const std::size_t np = 1 + static_cast<std::size_t>(400 * u01(rng));
        std::vector<Vec<D>> x(np);
        for (auto &p : x) {
            p = random_point<D>(rng, box, 0);
            // open axes: a few particles outside the box must still be found
            for (int a = 0; a < D; ++a)
                if (!per[std::size_t(a)] && u01(rng) < 0.05)
                    p[a] += (u01(rng) - 0.5) * box.length(a);
        }
        Real min_len = box.length(0);
        for (int a = 1; a < D; ++a) min_len = std::min(min_len, box.length(a));
        const Real cell = min_len * (0.05 + 1.2 * u01(rng));
        cl.build(std::span<const Vec<D>>(x), box, cell);
        for (int q = 0; q < 30; ++q) {
            const Real radius = cell * (q == 0 ? 1.0 : u01(rng));
            const Vec<D> xi = q % 2 == 0 ? x[std::size_t(q) % np] : random_point<D>(rng, box, 0.1);
            expect_same<D>(cl, std::span<const Vec<D>>(x), box, xi, radius, "random");
        }
    }
}

template <int D>
void check_order(const CellList<D> &cl, std::size_t np) {
    const auto &order = cl.sorted_order();
    ASSERT_EQ(order.size(), np);
    std::vector<std::size_t> seen(order);
    std::sort(seen.begin(), seen.end());
    for (std::size_t i = 0; i < np; ++i) ASSERT_EQ(seen[i], i) << "not a permutation";
    // the cells partition the order, in order
    std::size_t pos = 0;
    for (std::size_t c = 0; c < cl.cell_count(); ++c) {
        const auto part = cl.cell_particles(c);
        for (std::size_t k = 0; k < part.size(); ++k) {
            ASSERT_EQ(part[k], order[pos + k]);
            if (k > 0) {
                EXPECT_LT(part[k - 1], part[k]); // by index within a cell
            }
        }
        pos += part.size();
    }
    EXPECT_EQ(pos, np);
}

} // namespace

TEST(CellList, MatchesBruteForce1D) { random_study<1>(11); }
TEST(CellList, MatchesBruteForce2D) { random_study<2>(22); }
TEST(CellList, MatchesBruteForce3D) { random_study<3>(33); }

// Many cells per axis and every particle inside the box: the query applies one image correction
// per range of cells instead of testing each pair; it must agree with the brute force exactly.
template <int D>
void many_cells(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> u01(0, 1);
    for (int trial = 0; trial < 8; ++trial) {
        Vec<D> lo, hi;
        std::array<bool, D> per{};
        for (int a = 0; a < D; ++a) {
            lo[a] = -1 + u01(rng);
            hi[a] = lo[a] + 1 + u01(rng);
            per[std::size_t(a)] = trial % 4 != 3 || a == 0;
        }
        const Box<D> box(lo, hi, per);
        std::vector<Vec<D>> x(D == 1 ? 300 : 1500);
        for (auto &p : x) p = random_point<D>(rng, box, 0);
        Real min_len = box.length(0);
        for (int a = 1; a < D; ++a) min_len = std::min(min_len, box.length(a));
        const Real cell = min_len / (5 + 6 * u01(rng));
        CellList<D> cl;
        cl.build(std::span<const Vec<D>>(x), box, cell);
        for (std::size_t i = 0; i < x.size(); i += 3)
            expect_same<D>(cl, std::span<const Vec<D>>(x), box, x[i], cell * (0.3 + 0.7 * u01(rng)),
                           "many cells");
    }
}

TEST(CellList, ManyCellsPeriodic1D) { many_cells<1>(101); }
TEST(CellList, ManyCellsPeriodic2D) { many_cells<2>(202); }
TEST(CellList, ManyCellsPeriodic3D) { many_cells<3>(303); }

// Periodic boxes of one, two and three cells per axis, with radii up to the cell size (more than
// half the box): every particle must be reported once, with its minimum image.
TEST(CellList, TinyPeriodicBoxes) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<Real> u01(0, 1);
    for (Real cell : {0.3, 0.34, 0.45, 0.5, 0.9, 1.0, 1.5}) {
        const Box<3> box({0, 0, 0}, {1, 1, 1}, {true, true, true});
        std::vector<Vec<3>> x(60);
        for (auto &p : x) p = random_point<3>(rng, box, 0);
        CellList<3> cl;
        cl.build(std::span<const Vec<3>>(x), box, cell);
        for (auto n : cl.cells_per_axis()) EXPECT_LE(n, 3u);
        for (const auto &xi : x) {
            expect_same<3>(cl, std::span<const Vec<3>>(x), box, xi, std::min<Real>(cell, 1.0),
                           "tiny");
            expect_same<3>(cl, std::span<const Vec<3>>(x), box, xi, 0.5 * cell, "tiny");
        }
        // with radius above half the box every particle is within reach: each exactly once
        if (cell >= 0.9) {
            std::vector<int> hits(x.size(), 0);
            cl.for_each_neighbour(x[0], 0.9, [&](std::size_t j, const Vec<3> &) { ++hits[j]; });
            for (int h : hits) EXPECT_EQ(h, 1);
        }
        check_order<3>(cl, x.size());
    }
}

// A lattice puts many points exactly on cell faces and at exactly the radius: ties must be
// treated alike (|dx| < radius, strictly).
TEST(CellList, LatticeWithTies) {
    const int m = 8;
    std::vector<Vec<2>> x;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) x.push_back(Vec<2>{{0.125 * i, 0.125 * j}});
    for (bool periodic : {false, true}) {
        const Box<2> box({0, 0}, {1, 1}, {periodic, periodic});
        for (Real cell : {0.125, 0.25, 0.3}) {
            CellList<2> cl;
            cl.build(std::span<const Vec<2>>(x), box, cell);
            for (const auto &xi : x)
                for (Real r : {0.125, 0.25, cell})
                    if (r <= cell)
                        expect_same<2>(cl, std::span<const Vec<2>>(x), box, xi, r, "lattice");
            check_order<2>(cl, x.size());
        }
    }
}

TEST(CellList, LargerRadiusThanCellStillExact) {
    std::mt19937_64 rng(9);
    const Box<3> box({0, 0, 0}, {2, 1, 1}, {true, false, true});
    std::vector<Vec<3>> x(300);
    for (auto &p : x) p = random_point<3>(rng, box, 0);
    CellList<3> cl;
    cl.build(std::span<const Vec<3>>(x), box, 0.1);
    for (std::size_t i = 0; i < x.size(); i += 7)
        expect_same<3>(cl, std::span<const Vec<3>>(x), box, x[i], 0.35, "wide");
}

TEST(CellList, SortedOrderIsPermutationAndCellsPartition) {
    std::mt19937_64 rng(3);
    const Box<3> box({0, 0, 0}, {1, 2, 3}, {true, false, true});
    std::vector<Vec<3>> x(1000);
    for (auto &p : x) p = random_point<3>(rng, box, 0.05);
    CellList<3> cl;
    cl.build(std::span<const Vec<3>>(x), box, 0.2);
    check_order<3>(cl, x.size());
    // cells are in row-major order: the cell of the sorted particles never decreases
    std::size_t prev = 0;
    for (std::size_t i : cl.sorted_order()) {
        const std::size_t c = cl.cell_of(x[i]);
        EXPECT_GE(c, prev);
        prev = c;
    }
    // every cell is at least cell_size wide
    for (int a = 0; a < 3; ++a) EXPECT_GE(cl.cell_side(a), 0.2);
    // rebuilding with fewer particles reuses the object
    x.resize(10);
    cl.build(std::span<const Vec<3>>(x), box, 0.5);
    check_order<3>(cl, x.size());
}

TEST(CellList, ThirdArgumentIsSquaredDistance) {
    const Box<1> box({0}, {1}, {true});
    std::vector<Vec<1>> x{Vec<1>{{0.05}}, Vec<1>{{0.95}}, Vec<1>{{0.5}}};
    CellList<1> cl;
    cl.build(std::span<const Vec<1>>(x), box, 0.2);
    std::vector<std::size_t> js;
    cl.for_each_neighbour(x[0], 0.2, [&](std::size_t j, const Vec<1> &dx, Real r2) {
        EXPECT_EQ(r2, norm2(dx));
        js.push_back(j);
    });
    std::sort(js.begin(), js.end());
    EXPECT_EQ(js, (std::vector<std::size_t>{0, 1})); // 0.95 is 0.1 away through the wrap
}

TEST(CellList, BadInput) {
    const Box<2> box({0, 0}, {1, 1});
    std::vector<Vec<2>> x{Vec<2>{{0.5, 0.5}}};
    CellList<2> cl;
    EXPECT_THROW(cl.build(std::span<const Vec<2>>(x), box, 0.0), InputError);
    EXPECT_THROW(cl.build(std::span<const Vec<2>>(x), box, -1.0), InputError);
    EXPECT_THROW(cl.build(std::span<const Vec<2>>(x), box, std::nan("")), InputError);
    x.push_back(Vec<2>{{std::numeric_limits<Real>::quiet_NaN(), 0.1}});
    EXPECT_THROW(cl.build(std::span<const Vec<2>>(x), box, 0.1), RunError);
    // a tiny cell size is coarsened, never an allocation of 1e20 cells
    x.pop_back();
    cl.build(std::span<const Vec<2>>(x), box, 1e-10);
    EXPECT_LE(cl.cell_count(), 64u);
    expect_same<2>(cl, std::span<const Vec<2>>(x), box, x[0], 1e-10, "tiny cell");
}

TEST(CellList, EmptyAndSingle) {
    const Box<3> box({0, 0, 0}, {1, 1, 1}, {true, false, true});
    std::vector<Vec<3>> x;
    CellList<3> cl;
    cl.build(std::span<const Vec<3>>(x), box, 0.1);
    int hits = 0;
    cl.for_each_neighbour(Vec<3>{{0.5, 0.5, 0.5}}, 0.1,
                          [&](std::size_t, const Vec<3> &) { ++hits; });
    EXPECT_EQ(hits, 0);
    EXPECT_TRUE(cl.sorted_order().empty());
    x.push_back(Vec<3>{{0.99, 0.5, 0.01}});
    cl.build(std::span<const Vec<3>>(x), box, 0.1);
    expect_same<3>(cl, std::span<const Vec<3>>(x), box, Vec<3>{{0.02, 0.5, 0.98}}, 0.1, "single");
    cl.for_each_neighbour(Vec<3>{{0.02, 0.5, 0.98}}, 0.1,
                          [&](std::size_t, const Vec<3> &) { ++hits; });
    EXPECT_EQ(hits, 1); // through the wrap on x and z
}
