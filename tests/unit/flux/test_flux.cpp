#include <gtest/gtest.h>

#include <cmath>

#include "particula/flux/flux.hpp"

using particula::Real;
using namespace particula::flux;

namespace {

// Fourth-order central differences of g; error ~ h^4 g^(5) ~ 1e-12 for h = 1e-3.
template <class G>
Real derivative(G g, Real u, Real h = 1e-3) {
    return (-g(u + 2 * h) + 8 * g(u + h) - 8 * g(u - h) + g(u - 2 * h)) / (12 * h);
}

// a(u1,u2) from its integral form by composite Simpson with many panels (reference).
Real average_reference(const Flux &flux, Real u1, Real u2) {
    const int n = 20000;
    const Real h = (u2 - u1) / n;
    long double num = 0, den = 0;
    for (int k = 0; k <= n; ++k) {
        const Real u = u1 + h * k;
        const Real w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        num += w * flux.d2f(u) * u;
        den += w * flux.d2f(u);
    }
    return Real(num / den);
}

} // namespace

TEST(Flux, JetsAreConsistentDerivatives) {
    for (const Flux &flux :
         {Flux::burgers(), Flux::traffic(), Flux::quartic(), Flux::buckley_leverett(0.5)}) {
        for (Real u : {0.1, 0.3, 0.55, 0.8}) {
            const Jet j = flux.jet(u);
            for (int k = 0; k < 3; ++k) {
                auto g = [&](Real v) { return flux.jet(v)[std::size_t(k)]; };
                EXPECT_NEAR(derivative(g, u), j[std::size_t(k + 1)],
                            1e-8 * (1 + std::abs(j[std::size_t(k + 1)])))
                    << flux.name() << " u=" << u << " k=" << k;
            }
        }
    }
}

TEST(Flux, QuadraticAverageIsTheMean) {
    EXPECT_TRUE(Flux::burgers().quadratic());
    EXPECT_TRUE(Flux::traffic().quadratic());
    EXPECT_FALSE(Flux::quartic().quadratic());
    EXPECT_DOUBLE_EQ(Flux::burgers().average(0.2, 1.4), 0.8);
    EXPECT_DOUBLE_EQ(Flux::traffic().average(0.2, 1.4), 0.8);
}

TEST(Flux, QuarticAverageMatchesClosedForm) {
    const Flux q = Flux::quartic();
    for (auto [u1, u2] : {std::pair{0.3, 0.7}, {0.5, 0.52}, {0.5, 0.5001}, {0.2, 0.2 + 1e-9}}) {
        // a = (3/4)(u2^4 - u1^4)/(u2^3 - u1^3), factored to avoid cancellation.
        const Real closed = 0.75 * (u1 + u2) * (u1 * u1 + u2 * u2) / (u1 * u1 + u1 * u2 + u2 * u2);
        EXPECT_NEAR(q.average(u1, u2), closed, 4e-16) << u1 << " " << u2;
    }
}

TEST(Flux, AverageAcrossTheSmallDifferenceBranch) {
    const Flux bl = Flux::buckley_leverett(0.5);
    // Convex part of Buckley-Leverett (below its inflection point near 0.42).
    for (Real d : {0.3, 0.05, 0.0101, 0.0099, 1e-3, 1e-6}) {
        const Real u1 = 0.1, u2 = 0.1 + d;
        const Real a = bl.average(u1, u2);
        ASSERT_TRUE(std::isfinite(a));
        EXPECT_GT(a, u1);
        EXPECT_LT(a, u2);
        EXPECT_NEAR(a, average_reference(bl, u1, u2), 1e-13 * (1 + d * 1e3)) << d;
    }
}

TEST(Flux, InverseSpeedAndInterpolant) {
    const Flux q = Flux::quartic();
    const Real v = q.inverse_speed(0.2, 0.3, 0.9);
    EXPECT_NEAR(v * v * v, 0.2, 1e-15);
    // f'(v) linear in x between the particles.
    const Real x = 0.25;
    const Real w = q.interpolant(x, 0.0, 0.4, 1.0, 0.8);
    EXPECT_NEAR(w * w * w, 0.064 + 0.25 * (0.512 - 0.064), 1e-15);
    // An overturned pair (x1 > x2) uses the same formula.
    EXPECT_NEAR(Flux::burgers().interpolant(0.5, 1.0, 1.0, 0.0, 0.0), 0.5, 1e-16);
}

TEST(Flux, GodunovMinMax) {
    const Flux b = Flux::burgers();
    EXPECT_DOUBLE_EQ(b.godunov(-1, 2), 0.0); // transonic rarefaction: f(0)
    EXPECT_DOUBLE_EQ(b.godunov(2, -1), 2.0); // shock to the right: f(uL)
    EXPECT_DOUBLE_EQ(b.godunov(1, -2), 2.0); // left-moving shock (speed -1/2): f(uR)
    EXPECT_DOUBLE_EQ(b.godunov(1, 3), 0.5);  // right-moving rarefaction: f(uL)
    const Flux t = Flux::traffic();
    EXPECT_DOUBLE_EQ(t.godunov(0.2, 0.9), std::min(t.f(0.2), t.f(0.9)));
    EXPECT_DOUBLE_EQ(t.godunov(0.9, 0.2), 0.25); // max at u = 1/2
}

TEST(Flux, CurvatureAndInflection) {
    EXPECT_EQ(Flux::burgers().curvature(-1, 1), Curvature::convex);
    EXPECT_EQ(Flux::traffic().curvature(0, 1), Curvature::concave);
    EXPECT_EQ(Flux::quartic().curvature(0, 1), Curvature::convex);
    const Flux bl = Flux::buckley_leverett(0.5);
    EXPECT_EQ(bl.curvature(0, 1), Curvature::mixed);
    const auto infl = bl.inflections(0, 1);
    ASSERT_EQ(infl.size(), 1u);
    EXPECT_NEAR(bl.d2f(infl[0]), 0.0, 1e-12);
    EXPECT_TRUE(Flux::quartic().inflections(-1, 1).empty()); // f'' = 3u^2 does not change sign
}
