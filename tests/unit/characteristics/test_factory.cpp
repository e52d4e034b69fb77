// Building the characteristics method from case files: keys, defaults, and the checks that turn
// a bad case into one clear InputError.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "particula/core/error.hpp"
#include "particula/exact/continuity.hpp"
#include "particula/methods/characteristics/factory.hpp"
#include "particula/methods/characteristics/simulation.hpp"

namespace {

using namespace particula;
using characteristics::CharacteristicSimulation;
using characteristics::make_characteristics;
constexpr Real pi = std::numbers::pi_v<Real>;

const std::string sine_case = R"toml(
[velocity]
v = "sin(x)"
[initial]
rho = "1 + 0.5*cos(x)"
[domain]
xmin = 0
xmax = "2*pi"
periodic = true
[particles]
count = 40
[time]
end = 1.0
dt = 0.01
)toml";

std::unique_ptr<Simulation> build(const std::string &text,
                                  const std::vector<std::string> &overrides = {}) {
    io::Config cfg = io::Config::from_string(text, "test.toml", overrides);
    return make_characteristics(cfg);
}

const CharacteristicSimulation &as_char(const Simulation &s) {
    return dynamic_cast<const CharacteristicSimulation &>(s);
}

TEST(CharacteristicsFactory, SineCaseMatchesClosedForm) {
    auto sim = build(sine_case);
    while (sim->time() < 1.0) sim->step(1.0);
    const auto &c = as_char(*sim);
    EXPECT_EQ(c.settings().scheme, integrators::Scheme::rk4);
    EXPECT_NEAR(c.settings().domain.xmax, 2 * pi, 1e-15);
    const auto x = c.positions(), rho = c.densities();
    const exact::ScalarField rho0 = [](Real y) { return 1 + 0.5 * std::cos(y); };
    for (std::size_t j = 0; j < x.size(); ++j) {
        ASSERT_TRUE(std::isfinite(rho[j]));
        // RK4 with dt = 0.01: ODE error ~1e-10; the closed form needs x in (-pi, pi].
        const Real xs = x[j] > pi ? x[j] - 2 * pi : x[j];
        EXPECT_NEAR(rho[j], exact::sine_flow_density(rho0, xs, 1.0), 1e-8);
    }
    const auto err = sim->errors();
    ASSERT_FALSE(err.empty());
    EXPECT_LT(err[0].linf, 1e-8);
}

TEST(CharacteristicsFactory, UserDerivativeIsUsedWhenConsistent) {
    auto sim = build(sine_case, {"velocity.dv=\"cos(x)\"", "time.integrator=\"rk2\""});
    EXPECT_EQ(as_char(*sim).settings().scheme, integrators::Scheme::rk2_midpoint);
    EXPECT_THROW(build(sine_case, {"velocity.dv=\"-cos(x)\""}), InputError);
}

TEST(CharacteristicsFactory, StepsGiveTheStep) {
    std::string text = sine_case;
    text.replace(text.find("dt = 0.01"), 9, "steps = 8");
    auto sim = build(text);
    EXPECT_DOUBLE_EQ(as_char(*sim).settings().dt, 1.0 / 8);
    EXPECT_THROW(build(sine_case, {"time.steps=8"}), InputError);
}

TEST(CharacteristicsFactory, RejectsBadInput) {
    EXPECT_THROW(build(sine_case, {"particles.count=1"}), InputError);
    EXPECT_THROW(build(sine_case, {"particles.count=0"}), InputError);
    EXPECT_THROW(build(sine_case, {"particles.count=-5"}), InputError);
    EXPECT_THROW(build(sine_case, {"domain.xmax=0"}), InputError);
    EXPECT_THROW(build(sine_case, {"time.dt=0"}), InputError);
    EXPECT_THROW(build(sine_case, {"time.integrator=\"rk3\""}), InputError);
    EXPECT_THROW(build(sine_case, {"velocity.v=\"sin(x\""}), InputError);
    EXPECT_THROW(build(sine_case, {"velocity.v=\"sin(y)\""}), InputError);
    // Not periodic on [0, 2 pi): characteristics would jump at the seam.
    EXPECT_THROW(build(sine_case, {"velocity.v=\"x\""}), InputError);
    EXPECT_THROW(build(sine_case, {"initial.rho=\"log(x - 3)\""}), InputError);
}

TEST(CharacteristicsFactory, ResolvedCaseRecordsDefaults) {
    io::Config cfg = io::Config::from_string(sine_case, "test.toml");
    auto sim = make_characteristics(cfg);
    cfg.real("time.end");
    cfg.check_all_used();
    const std::string resolved = cfg.resolved_toml();
    EXPECT_NE(resolved.find("integrator"), std::string::npos);
    EXPECT_NE(resolved.find("rk4"), std::string::npos);
}

// Every shipped continuity case builds, and every key in it is read (the driver's own keys read
// here as the driver does).
TEST(CharacteristicsFactory, ShippedCasesBuild) {
    const std::filesystem::path dir = std::filesystem::path(PARTICULA_SOURCE_DIR) / "cases";
    int found = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir)) {
        const std::string stem = entry.path().stem().string();
        if (stem.rfind("continuity_", 0) != 0) continue;
        ++found;
        io::Config cfg = io::Config::from_file(entry.path());
        EXPECT_EQ(cfg.string("method"), "characteristics") << stem;
        EXPECT_FALSE(cfg.string("description").empty()) << stem;
        const Real t_end = cfg.real("time.end");
        cfg.reals("output.times");
        auto sim = make_characteristics(cfg);
        EXPECT_NO_THROW(cfg.check_all_used()) << stem;
        sim->step(t_end);
        EXPECT_GT(sim->time(), 0.0);
    }
    EXPECT_GE(found, 2);
}

} // namespace
