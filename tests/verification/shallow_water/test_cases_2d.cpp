// The 2D shallow-water cases against their exact or reference solutions (docs/methods/
// shallow_water.md, "2D: verification").  Criteria: Thacker's paraboloid converges at depth L1
// order >= 1 (a wet/dry shoreline limits a kernel method to first order); the line dam break is
// the 1D Stoker solution in every cross-section, within the error of the 1D particle scheme of
// the lecture at the same spacing; the circular dam break is within 2 % (L1 relative to the
// water's volume) of the radially symmetric reference; the lake at rest stays at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "case_run.hpp"
#include "particula/methods/shallow_water/simulation.hpp"
#include "particula/methods/shallow_water/simulation_2d.hpp"

using namespace particula;
using namespace particula::shallow_water;
using checks::count;

namespace {

using Run2D = checks::CaseRun<ConservativeSimulation2D>;

Run2D run_2d(const std::string &name, std::vector<std::string> overrides) {
    auto r =
        checks::make_case<ConservativeSimulation2D>(name, std::move(overrides), "conservative");
    checks::advance(r, r.t_end);
    return r;
}

Real depth_l1(const Simulation &s) {
    for (const auto &e : s.errors())
        if (e.field == "depth") return e.l1;
    return NAN;
}

} // namespace

TEST(ShallowWater2DCases, ThackerParaboloidFirstOrderAfterOnePeriod) {
    const Real e1 = depth_l1(*run_2d("thacker_2d", {count(24)}).sim);
    const Real e2 = depth_l1(*run_2d("thacker_2d", {count(48)}).sim);
    const Real order = std::log2(e1 / e2);
    RecordProperty("depth_l1", std::to_string(e1) + " " + std::to_string(e2));
    EXPECT_GE(order, 1.0) << e1 << " " << e2;
}

TEST(ShallowWater2DCases, LineDamBreakIsTheStokerSolutionInEveryCrossSection) {
    const std::size_t n = 200;
    Run2D r = run_2d("dam_break_2d_channel", {count(n)});
    const auto &s = r.typed().solver();
    const Real width = 50;
    const Real per_width = depth_l1(*r.sim) / width;
    // The lecture's 1D particle scheme on the same dam break at the same spacing.
    auto m = checks::make_case<ShallowWaterSimulation>("dam_break_wet", {count(n)}, "mls");
    checks::advance(m, m.t_end);
    const Real mls = depth_l1(*m.sim);
    EXPECT_LT(per_width, mls);
    // The flow stays one-dimensional: every cross-section is the same, the y velocities are
    // round-off.
    Real ymom = 0, xmom = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        ymom += s.volumes()[i] * std::abs(s.v()[i][1]);
        xmom += s.volumes()[i] * std::abs(s.v()[i][0]);
    }
    EXPECT_LT(ymom, 1e-9 * xmom);
}

TEST(ShallowWater2DCases, CircularDamBreakWithinTwoPercentOfTheRadialReference) {
    Run2D r = run_2d("dam_break_radial", {count(100)});
    const Real mass = r.sim->totals()[0].second;
    EXPECT_LT(depth_l1(*r.sim) / mass, 0.02);
}

TEST(ShallowWater2DCases, LakeAtRestStaysAtRest) {
    Run2D r = run_2d("lake_at_rest_2d", {count(20), "time.end=0.2", "output.times=[0.2]"});
    const auto &s = r.typed().solver();
    Real v = 0;
    for (const auto &w : s.v()) v = std::max(v, norm(w));
    EXPECT_LT(v, 1e-12);
    EXPECT_GT(s.steps(), 50u);
}
