#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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

namespace {

// The integral of w over [-S, S], S beyond every wave, equals S (uL + uR) + f(uL) - f(uR) (the
// conservation law integrated over the fan's triangle): it checks every shock speed.  Midpoint
// rule on n cells: error O(jump / n) from each jump.
Real conservation_defect(const ScalarRiemann &r, const Flux &f, Real S) {
    constexpr int n = 400000;
    Real sum = 0;
    for (int k = 0; k < n; ++k) sum += r.sample(-S + 2 * S * (k + Real(0.5)) / n);
    sum *= 2 * S / n;
    return sum - (S * (r.left() + r.right()) + f.f(r.left()) - f.f(r.right()));
}

} // namespace

TEST(ScalarRiemann, AbsoluteValueFluxKinkHoldsAConstantStateInTheFan) {
    // f = |u - 1/2| is convex with f' jumping from -1 to 1 at u = 1/2: from 0 up to 1 the
    // solution is 0 for x/t < -1, 1/2 in between, 1 for x/t > 1 (two contacts around a
    // constant state), from 1 down to 0 a stationary shock (the upper hull is the chord).
    const Flux f = Flux::from_spec("abs(u-0.5)");
    const ScalarRiemann up(f, 0, 1);
    EXPECT_EQ(up.sample(-1.5), 0.0);
    EXPECT_NEAR(up.sample(-0.7), 0.5, 1e-14);
    EXPECT_NEAR(up.sample(0.0), 0.5, 1e-14);
    EXPECT_NEAR(up.sample(0.7), 0.5, 1e-14);
    EXPECT_EQ(up.sample(1.5), 1.0);
    // The linear sides are contacts: jumps at x/t = -1 and 1.
    ASSERT_EQ(up.shocks(1).size(), 2u);
    EXPECT_NEAR(up.shocks(1)[0], -1.0, 1e-14);
    EXPECT_NEAR(up.shocks(1)[1], 1.0, 1e-14);
    const ScalarRiemann down(f, 1, 0);
    ASSERT_EQ(down.waves().size(), 1u);
    EXPECT_TRUE(down.waves()[0].shock);
    EXPECT_NEAR(down.waves()[0].speed_from, 0.0, 1e-15);
    EXPECT_EQ(down.sample(-1e-3), 1.0);
    EXPECT_EQ(down.sample(1e-3), 0.0);
}

TEST(ScalarRiemann, ConcaveKinkIsBridgedByOneShock) {
    // f = -|u| over [-1, 1] from below: the lower hull is the chord, one shock at speed 0.
    const Flux f = Flux::from_spec("-abs(u)");
    const ScalarRiemann r(f, -1, 1);
    ASSERT_EQ(r.waves().size(), 1u);
    EXPECT_TRUE(r.waves()[0].shock);
    EXPECT_NEAR(r.waves()[0].speed_from, 0.0, 1e-15);
}

TEST(ScalarRiemann, DoubleWellHasTwoFansAroundAStationaryShock) {
    // f = u^4/4 - u^2/2 has inflections at +-1/sqrt(3) and minima at +-1 (f = -1/4): from -1.5
    // up to 1.5 the lower hull is f, the chord from -1 to 1 tangent at both minima, and f.
    const Flux f = Flux::from_spec("u^4/4 - u^2/2");
    const ScalarRiemann r(f, -1.5, 1.5);
    ASSERT_EQ(r.waves().size(), 3u);
    EXPECT_FALSE(r.waves()[0].shock);
    EXPECT_TRUE(r.waves()[1].shock);
    EXPECT_FALSE(r.waves()[2].shock);
    EXPECT_NEAR(r.waves()[1].u_from, -1.0, 1e-12);
    EXPECT_NEAR(r.waves()[1].u_to, 1.0, 1e-12);
    EXPECT_NEAR(r.waves()[1].speed_from, 0.0, 1e-12);
    EXPECT_NEAR(r.waves()[0].speed_from, f.df(-1.5), 1e-14);
}

TEST(ScalarRiemann, GodunovFluxAndConservationHoldForEveryShape) {
    // f(w(0)) is the Godunov flux (min of f over [uL, uR] for uL < uR, max otherwise), and
    // the integral of w matches the fluxes: two checks independent of the hull construction.
    struct Case {
        const char *flux;
        Real ul, ur;
    };
    const Case cases[] = {{"u^2/2", 2, -1},
                          {"u^2/2", -1, 2},
                          {"u^4/4 - u^2/2", -1.5, 1.5},
                          {"u^4/4 - u^2/2", 1.5, -1.5},
                          {"u^4/4 - u^2/2", -1.5, 0.3},
                          {"u^3/3", -1, 2},
                          {"u^3/3", 2, -1},
                          {"abs(u-0.5)", 0, 1},
                          {"abs(u-0.5)", 1, 0},
                          {"max(u, u^2)", -0.5, 1.5},
                          {"max(u, u^2)", 1.5, -0.5},
                          {"u^2/(u^2+0.5*(1-u)^2)", 1, 0},
                          {"sin(3*u)", -1, 1.2},
                          {"sin(3*u)", 1.2, -1}};
    for (const Case &c : cases) {
        SCOPED_TRACE(std::string(c.flux) + " from " + std::to_string(c.ul) + " to " +
                     std::to_string(c.ur));
        const Flux f = Flux::from_spec(c.flux);
        const ScalarRiemann r(f, c.ul, c.ur);
        // At x/t = 0 exactly a stationary shock would sample its right state; just beside it
        // either side has the same flux.
        EXPECT_NEAR(f.f(r.sample(1e-13)), f.godunov(c.ul, c.ur), 1e-10);
        Real fastest = 0;
        for (const auto &w : r.waves())
            fastest = std::max({fastest, std::abs(w.speed_from), std::abs(w.speed_to)});
        EXPECT_NEAR(conservation_defect(r, f, fastest + 1), 0.0, 1e-4);
        for (std::size_t k = 1; k < r.waves().size(); ++k)
            EXPECT_LE(r.waves()[k - 1].speed_to, r.waves()[k].speed_from + 1e-12);
    }
}
