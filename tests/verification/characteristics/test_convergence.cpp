// Convergence study of the characteristic particle method, as `particula convergence` runs it:
// five levels, particles doubled and dt halved at each.  Particle values carry only ODE error,
// so the L-infinity error of rho falls like dt^p with p the order of the Runge-Kutta method;
// the band +-0.2 allows for the next term of the error expansion at these step sizes.  Mass
// sum m_j is a linear invariant and must stay within 1e-12 relative at every output.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "particula/methods/characteristics/simulation.hpp"

namespace {

using namespace particula;
using namespace particula::characteristics;
using integrators::Scheme;
constexpr Real pi = std::numbers::pi_v<Real>;

struct Problem {
    const char *name;
    VelocityField v;
    ScalarField rho0;
    Real t_end;
    std::vector<Real> outputs;
    std::size_t n0;
    Real dt0;
};

// The built-in cases continuity_sine and continuity_drift.  The sine case starts at dt = 1/8 so
// that the finest level (dt = 1/128, error ~5e-12) stays well above the ~1e-13 accuracy floor of
// the exact solution and of round-off; with dt = 0.05 the last level reaches that floor.
Problem sine_case() {
    return {"sine",
            [](Real x) {
                return VelocitySample{std::sin(x), std::cos(x)};
            },
            [](Real) { return 1.0; },
            1.0,
            {0.5, 1.0},
            100,
            0.125};
}
Problem drift_case() {
    return {"drift",
            [](Real x) {
                return VelocitySample{1 + 0.5 * std::sin(x), 0.5 * std::cos(x)};
            },
            [](Real x) { return 1 + 0.5 * std::cos(x); },
            2.0,
            {1.0, 2.0},
            100,
            0.1};
}

Real mass(const CharacteristicSimulation &sim) {
    for (const auto &[k, v] : sim.totals())
        if (k == "mass") return v;
    return NAN;
}

Real field_linf(const std::vector<FieldError> &e, const std::string &f) {
    for (const auto &x : e)
        if (x.field == f) return x.linf;
    return NAN;
}

void study(const Problem &p, Scheme scheme, Real expected_order) {
    const int levels = 5;
    std::vector<Real> err(levels);
    for (int k = 0; k < levels; ++k) {
        Settings st;
        st.domain = {0, 2 * pi, true};
        st.count = p.n0 << k;
        st.dt = p.dt0 / Real(1 << k);
        st.scheme = scheme;
        CharacteristicSimulation sim(st, p.v, p.rho0);
        const Real m0 = mass(sim);
        for (Real t : p.outputs) {
            while (sim.time() < t) sim.step(t);
            ASSERT_EQ(sim.time(), t);
            const Real m = mass(sim);
            ASSERT_TRUE(std::isfinite(m));
            EXPECT_LT(std::abs(m - m0) / m0, 1e-12) << p.name << " level " << k << " t " << t;
        }
        err[std::size_t(k)] = field_linf(sim.errors(), "rho");
        ASSERT_TRUE(std::isfinite(err[std::size_t(k)]));
        ASSERT_GT(err[std::size_t(k)], 0.0);
        std::printf("%s %s N=%zu dt=%g Linf(rho)=%.3e", p.name, std::string(name(scheme)).c_str(),
                    st.count, st.dt, err[std::size_t(k)]);
        if (k > 0)
            std::printf(" order %.3f", std::log2(err[std::size_t(k - 1)] / err[std::size_t(k)]));
        std::printf("\n");
    }
    for (int k = 1; k < levels; ++k) {
        const Real order = std::log2(err[std::size_t(k - 1)] / err[std::size_t(k)]);
        EXPECT_NEAR(order, expected_order, 0.2) << p.name << " levels " << k - 1 << "-" << k;
    }
}

TEST(CharacteristicsConvergence, SineRk4IsFourthOrder) { study(sine_case(), Scheme::rk4, 4); }
TEST(CharacteristicsConvergence, SineRk2IsSecondOrder) {
    study(sine_case(), Scheme::rk2_midpoint, 2);
}
TEST(CharacteristicsConvergence, DriftRk4IsFourthOrder) { study(drift_case(), Scheme::rk4, 4); }
TEST(CharacteristicsConvergence, DriftRk2IsSecondOrder) {
    study(drift_case(), Scheme::rk2_midpoint, 2);
}

} // namespace
