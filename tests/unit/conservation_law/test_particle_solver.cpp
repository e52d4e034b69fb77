#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/conservation_law/simulation.hpp"

using particula::Real;
using namespace particula::conservation_law;

namespace {

std::unique_ptr<particula::Simulation> make(const std::string &text) {
    auto cfg = particula::io::Config::from_string(text);
    return make_conservation_law(cfg);
}

std::string riemann_case(const char *flux, Real ul, Real ur, const char *shocks, int n = 50) {
    return fmt::format(R"toml(
[equation]
flux = "{}"
[domain]
xmin = -1
xmax = 1
[initial]
kind = "riemann"
left = {}
right = {}
x0 = 0.1
[particles]
count = {}
[conservation_law]
shocks = "{}"
)toml",
                       flux, ul, ur, n, shocks);
}

} // namespace

// Remark 19 of Farjoun & Seibold: Riemann problems are solved exactly (shocks after location).
class RiemannExact
    : public ::testing::TestWithParam<std::tuple<const char *, Real, Real, const char *>> {};

TEST_P(RiemannExact, InterpolantMatchesToRoundOff) {
    const auto [flux, ul, ur, shocks] = GetParam();
    auto sim = make(riemann_case(flux, ul, ur, shocks));
    auto *cl = dynamic_cast<ConservationLawSimulation *>(sim.get());
    ASSERT_NE(cl, nullptr);
    const Real a0 = cl->solver().conserved_area();
    for (Real t : {0.05, 0.2, 0.3}) {
        while (sim->time() < t) {
            sim->step(t);
            // Eq. (8): the area between the end particles changes by the boundary fluxes only.
            ASSERT_NEAR(cl->solver().conserved_area(), a0, 1e-13 * (1 + std::abs(a0)))
                << flux << " " << ul << " " << ur << " " << shocks << " t=" << sim->time();
        }
        ASSERT_DOUBLE_EQ(sim->time(), t);
        const auto e = sim->errors();
        ASSERT_EQ(e.size(), 1u);
        ASSERT_TRUE(std::isfinite(e[0].l1));
        EXPECT_LT(e[0].l1, 1e-12) << flux << " " << ul << " " << ur << " " << shocks << " t=" << t;
    }
}

INSTANTIATE_TEST_SUITE_P(
    BurgersAndTraffic, RiemannExact,
    ::testing::Values(std::tuple{"burgers", 1.0, -0.5, "merge"},
                      std::tuple{"burgers", 1.0, -0.5, "track"},
                      std::tuple{"burgers", -0.5, 1.0, "merge"}, // transonic rarefaction
                      std::tuple{"burgers", -0.5, 1.0, "envelope"},
                      std::tuple{"burgers", -0.5, 1.0, "shock_particles"},
                      std::tuple{"burgers", 0.2, 1.0, "merge"},
                      std::tuple{"burgers", 0.2, 1.0, "track"},
                      std::tuple{"traffic", 0.2, 0.9, "merge"}, // red light: shock
                      std::tuple{"traffic", 0.2, 0.9, "track"},
                      std::tuple{"traffic", 0.9, 0.1, "merge"}, // green light: fan
                      std::tuple{"traffic", 0.9, 0.1, "track"},
                      std::tuple{"burgers", 1.0, -0.5, "shock_particles"},
                      std::tuple{"burgers", 0.2, 1.0, "shock_particles"},
                      std::tuple{"traffic", 0.2, 0.9, "shock_particles"},
                      std::tuple{"traffic", 0.9, 0.1, "shock_particles"}));

// Buckley-Leverett Riemann data on one side of its inflection point (u* ~ 0.39 for a = 1/2):
// convex below, concave above; every treatment is exact there.
INSTANTIATE_TEST_SUITE_P(
    BuckleyLeverett, RiemannExact,
    ::testing::Values(std::tuple{"buckley_leverett", 0.3, 0.0, "merge"},
                      std::tuple{"buckley_leverett", 0.3, 0.0, "envelope"},
                      std::tuple{"buckley_leverett", 0.3, 0.0, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.0, 0.3, "merge"},
                      std::tuple{"buckley_leverett", 0.0, 0.3, "envelope"},
                      std::tuple{"buckley_leverett", 0.0, 0.3, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.5, 0.9, "merge"},
                      std::tuple{"buckley_leverett", 0.5, 0.9, "envelope"},
                      std::tuple{"buckley_leverett", 0.5, 0.9, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.9, 0.5, "merge"},
                      std::tuple{"buckley_leverett", 0.9, 0.5, "envelope"},
                      std::tuple{"buckley_leverett", 0.9, 0.5, "shock_particles"}));

