// Exact shallow-water solutions: published Stoker values, jump conditions at bores, the Ritter
// front, and the PDE residual of every smooth solution by centred differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "particula/exact/shallow_water.hpp"

using namespace particula;
using namespace particula::exact;

namespace {
constexpr Real g = 9.81;

/// Residuals of h_t + (h u)_x and u_t + u u_x + g (h + b)_x by centred differences.
template <class F, class B>
std::array<Real, 2> residual(const F &sample, const B &bed, Real x, Real t, Real e) {
    auto h = [&](Real y, Real s) { return sample(y, s).depth; };
    auto u = [&](Real y, Real s) { return sample(y, s).velocity; };
    const Real ht = (h(x, t + e) - h(x, t - e)) / (2 * e);
    const Real hux = (h(x + e, t) * u(x + e, t) - h(x - e, t) * u(x - e, t)) / (2 * e);
    const Real ut = (u(x, t + e) - u(x, t - e)) / (2 * e);
    const Real ux = (u(x + e, t) - u(x - e, t)) / (2 * e);
    const Real etax = (h(x + e, t) + bed(x + e) - h(x - e, t) - bed(x - e)) / (2 * e);
    return {ht + hux, ut + u(x, t) * ux + g * etax};
}
} // namespace

TEST(ShallowWaterExact, StokerPublishedValues) {
    // Reference mls_swe.md 2.2(a): h_L = 10, h_R = 5, dam at 1000 m, g = 9.81.
    const ShallowWaterRiemann rp({10, 0}, {5, 0}, g, 1000);
    EXPECT_NEAR(rp.star().depth, 7.26920, 5e-5);
    EXPECT_NEAR(rp.star().velocity, 2.91993, 5e-5);
    EXPECT_NEAR(rp.right_head(), 9.35376, 5e-5);
    EXPECT_FALSE(rp.left_is_bore());
    EXPECT_TRUE(rp.right_is_bore());
    EXPECT_NEAR(1000 + 50 * rp.left_head(), 504.77, 5e-3);
    EXPECT_NEAR(1000 + 50 * rp.left_tail(), 723.77, 5e-3);
    EXPECT_NEAR(1000 + 50 * rp.right_head(), 1467.69, 5e-3);
    // SWASHES form: c_m solves -8 g h_R c^2 (c_L - c)^2 + (c^2 - g h_R)^2 (c^2 + g h_R) = 0.
    const Real cm = std::sqrt(g * rp.star().depth), cl = std::sqrt(g * 10), ghr = g * 5;
    const Real poly = -8 * ghr * cm * cm * (cl - cm) * (cl - cm) +
                      (cm * cm - ghr) * (cm * cm - ghr) * (cm * cm + ghr);
    EXPECT_LT(std::abs(poly), 1e-9 * ghr * ghr * ghr);
    EXPECT_NEAR(rp.star().velocity, 2 * (cl - cm), 1e-12);
}

TEST(ShallowWaterExact, BoreSatisfiesJumpConditions) {
    for (auto [hl, hr, ul, ur] :
         {std::array<Real, 4>{10, 5, 0, 0}, {2, 1, 1, -1}, {1, 3, 2, 0}, {1, 1, 1, -1}}) {
        const ShallowWaterRiemann rp({hl, ul}, {hr, ur}, g);
        auto check = [&](ShallowWaterState a, ShallowWaterState b, Real s) {
            const Real mass = b.depth * (b.velocity - s) - a.depth * (a.velocity - s);
            const Real mom =
                (b.depth * b.velocity * (b.velocity - s) + 0.5 * g * b.depth * b.depth) -
                (a.depth * a.velocity * (a.velocity - s) + 0.5 * g * a.depth * a.depth);
            EXPECT_NEAR(mass, 0, 1e-12 * (1 + std::abs(a.depth * s)));
            EXPECT_NEAR(mom, 0, 1e-12 * (1 + g * a.depth * a.depth));
        };
        if (rp.right_is_bore()) check(rp.star(), {hr, ur}, rp.right_head());
        if (rp.left_is_bore()) check({hl, ul}, rp.star(), rp.left_head());
        // The sampled solution is piecewise consistent with the wave structure.
        EXPECT_NEAR(rp.sample_xi(0.5 * (rp.left_tail() + rp.right_tail())).depth, rp.star().depth,
                    1e-14 * rp.star().depth);
    }
}

TEST(ShallowWaterExact, RarefactionsKeepTheirRiemannInvariant) {
    const ShallowWaterRiemann rp({10, 0}, {5, 0}, g);
    const Real cl = std::sqrt(g * 10);
    for (int i = 0; i <= 10; ++i) {
        const Real xi = rp.left_head() + (rp.left_tail() - rp.left_head()) * Real(i) / 10;
        const auto s = rp.sample_xi(xi);
        EXPECT_NEAR(s.velocity + 2 * std::sqrt(g * s.depth), 2 * cl, 1e-12);
    }
    // Continuity at the edges of the fan.
    EXPECT_NEAR(rp.sample_xi(rp.left_tail() - 1e-12).depth, rp.star().depth, 1e-9);
    EXPECT_NEAR(rp.sample_xi(rp.left_head() + 1e-12).depth, 10, 1e-9);
}

