// A simulation continued from a saved state takes the steps the saved one would have taken:
// for every method family, the state saved at several steps is loaded into a simulation built
// from the same case (on 1 and 2 threads) and run to the end, and its final state must equal
// the uninterrupted run's bit for bit (the saved bytes hold every value that carries from step
// to step, so equal bytes are equal futures).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "particula/io/config.hpp"
#include "particula/io/hdf5_snapshot.hpp"
#include "particula/io/state.hpp"
#include "particula/run/build_info.hpp"
#include "particula/run/checkpoint.hpp"
#include "particula/run/runner.hpp"

using namespace particula;

namespace {

struct RestartCase {
    std::string label;
    std::string file;
    std::vector<std::string> set;
};

std::ostream &operator<<(std::ostream &os, const RestartCase &c) { return os << c.label; }

/// The case with its overrides; a shorter time.end is also the one output time.
run::PreparedRun make(const RestartCase &c) {
    std::vector<std::string> set = c.set;
    for (const std::string &s : c.set)
        if (s.rfind("time.end=", 0) == 0) set.push_back("output.times=[" + s.substr(9) + "]");
    return run::prepare(io::Config::from_file(run::cases_dir() / (c.file + ".toml"), set));
}

std::string state_of(const Simulation &sim) {
    io::StateWriter w;
    EXPECT_TRUE(sim.save_state(w));
    return w.bytes();
}

/// The name of the first record (io/state.hpp: name length, name, element size, count,
/// bytes) where two saved states differ, for the failure message.
std::string first_difference(const std::string &a, const std::string &b) {
    std::size_t pos = 0;
    while (pos < a.size() && pos < b.size()) {
        std::uint32_t len = 0, size = 0;
        std::uint64_t count = 0;
        std::memcpy(&len, a.data() + pos, 4);
        const std::string name = a.substr(pos + 4, len);
        std::memcpy(&size, a.data() + pos + 4 + len, 4);
        std::memcpy(&count, a.data() + pos + 8 + len, 8);
        const std::size_t end = pos + 16 + len + size * count;
        if (a.compare(pos, end - pos, b, pos, end - pos) != 0) return name;
        pos = end;
    }
    return a.size() == b.size() ? "none" : "the length";
}

/// The particle columns of a snapshot as bytes (coordinates, velocities, ids, every field).
std::string snapshot_bytes(const Snapshot &s) {
    std::string out;
    auto add = [&](const void *p, std::size_t n) { out.append(static_cast<const char *>(p), n); };
    add(s.coordinates.data(), s.coordinates.size() * sizeof(s.coordinates[0]));
    add(s.velocities.data(), s.velocities.size() * sizeof(s.velocities[0]));
    add(s.ids.data(), s.ids.size() * sizeof(s.ids[0]));
    for (const auto &f : s.fields) add(f.values.data(), f.values.size() * sizeof(Real));
    return out;
}

class Restart : public ::testing::TestWithParam<RestartCase> {};

TEST_P(Restart, ContinuesBitForBitFromAnySavedStep) {
    const RestartCase &c = GetParam();
    omp_set_num_threads(1);
    run::PreparedRun a = make(c);
    std::vector<std::string> states{state_of(*a.sim)};
    while (a.sim->time() < a.t_end) {
        a.sim->step(a.t_end);
        states.push_back(state_of(*a.sim));
        ASSERT_LT(states.size(), 3000u) << "keep the case small";
    }
    const std::size_t n = states.size() - 1;
    ASSERT_GE(n, 6u) << "too few steps to interrupt";
    const std::string end_snapshot = snapshot_bytes(a.sim->snapshot());
    for (const std::size_t k : {std::size_t(0), std::size_t(1), n / 3, 2 * n / 3 + 1})
        for (const int threads : {1, 2}) {
            SCOPED_TRACE(testing::Message()
                         << "saved at step " << k << " of " << n << ", " << threads << " threads");
            omp_set_num_threads(threads);
            run::PreparedRun b = make(c);
            io::StateReader r(states[k], "saved state");
            b.sim->load_state(r);
            EXPECT_TRUE(r.at_end());
            EXPECT_TRUE(state_of(*b.sim) == states[k]) << "the loaded state saves differently";
            std::size_t steps = k;
            while (b.sim->time() < b.t_end && steps < n + 5) {
                b.sim->step(b.t_end);
                ++steps;
            }
            EXPECT_EQ(steps, n);
            const std::string final_state = state_of(*b.sim);
            EXPECT_TRUE(final_state == states.back())
                << "the final states differ first in "
                << first_difference(final_state, states.back());
            EXPECT_TRUE(snapshot_bytes(b.sim->snapshot()) == end_snapshot);
        }
    omp_set_num_threads(1);
}

TEST(Restart, AStateOfAnotherCaseIsRefused) {
    omp_set_num_threads(1);
    run::PreparedRun a = make({"", "continuity_sine", {"particles.count=40"}});
    run::PreparedRun b = make({"", "continuity_sine", {"particles.count=50"}});
    const std::string s = state_of(*a.sim);
    io::StateReader r(s, "saved state");
    EXPECT_THROW(b.sim->load_state(r), InputError);
    run::PreparedRun fv = make({"", "buckley_leverett_fv", {}});
    io::StateReader r2(s, "saved state");
    EXPECT_THROW(fv.sim->load_state(r2), InputError);
}

const std::vector<RestartCase> cases = {
    {"characteristics", "continuity_sine", {"particles.count=40", "time.dt=0.02", "time.end=0.3"}},
    {"conservation_law_merge", "burgers_sine", {"particles.count=40"}},
    {"conservation_law_envelope",
     "burgers_sine",
     {"particles.count=40", "conservation_law.shocks=\"envelope\""}},
    {"conservation_law_shock_particles",
     "burgers_sine",
     {"particles.count=40", "conservation_law.shocks=\"shock_particles\""}},
    {"conservation_law_inflection", "buckley_leverett", {"particles.count=40"}},
    {"conservation_law_source", "burgers_obstacle", {"particles.count=30", "time.end=1"}},
    {"finite_volume", "buckley_leverett_fv", {"particles.count=50"}},
    {"shallow_water_conservative", "dam_break_dry", {"particles.count=60"}},
    {"shallow_water_mls",
     "dam_break_wet",
     {"particles.count=200", "shallow_water.scheme=\"mls\"", "time.end=5"}},
    {"shallow_water_2d", "dam_break_radial", {"particles.count=16", "time.end=0.05"}},
    {"sph_1d", "sod", {"particles.count=80", "time.end=0.05"}},
    {"sph_2d", "gresho_2d", {"particles.count=16", "time.end=0.05"}},
    {"sph_3d", "sedov_3d", {"particles.count=10", "time.end=0.008"}},
    // sedov_3d steps on individual time-step bins; a 2D blast with them too:
    {"sph_2d_individual",
     "sedov_2d",
     {"particles.count=24", "time.end=0.01", "sph.time_steps=\"individual\""}},
};

/// x doubles every step of 0.1; step `fail` makes it NaN (and throws, as the methods do).
class Doubling final : public Simulation {
public:
    explicit Doubling(std::size_t fail) : m_fail(fail) {}
    int dimension() const override { return 1; }
    Real time() const override { return m_t; }
    std::size_t particle_count() const override { return 1; }
    Real step(Real t_stop) override {
        const Real dt = std::min(Real(0.1), t_stop - m_t);
        m_t = dt == t_stop - m_t ? t_stop : m_t + dt;
        m_x = ++m_steps == m_fail ? std::numeric_limits<Real>::quiet_NaN() : 2 * m_x;
        if (std::isnan(m_x)) throw RunError("x is NaN");
        return dt;
    }
    Snapshot snapshot() const override {
        Snapshot s;
        s.time = m_t;
        s.box_size = {1, 0, 0};
        s.coordinates = {{m_x, 0, 0}};
        s.ids = {1};
        s.add(fields::masses, {1.0});
        return s;
    }
    std::vector<Total> totals() const override { return {{"x", m_x}}; }
    bool save_state(io::StateWriter &w) const override {
        w.value("x", m_x);
        w.value("t", m_t);
        w.value("steps", m_steps);
        return true;
    }
    void load_state(io::StateReader &r) override {
        m_x = r.value<Real>("x");
        m_t = r.value<Real>("t");
        m_steps = r.value<std::size_t>("steps");
    }

private:
    Real m_x = 1, m_t = 0;
    std::size_t m_steps = 0, m_fail;
};

TEST(FailedRun, WritesItsLastFiniteStateAsASnapshotAndACheckpoint) {
    namespace fs = std::filesystem;
    run::PreparedRun r{.config = io::Config::from_string("x = 1\n", "doubling.toml"),
                       .sim = std::make_unique<Doubling>(57),
                       .method = "doubling",
                       .t_end = 10,
                       .output_times = {2, 10},
                       .diagnostics_every = 5,
                       .writers = {io::make_hdf5_writer}};
    const fs::path dir = fs::temp_directory_path() / "particula_failed_run";
    fs::remove_all(dir);
    run::RunOptions opt;
    opt.output_dir = dir;
    opt.progress = false;
    EXPECT_THROW(run::execute(r, opt), RunError);
    // Outputs 0 (t = 0) and 1 (t = 2), then the state after step 56, the last finite one.
    const Snapshot last = io::read_snapshot_hdf5(dir / "snapshot_0002.h5");
    EXPECT_EQ(last.coordinates.at(0)[0], std::ldexp(1.0, 56));
    EXPECT_EQ(last.step, 56u);
    const auto files = run::list_checkpoints(dir);
    ASSERT_FALSE(files.empty());
    run::LoadedCheckpoint c = run::read_checkpoint(files.front());
    EXPECT_EQ(c.driver.steps, 56u);
    Doubling d(0);
    d.load_state(*c.method_state);
    EXPECT_EQ(d.snapshot().coordinates[0][0], std::ldexp(1.0, 56));
    std::ifstream json(dir / "run.json");
    std::stringstream text;
    text << json.rdbuf();
    EXPECT_NE(text.str().find("\"status\": \"failed\""), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("\"steps\": 56,"), std::string::npos) << text.str();
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(EveryMethodFamily, Restart, ::testing::ValuesIn(cases),
                         [](const auto &case_info) { return case_info.param.label; });

} // namespace
