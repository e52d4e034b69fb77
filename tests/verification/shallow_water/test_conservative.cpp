// The conservative shallow-water scheme on the built-in cases against their exact solutions
// (docs/methods/shallow_water.md): bores at the Rankine-Hugoniot position within one local
// spacing and first-order L1 convergence (a conservative, monotone-limited scheme at a
// discontinuity) and no overshoot above 1 % of the jump, the Ritter front within one spacing (u + 2
// sqrt(g h) is exact at the front), second order on the smooth simple wave, a lake at rest flat to
// round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "case_run.hpp"
#include "dam_break_metrics.hpp"
#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/conservative_simulation.hpp"
#include "particula/methods/shallow_water/factory.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

using CaseRun = checks::CaseRun<ConservativeSimulation>;
using checks::advance;
using checks::count;

CaseRun make(const std::string &name, std::vector<std::string> overrides) {
    return checks::make_case<ConservativeSimulation>(name, std::move(overrides), "conservative");
}

Real depth_l1(const Simulation &sim) {
    for (const auto &f : sim.errors())
        if (f.field == "depth") return f.l1;
    return NAN;
}

struct Ratio {
    Real left, right;
};

} // namespace

TEST(ShallowWaterConservative, WetDamBreaksPlaceTheBore) {
    for (const Ratio q : {Ratio{10, 5}, Ratio{10, 1}, Ratio{1, 0.1}}) {
        const exact::ShallowWaterRiemann rp({q.left, 0}, {q.right, 0}, 9.81, 1000);
        std::vector<Real> l1;
        for (std::size_t n : {400u, 800u}) {
            CaseRun r =
                make("dam_break_wet", {count(n), "initial.left.depth=" + std::to_string(q.left),
                                       "initial.right.depth=" + std::to_string(q.right)});
            const Real m0 = r.typed().solver().totals().mass;
            advance(r, r.t_end);
            const ConservativeSolver &s = r.typed().solver();
            const auto b = checks::measure_bore(rp, q.right, r.t_end, s.centres(), s.depths());
            l1.push_back(depth_l1(*r.sim));
            EXPECT_EQ(s.totals().mass, m0);
            EXPECT_LT(b.offset(), 1.0) << q.left << "|" << q.right << " N = " << n;
            EXPECT_LT(b.overshoot, 0.01) << q.left << "|" << q.right << " N = " << n;
            std::printf("%g|%g N=%zu: depth L1 %.4e, bore %.2f (exact %.2f, %.2f spacings), "
                        "overshoot %.2e of the jump\n",
                        q.left, q.right, n, l1.back(), b.position, b.exact, b.offset(),
                        b.overshoot);
        }
        EXPECT_GE(std::log2(l1[0] / l1[1]), 0.9) << q.left << "|" << q.right;
        std::printf("%g|%g: depth L1 order %.3f\n", q.left, q.right, std::log2(l1[0] / l1[1]));
    }
}

TEST(ShallowWaterConservative, RitterFrontWithinOneSpacing) {
    std::vector<Real> l1;
    for (std::size_t n : {400u, 800u}) {
        CaseRun r = make("dam_break_dry", {count(n)});
        advance(r, r.t_end);
        const ConservativeSolver &s = r.typed().solver();
        const Real front = s.interfaces().back(), exact = 2 * std::sqrt(9.81) * r.t_end;
        const Real spacing = s.lengths().back();
        l1.push_back(depth_l1(*r.sim));
        EXPECT_LT(std::abs(front - exact), spacing) << "N = " << n;
        for (Real h : s.depths()) EXPECT_GT(h, 0);
        // Overshoot: the largest depth above Ritter's at the particles, as a fraction of the
        // initial depth (the jump of a dry dam break).
        const exact::ShallowWaterRiemann rp({1, 0}, {0, 0}, 9.81, 0);
        Real over = -1;
        for (std::size_t j = 0; j < s.size(); ++j)
            over = std::max(over, s.depths()[j] - rp.sample(s.centres()[j], r.t_end).depth);
        EXPECT_LT(over, 0.01) << "N = " << n;
        std::printf("dam_break_dry N=%zu: front %.5f (exact %.5f, %.3f spacings), depth L1 "
                    "%.4e, overshoot %.2e of the depth\n",
                    n, front, exact, std::abs(front - exact) / spacing, l1.back(), over);
    }
    EXPECT_GE(std::log2(l1[0] / l1[1]), 0.9);
    std::printf("dam_break_dry: depth L1 order %.3f\n", std::log2(l1[0] / l1[1]));
}

TEST(ShallowWaterConservative, SimpleWaveSecondOrder) {
    std::vector<Real> l1;
    for (std::size_t n : {100u, 200u, 400u, 800u}) {
        CaseRun r = make("simple_wave", {count(n)});
        advance(r, r.t_end);
        l1.push_back(depth_l1(*r.sim));
        std::printf("simple_wave N=%zu: depth L1 %.4e\n", n, l1.back());
    }
    for (std::size_t k = 1; k < l1.size(); ++k) {
        EXPECT_GE(std::log2(l1[k - 1] / l1[k]), 1.8);
        std::printf("simple_wave order %.3f\n", std::log2(l1[k - 1] / l1[k]));
    }
}

TEST(ShallowWaterConservative, LakeAtRestFlatToRoundOff) {
    CaseRun r = make("lake_at_rest", {"time.dt=0.002"});
    for (int k = 0; k < 1000; ++k) r.sim->step(1e9);
    const ConservativeSolver &s = r.typed().solver();
    const auto c = s.centres();
    const auto h = s.depths();
    Real e = 0;
    for (std::size_t j = 0; j < s.size(); ++j)
        e = std::max({e, std::abs(h[j] + s.bed(c[j]) - 1), std::abs(s.u()[j])});
    EXPECT_LT(e, 1e-12);
    std::printf("lake_at_rest: 1000 steps, max |eta - 1|, |u| %.2e\n", e);
}
