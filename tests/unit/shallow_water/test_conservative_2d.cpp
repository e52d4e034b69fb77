// The 2D conservative shallow-water particles (include/particula/methods/shallow_water/
// conservative_2d.hpp): what the formulation guarantees to round-off.  The pressure forces act in
// antisymmetric pairs, so momentum changes only by the walls (mirror particles) and the bed; the
// volumes are fixed, so the mass is exact; a lake at rest on the lattice gives the same bracket
// V_j + a_j (b_j - b_i) for every neighbour, and forces that cancel over any bed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/methods/shallow_water/conservative_2d.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

struct Lattice {
    std::vector<Vec2> x, v;
    std::vector<Real> h;
};

/// Cell centres of an n x n lattice over the unit square with depth h(x, y), velocity u(x, y).
template <class H, class U>
Lattice lattice(std::size_t n, H h, U u) {
    Lattice l;
    const Real d = 1.0 / Real(n);
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 p{(Real(i) + 0.5) * d, (Real(j) + 0.5) * d};
            l.x.push_back(p);
            l.h.push_back(h(p[0], p[1]));
            l.v.push_back(u(p[0], p[1]));
        }
    return l;
}

Options2D options(std::size_t n, Boundary bx, Boundary by) {
    Options2D o;
    o.spacing = 1.0 / Real(n);
    o.boundary = {bx, by};
    return o;
}

/// A hump of water moving to the upper right: it steepens and reaches the walls.
ConservativeSolver2D basin(Boundary bx, Boundary by, std::size_t n = 24) {
    auto l = lattice(
        n,
        [](Real x, Real y) {
            return 1 + 0.5 * std::exp(-30 * ((x - 0.4) * (x - 0.4) + (y - 0.5) * (y - 0.5)));
        },
        [](Real x, Real y) {
            return Vec2{0.5 + 0.3 * std::sin(2 * M_PI * y), 0.4 * std::cos(2 * M_PI * x)};
        });
    return ConservativeSolver2D(options(n, bx, by), l.x, l.h, l.v);
}

/// Momentum scale: sum V_i (|v_i| + sqrt(g h_i)).
Real scale(const ConservativeSolver2D &s) {
    Real m = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        m += s.volumes()[i] * (norm(s.v()[i]) + std::sqrt(9.81 * s.depths()[i]));
    return m;
}

} // namespace

TEST(ShallowWater2D, MomentumChangesOnlyByTheWallImpulse) {
    ConservativeSolver2D s = basin(Boundary::wall, Boundary::wall);
    const Totals2D t0 = s.totals();
    for (int k = 0; k < 150; ++k) s.step(1e9);
    const Totals2D t = s.totals();
    EXPECT_EQ(t.mass, t0.mass);
    for (int a = 0; a < 2; ++a) {
        const Real dp = t.momentum[a] - t0.momentum[a];
        EXPECT_GT(std::abs(dp), 1e-3 * scale(s)) << "axis " << a; // the walls act
        EXPECT_NEAR(dp, s.wall_impulse()[a], 1e-10 * scale(s)) << "axis " << a;
        EXPECT_EQ(s.bed_impulse()[a], 0);
    }
}

TEST(ShallowWater2D, MomentumIsConstantWhenPeriodic) {
    ConservativeSolver2D s = basin(Boundary::periodic, Boundary::periodic);
    const Totals2D t0 = s.totals();
    for (int k = 0; k < 150; ++k) s.step(1e9);
    for (int a = 0; a < 2; ++a) {
        EXPECT_NEAR(s.totals().momentum[a], t0.momentum[a], 1e-12 * scale(s));
        EXPECT_EQ(s.wall_impulse()[a], 0);
    }
}

TEST(ShallowWater2D, MomentumWithABedChangesByTheWallAndBedImpulses) {
    const std::size_t n = 24;
    auto l = lattice(
        n, [](Real x, Real) { return 1 + 0.3 * x; },
        [](Real, Real) {
            return Vec2{0.2, -0.1};
        });
    ConservativeSolver2D s(
        options(n, Boundary::wall, Boundary::periodic), l.x, l.h, l.v,
        [](Real x, Real y) { return 0.2 * std::sin(3 * x) * std::cos(2 * M_PI * y); });
    const Totals2D t0 = s.totals();
    for (int k = 0; k < 100; ++k) s.step(1e9);
    for (int a = 0; a < 2; ++a) {
        const Real dp = s.totals().momentum[a] - t0.momentum[a];
        EXPECT_GT(std::abs(s.bed_impulse()[a]), 1e-4 * scale(s)) << "axis " << a;
        EXPECT_NEAR(dp, s.wall_impulse()[a] + s.bed_impulse()[a], 1e-10 * scale(s));
    }
}

