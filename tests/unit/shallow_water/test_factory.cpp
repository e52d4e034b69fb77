// The shallow-water factory: every case file builds, bad input names its key, the snapshot has
// the agreed layout, and the options reach the solver (RK2 order, radius neighbours, outflow).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/conservative_simulation.hpp"
#include "particula/methods/shallow_water/factory.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

std::unique_ptr<Simulation> from_case(const std::string &name,
                                      const std::vector<std::string> &overrides = {}) {
    auto all = overrides;
    all.push_back("shallow_water.scheme=mls");
    auto cfg =
        io::Config::from_file(std::string(PARTICULA_SOURCE_DIR) + "/cases/" + name + ".toml", all);
    (void)cfg.real("time.end");
    return make_shallow_water(cfg);
}

std::unique_ptr<Simulation> from_text(const std::string &text) {
    auto cfg = io::Config::from_string(text, "case.toml", {"shallow_water.scheme=mls"});
    return make_shallow_water(cfg);
}

Real run_error(std::unique_ptr<Simulation> sim, Real t, const std::string &f) {
    while (sim->time() < t) sim->step(t);
    for (const auto &e : sim->errors())
        if (e.field == f) return e.l1;
    return NAN;
}

const std::string base = R"(
[domain]
lo = 0.0
hi = 1.0
boundary = "periodic"
[particles]
count = 50
)";

} // namespace

TEST(ShallowWaterFactory, EveryCaseBuildsWithTheSnapshotLayout) {
    for (const char *name :
         {"lake_at_rest", "simple_wave", "dam_break_wet", "dam_break_dry", "thacker_bowl"}) {
        const auto sim = from_case(name);
        ASSERT_GT(sim->particle_count(), 7u) << name;
        const Snapshot s = sim->snapshot();
        EXPECT_EQ(s.dimension, 1);
        EXPECT_EQ(s.velocities.size(), s.size());
        bool heights = false;
        for (const auto &f : s.fields)
            if (f.hdf5_name == "Heights" && f.csv_name == "depth") heights = true;
        EXPECT_TRUE(heights) << name;
        ASSERT_EQ(s.curves.size(), 1u) << name;
        EXPECT_EQ(s.curves[0].name, "exact");
        EXPECT_EQ(s.curves[0].table.names, (std::vector<std::string>{"x", "depth", "vx"}));
        const auto t = sim->totals();
        ASSERT_EQ(t.size(), 3u);
        EXPECT_EQ(t[0].first, "mass");
        EXPECT_GT(t[0].second, 0);
        // At t = 0 the particles carry the exact initial data (smoothed dam breaks aside).
        for (const auto &e : sim->errors())
            if (std::string(name) != "dam_break_wet") {
                EXPECT_LT(e.linf, 1e-12) << name << e.field;
            }
    }
}

TEST(ShallowWaterFactory, BadInputNamesTheKey) {
    auto expect_key = [](const std::string &text, const std::string &key) {
        try {
            from_text(text);
            ADD_FAILURE() << "no error for " << key;
        } catch (const InputError &e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    };
    expect_key(base + "[initial]\nkind = \"expression\"\n", "initial.depth");
    expect_key(base + "[initial]\nkind = \"tsunami\"\n", "initial.kind");
    expect_key(base + "[initial]\ndepth = \"1\"\n[mls]\norder = 4\n", "mls.order");
    expect_key(base + "[initial]\ndepth = \"1\"\n[mls]\nweight = \"cubic\"\n", "mls.weight");
    expect_key(base + "[initial]\ndepth = \"1 - 2*x\"\n", "initial.depth");
    expect_key("[domain]\nlo = -0.5\nhi = 0.5\n[initial]\nkind = \"thacker\"\n", "domain.lo");
    expect_key(base + "[initial]\nkind = \"dam_break\"\nleft = { depth = 0.0 }\nright = { depth "
                      "= 0.0 }\n",
               "initial.left.depth");
}

TEST(ShallowWaterFactory, Rk2IsSecondOrderInTime) {
    // Thacker: the particle method is exact in space, so the error is the integrator's.  At
    // omega t ~ pi the velocity crosses zero, where a phase error shows at first order (at a
    // maximum of u it would appear squared).
    const Real t = 1.0;
    const Real e1 =
        run_error(from_case("thacker_bowl", {"time.integrator=\"rk2\"", "time.dt=0.01"}), t, "u");
    const Real e2 =
        run_error(from_case("thacker_bowl", {"time.integrator=\"rk2\"", "time.dt=0.005"}), t, "u");
    ASSERT_TRUE(std::isfinite(e1) && std::isfinite(e2) && e2 > 0);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.2);
}

