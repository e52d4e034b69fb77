// Buckley-Leverett f = u^2/(u^2 + (1-u)^2/2) with u = 1 | 0 (the built-in case): a rarefaction
// down to the Welge point u_W = sqrt(1/3), where f'(u_W) = f(u_W)/u_W, then a shock to 0.  The
// tracking treatments are exact there; the shock particle's left state is the tangency point.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/flux/flux.hpp"
#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/conservation_law/simulation.hpp"

using particula::Real;

namespace {

std::unique_ptr<particula::Simulation> make(const std::vector<std::string> &overrides) {
    auto cfg = particula::io::Config::from_file(
        std::string(PARTICULA_SOURCE_DIR) + "/cases/buckley_leverett.toml", overrides);
    return particula::conservation_law::make_conservation_law(cfg);
}

Real total(const particula::Simulation &sim, const std::string &name) {
    for (const auto &t : sim.totals())
        if (t.first == name) return t.second;
    return NAN;
}

} // namespace

TEST(NonConvexFlux, TrackingTreatmentsAreExactOnTheBuiltInCase) {
    for (const std::string shocks : {"envelope", "shock_particles"}) {
        auto sim = make({"conservation_law.shocks=\"" + shocks + "\""});
        const Real a0 = total(*sim, "mass_balance");
        for (Real t : {0.1, 0.25, 0.5}) {
            while (sim->time() < t) {
                sim->step(t);
                ASSERT_NEAR(total(*sim, "mass_balance"), a0, 1e-13 * std::abs(a0)) << shocks;
            }
            EXPECT_LE(sim->errors().at(0).l1, 1e-12) << shocks << " t = " << t;
        }
    }
}

TEST(NonConvexFlux, TheShockParticleRidesTheWelgeTangent) {
    const auto f = particula::flux::Flux::buckley_leverett(0.5);
    const Real uw = std::sqrt(Real(1) / 3);
    const Real s = f.f(uw) / uw;
    ASSERT_NEAR(f.df(uw), s, 1e-14); // the tangency that defines the Welge point
    auto sim = make({"conservation_law.shocks=\"shock_particles\""});
    const auto *cl =
        dynamic_cast<const particula::conservation_law::ConservationLawSimulation *>(sim.get());
    ASSERT_NE(cl, nullptr);
    for (Real t : {0.05, 0.25, 0.5}) {
        while (sim->time() < t) sim->step(t);
        const auto p = cl->solver().particles();
        std::vector<std::size_t> shocks;
        for (std::size_t k = 0; k < p.x.size(); ++k)
            if (p.shock[k] == 1) shocks.push_back(k);
        ASSERT_EQ(shocks.size(), 1u) << t;
        EXPECT_NEAR(p.x[shocks[0]], 0.5 + s * t, 1e-12) << t;
        // The reported value is the mean of the two states, u_W and 0.
        EXPECT_NEAR(2 * p.u[shocks[0]], uw, 1e-12) << t;
    }
}

TEST(NonConvexFlux, TheEnvelopeRefusesNonMonotoneDataAcrossTheInflection) {
    // A tent from 0 up to 1 and back: jumps of both directions, for which one Lax-Oleinik
    // envelope cannot hold; the other two treatments accept it.
    const std::vector<std::string> tent{"initial.kind=\"piecewise_linear\"",
                                        "initial.points=[[0.2, 0.0], [0.6, 1.0], [1.0, 0.0]]",
                                        "exact.kind=\"none\""};
    auto with = [&](const std::string &shocks) {
        std::vector<std::string> o = tent;
        o.push_back("conservation_law.shocks=\"" + shocks + "\"");
        return o;
    };
    EXPECT_THROW(make(with("envelope")), particula::InputError);
    for (const std::string shocks : {"merge", "shock_particles"}) {
        auto sim = make(with(shocks));
        const Real a0 = total(*sim, "mass_balance");
        while (sim->time() < 0.5) sim->step(0.5);
        EXPECT_NEAR(total(*sim, "mass_balance"), a0, 1e-13) << shocks;
    }
}

TEST(NonConvexFlux, ShockParticlesRefuseATangencyTheyCannotFollow) {
    // On the tent the left shock becomes tangent to the states behind it (s = f'(u_l)) and
    // sheds characteristics of changing value; at this resolution a ghost comes back through
    // the shock before a particle is absorbed, and the run stops instead of losing area.
    auto sim = make({"initial.kind=\"piecewise_linear\"",
                     "initial.points=[[0.2, 0.0], [0.6, 1.0], [1.0, 0.0]]", "exact.kind=\"none\"",
                     "conservation_law.shocks=\"shock_particles\"", "particles.count=3200"});
    const Real a0 = total(*sim, "mass_balance");
    bool refused = false;
    try {
        while (sim->time() < 0.5) {
            sim->step(0.5);
            ASSERT_NEAR(total(*sim, "mass_balance"), a0, 1e-13);
        }
    } catch (const particula::InputError &e) {
        refused = std::string(e.what()).find("shocks = \"merge\"") != std::string::npos;
    }
    EXPECT_TRUE(refused);
}