TEST(ShallowWater2D, LakeAtRestOverABumpStaysFlat) {
    // Walls on one axis, periodic on the other; the bump reaches the walls.
    for (const Boundary by : {Boundary::wall, Boundary::periodic}) {
        const std::size_t n = 20;
        auto bed = [](Real x, Real y) {
            return 0.4 * std::exp(-10 * ((x - 0.45) * (x - 0.45) + (y - 0.5) * (y - 0.5))) +
                   0.1 * x;
        };
        auto l = lattice(
            n, [&](Real x, Real y) { return 1 - bed(x, y); },
            [](Real, Real) {
                return Vec2{0, 0};
            });
        ConservativeSolver2D s(options(n, Boundary::wall, by), l.x, l.h, l.v, bed);
        const std::vector<Vec2> x0 = s.x();
        for (int k = 0; k < 200; ++k) s.step(1e9);
        Real dx = 0, dv = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            dx = std::max(dx, norm(s.x()[i] - x0[i]));
            dv = std::max(dv, norm(s.v()[i]));
        }
        EXPECT_LT(dx, 1e-12);
        EXPECT_LT(dv, 1e-12);
        EXPECT_GT(s.time(), 0.05);
    }
}

/// The scatter-form depth integrated over the unit square by the midpoint rule on m x m points.
Real scatter_integral(const ConservativeSolver2D &s, std::size_t m) {
    Real sum = 0;
    const Real d = 1.0 / Real(m);
    for (std::size_t j = 0; j < m; ++j)
        for (std::size_t i = 0; i < m; ++i)
            sum += s.scatter_depth({(Real(i) + 0.5) * d, (Real(j) + 0.5) * d});
    return sum * d * d;
}

// The reconstructed depth of the 2D particles is the scatter-form kernel sum; its integral is
// sum V_j exactly (each kernel integrates to one, the walls' mirrors return what crosses them).
// Measured by quadrature, which converges to it as the grid refines (the kernel is C2, so the
// midpoint rule's error falls fast); the particles' own measure sum h_i a_i (gather form) does
// not: it is off by the interpolation error once the particles have moved.
TEST(ShallowWater2D, ScatterDepthIntegratesToTheVolume) {
    for (Boundary b : {Boundary::wall, Boundary::periodic}) {
        ConservativeSolver2D s = basin(b, b);
        for (int k = 0; k < 150; ++k) s.step(1e9);
        const Real mass = s.totals().mass;
        const Real coarse = scatter_integral(s, 96), fine = scatter_integral(s, 384);
        const Real gather = s.depth_integral();
        EXPECT_LT(std::abs(fine / mass - 1), 1e-9) << "periodic " << (b == Boundary::periodic);
        EXPECT_LT(std::abs(fine / mass - 1), std::abs(coarse / mass - 1) + 1e-15);
        std::printf("%s: scatter integral - V at 96^2, 384^2 points: %.2e, %.2e relative; "
                    "sum h_i a_i - V: %.2e\n",
                    b == Boundary::wall ? "walls" : "periodic", coarse / mass - 1, fine / mass - 1,
                    gather / mass - 1);
    }
}

TEST(ShallowWater2D, DepthsStayPositiveAtAFrontAndTheMassIsExact) {
    // Water in the left half only: a dry dam break.
    const std::size_t n = 24;
    auto l = lattice(
        n, [](Real, Real) { return 1.0; },
        [](Real, Real) {
            return Vec2{0, 0};
        });
    Lattice wet;
    for (std::size_t i = 0; i < l.x.size(); ++i)
        if (l.x[i][0] < 0.5) wet.x.push_back(l.x[i]), wet.h.push_back(1), wet.v.push_back({0, 0});
    ConservativeSolver2D s(options(n, Boundary::wall, Boundary::wall), wet.x, wet.h, wet.v);
    const Real m0 = s.totals().mass;
    Real front0 = 0;
    for (const auto &p : s.x()) front0 = std::max(front0, p[0]);
    for (int k = 0; k < 100; ++k) s.step(1e9);
    Real front = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_GT(s.depths()[i], 0);
        front = std::max(front, s.x()[i][0]);
    }
    EXPECT_EQ(s.totals().mass, m0);
    EXPECT_GT(front, front0 + 0.05); // the front moved into the dry half
}

TEST(ShallowWater2D, RefusesDryParticles) {
    auto l = lattice(
        8, [](Real, Real) { return 1.0; },
        [](Real, Real) {
            return Vec2{0, 0};
        });
    l.h[3] = 0;
    EXPECT_THROW(ConservativeSolver2D(options(8, Boundary::wall, Boundary::wall), l.x, l.h, l.v),
                 InputError);
}
