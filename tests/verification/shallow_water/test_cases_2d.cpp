// The 2D shallow-water cases against their exact or reference solutions (docs/methods/
// shallow_water.md, "2D: verification").  Criteria: Thacker's paraboloid converges at depth L1
// order >= 1 (a wet/dry shoreline limits a kernel method to first order); the line dam break is
// the 1D Stoker solution in every cross-section, within the error of the 1D particle scheme of
// the lecture at the same spacing; the circular dam break is within 2 % (L1 relative to the
// water's volume) of the radially symmetric reference; the lake at rest stays at rest; open sides
// keep a uniform stream uniform and let a bore leave (the error left of the side within 2.5 times
// that of a channel long enough to hold the bore; a wall there gives ten times).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "case_run.hpp"
#include "particula/exact/shallow_water.hpp"
#include "particula/methods/shallow_water/conservative_simulation.hpp"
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
    // The 1D conservative scheme at the same spacing: the goal is its error; measured 1.91
    // times it at this spacing (the kernel's smoothing of the exact profile alone is 0.83
    // times it, docs/methods/shallow_water.md).
    auto c = checks::make_case<ConservativeSimulation>("dam_break_wet", {count(n)}, "conservative");
    checks::advance(c, c.t_end);
    const Real ratio = per_width / depth_l1(*c.sim);
    RecordProperty("ratio_to_1d_conservative", std::to_string(ratio));
    EXPECT_LT(ratio, 2.0);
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

namespace {

/// The channel dam break cut at x = 1300 m, its sides in x open: the bore leaves through the
/// right side between t = 32 s and t = 50 s.
Run2D open_channel(std::size_t n, std::vector<std::string> more = {}) {
    more.insert(more.end(),
                {count(n), "domain.hi=1300", "domain.boundary=open", "domain.boundary_y=wall"});
    return run_2d("dam_break_2d_channel", more);
}

/// Depth L1 per unit width of the particles inside x < x_max against the Stoker solution.
Real depth_l1_left_of(const ConservativeSolver2D &s, Real x_max) {
    const exact::ShallowWaterRiemann rp({10, 0}, {5, 0}, s.options().gravity, 1000);
    Real e = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s.inside(i) && s.x()[i][0] < x_max)
            e += std::abs(s.depths()[i] - rp.sample(s.x()[i][0], s.time()).depth) * s.areas()[i];
    return e / 50;
}

} // namespace

TEST(ShallowWater2DCases, AUniformStreamThroughOpenSidesStaysUniform) {
    // 5 m deep at 2 m/s through the channel cut at 1300 m: in 100 s, 200 m of water leave at
    // the right and as much comes in from the left buffer.
    auto r = checks::make_case<ConservativeSimulation2D>(
        "dam_break_2d_channel",
        {count(65), "domain.hi=1300", "domain.boundary=open", "domain.boundary_y=wall",
         "initial.left.depth=5", "initial.left.velocity=2", "initial.right.velocity=2"},
        "conservative");
    const Real mass0 = r.sim->totals()[0].second;
    checks::advance(r, 100);
    const auto &s = r.typed().solver();
    Real dv = 0, dh = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!s.inside(i)) continue;
        dv = std::max(dv, norm(s.v()[i] - Vec2{2, 0}));
        dh = std::max(dh, std::abs(s.depths()[i] - 5));
    }
    EXPECT_LT(dv, 1e-8);
    EXPECT_LT(dh, 1e-8);
    // The water inside and the net outflow add up to the initial water; the outflow itself is
    // zero as much came in as went out, of the same volumes.
    EXPECT_NEAR(r.sim->totals()[0].second + s.outflow_volume(), mass0, 1e-12 * mass0);
    EXPECT_GT(s.outflow_momentum()[0], -1e-9 * mass0);
}

TEST(ShallowWater2DCases, TheBoreLeavesThroughAnOpenSide) {
    // The same spacing (10 m) in the long walled channel, where the bore is still inside at
    // t = 50 s, and in the channel cut at 1300 m with open sides: left of 1300 m the two should
    // agree.  A wall at 1300 m reflects the bore (error 9.7 times the long channel's).
    const Run2D open = open_channel(130);
    const Run2D closed = run_2d("dam_break_2d_channel", {count(200)});
    const Real e_open = depth_l1_left_of(open.typed().solver(), 1300);
    const Real e_closed = depth_l1_left_of(closed.typed().solver(), 1300);
    RecordProperty("depth_l1", std::to_string(e_open) + " " + std::to_string(e_closed));
    EXPECT_LT(e_open, 2.5 * e_closed) << e_open << " " << e_closed;
    const auto &s = open.typed().solver();
    EXPECT_GT(s.outflow_volume(), 0);
}
