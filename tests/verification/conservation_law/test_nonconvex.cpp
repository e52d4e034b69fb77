// Buckley-Leverett f = u^2/(u^2 + (1-u)^2/2) with u = 1 | 0 (the built-in case): a rarefaction
// down to the Welge point u_W = sqrt(1/3), where f'(u_W) = f(u_W)/u_W, then a shock to 0.  Every
// treatment is exact there; the shock particle's left state is the tangency point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/quadrature.hpp"
#include "particula/flux/flux.hpp"
#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/conservation_law/simulation.hpp"

using particula::Real;
using particula::conservation_law::Node;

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

TEST(NonConvexFlux, EveryTreatmentIsExactOnTheBuiltInCase) {
    for (const std::string shocks : {"merge", "envelope", "shock_particles"}) {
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

namespace {

// The value at x of a piecewise solution (similarity interpolants between nodes, jumps where
// two nodes share x; constant beyond the ends).
Real value_at(const particula::flux::Flux &f, const std::vector<Node> &n, Real x) {
    if (x <= n.front().x) return n.front().u;
    if (x >= n.back().x) return n.back().u;
    const auto it = std::upper_bound(n.begin(), n.end(), x,
                                     [](Real v, const Node &node) { return v < node.x; });
    const Node &b = *it, &a = *(it - 1);
    return f.interpolant(x, a.x, a.u, b.x, b.u);
}

// L1 distance of two piecewise solutions on [lo, hi]: 8-point Gauss on every interval between
// the nodes of both, where both are smooth.
Real distance(const particula::flux::Flux &f, const std::vector<Node> &a,
              const std::vector<Node> &b, Real lo, Real hi) {
    std::vector<Real> xs{lo, hi};
    for (const auto *n : {&a, &b})
        for (const Node &node : *n)
            if (node.x > lo && node.x < hi) xs.push_back(node.x);
    std::sort(xs.begin(), xs.end());
    Real s = 0;
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        if (!(xs[k + 1] > xs[k])) continue;
        s += particula::integrate_gauss8(xs[k], xs[k + 1], [&](Real x) {
            return std::abs(value_at(f, a, x) - value_at(f, b, x));
        });
    }
    return s;
}

// The tent on [0, 6] to t = 1 with `count` particles: the solution, and the shock particles'
// counters.  The area is checked after every event.
std::vector<Node> tent(int count, const std::string &shocks, std::size_t &shed) {
    auto sim = make({"initial.kind=\"piecewise_linear\"",
                     "initial.points=[[0.2, 0.0], [0.6, 1.0], [1.0, 0.0]]", "exact.kind=\"none\"",
                     "domain.xmax=6", "conservation_law.shocks=\"" + shocks + "\"",
                     "particles.count=" + std::to_string(count)});
    const auto *cl =
        dynamic_cast<const particula::conservation_law::ConservationLawSimulation *>(sim.get());
    const Real a0 = total(*sim, "mass_balance");
    while (sim->time() < 1) {
        sim->step(1);
        EXPECT_NEAR(total(*sim, "mass_balance"), a0, 1e-13 * a0) << count << " t=" << sim->time();
    }
    shed = cl->solver().counters().shed;
    return cl->solver().reconstruction();
}

} // namespace

TEST(NonConvexFlux, ShockParticlesFollowAShockThatTurnsTangent) {
    // On the tent the left shock (from the rising side's rarefaction below u* to the top)
    // becomes tangent to the states behind it, s = f'(u_l), and then runs faster than some
    // characteristics it absorbed: they come out behind it again (shed).  No exact solution:
    // the distance to a run with 16 times the count falls at the method's second order.
    const auto f = particula::flux::Flux::buckley_leverett(0.5);
    for (const std::string shocks : {"shock_particles", "merge"}) {
        std::size_t shed = 0, total_shed = 0;
        const std::vector<Node> ref = tent(2400, shocks, shed);
        std::vector<Real> d;
        for (int n : {150, 300, 600}) {
            d.push_back(distance(f, tent(n, shocks, shed), ref, 0, 6));
            total_shed += shed;
        }
        EXPECT_GT(total_shed, 0u) << shocks;
        for (std::size_t k = 1; k < d.size(); ++k)
            EXPECT_GT(std::log2(d[k - 1] / d[k]), 1.7) << shocks << " " << d[k - 1] << " " << d[k];
    }
}
