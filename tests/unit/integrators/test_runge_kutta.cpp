// Observed orders of the Runge-Kutta steppers on y' = y and on a non-autonomous problem, and
// preservation of a linear invariant to round-off.
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "particula/integrators/runge_kutta.hpp"

namespace {

using particula::Real;
using particula::integrators::RungeKutta;
using particula::integrators::Scheme;

// Integrate y' = y from 0 to 1 with n steps; return |y(1) - e|.
Real growth_error(Scheme scheme, int n) {
    RungeKutta<std::vector<Real>> rk(scheme);
    std::vector<Real> y{1.0};
    const Real dt = 1.0 / n;
    auto f = [](Real, const std::vector<Real> &s, std::vector<Real> &d) { d[0] = s[0]; };
    for (int i = 0; i < n; ++i) rk.step(f, i * dt, y, dt);
    EXPECT_TRUE(std::isfinite(y[0]));
    return std::abs(y[0] - std::exp(1.0));
}

// y' = cos(t) y, y(0) = 1, exact y = exp(sin t): checks that stage times are right.
Real nonautonomous_error(Scheme scheme, int n) {
    RungeKutta<std::array<Real, 1>> rk(scheme);
    std::array<Real, 1> y{1.0};
    const Real dt = 2.0 / n;
    auto f = [](Real t, const std::array<Real, 1> &s, std::array<Real, 1> &d) {
        d[0] = std::cos(t) * s[0];
    };
    for (int i = 0; i < n; ++i) rk.step(f, i * dt, y, dt);
    EXPECT_TRUE(std::isfinite(y[0]));
    return std::abs(y[0] - std::exp(std::sin(2.0)));
}

class Orders : public ::testing::TestWithParam<Scheme> {};

// The leading error term dominates once dt is small, so the observed order from two step sizes
// approaches p; 0.1 is wide enough for the next term at these step sizes and far narrower than
// the gap between consecutive orders.
TEST_P(Orders, ObservedOrderMatchesTheory) {
    const Scheme s = GetParam();
    const int p = particula::integrators::order(s);
    const int n = 40;
    const Real e1 = growth_error(s, n), e2 = growth_error(s, 2 * n);
    ASSERT_GT(e2, 0.0);
    EXPECT_NEAR(std::log2(e1 / e2), p, 0.1) << name(s);
    const Real g1 = nonautonomous_error(s, n), g2 = nonautonomous_error(s, 2 * n);
    ASSERT_GT(g2, 0.0);
    EXPECT_NEAR(std::log2(g1 / g2), p, 0.1) << name(s);
}

INSTANTIATE_TEST_SUITE_P(AllSchemes, Orders,
                         ::testing::Values(Scheme::euler, Scheme::rk2_midpoint, Scheme::rk2_heun,
                                           Scheme::rk4));

// a' = g(t, a), b' = -g(t, a): a + b is a linear invariant.  Every explicit RK method keeps it,
// and because the two stage increments are exact negatives the only error is the rounding of
// the two additions per step.
TEST(RungeKutta, KeepsLinearInvariantToRoundOff) {
    for (Scheme s : {Scheme::euler, Scheme::rk2_midpoint, Scheme::rk2_heun, Scheme::rk4}) {
        RungeKutta<std::vector<Real>> rk(s);
        std::vector<Real> y{0.3, -0.3};
        auto f = [](Real t, const std::vector<Real> &z, std::vector<Real> &d) {
            d[0] = std::sin(3 * z[0]) + t;
            d[1] = -d[0];
        };
        const int n = 1000;
        for (int i = 0; i < n; ++i) rk.step(f, i * 1e-2, y, 1e-2);
        ASSERT_TRUE(std::isfinite(y[0]) && std::isfinite(y[1]));
        EXPECT_LT(std::abs(y[0] + y[1]), 1e-13 * (std::abs(y[0]) + 1)) << name(s);
    }
}

TEST(RungeKutta, OrderAndName) {
    EXPECT_EQ(particula::integrators::order(Scheme::rk4), 4);
    EXPECT_EQ(RungeKutta<std::vector<Real>>(Scheme::rk2_heun).order(), 2);
    EXPECT_EQ(name(Scheme::rk2_midpoint), "rk2_midpoint");
}

} // namespace
