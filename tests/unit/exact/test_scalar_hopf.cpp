#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/exact/scalar_hopf.hpp"
#include "particula/exact/scalar_riemann.hpp"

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
    const auto sm = h.shocks(t - dt, s[0] - 0.1, s[0] + 0.1);
    const auto sp = h.shocks(t + dt, s[0] - 0.1, s[0] + 0.1);
    ASSERT_EQ(sm.size(), 1u);
    ASSERT_EQ(sp.size(), 1u);
    const Real ul = h.value(s[0] - 1e-9, t), ur = h.value(s[0] + 1e-9, t);
    EXPECT_GT(ul, ur);
    EXPECT_NEAR((sp[0] - sm[0]) / (2 * dt), 0.5 * (ul + ur), 1e-5);
}

TEST(ScalarHopf, RejectsANonConvexFlux) {
    EXPECT_THROW(ScalarHopf(Flux::buckley_leverett(0.5), u0, 0, 1), particula::InputError);
}

namespace {
using Points = std::vector<std::pair<Real, Real>>;
// The tent 0 | rising to 1 at x = 1 | falling to 0 at x = 1.5: under Burgers the falling side
// focuses at t = 0.5, x = 1.5; then the ramp u = (x - 0.5)/(t + 0.5) ends in a shock that keeps
// the area 1/2: x_s = 0.5 + sqrt(t + 0.5).
const Points tent{{0, 0}, {0.5, 0}, {1, 1}, {1.5, 0}, {3, 0}};
} // namespace

TEST(ScalarHopfPiecewiseLinear, TentShockAndValuesInClosedForm) {
    const ScalarHopf h = ScalarHopf::piecewise_linear(Flux::burgers(), tent, false);
    for (Real t : {0.75, 1.0, 2.0, 3.5}) {
        const Real xs = 0.5 + std::sqrt(t + 0.5);
        const auto s = h.shocks(t, 0, 3);
        ASSERT_EQ(s.size(), 1u) << t;
        EXPECT_NEAR(s[0], xs, 4e-15) << t;
        for (Real x = 0.01; x < 3; x += 0.0731) {
            const Real exact = x < 0.5 || x > xs ? 0 : (x - 0.5) / (t + 0.5);
            EXPECT_NEAR(h.value(x, t), exact, 2e-16) << x << " " << t;
        }
    }
    // Before the focus: linear pieces, no shock.
    EXPECT_TRUE(h.shocks(0.25, 0, 3).empty());
    EXPECT_NEAR(h.value(1.375, 0.25), 0.5, 1e-15); // from y = 1.25, u = 0.5
}

TEST(ScalarHopfPiecewiseLinear, RampIntoAJump) {
    // 0 | ramp to 1 at x = 2 | jump to 0: shock from t = 0 at 1 + sqrt(1 + t).
    const ScalarHopf h = ScalarHopf::piecewise_linear(
        Flux::burgers(), {{0, 0}, {1, 0}, {2, 1}, {2, 0}, {4, 0}}, false);
    for (Real t : {0.1, 1.0, 2.0}) {
        const auto s = h.shocks(t, 0, 4);
        ASSERT_EQ(s.size(), 1u);
        EXPECT_NEAR(s[0], 1 + std::sqrt(1 + t), 4e-15);
        EXPECT_NEAR(h.value(1.5, t), 0.5 / (1 + t), 1e-16);
    }
}

TEST(ScalarHopfPiecewiseLinear, RiemannDataAgreeWithTheRiemannSolution) {
    // Shocks and fans of the quadratic fluxes, convex (Burgers) and concave (traffic).
    for (const Flux &f : {Flux::burgers(), Flux::traffic()}) {
        for (const auto &[ul, ur] : {std::pair<Real, Real>{1, 0}, {0, 1}, {0.2, 0.9}}) {
            const ScalarHopf h =
                ScalarHopf::piecewise_linear(f, {{-1, ul}, {0, ul}, {0, ur}, {1, ur}}, false);
            const particula::exact::ScalarRiemann r(f, ul, ur, 0);
            const Real t = 0.5;
            for (Real x = -0.99; x < 1; x += 0.0173)
                EXPECT_NEAR(h.value(x, t), r.value(x, t), 4e-16) << f.name() << " " << x;
            const auto s = h.shocks(t, -1, 1);
            ASSERT_EQ(s.size(), r.shocks(t).size());
            if (!s.empty()) {
                EXPECT_NEAR(s[0], r.shocks(t)[0], 1e-15);
            }
        }
    }
}

TEST(ScalarHopfPiecewiseLinear, PeriodicDataAndOneEnvelopePerTime) {
    // A periodic saw tooth under Burgers: the falling sides focus at t = 1 (slope -1), then
    // each tooth is a ramp of slope 1/(1 + t) ending in a shock; the area of a period is kept.
    const ScalarHopf h =
        ScalarHopf::piecewise_linear(Flux::burgers(), {{0, 0}, {1, 1}, {2, 0}}, true);
    const Real t = 3;
    const auto s = h.shocks(t, 0, 2);
    ASSERT_EQ(s.size(), 1u);
    Real area = 0;
    const Real xs = s[0];
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
        const Real a = 2.0 * k / n, b = 2.0 * (k + 1) / n;
        if (a < xs && xs < b) {
            area += (xs - a) * 0.5 * (h.value(a, t) + h.value(xs - 1e-15, t)) +
                    (b - xs) * 0.5 * (h.value(xs + 1e-15, t) + h.value(b, t));
        } else {
            area += (b - a) * 0.5 * (h.value(a, t) + h.value(b, t));
        }
    }
    EXPECT_NEAR(area, 1.0, 1e-13); // u is linear between the shock and itself: trapezoids exact
    EXPECT_EQ(h.builds(), 1u);
}
