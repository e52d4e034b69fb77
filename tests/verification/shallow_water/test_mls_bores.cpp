// The MLS shallow-water scheme at strong bores (docs/methods/shallow_water.md, "The MLS scheme"):
// every wet dam break of the table and the dry one run to the end, the bore within two local
// particle spacings of its Rankine-Hugoniot position at N = 400 (N = 800: the slow study), mass
// exact; with the Riemann dissipation on, the simple wave keeps its second order (the
// dissipation acts on jumps of second order in smooth flow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "mls_bores.hpp"

using namespace particula;
using namespace particula::shallow_water;
using checks::advance;
using checks::count;
using checks::depth_l1;

TEST(ShallowWaterMlsBores, DamBreak10To5) { checks::check_mls_wet_dam_break(10, 5, 400); }
TEST(ShallowWaterMlsBores, DamBreak10To1) { checks::check_mls_wet_dam_break(10, 1, 400); }
TEST(ShallowWaterMlsBores, DamBreak1To01) { checks::check_mls_wet_dam_break(1, 0.1, 400); }
TEST(ShallowWaterMlsBores, DryDamBreak) { checks::check_mls_dry_dam_break(400); }

TEST(ShallowWaterMlsBores, RiemannDissipationKeepsTheSimpleWaveSecondOrder) {
    std::vector<Real> l1;
    for (std::size_t n : {100u, 200u, 400u}) {
        auto r = checks::make_case<ShallowWaterSimulation>(
            "simple_wave", {count(n), "viscosity.riemann=1"}, "mls");
        advance(r, r.t_end);
        l1.push_back(depth_l1(*r.sim));
        std::printf("mls simple_wave N=%zu, viscosity.riemann=1: depth L1 %.4e\n", n, l1.back());
    }
    for (std::size_t k = 1; k < l1.size(); ++k) EXPECT_GE(std::log2(l1[k - 1] / l1[k]), 1.8);
}