TEST(ShallowWaterFactory, RadiusNeighboursAndOtherWeightsConverge) {
    for (const std::string &extra :
         {std::string("mls.neighbours=\"radius\""), std::string("mls.weight=\"inverse_power\""),
          std::string("mls.weight=\"gaussian\""), std::string("mls.weight=\"exponential\"")}) {
        const Real e1 =
            run_error(from_case("simple_wave", {"particles.count=100", extra}), 0.15, "depth");
        const Real e2 =
            run_error(from_case("simple_wave", {"particles.count=200", extra}), 0.15, "depth");
        ASSERT_TRUE(std::isfinite(e1) && std::isfinite(e2)) << extra;
        EXPECT_GE(std::log2(e1 / e2), 1.8) << extra;
    }
}

TEST(ShallowWaterFactory, OpenBoundaryCountsOutflow) {
    auto sim = from_text(R"(
[domain]
lo = 0.0
hi = 1.0
boundary = "open"
[particles]
count = 40
[initial]
depth = "1"
velocity = "1"
)");
    const auto &sw = dynamic_cast<const ShallowWaterSimulation &>(*sim);
    const Real m0 = sw.solver().totals().mass;
    while (sim->time() < 0.3) sim->step(0.3);
    EXPECT_LT(sim->particle_count(), 40u);
    EXPECT_NEAR(sw.solver().totals().mass + sw.solver().outflow_mass(), m0, 1e-14);
}

// Defaults that depend on other choices come from the key table: the MLS weight's own alpha,
// the stencil size of the order, and the dam break's viscosity, dissipation and gap sizes.
TEST(ShallowWaterFactory, DefaultsFollowTheChoices) {
    auto cfg = io::Config::from_string(
        base + "[initial]\ndepth = \"1 + 0.1*sin(2*pi*x)\"\n", "base.toml",
        {"mls.weight=\"gaussian\"", "mls.order=3", "shallow_water.scheme=mls"});
    make_shallow_water(cfg);
    EXPECT_EQ(cfg.resolved_real("mls.alpha"), 6.25);
    EXPECT_EQ(cfg.resolved_real("mls.count"), 2 * mls::basis_size(1, 3) + 1);
    auto dam = io::Config::from_string(
        "[initial]\nkind = \"dam_break\"\nleft = { depth = 1.0 }\nright = { depth = 0.5 }\n",
        "dam.toml", {"shallow_water.scheme=mls"});
    make_shallow_water(dam);
    EXPECT_EQ(dam.resolved_real("particles.insert_gap"), 2.5);
    EXPECT_EQ(dam.resolved_real("particles.merge_gap"), 0.1);
    EXPECT_EQ(dam.resolved_real("viscosity.riemann"), 1.0);
    EXPECT_EQ(dam.resolved_real("viscosity.linear"), 1.0);
    EXPECT_EQ(dam.resolved_real("initial.smoothing"), 1.0); // both sides wet
    EXPECT_NE(dam.resolved_toml().find("model = \"von_neumann_richtmyer\""), std::string::npos)
        << dam.resolved_toml();
}

// Without shallow_water.scheme every case runs the conservative scheme, with the same snapshot
// layout and the exact initial data at the segment centres; a key of the MLS scheme is refused
// naming the choice that enables it.
TEST(ShallowWaterFactory, ConservativeIsTheDefault) {
    for (const char *name :
         {"lake_at_rest", "simple_wave", "dam_break_wet", "dam_break_dry", "thacker_bowl"}) {
        auto cfg = io::Config::from_file(
            std::string(PARTICULA_SOURCE_DIR) + "/cases/" + name + ".toml", {});
        (void)cfg.real("time.end");
        const auto sim = make_shallow_water(cfg);
        EXPECT_NE(dynamic_cast<const ConservativeSimulation *>(sim.get()), nullptr) << name;
        const Snapshot s = sim->snapshot();
        EXPECT_EQ(s.velocities.size(), s.size());
        ASSERT_EQ(s.curves.size(), 1u) << name;
        for (const auto &e : sim->errors()) EXPECT_LT(e.linf, 1e-12) << name << e.field;
    }
    auto cfg = io::Config::from_string(base + "[initial]\ndepth = \"1\"\n", "case.toml",
                                       {"viscosity.model=\"none\""});
    try {
        make_shallow_water(cfg);
        cfg.check_all_used(); // as the driver does after building the method
        ADD_FAILURE() << "viscosity.model accepted with the conservative scheme";
    } catch (const InputError &e) {
        EXPECT_NE(std::string(e.what()).find("shallow_water.scheme"), std::string::npos)
            << e.what();
    }
}
