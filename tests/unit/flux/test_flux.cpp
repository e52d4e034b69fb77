#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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

template <class F>
class FluxType : public ::testing::Test {};
// Every flux of the list.
using EveryFlux = AllFluxes::into<::testing::Types>;
TYPED_TEST_SUITE(FluxType, EveryFlux);

// Sample states inside and outside [0, 1] (the Buckley-Leverett denominator has no zero).
constexpr Real kStates[] = {-0.7, 0.1, 0.3, 0.55, 0.8, 1.6};

TYPED_TEST(FluxType, JetIsConsistentDerivatives) {
    const TypeParam flux{};
    for (Real u : kStates) {
        const Jet j = flux.jet(u);
        for (std::size_t k = 0; k < 3; ++k) {
            auto g = [&](Real v) { return flux.jet(v)[k]; };
            EXPECT_NEAR(derivative(g, u), j[k + 1], 1e-8 * (1 + std::abs(j[k + 1])))
                << TypeParam::name << " u=" << u << " k=" << k;
        }
    }
}

// f' vanishes at the listed points, and every sign change of f' on a fine grid over [-3, 3]
// (offset so that no grid point is a simple number) brackets one of them: Godunov's min/max
// relies on the list being complete.
TYPED_TEST(FluxType, CriticalPointsAreAllZerosOfTheSpeed) {
    const TypeParam flux{};
    for (Real u : TypeParam::critical) EXPECT_NEAR(flux.jet(u)[1], 0.0, 1e-15) << u;
    const int n = 6000;
    for (int k = 0; k < n; ++k) {
        const Real a = -3 + 6.0 * (k + 0.377) / n, b = -3 + 6.0 * (k + 1.377) / n;
        if (flux.jet(a)[1] * flux.jet(b)[1] >= 0) continue;
        bool listed = false;
        for (Real u : TypeParam::critical) listed = listed || (u >= a && u <= b);
        EXPECT_TRUE(listed) << TypeParam::name << ": f' changes sign in [" << a << ", " << b << "]";
    }
}

TYPED_TEST(FluxType, QuadraticMeansConstantCurvature) {
    const TypeParam flux{};
    bool constant = true;
    for (Real u : kStates)
        constant = constant && flux.jet(u)[2] == flux.jet(0)[2] && flux.jet(u)[3] == 0;
    EXPECT_EQ(constant, TypeParam::quadratic) << TypeParam::name;
}

// The run-time flux chosen by name is the value type: same name, same flags, same jets.
TYPED_TEST(FluxType, SelectedByName) {
    const Flux flux = Flux::from_spec(TypeParam::name);
    EXPECT_EQ(flux.name(), TypeParam::name);
    EXPECT_EQ(flux.quadratic(), TypeParam::quadratic);
    // Equal to round-off: the same formulas, inlined in two places, may contract into fused
    // multiply-adds differently (the build targets the host CPU).
    for (Real u : kStates) {
        const auto a = flux.jet(u), b = TypeParam{}.jet(u);
        for (std::size_t k = 0; k < a.size(); ++k)
            EXPECT_NEAR(a[k], b[k],
                        4 * std::numeric_limits<Real>::epsilon() *
                            std::max(Real(1), std::abs(b[k])))
                << "u = " << u << ", derivative " << k;
    }
    EXPECT_EQ(
        Flux::parameter(TypeParam::name).has_value(), requires { TypeParam::parameter; });
    EXPECT_EQ(Flux(TypeParam{}).name(), TypeParam::name);
}

TEST(FluxNames, FromTheListAndUnknownNamesRejected) {
    ASSERT_EQ(Flux::names().size(), AllFluxes::size);
    for (std::size_t i = 0; i < AllFluxes::size; ++i)
        EXPECT_EQ(Flux::names()[i], AllFluxes::names[i]);
    try {
        Flux::from_spec("u +* 2");
        FAIL() << "expected InputError";
    } catch (const particula::InputError &e) {
        const std::string msg = e.what();
        for (std::string_view n : AllFluxes::names)
            EXPECT_NE(msg.find(n), std::string::npos) << msg;
    }
    // An expression is a user flux, with its text as name; quadratic found by sampling.
    const Flux user = Flux::from_spec("u^2/2 + u");
    EXPECT_EQ(user.name(), "u^2/2 + u");
    EXPECT_TRUE(user.quadratic());
    EXPECT_FALSE(Flux::from_spec("u^3").quadratic());
    EXPECT_FALSE(Flux::parameter("u^3"));
}

TEST(FluxNames, ParameterOfBuckleyLeverett) {
    const auto p = Flux::parameter("buckley_leverett");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->name, "a");
    EXPECT_EQ(p->default_value, 0.5);
    EXPECT_EQ(Flux::from_spec("buckley_leverett", 2.0).jet(0.5), BuckleyLeverett(2.0).jet(0.5));
    EXPECT_EQ(Flux::from_spec("buckley_leverett").jet(0.3), BuckleyLeverett(0.5).jet(0.3));
    EXPECT_THROW(Flux::from_spec("buckley_leverett", -1.0), particula::InputError);
    EXPECT_THROW(Flux::buckley_leverett(NAN), particula::InputError);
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

TEST(Flux, AKinkIsNeitherLinearNorConvex) {
    // |u - 1/2| has f'' = 0 wherever it is defined, but f' jumps from -1 to 1 at 1/2.
    const Flux kinked = Flux::from_spec("abs(u-0.5)");
    EXPECT_EQ(kinked.curvature(0, 1), Curvature::kink);
    const auto piece = kinked.kink(0, 1);
    ASSERT_TRUE(piece.has_value());
    EXPECT_LE((*piece)[0], 0.5);
    EXPECT_GE((*piece)[1], 0.5);
    EXPECT_EQ(kinked.curvature(0.6, 1), Curvature::linear); // one side of the kink only
    // A kink on top of a curvature, and one at a sample point (u = 0 is the 33rd of [-1, 1]).
    EXPECT_EQ(Flux::from_spec("u^2 + abs(u - 0.3)").curvature(-1, 1), Curvature::kink);
    EXPECT_EQ(Flux::from_spec("max(u, 0)").curvature(-1, 1), Curvature::kink);
    // Smooth fluxes have none, the stiff ones included.
    EXPECT_FALSE(Flux::burgers().kink(-1, 1));
    EXPECT_FALSE(Flux::buckley_leverett(0.5).kink(0, 1));
    EXPECT_FALSE(Flux::buckley_leverett(0.01).kink(0, 1));
    EXPECT_FALSE(Flux::from_spec("u^5").kink(-1, 1));
    EXPECT_FALSE(Flux::from_spec("exp(10*u)").kink(-1, 1));
    EXPECT_FALSE(Flux::from_spec("sin(u)").kink(-3.14159, 3.14159));
    EXPECT_FALSE(Flux::from_spec("u + 2").kink(-1, 1));
    EXPECT_EQ(Flux::from_spec("u + 2").curvature(-1, 1), Curvature::linear);
}
