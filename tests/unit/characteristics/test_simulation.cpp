// The characteristic particle method on its own (velocity fields as lambdas): placement, mass
// invariant, landing on t_stop, periodic output, open domains, error reporting.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "particula/core/error.hpp"
#include "particula/methods/characteristics/simulation.hpp"

namespace {

using namespace particula;
using namespace particula::characteristics;
using integrators::Scheme;
constexpr Real pi = std::numbers::pi_v<Real>;

VelocityField sine() {
    return [](Real x) { return VelocitySample{std::sin(x), std::cos(x)}; };
}
VelocityField drift(Real eps) {
    return [eps](Real x) { return VelocitySample{1 + eps * std::sin(x), eps * std::cos(x)}; };
}
ScalarField bump() {
    return [](Real x) { return 1 + 0.5 * std::cos(x); };
}

Settings periodic_settings(std::size_t n, Real dt, Scheme s = Scheme::rk4) {
    Settings st;
    st.domain = {0, 2 * pi, true};
    st.count = n;
    st.dt = dt;
    st.scheme = s;
    return st;
}

Real total(const std::vector<Total> &t, const std::string &name) {
    for (const auto &[k, v] : t)
        if (k == name) return v;
    ADD_FAILURE() << "no total " << name;
    return 0;
}

void run_to(CharacteristicSimulation &sim, Real t) {
    while (sim.time() < t) {
        const Real h = sim.step(t);
        ASSERT_GT(h, 0.0);
        ASSERT_LE(sim.time(), t);
    }
}

TEST(Characteristics, PlacesParticlesAtCellCentres) {
    CharacteristicSimulation sim(periodic_settings(8, 0.1), sine(), bump());
    const auto x = sim.positions();
    const auto m = sim.masses();
    const Real dx = 2 * pi / 8;
    ASSERT_EQ(x.size(), 8u);
    for (std::size_t j = 0; j < 8; ++j) {
        EXPECT_NEAR(x[j], (Real(j) + 0.5) * dx, 1e-15);
        EXPECT_NEAR(m[j], (1 + 0.5 * std::cos(x[j])) * dx, 1e-15);
    }
    for (Real l : sim.voronoi_lengths()) EXPECT_NEAR(l, dx, 1e-14);
}

// Mass is a linear invariant of the (log rho, log J) system: conserved to round-off by RK4 and
// RK2 alike, even with a step far too large for accuracy.
TEST(Characteristics, MassConservedToRoundOff) {
    for (Scheme s : {Scheme::rk4, Scheme::rk2_midpoint}) {
        for (Real dt : {0.05, 0.4}) {
            CharacteristicSimulation sim(periodic_settings(64, dt, s), sine(), bump());
            const Real m0 = total(sim.totals(), "mass");
            const auto mj0 = sim.masses();
            run_to(sim, 3.0);
            const Real m1 = total(sim.totals(), "mass");
            ASSERT_TRUE(std::isfinite(m1));
            EXPECT_LT(std::abs(m1 - m0) / m0, 1e-13) << name(s) << " dt " << dt;
            const auto mj = sim.masses();
            for (std::size_t j = 0; j < mj.size(); ++j) ASSERT_NEAR(mj[j], mj0[j], 1e-13 * mj0[j]);
        }
    }
}

TEST(Characteristics, StepsLandExactlyOnStopTime) {
    CharacteristicSimulation sim(periodic_settings(16, 0.3), sine(), bump());
    std::vector<Real> steps;
    while (sim.time() < 1.0) steps.push_back(sim.step(1.0));
    ASSERT_EQ(steps.size(), 4u);
    EXPECT_DOUBLE_EQ(steps[3], 1.0 - 3 * 0.3);
    EXPECT_EQ(sim.time(), 1.0);
    EXPECT_EQ(sim.step(1.0), 0.0);
    // Ten steps of 0.1 accumulate rounding; the tenth must still land on 1 exactly.
    CharacteristicSimulation sim2(periodic_settings(16, 0.1), sine(), bump());
    int n = 0;
    while (sim2.time() < 1.0) {
        sim2.step(1.0);
        ++n;
    }
    EXPECT_EQ(n, 10);
    EXPECT_EQ(sim2.time(), 1.0);
}

// Particle values carry only ODE error: RK4 on the sine flow agrees with the closed form.
TEST(Characteristics, MatchesClosedFormSineFlow) {
    CharacteristicSimulation sim(periodic_settings(50, 0.01), sine(), bump());
    run_to(sim, 1.0);
    const auto x = sim.positions(), rho = sim.densities(), J = sim.jacobians();
    for (std::size_t j = 0; j < x.size(); ++j) {
        const Real x0 = 2 * pi * (Real(j) + 0.5) / 50;
        const exact::FlowPoint p = exact::sine_flow_position(x0, 1.0);
        // The closed form works in (-pi, pi]: compare modulo 2 pi.
        const Real d = x[j] - p.x;
        EXPECT_NEAR(d - 2 * pi * std::round(d / (2 * pi)), 0.0, 1e-8);
        EXPECT_NEAR(J[j], p.jacobian, 1e-8 * p.jacobian);
        EXPECT_NEAR(rho[j], (1 + 0.5 * std::cos(x0)) / p.jacobian, 1e-8);
    }
    const auto err = sim.errors();
    ASSERT_EQ(err.size(), 2u);
    EXPECT_EQ(err[0].field, "rho");
    EXPECT_TRUE(std::isfinite(err[0].linf));
    EXPECT_LT(err[0].linf, 1e-8);
    EXPECT_LE(err[0].l1, err[0].linf * 2 * pi * (1 + 1e-12));
}

TEST(Characteristics, PeriodicSnapshotIsWrappedAndSorted) {
    CharacteristicSimulation sim(periodic_settings(40, 0.01), drift(0.5), bump());
    run_to(sim, 2.0);
    const Snapshot s = sim.snapshot();
    ASSERT_EQ(s.size(), 40u);
    std::set<ParticleId> ids(s.ids.begin(), s.ids.end());
    EXPECT_EQ(ids.size(), 40u);
    for (std::size_t k = 0; k < s.size(); ++k) {
        EXPECT_GE(s.coordinates[k][0], 0.0);
        EXPECT_LT(s.coordinates[k][0], 2 * pi);
        if (k > 0) {
            EXPECT_LE(s.coordinates[k - 1][0], s.coordinates[k][0]);
        }
    }
    // Some particle crossed xmax, so the unwrapped positions left the box.
    const auto x = sim.positions();
    EXPECT_GT(*std::max_element(x.begin(), x.end()), 2 * pi);
    // The Voronoi lengths tile the period.
    const auto dx = sim.voronoi_lengths();
    Real sum = 0;
    for (Real l : dx) sum += l;
    EXPECT_NEAR(sum, 2 * pi, 1e-12);
    ASSERT_EQ(s.curves.size(), 1u);
    EXPECT_EQ(s.curves[0].name, "exact");
    EXPECT_EQ(s.curves[0].table.names, (std::vector<std::string>{"x", "rho"}));
    // rho v is invariant along each particle (only ODE error, O(dt^4) with a small constant).
    const auto rho = sim.densities();
    for (std::size_t j = 0; j < x.size(); ++j) {
        const Real x0 = 2 * pi * (Real(j) + 0.5) / 40;
        ASSERT_TRUE(std::isfinite(rho[j]));
        EXPECT_NEAR(rho[j] * (1 + 0.5 * std::sin(x[j])),
                    (1 + 0.5 * std::cos(x0)) * (1 + 0.5 * std::sin(x0)), 1e-6);
    }
    bool found_rho = false;
    for (const auto &f : s.fields) {
        EXPECT_EQ(f.values.size(), 40u);
        if (f.csv_name == "rho") found_rho = true;
    }
    EXPECT_TRUE(found_rho);
}

// v = a x on an open interval: particles leave [xmin, xmax] and are kept.
TEST(Characteristics, OpenDomainKeepsParticlesThatLeave) {
    Settings st;
    st.domain = {-3, 3, false};
    st.count = 60;
    st.dt = 0.01;
    const Real a = 0.5;
    CharacteristicSimulation sim(
        st,
        [a](Real x) {
            return VelocitySample{a * x, a};
        },
        [](Real x) { return std::exp(-x * x); });
    const Real m0 = total(sim.totals(), "mass");
    run_to(sim, 1.0);
    EXPECT_EQ(sim.particle_count(), 60u);
    const auto x = sim.positions();
    EXPECT_LT(x.front(), -3.0);
    EXPECT_GT(x.back(), 3.0);
    for (std::size_t j = 0; j < x.size(); ++j) {
        const Real x0 = -3 + 6 * (Real(j) + 0.5) / 60;
        EXPECT_NEAR(x[j], exact::linear_flow_position(a, x0, 1.0).x, 1e-9);
    }
    EXPECT_NEAR(total(sim.totals(), "mass"), m0, 1e-13 * m0);
    const Snapshot s = sim.snapshot();
    EXPECT_LE(s.curves[0].table.column("x").front(), x.front());
    EXPECT_GE(s.curves[0].table.column("x").back(), x.back());
}

TEST(Characteristics, NonFiniteStateIsARunError) {
    Settings st;
    st.domain = {0, 1, false};
    st.count = 10;
    st.dt = 0.5;
    // x' = x^2 blows up at t = 1/x0: a large step overflows.
    CharacteristicSimulation sim(
        st,
        [](Real x) {
            return VelocitySample{1e200 * x * x, 2e200 * x};
        },
        [](Real) { return 1.0; });
    EXPECT_THROW(sim.step(1.0), RunError);
}

TEST(Characteristics, RejectsBadSettings) {
    Settings st = periodic_settings(1, 0.1);
    EXPECT_THROW(CharacteristicSimulation(st, sine(), bump()), InputError);
    st = periodic_settings(10, 0.1);
    EXPECT_THROW(CharacteristicSimulation(st, sine(), [](Real) { return NAN; }), InputError);
}

} // namespace
