#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "particula/core/error.hpp"
#include "particula/exact/scalar_hopf.hpp"

using particula::Real;
using particula::exact::ScalarHopf;
using particula::flux::Flux;

namespace {
constexpr Real pi = std::numbers::pi;
Real u0(Real x) { return 0.5 + std::sin(pi * x); } // period 2, breaks at t = 1/pi
} // namespace

TEST(ScalarHopf, SmoothSolutionSolvesTheImplicitEquation) {
    const ScalarHopf h(Flux::burgers(), u0, -0.5, 1.5, 2.0, -1.0);
    const Real t = 0.25;
    for (Real x = -1; x < 1; x += 0.0937) {
        const Real u = h.value(x, t);
        ASSERT_TRUE(std::isfinite(u));
        EXPECT_NEAR(u, u0(x - t * u), 1e-13) << x;
    }
    EXPECT_TRUE(h.shocks(t, -1, 1).empty());
}

TEST(ScalarHopf, ShockAfterBreakingConservesAreaAndObeysRankineHugoniot) {
    const ScalarHopf h(Flux::burgers(), u0, -0.5, 1.5, 2.0, -1.0);
    const Real t = 1.0;
    const auto s = h.shocks(t, -1, 1);
    ASSERT_EQ(s.size(), 1u);
    // Mass over one period (mean 0.5) by Gauss-free midpoint sums split at the shock.
    Real mass = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) mass += h.value(-1 + 2 * (k + 0.5) / n, t) * 2.0 / n;
    EXPECT_NEAR(mass, 1.0, 2e-4); // midpoint rule across one jump: error ~ jump * dx = 2e-4
    // Shock speed: centred difference of the position against the RH speed.
    const Real dt = 1e-4;
    const auto sm = h.shocks(t - dt, s[0] - 0.1, s[0] + 0.1, 200);
    const auto sp = h.shocks(t + dt, s[0] - 0.1, s[0] + 0.1, 200);
    ASSERT_EQ(sm.size(), 1u);
    ASSERT_EQ(sp.size(), 1u);
    const Real ul = h.value(s[0] - 1e-9, t), ur = h.value(s[0] + 1e-9, t);
    EXPECT_GT(ul, ur);
    EXPECT_NEAR((sp[0] - sm[0]) / (2 * dt), 0.5 * (ul + ur), 1e-5);
}

TEST(ScalarHopf, RejectsANonConvexFlux) {
    EXPECT_THROW(ScalarHopf(Flux::buckley_leverett(0.5), u0, 0, 1), particula::InputError);
}
