// Longer studies: the simple wave over five levels (the `particula convergence simple_wave
// --levels 5` study), Stoker to N = 1600, and the Ritter front speed as the particles refine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/factory.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

using namespace particula;
using namespace particula::shallow_water;

namespace {

struct Result {
    Real depth_l1 = NAN;
    Real front = NAN; ///< extrapolated wet/dry front (Ritter only)
    Real mass_drift = NAN;
};

Result run(const std::string &name, std::size_t n) {
    auto cfg =
        io::Config::from_file(std::string(PARTICULA_SOURCE_DIR) + "/cases/" + name + ".toml",
                              {"particles.count=" + std::to_string(n), "shallow_water.scheme=mls"});
    const Real t_end = cfg.real("time.end");
    auto sim = make_shallow_water(cfg);
    const auto &sw = dynamic_cast<const ShallowWaterSimulation &>(*sim);
    const Real m0 = sw.solver().totals().mass;
    while (sim->time() < t_end) sim->step(t_end);
    Result r;
    for (const auto &e : sim->errors())
        if (e.field == "depth") r.depth_l1 = e.l1;
    const Solver &s = sw.solver();
    r.mass_drift = std::abs(s.totals().mass - m0) / m0;
    const Real g = s.options().gravity, cl = std::sqrt(g * 1.0);
    Real sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Real c = std::sqrt(g * s.h()[i]);
        if (c < 0.1 * cl || c > 0.6 * cl) continue;
        sx += s.x()[i], sy += c, sxx += s.x()[i] * s.x()[i], sxy += s.x()[i] * c, cnt += 1;
    }
    if (cnt > 5) {
        const Real slope = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
        r.front = -(sy - slope * sx) / cnt / slope;
    }
    return r;
}

} // namespace

TEST(ShallowWaterStudies, SimpleWaveFiveLevels) {
    std::vector<Real> e;
    for (std::size_t n = 100; n <= 1600; n *= 2) {
        const Result r = run("simple_wave", n);
        ASSERT_TRUE(std::isfinite(r.depth_l1));
        EXPECT_LT(r.mass_drift, 1e-14);
        e.push_back(r.depth_l1);
    }
    for (std::size_t k = 1; k < e.size(); ++k) {
        const Real q = std::log2(e[k - 1] / e[k]);
        std::printf("simple_wave level %zu: depth L1 %.4e, order %.3f\n", k, e[k], q);
        EXPECT_GE(q, 1.8);
    }
}

TEST(ShallowWaterStudies, StokerToSixteenHundred) {
    std::vector<Real> e;
    for (std::size_t n = 200; n <= 1600; n *= 2) {
        const Result r = run("dam_break_wet", n);
        ASSERT_TRUE(std::isfinite(r.depth_l1));
        EXPECT_LT(r.mass_drift, 1e-14);
        e.push_back(r.depth_l1);
    }
    for (std::size_t k = 1; k < e.size(); ++k) {
        const Real q = std::log2(e[k - 1] / e[k]);
        std::printf("dam_break_wet level %zu: depth L1 %.4e, order %.3f\n", k, e[k], q);
        EXPECT_GE(q, 0.8);
    }
}

TEST(ShallowWaterStudies, RitterFrontSpeedUnderRefinement) {
    const Real exact = 2 * std::sqrt(9.81) * 0.25; // front position at t = 0.25 from x0 = 0
    for (std::size_t n : {100u, 200u, 400u}) {
        const Result r = run("dam_break_dry", n);
        ASSERT_TRUE(std::isfinite(r.front));
        EXPECT_LT(r.mass_drift, 1e-13);
        EXPECT_NEAR(r.front / exact, 1, 0.05) << "N = " << n;
        std::printf("dam_break_dry N=%zu: front %.4f (exact %.4f), depth L1 %.3e\n", n, r.front,
                    exact, r.depth_l1);
    }
}