TEST(ShallowWaterExact, RitterDryBed) {
    const Real hl = 1, cl = std::sqrt(g * hl);
    const ShallowWaterRiemann rp({hl, 0}, {0, 0}, g, 0.5);
    EXPECT_DOUBLE_EQ(rp.left_head(), -cl);
    EXPECT_DOUBLE_EQ(rp.left_tail(), 2 * cl);
    const Real t = 0.1;
    EXPECT_DOUBLE_EQ(rp.sample(0.5 + 2 * cl * t * 1.0001, t).depth, 0);
    EXPECT_GT(rp.sample(0.5 + 2 * cl * t * 0.999, t).depth, 0);
    // Ritter's parabola h = (2 c_L - xi)^2 / (9 g), u = 2/3 (xi + c_L).
    for (Real xi : {-0.9 * cl, 0.0, cl, 1.9 * cl}) {
        const auto s = rp.sample_xi(xi);
        EXPECT_NEAR(s.depth, (2 * cl - xi) * (2 * cl - xi) / (9 * g), 1e-14);
        EXPECT_NEAR(s.velocity, 2 * (xi + cl) / 3, 1e-14);
    }
    // Mirror image: dry on the left.
    const ShallowWaterRiemann mirror({0, 0}, {hl, 0}, g, 0.5);
    for (Real x : {0.0, 0.3, 0.45, 0.6, 1.0}) {
        const auto a = rp.sample(x, t), b = mirror.sample(1 - x, t);
        EXPECT_NEAR(a.depth, b.depth, 1e-14);
        EXPECT_NEAR(a.velocity, -b.velocity, 1e-14);
    }
}

TEST(ShallowWaterExact, DryRegionOpensBetweenRarefactions) {
    const ShallowWaterRiemann rp({1, -10}, {1, 10}, g);
    EXPECT_DOUBLE_EQ(rp.sample_xi(0).depth, 0);
    EXPECT_GT(rp.sample_xi(-10).depth, 0);
    EXPECT_LT(rp.left_tail(), rp.right_tail());
}

TEST(ShallowWaterExact, SmoothSolutionsSolveTheEquations) {
    for (auto [x, t] : {std::pair<Real, Real>{-350, 20}, {800, 20}, {1200, 10}}) {
        const ShallowWaterRiemann rp({10, 0}, {5, 0}, g, 1000);
        if (std::abs(x - 1000 - rp.right_head() * t) < 10) continue;
        const auto r = residual([&](Real y, Real s) { return rp.sample(y, s); },
                                [](Real) { return 0.0; }, x, t, 1e-4);
        EXPECT_LT(std::abs(r[0]), 1e-5);
        EXPECT_LT(std::abs(r[1]), 1e-5);
    }
    const Real pi = std::numbers::pi;
    const SimpleWave sw([&](Real x) { return 1 + 0.1 * std::sin(2 * pi * x); },
                        [&](Real x) { return 0.2 * pi * std::cos(2 * pi * x); }, g, 1);
    const Real tb = sw.breaking_time(0, 1);
    ASSERT_TRUE(std::isfinite(tb));
    // Hand check: -3 c0' is largest near x = 1/2, where c0' = -sqrt(g) 0.2 pi / 2.
    EXPECT_NEAR(tb, 1 / (3 * std::sqrt(g) * 0.1 * pi), 0.02 * tb);
    for (Real x : {0.1, 0.37, 0.5, 0.81}) {
        EXPECT_NEAR(sw.sample(x, 0).depth, 1 + 0.1 * std::sin(2 * pi * x), 1e-15);
        const auto r = residual([&](Real y, Real s) { return sw.sample(y, s); },
                                [](Real) { return 0.0; }, x, 0.6 * tb, 1e-5);
        EXPECT_LT(std::abs(r[0]), 1e-5) << x;
        EXPECT_LT(std::abs(r[1]), 1e-5) << x;
        const auto s = sw.sample(x, 0.6 * tb);
        EXPECT_NEAR(s.velocity - 2 * std::sqrt(g * s.depth), -2 * std::sqrt(g), 1e-12);
    }
    const ThackerBowl tk(1, 0.5, 0.3, g);
    EXPECT_NEAR(tk.omega(), 3.1321, 1e-4);
    EXPECT_NEAR(tk.period(), 2.0061, 1e-4);
    for (Real x : {-0.8, -0.2, 0.3, 0.7})
        for (Real t : {0.3, 1.1}) {
            if (tk.sample(x, t).depth < 0.05) continue;
            const auto r = residual([&](Real y, Real s) { return tk.sample(y, s); },
                                    [&](Real y) { return tk.bed(y); }, x, t, 1e-5);
            EXPECT_LT(std::abs(r[0]), 1e-6);
            EXPECT_LT(std::abs(r[1]), 1e-6);
        }
    // A particle keeps its depth while translating rigidly.
    const Real x0 = 0.25, t = 0.77;
    EXPECT_NEAR(tk.sample(x0 + tk.displacement(t), t).depth, tk.sample(x0, 0).depth, 1e-14);
    EXPECT_NEAR(tk.shorelines(tk.period()).first, tk.shorelines(0).first, 1e-14);
}
