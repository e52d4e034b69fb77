// Piecewise-linear data under a quadratic flux: the particles on every vertex carry the exact
// solution (the similarity interpolant is linear in x, as the solution is), so the tracking
// treatments match the closed-form Lax-Oleinik solution to round-off, shocks included.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/conservation_law/simulation.hpp"

using particula::Real;

namespace {

std::unique_ptr<particula::Simulation> make(const std::string &name,
                                            const std::vector<std::string> &overrides) {
    auto cfg = particula::io::Config::from_file(
        std::string(PARTICULA_SOURCE_DIR) + "/cases/" + name + ".toml", overrides);
    return particula::conservation_law::make_conservation_law(cfg);
}

Real total(const particula::Simulation &sim, const std::string &name) {
    for (const auto &t : sim.totals())
        if (t.first == name) return t.second;
    return NAN;
}

struct Series {
    std::vector<Real> l1; ///< at t = 0.25, 0.5, ..., 2
    Real area_drift = 0;
};

Series run(const std::string &name, const std::string &shocks, int count) {
    auto sim = make(name, {"conservation_law.shocks=\"" + shocks + "\"",
                           "particles.count=" + std::to_string(count)});
    const Real a0 = total(*sim, "mass_balance");
    Series r;
    for (int k = 1; k <= 8; ++k) {
        const Real t = 0.25 * k;
        while (sim->time() < t) sim->step(t);
        r.l1.push_back(sim->errors().at(0).l1);
        r.area_drift = std::max(r.area_drift, std::abs(total(*sim, "mass_balance") - a0));
    }
    return r;
}

} // namespace

TEST(PiecewiseLinearExactness, TrackingIsExactOnTentAndRamp) {
    for (const std::string shocks : {"envelope", "shock_particles"}) {
        for (const std::string name : {"burgers_tent", "burgers_ramp"}) {
            const Series r = run(name, shocks, 60);
            for (std::size_t k = 0; k < r.l1.size(); ++k)
                EXPECT_LE(r.l1[k], 1e-13) << name << " " << shocks << " t = " << 0.25 * Real(k + 1);
            EXPECT_LE(r.area_drift, 1e-13) << name << " " << shocks;
        }
    }
}

TEST(PiecewiseLinearExactness, TheTentsShockParticleSitsOnTheExactShock) {
    // After the focus at t = 0.5 one shock particle carries the jump, at 0.5 + sqrt(t + 0.5);
    // it has absorbed the falling side, so fewer particles remain than with the envelope.
    auto sim = make("burgers_tent", {"conservation_law.shocks=\"shock_particles\""});
    const auto *cl =
        dynamic_cast<const particula::conservation_law::ConservationLawSimulation *>(sim.get());
    ASSERT_NE(cl, nullptr);
    for (Real t : {0.5 + 1e-9, 0.6, 1.0, 1.5, 2.0}) {
        while (sim->time() < t) sim->step(t);
        const auto p = cl->solver().particles();
        std::vector<Real> shocks;
        for (std::size_t k = 0; k < p.x.size(); ++k)
            if (p.shock[k] == 1) shocks.push_back(p.x[k]);
        ASSERT_EQ(shocks.size(), 1u) << t;
        EXPECT_NEAR(shocks[0], 0.5 + std::sqrt(t + 0.5), 1e-12) << t;
    }
    auto envelope = make("burgers_tent", {"conservation_law.shocks=\"envelope\""});
    while (envelope->time() < 2.0) envelope->step(2.0);
    EXPECT_LT(
        cl->solver().size() + 10,
        dynamic_cast<const particula::conservation_law::ConservationLawSimulation &>(*envelope)
            .solver()
            .size());
}

TEST(PiecewiseLinearExactness, MergingKeepsTheAreaButNotTheExactSolution) {
    // Merging moves the collided particles to their midpoint (Farjoun-Seibold 2009, Sect. 5):
    // the area is kept to round-off, the solution is not exact (docs/methods/conservation_law.md
    // gives its errors).
    const Series r = run("burgers_tent", "merge", 60);
    EXPECT_LE(r.area_drift, 1e-13);
    EXPECT_GT(r.l1.back(), 1e-6);
}

TEST(PiecewiseLinearExactness, PeriodicAndConcaveToo) {
    // The tent on a ring (the shock runs round it) under Burgers and under the concave traffic
    // flux, whose shocks have u_L < u_R: still exact for both tracking treatments.
    for (const std::string flux : {"burgers", "traffic"}) {
        for (const std::string shocks : {"envelope", "shock_particles"}) {
            auto sim =
                make("burgers_tent", {"equation.flux=\"" + flux + "\"", "domain.periodic=true",
                                      "conservation_law.shocks=\"" + shocks + "\""});
            const Real a0 = sim->totals().at(0).second;
            while (sim->time() < 4) sim->step(4);
            EXPECT_LE(sim->errors().at(0).l1, 1e-13) << flux << " " << shocks;
            EXPECT_NEAR(sim->totals().at(0).second, a0, 1e-13) << flux << " " << shocks;
        }
    }
}
