// The per-step physical checks: a finite state that is not physical (a particle beyond the
// walls of its domain) stops the run at the first step that shows it, with a message naming
// the particle, its position and the rule.  The fault is injected into a saved state (one
// coordinate of one particle set far outside the walls, as a step too large for the pressure
// of a wall would leave it), which is loaded into a simulation built from the same case.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include "particula/core/error.hpp"
#include "particula/core/particle_check.hpp"
#include "particula/io/config.hpp"
#include "particula/io/state.hpp"
#include "particula/run/build_info.hpp"
#include "particula/run/runner.hpp"

using namespace particula;

namespace {

run::PreparedRun make(const std::string &file, const std::vector<std::string> &set) {
    return run::prepare(io::Config::from_file(run::cases_dir() / (file + ".toml"), set));
}

/// The saved state with the double at element `index`, component `component` of the record
/// `name` replaced by `value` (io/state.hpp: name length, name, element size, count, bytes).
std::string patched(std::string bytes, const std::string &name, std::size_t index,
                    std::size_t component, double value) {
    std::size_t pos = 0;
    while (pos < bytes.size()) {
        std::uint32_t len = 0, size = 0;
        std::uint64_t count = 0;
        std::memcpy(&len, bytes.data() + pos, 4);
        std::memcpy(&size, bytes.data() + pos + 4 + len, 4);
        std::memcpy(&count, bytes.data() + pos + 8 + len, 8);
        if (bytes.compare(pos + 4, len, name) == 0) {
            EXPECT_LT(index, count);
            EXPECT_LE((component + 1) * sizeof(double), size);
            std::memcpy(bytes.data() + pos + 16 + len + index * size + component * sizeof(double),
                        &value, sizeof(double));
            return bytes;
        }
        pos += 16 + len + std::size_t(size) * count;
    }
    ADD_FAILURE() << "no record " << name;
    return bytes;
}

/// Runs the case with particle 3 moved to `x` in the saved state after its first step; returns
/// the RunError's text (empty if five more steps went on).
std::string fault_of(const std::string &file, const std::vector<std::string> &set,
                     const std::string &record, std::size_t component, double x) {
    omp_set_num_threads(1);
    run::PreparedRun a = make(file, set);
    a.sim->step(a.t_end);
    io::StateWriter w;
    EXPECT_TRUE(a.sim->save_state(w));
    const std::string bytes = patched(w.bytes(), record, 3, component, x);
    run::PreparedRun b = make(file, set);
    io::StateReader r(bytes, "patched state");
    b.sim->load_state(r);
    try {
        for (int k = 0; k < 5 && b.sim->time() < b.t_end; ++k) b.sim->step(b.t_end);
    } catch (const RunError &e) {
        return e.what();
    }
    return "";
}

TEST(PhysicalChecks, AParticleThrownBeyondTheWallsOfAShallowWaterRunStopsIt) {
    // The dry dam break between walls at -1 and 2 (moving least squares) with a step 50 times
    // the stable one: the first step throws particles through the walls (one lands at x = -2.9
    // after its reflection).
    omp_set_num_threads(1);
    run::PreparedRun r = make("dam_break_dry", {"shallow_water.scheme=\"mls\"", "time.dt=0.05"});
    try {
        r.sim->step(r.t_end);
        FAIL() << "the step went on";
    } catch (const RunError &e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("shallow water: particle "), std::string::npos) << m;
        EXPECT_NE(m.find(": x is outside the walls [-1, 2], at step 1, t = 0.05"),
                  std::string::npos)
            << m;
    }
}

TEST(PhysicalChecks, AParticleBeyondTheWallsOf2DShallowWaterStopsIt) {
    const std::string e = fault_of("dam_break_radial", {"particles.count=12"}, "sw2.x", 1, -4e5);
    EXPECT_NE(e.find("2D shallow water: particle 4 at x = "), std::string::npos) << e;
    EXPECT_NE(e.find(", y = "), std::string::npos) << e;
    EXPECT_NE(e.find(": y is outside the walls [-1, 1], at step 2,"), std::string::npos) << e;
}

TEST(PhysicalChecks, AnSphParticleBeyondItsWallsStopsTheRun) {
    // Sod's tube has walls at both ends; column 0 of the SPH particles is x.
    const std::string e = fault_of("sod", {"particles.count=60"}, "sph.column.0", 0, 1.5e6);
    EXPECT_NE(e.find("sph: particle "), std::string::npos) << e;
    EXPECT_NE(e.find(": x is outside the walls [-0.5, 0.5], at step 2,"), std::string::npos) << e;
}

TEST(PhysicalChecks, TheFirstFaultyParticleIsNamedWithItsValueAndRule) {
    const auto fault = [](std::size_t i) -> std::optional<ParticleFault> {
        if (i < 2) return std::nullopt;
        return ParticleFault{100 + i, {Real(i), -2.5}, "depth", -0.25, "must be >= 0"};
    };
    try {
        check_particles("method", 5, 7, 0.5, fault);
        FAIL() << "no error";
    } catch (const RunError &e) {
        EXPECT_STREQ(e.what(), "method: particle 102 at x = 2, y = -2.5: depth = -0.25, must be "
                               ">= 0, at step 7, t = 0.5");
    }
    EXPECT_NO_THROW(check_particles("method", 2, 7, 0.5, fault));
    EXPECT_TRUE(between_walls(2, -1, 2));
    EXPECT_FALSE(between_walls(2.0000001, -1, 2));
    EXPECT_FALSE(between_walls(-1.5e6, -1, 2));
}

} // namespace
