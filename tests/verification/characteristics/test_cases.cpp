// The built-in continuity cases, read from cases/*.toml and refined as `particula convergence`
// refines them (--set particles.count=..., time.dt=...): L-infinity orders of rho within 0.2 of
// the Runge-Kutta order, mass within 1e-12 relative at every output time of every level.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "particula/methods/characteristics/factory.hpp"

namespace {

using namespace particula;

Real total(const Simulation &sim, const std::string &name) {
    for (const auto &[k, v] : sim.totals())
        if (k == name) return v;
    return NAN;
}

void study(const std::string &case_name, const std::string &integrator, Real expected_order) {
    const auto file = std::filesystem::path(PARTICULA_SOURCE_DIR) / "cases" / (case_name + ".toml");
    const int levels = 5;
    std::vector<Real> linf;
    std::int64_t n0 = 0;
    Real dt0 = 0;
    {
        io::Config cfg = io::Config::from_file(file);
        n0 = cfg.integer("particles.count");
        dt0 = cfg.real("time.dt");
    }
    for (int k = 0; k < levels; ++k) {
        io::Config cfg =
            io::Config::from_file(file, {fmt::format("particles.count={}", n0 << k),
                                         fmt::format("time.dt={:.17g}", dt0 / Real(1 << k)),
                                         fmt::format("time.integrator=\"{}\"", integrator)});
        const std::vector<Real> outputs = cfg.reals("output.times");
        auto sim = characteristics::make_characteristics(cfg);
        const Real m0 = total(*sim, "mass");
        for (Real t : outputs) {
            while (sim->time() < t) sim->step(t);
            const Real m = total(*sim, "mass");
            ASSERT_TRUE(std::isfinite(m));
            EXPECT_LT(std::abs(m - m0) / std::abs(m0), 1e-12)
                << case_name << " level " << k << " t = " << t;
        }
        for (const auto &e : sim->errors())
            if (e.field == "rho") linf.push_back(e.linf);
        ASSERT_EQ(linf.size(), std::size_t(k + 1));
        ASSERT_TRUE(std::isfinite(linf.back()));
        ASSERT_GT(linf.back(), 0.0);
    }
    for (int k = 1; k < levels; ++k) {
        const Real order = std::log2(linf[std::size_t(k - 1)] / linf[std::size_t(k)]);
        EXPECT_NEAR(order, expected_order, 0.2)
            << case_name << " " << integrator << " levels " << k - 1 << "-" << k;
    }
}

TEST(ContinuityCases, SineRk4) { study("continuity_sine", "rk4", 4); }
TEST(ContinuityCases, SineRk2) { study("continuity_sine", "rk2", 2); }
TEST(ContinuityCases, DriftRk4) { study("continuity_drift", "rk4", 4); }
TEST(ContinuityCases, LinearRk4) { study("continuity_linear", "rk4", 4); }

} // namespace
