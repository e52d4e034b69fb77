// The shallow-water particle solver: a lake at rest stays at rest to round-off (flat bed and a
// bump, walls and periodic), mass is conserved to round-off, insertion and merging keep mass
// and momentum, the step lands on t_stop, and bad input is rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <omp.h>

#include "particula/core/error.hpp"
#include "particula/methods/shallow_water/solver.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

Solver lake(Boundary boundary, bool bump, bool viscosity, std::size_t n = 100) {
    Options o;
    o.lo = 0;
    o.hi = 10;
    o.boundary = boundary;
    o.viscosity = viscosity;
    auto bed = [bump](Real x) { return bump ? 0.2 * std::exp(-(x - 5) * (x - 5)) : 0.0; };
    auto p = uniform_particles(0, 10, n, [&](Real x) { return 1 - bed(x); });
    // Jitter the positions: a lake at rest is exact on any point set.
    for (std::size_t i = 0; i < n; ++i) {
        p.x[i] += 0.03 * std::sin(7.0 * Real(i));
        p.h[i] = 1 - bed(p.x[i]);
    }
    return Solver(o, p.x, p.h, p.u, p.m, bed);
}

} // namespace

TEST(ShallowWaterSolver, LakeAtRestStaysAtRest) {
    for (Boundary b : {Boundary::wall, Boundary::periodic})
        for (bool bump : {false, true}) {
            Solver s = lake(b, bump, true);
            const auto x0 = s.x();
            const auto h0 = s.h();
            for (int k = 0; k < 1000; ++k) s.advance(0.01);
            Real ex = 0, eh = 0, eu = 0;
            for (std::size_t i = 0; i < s.size(); ++i) {
                ASSERT_TRUE(std::isfinite(s.x()[i]) && std::isfinite(s.h()[i]) &&
                            std::isfinite(s.u()[i]));
                ex = std::max(ex, std::abs(s.x()[i] - x0[i]));
                eh = std::max(eh, std::abs(s.h()[i] - h0[i]));
                eu = std::max(eu, std::abs(s.u()[i]));
            }
            EXPECT_LT(ex, 1e-12) << "bump " << bump;
            EXPECT_LT(eh, 1e-12) << "bump " << bump;
            EXPECT_LT(eu, 1e-12) << "bump " << bump;
            std::printf("lake at rest (%s, bump %d): max |dx| %.2e, |dh| %.2e, |u| %.2e\n",
                        b == Boundary::wall ? "wall" : "periodic", int(bump), ex, eh, eu);
        }
}

TEST(ShallowWaterSolver, StepLandsOnStopTime) {
    Solver s = lake(Boundary::wall, false, false, 40);
    const Real dt = s.stable_dt();
    ASSERT_TRUE(std::isfinite(dt) && dt > 0);
    s.step(0.3 * dt);
    EXPECT_EQ(s.time(), 0.3 * dt);
    while (s.time() < 1.0) s.step(1.0);
    EXPECT_EQ(s.time(), 1.0);
}

namespace {
struct BoreRun {
    Real mass_drift = 0, max_rise = 0, final_change = 0;
};
/// Wet dam break 2 | 1 with walls, the step spread over one spacing (tanh).
BoreRun bore_run(std::size_t n) {
    Options o;
    o.lo = 0;
    o.hi = 10;
    o.boundary = Boundary::wall;
    o.viscosity = true;
    const Real w = 10.0 / Real(n);
    auto p =
        uniform_particles(0, 10, n, [w](Real x) { return 1.5 - 0.5 * std::tanh((x - 5) / w); });
    Solver s(o, p.x, p.h, p.u, p.m);
    const Totals t0 = s.totals();
    BoreRun r;
    while (s.time() < 0.4) {
        s.step(0.4);
        const Totals t = s.totals();
        if (!std::isfinite(t.energy)) return {1, 1, 1};
        r.mass_drift = std::max(r.mass_drift, std::abs(t.mass - t0.mass) / t0.mass);
        r.max_rise = std::max(r.max_rise, t.energy / t0.energy - 1);
        r.final_change = t.energy / t0.energy - 1;
    }
    return r;
}
} // namespace

