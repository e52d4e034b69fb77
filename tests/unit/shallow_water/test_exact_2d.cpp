// The 2D exact and reference solutions (include/particula/exact/shallow_water_2d.hpp): Thacker's
// planar paraboloid satisfies the equations (residuals by central differences) and keeps its
// volume; the radial dam break keeps the volume 2 pi int r h dr, converges with the number of
// annuli, and starts as the planar (Stoker) Riemann problem at the dam.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "particula/exact/shallow_water.hpp"
#include "particula/exact/shallow_water_2d.hpp"

using namespace particula;
using namespace particula::exact;

TEST(ShallowWaterExact2D, ThackerParaboloidSolvesTheEquations) {
    const Real g = 9.81;
    const ThackerPlanar2D tb(1.0, 0.5, 0.25, g);
    EXPECT_NEAR(tb.period(), 2 * std::numbers::pi / std::sqrt(g), 1e-14);
    const Real e = 1e-5;
    for (const Real t : {0.1, 0.7, 1.3})
        for (const Real x : {-0.3, 0.0, 0.4})
            for (const Real y : {-0.2, 0.1, 0.5}) {
                const auto s = tb.sample(x, y, t);
                ASSERT_GT(s.depth, 0);
                auto h = [&](Real a, Real b, Real c) { return tb.sample(a, b, c).depth; };
                auto eta = [&](Real a, Real b) { return h(a, b, t) + tb.bed(a, b); };
                const Real ht = (h(x, y, t + e) - h(x, y, t - e)) / (2 * e);
                const Real hx = (h(x + e, y, t) - h(x - e, y, t)) / (2 * e);
                const Real hy = (h(x, y + e, t) - h(x, y - e, t)) / (2 * e);
                // The velocity is uniform: div(h v) = v . grad h.
                EXPECT_NEAR(ht + s.u * hx + s.v * hy, 0, 1e-8);
                const Real ut = (tb.sample(x, y, t + e).u - tb.sample(x, y, t - e).u) / (2 * e);
                const Real vt = (tb.sample(x, y, t + e).v - tb.sample(x, y, t - e).v) / (2 * e);
                EXPECT_NEAR(ut + g * (eta(x + e, y) - eta(x - e, y)) / (2 * e), 0, 1e-7);
                EXPECT_NEAR(vt + g * (eta(x, y + e) - eta(x, y - e)) / (2 * e), 0, 1e-7);
            }
}

namespace {

Real radial_volume(const RadialDamBreak &r, Real r_max, Real t) {
    const int n = 20000;
    Real v = 0;
    for (int k = 0; k < n; ++k) {
        const Real rr = (k + 0.5) * r_max / n;
        v += 2 * std::numbers::pi * rr * r.sample(rr, t).depth * r_max / n;
    }
    return v;
}

} // namespace

TEST(ShallowWaterExact2D, RadialDamBreakKeepsItsVolumeAndConverges) {
    const Real r_max = std::sqrt(2.0);
    const RadialDamBreak fine(0.5, 1.0, 0.5, 9.81, r_max, 4000);
    const RadialDamBreak coarse(0.5, 1.0, 0.5, 9.81, r_max, 1000);
    const Real v0 = radial_volume(fine, r_max, 0);
    // Nothing reaches r_max by t = 0.15, so the volume is that of t = 0 (up to the sampling).
    EXPECT_NEAR(radial_volume(fine, r_max, 0.15), v0, 1e-5 * v0);
    Real diff = 0, total = 0;
    for (int k = 0; k < 1000; ++k) {
        const Real rr = (k + 0.5) * r_max / 1000;
        diff += rr * std::abs(fine.sample(rr, 0.15).depth - coarse.sample(rr, 0.15).depth);
        total += rr * fine.sample(rr, 0.15).depth;
    }
    // Second order in smooth parts, first at the bore: 4x finer changes L1 by well under 1 %.
    EXPECT_LT(diff / total, 2e-3);
}

TEST(ShallowWaterExact2D, RadialDamBreakStartsAsTheStokerProblem) {
    // Shortly after the release the dam is a planar Riemann problem: the middle state at the dam
    // is Stoker's, to the curvature correction of order c t / r0.
    const RadialDamBreak r(0.5, 1.0, 0.5, 9.81, 1.0, 8000);
    const ShallowWaterRiemann planar({1.0, 0}, {0.5, 0}, 9.81, 0.5);
    const Real t = 0.005;
    const auto a = r.sample(0.5, t), b = planar.sample(0.5, t);
    EXPECT_NEAR(a.depth, b.depth, 0.01 * b.depth);
    EXPECT_NEAR(a.velocity, b.velocity, 0.03 * b.velocity);
}