// Buckley-Leverett Riemann data across the inflection point: the admissible wave is a shock
// (Oleinik's chord condition) or a shock attached to a rarefaction at the tangency point (Welge).
// Every treatment is exact: the shock particle keeps the fan behind it and sits where the area
// is exact (merge tracks the shocks that meet an inflection particle the same way); the
// envelope takes the equal-area jump of the one fold.
INSTANTIATE_TEST_SUITE_P(
    BuckleyLeverettAcrossInflection, RiemannExact,
    ::testing::Values(std::tuple{"buckley_leverett", 1.0, 0.0, "merge"},
                      std::tuple{"buckley_leverett", 1.0, 0.0, "envelope"},
                      std::tuple{"buckley_leverett", 1.0, 0.0, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.0, 1.0, "merge"},
                      std::tuple{"buckley_leverett", 0.0, 1.0, "envelope"},
                      std::tuple{"buckley_leverett", 0.0, 1.0, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.9, 0.1, "merge"},
                      std::tuple{"buckley_leverett", 0.9, 0.1, "envelope"},
                      std::tuple{"buckley_leverett", 0.9, 0.1, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.1, 0.9, "merge"},
                      std::tuple{"buckley_leverett", 0.1, 0.9, "envelope"},
                      std::tuple{"buckley_leverett", 0.1, 0.9, "shock_particles"},
                      std::tuple{"buckley_leverett", 0.45, 0.3, "merge"},
                      std::tuple{"buckley_leverett", 0.45, 0.3, "envelope"},
                      std::tuple{"buckley_leverett", 0.45, 0.3, "shock_particles"}));

TEST(ParticleSolver, PeriodicAreaIsConservedThroughMergesAndInsertions) {
    for (const char *shocks : {"merge", "track", "shock_particles"}) {
        auto sim = make(fmt::format(R"toml(
[equation]
flux = "burgers"
[domain]
xmin = -1
xmax = 1
periodic = true
[initial]
u = "0.5 + sin(pi*x)"
[particles]
count = 80
[conservation_law]
shocks = "{}"
)toml",
                                    shocks));
        const Real m0 = sim->totals()[0].second;
        ASSERT_NEAR(m0, 1.0, 1e-3); // the trapezoid-like initial sampling of mean 1/2 on [-1,1)
        auto *cl = dynamic_cast<ConservationLawSimulation *>(sim.get());
        ASSERT_NE(cl, nullptr);
        while (sim->time() < 2.0) {
            sim->step(2.0);
            const Real m = sim->totals()[0].second;
            ASSERT_TRUE(std::isfinite(m));
            ASSERT_NEAR(m, m0, 1e-13 * std::abs(m0)) << shocks << " t=" << sim->time();
        }
        if (std::string(shocks) != "track") {
            EXPECT_GT(cl->solver().counters().merges, 0u);
        }
        EXPECT_GT(cl->solver().counters().insertions, 10u);
        // The reconstruction (shocks located) keeps the same area.
        EXPECT_NEAR(area(cl->problem().flux, cl->solver().reconstruction()), m0, 1e-12);
    }
}

namespace {
Real variation(const std::vector<Node> &nodes) {
    Real s = 0;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) s += std::abs(nodes[k + 1].u - nodes[k].u);
    return s;
}
} // namespace

// Sect. 3 of the paper: the method is TVD.  merge: the chain itself; track: the chain keeps its
// values (overtaken particles are hidden), so the single-valued reconstruction is checked.
TEST(ParticleSolver, TotalVariationNeverIncreases) {
    for (const ShockTreatment shocks :
         {ShockTreatment::merge, ShockTreatment::envelope, ShockTreatment::shock_particles}) {
        std::vector<Real> x, u;
        const int n = 100;
        for (int k = 0; k < n; ++k) {
            x.push_back(Real(k) / n);
            u.push_back(0.5 + 0.4 * std::sin(2 * M_PI * x.back()) +
                        0.2 * std::cos(6 * M_PI * x.back()));
        }
        SolverSettings s;
        s.flux = particula::flux::Flux::quartic();
        s.lo = 0;
        s.hi = 1;
        s.d_max = 4.0 / 3.0 / n;
        s.shocks = shocks;
        ParticleSolver solver(s, x, u);
        auto tv_now = [&] {
            return shocks == ShockTreatment::envelope ? variation(solver.reconstruction())
                                                      : solver.total_variation();
        };
        Real tv = tv_now();
        ASSERT_TRUE(std::isfinite(tv));
        std::size_t steps = 0;
        while (solver.time() < 20) {
            solver.advance(20);
            ++steps;
            const Real now = tv_now();
            ASSERT_TRUE(std::isfinite(now));
            // Round-off only: the reconstruction's shock points come from bisection.
            ASSERT_LE(now, tv * (1 + 1e-13)) << "t=" << solver.time() << " event " << steps;
            tv = now;
        }
        if (shocks == ShockTreatment::merge) {
            EXPECT_GT(solver.counters().merges, 20u);
        } else {
            EXPECT_LT(tv, 0.9 * (0.8 + 0.4 + 2 * 0.2)); // shocks have formed and interacted
        }
    }
}