TEST(ShallowWaterSolver, MassConservedAndEnergyDecaysAtABore) {
    // sum m_j is exact.  The pairwise viscosity only removes energy, but the MLS gradients are
    // not an energy-conserving discretisation: the start-up from the step raises E by an
    // amount that must vanish at first order with the spacing; at the end the bore has
    // dissipated energy.
    const BoreRun a = bore_run(100), b = bore_run(200);
    EXPECT_LT(a.mass_drift, 1e-14);
    EXPECT_LT(b.mass_drift, 1e-14);
    EXPECT_LT(a.final_change, 0);
    EXPECT_LT(b.final_change, 0);
    EXPECT_GT(a.max_rise / b.max_rise, 1.6);
    std::printf("dam break 2|1: start-up energy rise %.3e (N=100), %.3e (N=200); E(0.4)/E(0)-1 = "
                "%.3e, %.3e\n",
                a.max_rise, b.max_rise, a.final_change, b.final_change);
}

TEST(ShallowWaterSolver, InsertionAndMergingConserveMassAndMomentum) {
    Options o;
    o.lo = 0;
    o.hi = 1;
    o.boundary = Boundary::periodic;
    std::vector<Real> x, h, u, m;
    // Uneven spacing: a wide gap near 0.5 and two close pairs.
    for (int i = 0; i < 40; ++i) {
        Real xi = (i + 0.5) / 40;
        if (i == 20) xi += 0.014;
        if (i == 21) xi += 0.008;
        if (i == 30) xi -= 0.014;
        x.push_back(xi);
        h.push_back(1 + 0.1 * std::sin(2 * std::numbers::pi * xi));
        u.push_back(0.3 * std::cos(2 * std::numbers::pi * xi));
        m.push_back(h.back() / 40);
    }
    o.max_gap = 1.5 / 40;
    o.min_gap = 0.5 / 40;
    Solver s(o, x, h, u, m);
    const Totals t0 = s.totals();
    s.advance(1e-4);
    const Totals t1 = s.totals();
    EXPECT_GE(s.inserted(), 1u);
    EXPECT_GE(s.merged(), 1u);
    // Momentum changes only through the step itself: compare with the same step unmanaged.
    Options o2 = o;
    o2.max_gap = o2.min_gap = 0;
    Solver r(o2, x, h, u, m);
    r.advance(1e-4);
    EXPECT_NEAR(t1.mass, t0.mass, 1e-15 * 40);
    EXPECT_NEAR(t1.momentum, r.totals().momentum, 1e-15 * 40);
    EXPECT_LE(t1.energy, r.totals().energy * (1 + 1e-15));
    for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LT(s.x()[i - 1], s.x()[i]);
}

TEST(ShallowWaterSolver, RejectsBadInput) {
    Options o;
    auto p = uniform_particles(0, 1, 20, [](Real) { return 1.0; });
    auto bad = p;
    bad.h[3] = -1;
    EXPECT_THROW(Solver(o, bad.x, bad.h, bad.u, bad.m), InputError);
    Options few = o;
    few.stencil_count = 3;
    EXPECT_THROW(Solver(few, p.x, p.h, p.u, p.m), InputError);
    auto tiny = uniform_particles(0, 1, 4, [](Real) { return 1.0; });
    EXPECT_THROW(Solver(o, tiny.x, tiny.h, tiny.u, tiny.m), InputError);
}

TEST(ShallowWaterSolver, ThreadsGiveIdenticalResults) {
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        Options o;
        o.boundary = Boundary::periodic;
        o.viscosity = true;
        auto p = uniform_particles(
            0, 1, 4096, [](Real x) { return 1 + 0.2 * std::sin(2 * std::numbers::pi * x); });
        Solver s(o, p.x, p.h, p.u, p.m);
        for (int k = 0; k < 3; ++k) s.advance(1e-4);
        return std::vector<Real>(s.u());
    };
    const int saved = omp_get_max_threads();
    const auto a = run(1), b = run(2);
    omp_set_num_threads(saved);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
}
