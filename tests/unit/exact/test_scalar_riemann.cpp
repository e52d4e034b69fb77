#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "particula/core/error.hpp"
#include "particula/exact/scalar_riemann.hpp"

using particula::Real;
using particula::exact::ScalarRiemann;
using particula::flux::Flux;

TEST(ScalarRiemann, BurgersShockMovesWithTheRankineHugoniotSpeed) {
    const ScalarRiemann r(Flux::burgers(), 2, 0, 0.5);
    ASSERT_EQ(r.waves().size(), 1u);
    EXPECT_TRUE(r.waves()[0].shock);
    EXPECT_DOUBLE_EQ(r.waves()[0].speed_from, 1.0);
    EXPECT_DOUBLE_EQ(r.value(1.49, 1.0), 2.0);
    EXPECT_DOUBLE_EQ(r.value(1.51, 1.0), 0.0);
    ASSERT_EQ(r.shocks(1.0).size(), 1u);
    EXPECT_DOUBLE_EQ(r.shocks(1.0)[0], 1.5);
}

TEST(ScalarRiemann, BurgersTransonicRarefaction) {
    const ScalarRiemann r(Flux::burgers(), -1, 2);
    ASSERT_EQ(r.waves().size(), 1u);
    EXPECT_FALSE(r.waves()[0].shock);
    EXPECT_DOUBLE_EQ(r.value(-1.5, 1.0), -1.0);
    EXPECT_DOUBLE_EQ(r.value(0.5, 1.0), 0.5);
    // The sonic point u = 0 is computed from the data (scale 2): to round-off of that scale
    // (with fused multiply-adds the last bit may differ from the unfused result).
    EXPECT_NEAR(r.value(0.0, 1.0), 0.0, 4 * std::numeric_limits<double>::epsilon() * 2);
    EXPECT_DOUBLE_EQ(r.value(2.5, 1.0), 2.0);
}

TEST(ScalarRiemann, TrafficRedLight) {
    // Concave flux: uL < uR is a shock (cars stopping at a jam), speed 1 - uL - uR.
    const ScalarRiemann jam(Flux::traffic(), 0.4, 1.0);
    ASSERT_EQ(jam.waves().size(), 1u);
    EXPECT_TRUE(jam.waves()[0].shock);
    EXPECT_NEAR(jam.waves()[0].speed_from, -0.4, 1e-15);
    // uL > uR is a fan with u = (1 - xi)/2.
    const ScalarRiemann green(Flux::traffic(), 1.0, 0.0);
    EXPECT_FALSE(green.waves()[0].shock);
    EXPECT_NEAR(green.value(0.3, 1.0), 0.35, 1e-15);
}

TEST(ScalarRiemann, QuarticFan) {
    const ScalarRiemann r(Flux::quartic(), 0.5, 1.0);
    const Real u = r.sample(0.5);
    EXPECT_NEAR(u * u * u, 0.5, 1e-15);
}

TEST(ScalarRiemann, BuckleyLeverettWelgeTangent) {
    // f = u^2/(u^2 + a(1-u)^2) from 1 to 0: a fan from 1 down to the tangency point
    // sqrt(a/(1+a)), then a shock to 0 moving with f'(u_s) = f(u_s)/u_s.
    const Real a = 0.5;
    const Flux f = Flux::buckley_leverett(a);
    const ScalarRiemann r(f, 1.0, 0.0);
    ASSERT_EQ(r.waves().size(), 2u);
    EXPECT_FALSE(r.waves()[0].shock);
    EXPECT_TRUE(r.waves()[1].shock);
    const Real us = std::sqrt(a / (1 + a));
    EXPECT_NEAR(r.waves()[0].u_to, us, 1e-12);
    EXPECT_NEAR(r.waves()[1].speed_from, f.f(us) / us, 1e-12);
    EXPECT_NEAR(r.waves()[1].speed_from, f.df(us), 1e-10);
    // Data on the convex side only: a pure shock.
    const ScalarRiemann s(f, 0.3, 0.0);
    ASSERT_EQ(s.waves().size(), 1u);
    EXPECT_TRUE(s.waves()[0].shock);
}

TEST(ScalarRiemann, NonFiniteDataIsRejected) {
    EXPECT_THROW(ScalarRiemann(Flux::burgers(), NAN, 0), particula::InputError);
}