// Sect. 6: Buckley-Leverett u = 1 | 0 crosses the inflection point.  merge meets the inflection
// particle with a shock particle, which cuts the fan at the Welge point: exact at every count
// (the special merge of the paper's Theorem 29 moves particles off their characteristics and is
// first order), the area kept to round-off and the total variation non-increasing at every event.
TEST(ParticleSolver, BuckleyLeverettMergeIsExactAtEveryCount) {
    for (int n : {100, 200, 400}) {
        auto sim = make(riemann_case("buckley_leverett", 1.0, 0.0, "merge", n));
        auto *cl = dynamic_cast<ConservationLawSimulation *>(sim.get());
        ASSERT_NE(cl, nullptr);
        const Real a0 = cl->solver().conserved_area();
        Real tv = cl->solver().total_variation();
        while (sim->time() < 0.5) {
            sim->step(0.5);
            const Real a = cl->solver().conserved_area();
            const Real now = cl->solver().total_variation();
            ASSERT_TRUE(std::isfinite(a) && std::isfinite(now));
            ASSERT_NEAR(a, a0, 1e-13 * std::abs(a0)) << "t=" << sim->time();
            ASSERT_LE(now, tv * (1 + 1e-14)) << "t=" << sim->time();
            tv = now;
        }
        EXPECT_GT(cl->solver().counters().removals, 5u); // particles reached the shock
        const auto e = sim->errors();
        ASSERT_TRUE(std::isfinite(e[0].l1));
        EXPECT_LT(e[0].l1, 1e-12) << n;
    }
}

// Several inflection particles on a periodic domain: f = -u^3/3 (f''' < 0 at u* = 0) and data
// crossing u* twice per period.  Area and total variation are kept at every event, and merge
// (which tracks the shocks that meet an inflection particle) and shock particles agree.
TEST(ParticleSolver, PeriodicInflectionParticles) {
    std::vector<std::vector<Node>> solutions;
    for (const char *shocks : {"merge", "shock_particles"}) {
        auto sim = make(fmt::format(R"toml(
[equation]
flux = "-u^3/3"
[domain]
xmin = -1
xmax = 1
periodic = true
[initial]
u = "0.5*sin(pi*x) + 0.1"
[particles]
count = 100
[conservation_law]
shocks = "{}"
)toml",
                                    shocks));
        auto *cl = dynamic_cast<ConservationLawSimulation *>(sim.get());
        ASSERT_NE(cl, nullptr);
        const Real a0 = cl->solver().chain_area();
        ASSERT_NEAR(a0, 0.2, 1e-3);
        Real tv = cl->solver().total_variation();
        while (sim->time() < 10) {
            sim->step(10);
            const Real a = cl->solver().chain_area();
            const Real now = cl->solver().total_variation();
            ASSERT_TRUE(std::isfinite(a) && std::isfinite(now));
            ASSERT_NEAR(a, a0, 1e-13 * std::abs(a0)) << shocks << " t=" << sim->time();
            ASSERT_LE(now, tv * (1 + 1e-14)) << shocks << " t=" << sim->time();
            tv = now;
        }
        EXPECT_GT(cl->solver().counters().removals, 50u) << shocks; // absorbed by shocks
        solutions.push_back(cl->solver().reconstruction());
    }
    EXPECT_LT(std::abs(variation(solutions[0]) - variation(solutions[1])), 1e-12);
}

namespace {
// The value at x of a piecewise solution with nodes increasing in x.
Real value_at(const particula::flux::Flux &f, const std::vector<Node> &n, Real x) {
    const auto it = std::upper_bound(n.begin(), n.end(), x,
                                     [](Real v, const Node &node) { return v < node.x; });
    if (it == n.begin()) return n.front().u;
    if (it == n.end()) return n.back().u;
    const Node &b = *it, &a = *(it - 1);
    return f.interpolant(x, a.x, a.u, b.x, b.u);
}
} // namespace

