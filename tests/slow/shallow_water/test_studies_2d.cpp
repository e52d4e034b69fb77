// Longer 2D shallow-water studies (label slow): the circular dam break at 200 x 200 particles
// against the radial reference, and Thacker's paraboloid over three levels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "../../verification/shallow_water/case_run.hpp"
#include "particula/methods/shallow_water/simulation_2d.hpp"

using namespace particula;
using namespace particula::shallow_water;
using checks::count;

namespace {

Real depth_l1(const Simulation &s) {
    for (const auto &e : s.errors())
        if (e.field == "depth") return e.l1;
    return NAN;
}

std::unique_ptr<Simulation> run(const std::string &name, std::size_t n) {
    auto r = checks::make_case<ConservativeSimulation2D>(name, {count(n)}, "conservative");
    checks::advance(r, r.t_end);
    return std::move(r.sim);
}

} // namespace

TEST(ShallowWater2DStudies, CircularDamBreakAt200x200) {
    auto s = run("dam_break_radial", 200);
    const Real rel = depth_l1(*s) / s->totals()[0].second;
    RecordProperty("relative_l1", std::to_string(rel));
    EXPECT_LT(rel, 0.02);
}

TEST(ShallowWater2DStudies, ThackerParaboloidThreeLevels) {
    // First order (the shoreline, where the depth's slope jumps, limits a kernel method to it):
    // the order over the whole study is at least 1 and every level reduces the error.  The
    // order of single levels scatters about 1 (1.87, then 0.97 from 48 to 96).
    Real prev = 0, first = 0;
    for (const std::size_t n : {24, 48, 96}) {
        const Real e = depth_l1(*run("thacker_2d", n));
        if (prev > 0) EXPECT_LT(e, prev) << n;
        if (first == 0) first = e;
        std::printf("thacker_2d count %zu: depth L1 %.4e\n", n, e);
        prev = e;
    }
    EXPECT_GE(std::log2(first / prev) / 2, 1.0);
}
