// The exact solutions of the continuity equation: closed forms checked against their defining
// identities, and the general solver checked against the closed forms.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "particula/core/error.hpp"
#include "particula/exact/continuity.hpp"

namespace {

using namespace particula::exact;
using particula::Real;
constexpr Real pi = std::numbers::pi_v<Real>;

Real wrap_2pi(Real d) { return d - 2 * pi * std::round(d / (2 * pi)); }

ContinuityExact sine_solver(ScalarField rho0) {
    return ContinuityExact(
        [](Real x) {
            return VelocitySample{std::sin(x), std::cos(x)};
        },
        std::move(rho0));
}

TEST(SineFlow, ClosedFormSatisfiesIdentities) {
    for (Real x0 : {-3.0, -1.2, 0.0, 0.4, 1.0, 2.5, 3.1}) {
        for (Real t : {0.3, 1.0, 2.0}) {
            const FlowPoint p = sine_flow_position(x0, t);
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.jacobian));
            // J = sin x / sin x0 away from the fixed points.
            if (std::abs(std::sin(x0)) > 0.1) {
                EXPECT_NEAR(p.jacobian, std::sin(p.x) / std::sin(x0), 1e-13);
            }
            // The foot of the forward image is the start.
            const FlowPoint f = sine_flow_foot(p.x, t);
            EXPECT_NEAR(wrap_2pi(f.x - x0), 0.0, 1e-12);
            EXPECT_NEAR(f.jacobian, p.jacobian, 1e-12 * p.jacobian);
        }
    }
}

TEST(SineFlow, DensityFormulaAgreesWithLiouville) {
    const ScalarField rho0 = [](Real x) { return 1 + 0.5 * std::cos(x); };
    for (Real x : {-2.9, -1.0, 0.2, 1.7, 3.0}) {
        const Real t = 0.7;
        const FlowPoint f = sine_flow_foot(x, t);
        EXPECT_NEAR(sine_flow_density(rho0, x, t), rho0(f.x) / f.jacobian, 1e-13);
    }
}

// Reference check of mls_swe.md section 3: RK4 from x0 = 1 to t = 0.7 agrees with the closed form
// to 1e-10, and rho v is constant along the particle.
TEST(SineFlow, AgreesWithGeneralSolverAndRhoVInvariant) {
    const ScalarField rho0 = [](Real x) { return 1 + 0.5 * std::cos(x); };
    const ContinuityExact exact = sine_solver(rho0);
    for (Real x0 : {-3.0, -1.2, 0.0, 0.4, 1.0, 2.5, 3.1}) {
        for (Real t : {0.5, 1.0, 2.0}) {
            const FlowPoint c = sine_flow_position(x0, t);
            const FlowPoint g = exact.position(x0, t);
            ASSERT_TRUE(std::isfinite(g.x) && std::isfinite(g.jacobian));
            EXPECT_NEAR(g.x, c.x, 1e-13);
            EXPECT_NEAR(g.jacobian, c.jacobian, 1e-13 * c.jacobian);
            const Real x = c.x;
            const Real rho = exact.density(x, t);
            ASSERT_TRUE(std::isfinite(rho));
            EXPECT_NEAR(rho, sine_flow_density(rho0, x, t), 1e-13 * rho);
            if (std::abs(std::sin(x0)) > 0.1) {
                EXPECT_NEAR(rho * std::sin(x), rho0(x0) * std::sin(x0), 1e-13);
            }
        }
    }
}

TEST(SineFlow, GeneralSolverOutsideTheBaseCell) {
    // Positions beyond (-pi, pi] belong to a shifted cell between fixed points: compare mod 2pi.
    const ContinuityExact exact = sine_solver([](Real) { return 1.0; });
    for (Real x : {3.5, 5.0, 6.2}) {
        const FlowPoint g = exact.foot(x, 1.0);
        const FlowPoint c = sine_flow_foot(x, 1.0);
        EXPECT_NEAR(wrap_2pi(g.x - c.x), 0.0, 1e-13);
        EXPECT_NEAR(g.jacobian, c.jacobian, 1e-13 * c.jacobian);
    }
}

