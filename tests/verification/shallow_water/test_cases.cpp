// The built-in shallow-water cases against their exact solutions (docs/methods/shallow_water.md):
// orders and bands come from the method (second-order MLS gradients and RK4 for smooth flow,
// first order at bores, exactness up to time integration in the Thacker bowl).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case_run.hpp"
#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/factory.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

using CaseRun = checks::CaseRun<ShallowWaterSimulation>;
using checks::advance;
using checks::count;

CaseRun make(const std::string &name, std::vector<std::string> overrides) {
    return checks::make_case<ShallowWaterSimulation>(name, std::move(overrides), "mls");
}

/// A copy, not a reference: the callers pass the temporary that errors() returns.
FieldError field(const std::vector<FieldError> &e, const std::string &name) {
    for (const auto &f : e)
        if (f.field == name) return f;
    throw Error("no error for " + name);
}

} // namespace

TEST(ShallowWaterCases, LakeAtRestFor1000Steps) {
    CaseRun r = make("lake_at_rest", {"time.dt=0.002"});
    const auto x0 = r.typed().solver().x();
    const auto h0 = r.typed().solver().h();
    const Real m0 = r.typed().solver().totals().mass;
    for (int k = 0; k < 1000; ++k) r.sim->step(1e9);
    const Solver &s = r.typed().solver();
    Real e = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        ASSERT_TRUE(std::isfinite(s.h()[i]) && std::isfinite(s.u()[i]));
        e = std::max(
            {e, std::abs(s.x()[i] - x0[i]), std::abs(s.h()[i] - h0[i]), std::abs(s.u()[i])});
    }
    EXPECT_LT(e, 1e-12);
    EXPECT_EQ(s.totals().mass, m0);
    EXPECT_LT(field(r.sim->errors(), "depth").linf, 1e-12);
    std::printf("lake_at_rest: 1000 steps, max deviation %.2e\n", e);
}

TEST(ShallowWaterCases, SimpleWaveSecondOrder) {
    std::vector<Real> l1, drift;
    for (std::size_t n : {100u, 200u, 400u, 800u}) {
        CaseRun r = make("simple_wave", {count(n)});
        const Real m0 = r.typed().solver().totals().mass;
        const Real e0 = r.typed().solver().totals().energy;
        advance(r, r.t_end);
        // Smooth flow: the energy changes only by the discretisation error, O(h^2).
        drift.push_back(std::abs(r.typed().solver().totals().energy / e0 - 1));
        const auto e = field(r.sim->errors(), "depth");
        ASSERT_TRUE(std::isfinite(e.l1));
        EXPECT_NEAR(r.typed().solver().totals().mass, m0, 1e-14 * m0);
        l1.push_back(e.l1);
        std::printf(
            "simple_wave N=%zu: depth L1 %.4e%s\n", n, e.l1,
            l1.size() > 1
                ? (", order " + std::to_string(std::log2(l1[l1.size() - 2] / l1.back()))).c_str()
                : "");
    }
    for (std::size_t k = 2; k < l1.size(); ++k) EXPECT_GE(std::log2(l1[k - 1] / l1[k]), 1.8);
    for (std::size_t k = 1; k < drift.size(); ++k) {
        EXPECT_GE(std::log2(drift[k - 1] / drift[k]), 1.8);
        std::printf("simple_wave N=%d: relative energy change %.3e\n", 100 << k, drift[k]);
    }
}

TEST(ShallowWaterCases, ThackerExactUpToTimeIntegration) {
    CaseRun r = make("thacker_bowl", {"time.cfl=0.05"});
    const Real m0 = r.typed().solver().totals().mass;
    advance(r, r.t_end);
    const auto e = field(r.sim->errors(), "depth");
    ASSERT_TRUE(std::isfinite(e.linf));
    EXPECT_LT(e.linf, 1e-6);
    EXPECT_EQ(r.typed().solver().totals().mass, m0);
    std::printf("thacker_bowl after one period (cfl 0.05, RK4): depth Linf %.3e, L1 %.3e, u Linf "
                "%.3e\n",
                e.linf, e.l1, field(r.sim->errors(), "u").linf);
}

TEST(ShallowWaterCases, StokerConvergesAndPlacesTheBore) {
    const exact::ShallowWaterRiemann rp({10, 0}, {5, 0}, 9.81, 1000);
    std::vector<Real> l1;
    for (std::size_t n : {200u, 400u, 800u}) {
        CaseRun r = make("dam_break_wet", {count(n)});
        const Real m0 = r.typed().solver().totals().mass, e0 = r.typed().solver().totals().energy;
        advance(r, r.t_end);
        const Solver &s = r.typed().solver();
        const auto e = field(r.sim->errors(), "depth");
        ASSERT_TRUE(std::isfinite(e.l1));
        EXPECT_NEAR(s.totals().mass, m0, 1e-14 * m0);
        EXPECT_LT(s.totals().energy, e0);
        l1.push_back(e.l1);
        // Bore: where the depth crosses (h_m + h_R)/2, interpolated between particles.
        const Real hb = 0.5 * (rp.star().depth + 5);
        Real xb = 0;
        for (std::size_t i = 0; i + 1 < s.size(); ++i)
            if (s.h()[i] >= hb && s.h()[i + 1] < hb)
                xb = s.x()[i] +
                     (hb - s.h()[i]) * (s.x()[i + 1] - s.x()[i]) / (s.h()[i + 1] - s.h()[i]);
        const Real spacing = 2000.0 / Real(n), xe = 1000 + rp.right_head() * r.t_end;
        EXPECT_LT(std::abs(xb - xe), 2 * spacing) << "N = " << n;
        std::printf("dam_break_wet N=%zu: depth L1 %.4e, bore at %.2f (exact %.2f, %.2f spacings), "
                    "E/E0-1 %.2e\n",
                    n, e.l1, xb, xe, std::abs(xb - xe) / spacing, s.totals().energy / e0 - 1);
    }
    for (std::size_t k = 1; k < l1.size(); ++k) EXPECT_GE(std::log2(l1[k - 1] / l1[k]), 0.8);
}

TEST(ShallowWaterCases, RitterFrontSpeed) {
    CaseRun r = make("dam_break_dry", {});
    const Real m0 = r.typed().solver().totals().mass;
    advance(r, r.t_end);
    const Solver &s = r.typed().solver();
    EXPECT_NEAR(s.totals().mass, m0, 1e-14 * m0);
    const Real g = 9.81, cl = std::sqrt(g * 1.0), t = r.t_end;
    // In the fan sqrt(g h) = (2 c_L - x/t)/3 is linear in x: a least-squares line through the
    // particles with 0.1 c_L < c < 0.6 c_L, extrapolated to c = 0, locates the front.
    Real sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Real c = std::sqrt(g * s.h()[i]);
        if (c < 0.1 * cl || c > 0.6 * cl) continue;
        sx += s.x()[i], sy += c, sxx += s.x()[i] * s.x()[i], sxy += s.x()[i] * c, cnt += 1;
    }
    ASSERT_GT(cnt, 5);
    const Real slope = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
    const Real icpt = (sy - slope * sx) / cnt;
    const Real front = -icpt / slope;
    const Real speed = front / t, lead = s.x().back() / t;
    ASSERT_TRUE(std::isfinite(speed));
    EXPECT_NEAR(speed / (2 * cl), 1, 0.05);
    std::printf(
        "dam_break_dry: front (extrapolated) speed %.4f, leading particle %.4f, exact %.4f; "
        "inserted %zu\n",
        speed, lead, 2 * cl, s.inserted());
}