// A shock particle whose jump falls below round-off turns into an ordinary particle with the
// mean state, which lies on the solution.  Here a compressive jump of one unit in the last
// place at x = 0.5 makes a shock particle at t = 0 whose jump vanishes at once: the solution
// then equals the one of the same data without the jump (smooth until t = 1/(0.4 pi)).
TEST(ParticleSolver, AShockParticleWhoseJumpVanishesBecomesOrdinary) {
    std::vector<std::vector<Node>> solutions;
    for (const bool jump : {false, true}) {
        std::vector<Real> x, u;
        const int n = 40;
        for (int k = 0; k < n; ++k) {
            x.push_back(Real(k) / n);
            u.push_back(0.5 + 0.2 * std::sin(2 * M_PI * x.back()));
            if (jump && k == n / 2) {
                x.push_back(x.back());
                u.push_back(u.back());
                u[u.size() - 2] = std::nextafter(u.back(), 2.0); // the left state, one ulp up
            }
        }
        SolverSettings s;
        s.flux = particula::flux::Flux::burgers();
        s.d_max = 4.0 / 3.0 / n;
        s.shocks = ShockTreatment::shock_particles;
        ParticleSolver solver(s, x, u);
        const Real a0 = solver.chain_area();
        while (solver.time() < 0.5) {
            solver.advance(0.5);
            ASSERT_NEAR(solver.chain_area(), a0, 1e-14);
        }
        EXPECT_EQ(solver.counters().vanished, jump ? 1u : 0u);
        EXPECT_EQ(solver.counters().merges, jump ? 1u : 0u); // the only shock particle
        solutions.push_back(solver.reconstruction());
    }
    Real worst = 0;
    for (int k = 0; k <= 1000; ++k) {
        const Real x = k / 1000.0;
        const auto f = particula::flux::Flux::burgers();
        worst =
            std::max(worst, std::abs(value_at(f, solutions[0], x) - value_at(f, solutions[1], x)));
    }
    EXPECT_LT(worst, 1e-14);
}

TEST(ParticleSolver, BadInputIsRejected) {
    // One inflection point is handled by every treatment (the envelope for monotone data
    // only: see test_nonconvex.cpp); two are not handled.
    EXPECT_NO_THROW(make(riemann_case("buckley_leverett", 1.0, 0.0, "track")));
    EXPECT_THROW(make(riemann_case("u^4/4 - u^2/2", 1.0, -1.0, "merge")), particula::InputError);
    EXPECT_THROW(make(R"toml(
[domain]
xmin = 0
xmax = 1
[initial]
u = "x"
jumps = [2.0]
[particles]
count = 10
)toml"),
                 particula::InputError);
    EXPECT_THROW(make(R"toml(
[domain]
xmin = 0
xmax = 1
[initial]
u = "1/(x-0.5)"
[particles]
count = 10
)toml"),
                 particula::InputError);
}

namespace {

// Max error over the obstacle against the steady state u = 2 + cos(pi x) (u u_x = b' u).
Real obstacle_error(int count, Real dt) {
    auto cfg = particula::io::Config::from_file(
        std::string(PARTICULA_SOURCE_DIR) + "/cases/burgers_obstacle.toml",
        {"particles.count=" + std::to_string(count), "time.dt=" + std::to_string(dt)});
    auto sim = make_conservation_law(cfg);
    while (sim->time() < 4.0) sim->step(4.0);
    auto *cl = dynamic_cast<ConservationLawSimulation *>(sim.get());
    const auto rec = cl->solver().reconstruction();
    Real err = 0;
    for (std::size_t k = 0; k + 1 < rec.size(); ++k) {
        if (!(rec[k + 1].x > rec[k].x) || rec[k].x < 4.55 || rec[k + 1].x > 5.45) continue;
        const Real x = 0.5 * (rec[k].x + rec[k + 1].x);
        const Real v =
            cl->problem().flux.interpolant(x, rec[k].x, rec[k].u, rec[k + 1].x, rec[k + 1].u);
        err = std::max(err, std::abs(v - (2 + std::cos(M_PI * x))));
    }
    return err;
}

} // namespace

TEST(ParticleSolver, SourceTermReachesTheSteadyStateOverTheObstacle) {
    // RK4 characteristics, but the source jumps at x = 4.5 (b' = -pi there, 0 before): a fixed
    // step across the jump is first order (the paper's Sect. 8 notes the special care this
    // needs), so the band is order 1.
    const Real e1 = obstacle_error(200, 0.01), e2 = obstacle_error(400, 0.005);
    ASSERT_TRUE(std::isfinite(e1) && std::isfinite(e2));
    EXPECT_LT(e1, 2e-2);
    EXPECT_GT(e1 / e2, 1.7);
}