TEST(LinearFlow, AgreesWithGeneralSolverAndKeepsMass) {
    const Real a = 0.7;
    const ScalarField rho0 = [](Real x) { return std::exp(-x * x); };
    const ContinuityExact exact([a](Real x) { return VelocitySample{a * x, a}; }, rho0);
    for (Real x0 : {-2.0, -0.3, 0.0, 1.1}) {
        for (Real t : {0.5, 1.5}) {
            const FlowPoint c = linear_flow_position(a, x0, t);
            EXPECT_NEAR(c.x, x0 * std::exp(a * t), 1e-15 * (1 + std::abs(c.x)));
            const FlowPoint g = exact.position(x0, t);
            ASSERT_TRUE(std::isfinite(g.x));
            EXPECT_NEAR(g.x, c.x, 1e-13 * (1 + std::abs(c.x)));
            EXPECT_NEAR(g.jacobian, c.jacobian, 1e-13 * c.jacobian);
            const FlowPoint f = linear_flow_foot(a, c.x, t);
            EXPECT_NEAR(f.x, x0, 1e-14 * (1 + std::abs(x0)));
        }
    }
    // Mass sqrt(pi) at any time: trapezoid rule on a wide grid (spectrally accurate for this
    // rapidly decaying smooth integrand).
    const Real t = 1.0;
    const Real h = 0.01;
    Real mass = 0;
    for (int i = -2000; i <= 2000; ++i) mass += exact.density(i * h, t) * h;
    EXPECT_NEAR(mass, std::sqrt(pi), 1e-12);
}

// tau(x) against composite Simpson quadrature of 1/v.
TEST(DriftFlow, TimeOfFlightMatchesQuadrature) {
    const Real eps = 0.5;
    for (Real x : {-4.0, -1.0, 0.5, 2.5, 3.3, 7.0, 13.0}) {
        const int n = 20000;
        const Real h = x / n;
        Real s = 0;
        for (int i = 0; i <= n; ++i) {
            const Real w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            s += w / (1 + eps * std::sin(i * h));
        }
        s *= h / 3;
        EXPECT_NEAR(drift_time_of_flight(eps, x), s, 1e-12) << "x = " << x;
    }
}

TEST(DriftFlow, PeriodAndInvariant) {
    const Real eps = 0.5;
    const Real period = 2 * pi / std::sqrt(1 - eps * eps);
    for (Real x0 : {-1.0, 0.0, 2.0}) {
        const FlowPoint p = drift_flow_position(eps, x0, period);
        EXPECT_NEAR(p.x, x0 + 2 * pi, 1e-13);
        EXPECT_NEAR(p.jacobian, 1.0, 1e-13);
    }
}

TEST(DriftFlow, AgreesWithGeneralSolver) {
    const Real eps = 0.5;
    const ScalarField rho0 = [](Real x) { return 1 + 0.5 * std::cos(x); };
    const ContinuityExact exact(
        [eps](Real x) {
            return VelocitySample{1 + eps * std::sin(x), eps * std::cos(x)};
        },
        rho0);
    for (Real x0 : {-2.0, 0.0, 1.3, 4.0}) {
        for (Real t : {0.5, 2.0, 9.0}) {
            const FlowPoint c = drift_flow_position(eps, x0, t);
            const FlowPoint g = exact.position(x0, t);
            ASSERT_TRUE(std::isfinite(g.x) && std::isfinite(g.jacobian));
            EXPECT_NEAR(g.x, c.x, 1e-13 * (1 + std::abs(c.x)));
            EXPECT_NEAR(g.jacobian, c.jacobian, 1e-13);
            // rho v is constant along the characteristic: rho(x, t) v(x) = rho0(x0) v(x0).
            const Real rho = exact.density(c.x, t);
            EXPECT_NEAR(rho * (1 + eps * std::sin(c.x)), rho0(x0) * (1 + eps * std::sin(x0)),
                        1e-13);
            const FlowPoint f = drift_flow_foot(eps, c.x, t);
            EXPECT_NEAR(f.x, x0, 1e-13 * (1 + std::abs(x0)));
        }
    }
}

TEST(DriftFlow, RejectsEpsOutsideUnitInterval) {
    EXPECT_THROW(drift_time_of_flight(1.0, 0.5), particula::InputError);
}

TEST(ContinuityExact, ZeroTimeIsIdentity) {
    const ContinuityExact exact = sine_solver([](Real x) { return 2 + x; });
    const FlowPoint f = exact.foot(0.3, 0.0);
    EXPECT_EQ(f.x, 0.3);
    EXPECT_EQ(f.jacobian, 1.0);
    EXPECT_DOUBLE_EQ(exact.density(0.3, 0.0), 2.3);
}

TEST(ContinuityExact, NonFiniteVelocityIsReported) {
    const ContinuityExact exact(
        [](Real x) {
            return VelocitySample{-1 / (x - 0.5), 0};
        },
        [](Real) { return 1.0; });
    EXPECT_THROW(exact.position(0.0, 1.0), particula::RunError);
}

} // namespace
