// The MLS shallow-water scheme at strong bores (docs/methods/shallow_water.md, "The MLS scheme"):
// every wet dam break of the table and the dry one run to the end, the bore within two local
// particle spacings of its Rankine-Hugoniot position at N = 400 (N = 800: the slow study), mass
// exact; with the Riemann dissipation on, the simple wave keeps its second order (the
// dissipation acts on jumps of second order in smooth flow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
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

// With the TVD bound on the dissipation's velocity reconstruction and viscosity.linear = 2.5 the
// bores lose their overshoot (below 1 % of the jump, against 2 to 6 % with the defaults).
TEST(ShallowWaterMlsBores, DamBreak10To5WithoutOvershoot) {
    checks::check_mls_wet_dam_break(10, 5, 400, checks::without_overshoot(), 0.01);
}
TEST(ShallowWaterMlsBores, DamBreak10To1WithoutOvershoot) {
    checks::check_mls_wet_dam_break(10, 1, 400, checks::without_overshoot(), 0.01);
}
TEST(ShallowWaterMlsBores, DamBreak1To01WithoutOvershoot) {
    checks::check_mls_wet_dam_break(1, 0.1, 400, checks::without_overshoot(), 0.01);
}

namespace {
void check_simple_wave_order(const std::vector<std::string> &extra) {
    std::vector<Real> l1;
    for (std::size_t n : {100u, 200u, 400u}) {
        std::vector<std::string> o = extra;
        o.push_back(count(n));
        auto r = checks::make_case<ShallowWaterSimulation>("simple_wave", o, "mls");
        advance(r, r.t_end);
        l1.push_back(depth_l1(*r.sim));
        std::printf("mls simple_wave N=%zu, %s: depth L1 %.4e\n", n, extra.back().c_str(),
                    l1.back());
    }
    for (std::size_t k = 1; k < l1.size(); ++k) EXPECT_GE(std::log2(l1[k - 1] / l1[k]), 1.8);
}
} // namespace

TEST(ShallowWaterMlsBores, RiemannDissipationKeepsTheSimpleWaveSecondOrder) {
    check_simple_wave_order({"viscosity.riemann=1"});
}

// The TVD bound leaves smooth flow alone: the MLS slope lies within twice the outer neighbour
// difference except at an extremum of u.
TEST(ShallowWaterMlsBores, TvdRiemannDissipationKeepsTheSimpleWaveSecondOrder) {
    check_simple_wave_order({"viscosity.riemann=1", "viscosity.riemann_tvd=true"});
}
