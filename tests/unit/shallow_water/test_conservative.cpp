// The conservative shallow-water particles (include/particula/methods/shallow_water/
// conservative.hpp): what the formulation guarantees to round-off, whatever the resolution.
// The volumes are fixed and the depth is V_j over the segment, so sum V_j and the integral of the
// depth agree to round-off; the pressure of each interface acts on its two particles with
// opposite signs, so momentum changes only by the wall and bed impulses; a lake at rest gives
// equal face depths at every interface, over any bed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/methods/shallow_water/conservative.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

ConservativeSolver basin(Boundary boundary, std::size_t n, std::function<Real(Real)> bed = {}) {
    ConservativeOptions o;
    o.boundary = boundary;
    // A hump of water moving right: it steepens into a bore within the run.
    auto h = [](Real x) { return 1 + 0.5 * std::exp(-50 * (x - 0.4) * (x - 0.4)); };
    auto u = [](Real x) { return 0.8 * std::sin(2 * M_PI * x) + 0.3; };
    auto p = conservative_particles(0, 1, n, h, u);
    return ConservativeSolver(o, p.X, p.V, p.u, std::move(bed));
}

/// Momentum scale: sum V_j (|u_j| + sqrt(g h_j)).
Real scale(const ConservativeSolver &s) {
    Real m = 0;
    const auto h = s.depths();
    for (std::size_t j = 0; j < s.size(); ++j)
        m += s.volumes()[j] * (std::abs(s.u()[j]) + std::sqrt(9.81 * h[j]));
    return m;
}

} // namespace

TEST(ShallowWaterConservative, MassAndDepthIntegralAgreeEveryStep) {
    ConservativeSolver s = basin(Boundary::wall, 300);
    const Real m0 = s.totals().mass;
    for (int k = 0; k < 400; ++k) {
        s.step(1e9);
        ASSERT_EQ(s.totals().mass, m0);
        ASSERT_NEAR(s.depth_integral(), m0, 1e-12 * m0) << "step " << k;
    }
}

TEST(ShallowWaterConservative, MomentumChangesOnlyByTheWallImpulse) {
    ConservativeSolver s = basin(Boundary::wall, 300);
    const Real p0 = s.totals().momentum;
    for (int k = 0; k < 400; ++k) s.step(1e9);
    const Real p = s.totals().momentum;
    // The walls act (the change is of order one), and account for all of it.
    EXPECT_GT(std::abs(p - p0), 1e-3 * scale(s));
    EXPECT_NEAR(p - p0, s.wall_impulse(), 1e-10 * scale(s));
    EXPECT_EQ(s.bed_impulse(), 0);
}

TEST(ShallowWaterConservative, MomentumConstantWhenPeriodic) {
    ConservativeSolver s = basin(Boundary::periodic, 300);
    const Real p0 = s.totals().momentum;
    for (int k = 0; k < 400; ++k) s.step(1e9);
    EXPECT_NEAR(s.totals().momentum, p0, 1e-12 * scale(s));
    EXPECT_EQ(s.wall_impulse(), 0);
}

TEST(ShallowWaterConservative, MomentumChangesByWallAndBedImpulses) {
    ConservativeSolver s = basin(Boundary::wall, 300, [](Real x) { return 0.2 * std::cos(9 * x); });
    const Real p0 = s.totals().momentum;
    for (int k = 0; k < 400; ++k) s.step(1e9);
    EXPECT_GT(std::abs(s.bed_impulse()), 1e-3 * scale(s));
    EXPECT_NEAR(s.totals().momentum - p0, s.wall_impulse() + s.bed_impulse(), 1e-10 * scale(s));
}

TEST(ShallowWaterConservative, LakeAtRestOverARoughBedStaysFlat) {
    // A bed with jumps and noise (a step, a spike, a rough stretch), walls, 2000 steps.
    auto bed = [](Real x) {
        Real b = x > 0.3 ? 0.3 : 0.0;
        if (std::abs(x - 0.6) < 0.05) b += 0.4;
        if (x > 0.7) b += 0.05 * std::sin(1e3 * x);
        return b;
    };
    for (Limiter l : {Limiter::none, Limiter::minmod, Limiter::mc, Limiter::van_leer}) {
        ConservativeOptions o;
        o.limiter = l;
        auto p = conservative_particles(0, 1, 200, [&](Real x) { return 1 - bed(x); }, {});
        ConservativeSolver s(o, p.X, p.V, p.u, bed);
        for (int k = 0; k < 2000; ++k) s.step(1e9);
        const auto h = s.depths();
        const auto c = s.centres();
        Real e = 0;
        for (std::size_t j = 0; j < s.size(); ++j)
            e = std::max({e, std::abs(h[j] + bed(c[j]) - 1), std::abs(s.u()[j])});
        EXPECT_LT(e, 1e-12) << "limiter " << int(l);
    }
}

TEST(ShallowWaterConservative, DryFrontKeepsDepthPositiveAndConserves) {
    // Ritter's dam break against the left wall; the front particle is split as it stretches.
    ConservativeOptions o;
    o.lo = -1, o.hi = 2;
    auto p = conservative_particles(-1, 0, 100, [](Real) { return 1.0; }, {});
    ConservativeSolver s(o, p.X, p.V, p.u);
    const Real m0 = s.totals().mass;
    while (s.time() < 0.25) s.step(0.25);
    EXPECT_GT(s.splits(), 0u);
    EXPECT_EQ(s.size(), 100 + s.splits());
    EXPECT_NEAR(s.totals().mass, m0, 1e-14 * m0);
    EXPECT_NEAR(s.totals().momentum, s.wall_impulse(), 1e-10 * scale(s));
    for (Real h : s.depths()) EXPECT_GT(h, 0);
    for (std::size_t k = 0; k + 1 < s.interfaces().size(); ++k)
        EXPECT_LT(s.interfaces()[k], s.interfaces()[k + 1]);
}

TEST(ShallowWaterConservative, UniformFlowIsExact) {
    // A uniform stream on a periodic domain: every interface moves with the water, no force.
    ConservativeOptions o;
    o.boundary = Boundary::periodic;
    auto p = conservative_particles(
        0, 1, 50, [](Real) { return 2.0; }, [](Real) { return 0.7; });
    ConservativeSolver s(o, p.X, p.V, p.u);
    ConservativeSolver::Rates r;
    s.rates(s.interfaces(), s.u(), r);
    for (Real v : r.dX) EXPECT_DOUBLE_EQ(v, 0.7);
    for (Real a : r.du) EXPECT_NEAR(a, 0, 1e-13);
}

TEST(ShallowWaterConservative, RejectsBadInput) {
    ConservativeOptions o;
    EXPECT_THROW(ConservativeSolver(o, {0, 0.5, 0.4}, {1, 1}, {0, 0}), InputError);
    EXPECT_THROW(ConservativeSolver(o, {0, 0.5, 1}, {1, -1}, {0, 0}), InputError);
    EXPECT_THROW(ConservativeSolver(o, {0, 0.5, 1}, {1, 1}, {0}), InputError);
    EXPECT_THROW(ConservativeSolver(o, {-1, 0.5, 1}, {1, 1}, {0, 0}), InputError);
    o.boundary = Boundary::periodic;
    EXPECT_THROW(ConservativeSolver(o, {0.1, 0.5, 1}, {1, 1}, {0, 0}), InputError);
}
