#include "particula/run/runner.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "particula/io/csv.hpp"
#include "particula/io/hdf5_snapshot.hpp"
#include "particula/run/convergence.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/run_directory.hpp"

using namespace particula;
namespace fs = std::filesystem;

namespace {

/// Particles x_j(t) = x_j(0) e^{-t}, advanced by explicit Euler with a fixed step, so that the
/// error is first order in dt; `fail_at` makes a step throw RunError.
class Decay final : public Simulation {
public:
    Decay(std::size_t n, Real dt, Real fail_at = -1) : m_x(n), m_dt(dt), m_fail_at(fail_at) {
        for (std::size_t i = 0; i < n; ++i) m_x[i] = 1 + Real(i);
    }
    int dimension() const override { return 1; }
    Real time() const override { return m_t; }
    std::size_t particle_count() const override { return m_x.size(); }
    Real step(Real t_stop) override {
        if (m_fail_at >= 0 && m_t >= m_fail_at) throw RunError("particle 1: x is NaN");
        const Real dt = std::min(m_dt, t_stop - m_t);
        for (auto &x : m_x) x -= dt * x;
        m_t = (dt == t_stop - m_t) ? t_stop : m_t + dt;
        return dt;
    }
    Snapshot snapshot() const override {
        Snapshot s;
        s.time = m_t;
        s.box_size = {10, 0, 0};
        for (std::size_t i = 0; i < m_x.size(); ++i) {
            s.coordinates.push_back({m_x[i], 0, 0});
            s.ids.push_back(i + 1);
        }
        s.add(fields::masses, std::vector<Real>(m_x.size(), 1.0));
        Table exact({"x", "m"});
        exact.add_row({0, 1});
        s.curves.push_back({"exact", exact});
        return s;
    }
    std::vector<Total> totals() const override { return {{"mass", Real(m_x.size())}}; }
    std::vector<FieldError> errors() const override {
        Real linf = 0;
        for (std::size_t i = 0; i < m_x.size(); ++i)
            linf = std::max(linf, std::abs(m_x[i] - (1 + Real(i)) * std::exp(-m_t)));
        return {{"x", linf, linf, linf}};
    }

private:
    std::vector<Real> m_x;
    Real m_t = 0, m_dt, m_fail_at;
};

run::PreparedRun make_run(const std::string &toml, Real dt, Real fail_at = -1) {
    run::PreparedRun r{
        .config = io::Config::from_string(toml, "decay.toml"),
        .sim = std::make_unique<Decay>(4, dt, fail_at),
        .method = "decay",
        .t_end = 1.0,
        .output_times = {0.25, 0.5, 1.0},
        .diagnostics_every = 3,
        .writers = {io::make_hdf5_writer, io::make_curves_writer, io::make_csv_writer}};
    return r;
}

std::string read(const fs::path &p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path fresh_dir(const std::string &name) {
    const fs::path d = fs::temp_directory_path() / name;
    fs::remove_all(d);
    return d;
}

} // namespace

TEST(Runner, HitsEveryOutputTimeExactlyAndWritesTheRunDirectory) {
    auto run = make_run("x = 1\n", 0.03);
    const fs::path dir = fresh_dir("particula_runner_ok");
    run::RunOptions opt;
    opt.output_dir = dir;
    opt.progress = false;
    const auto summary = run::execute(run, opt);
    ASSERT_EQ(summary.outputs.size(), 4u); // t = 0 and the three output times
    EXPECT_EQ(summary.outputs[1].time, 0.25);
    EXPECT_EQ(summary.outputs[2].time, 0.5);
    EXPECT_EQ(summary.outputs[3].time, 1.0);
    for (const char *f : {"case.toml", "run.json", "diagnostics.csv", "snapshot_0000.h5",
                          "snapshot_0003.h5", "snapshot_0003.csv", "exact_0003.csv"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    for (const auto &e : fs::directory_iterator(dir)) { // .lock stays: the directory's lock
        if (e.path().filename() != ".lock") {
            EXPECT_NE(e.path().filename().string().front(), '.')
                << "temporary file left: " << e.path();
        }
    }
    EXPECT_NE(read(dir / "run.json").find("\"status\": \"completed\""), std::string::npos);
    EXPECT_EQ(io::read_snapshot_hdf5(dir / "snapshot_0002.h5").time, 0.5);
    const Table diag = io::read_table_csv(dir / "diagnostics.csv");
    EXPECT_EQ(diag.names.front(), "time");
    EXPECT_GE(diag.rows(), 4u + summary.steps / 3 - 4); // outputs plus every third step
    for (std::size_t i = 1; i < diag.rows(); ++i)
        EXPECT_GT(diag.column("time")[i], diag.column("time")[i - 1]);
    fs::remove_all(dir);
}

TEST(Runner, InterruptionKeepsTheStateReached) {
    auto run = make_run("x = 1\n", 0.01);
    const fs::path dir = fresh_dir("particula_runner_stop");
    std::atomic<bool> stop{true};
    run::RunOptions opt;
    opt.output_dir = dir;
    opt.progress = false;
    opt.stop = &stop;
    const auto summary = run::execute(run, opt);
    EXPECT_TRUE(summary.interrupted);
    EXPECT_NE(read(dir / "run.json").find("\"status\": \"interrupted\""), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "snapshot_0001.h5"));
    fs::remove_all(dir);
}

TEST(Runner, AFailingStepWritesALastSnapshotAndSaysWhy) {
    auto run = make_run("x = 1\n", 0.1, 0.3);
    const fs::path dir = fresh_dir("particula_runner_fail");
    run::RunOptions opt;
    opt.output_dir = dir;
    opt.progress = false;
    EXPECT_THROW(run::execute(run, opt), RunError);
    const std::string json = read(dir / "run.json");
    EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
    EXPECT_NE(json.find("x is NaN"), std::string::npos) << json;
    EXPECT_TRUE(fs::exists(dir / "snapshot_0002.h5")); // t = 0, 0.25, then the failed state
    fs::remove_all(dir);
}

TEST(Runner, UnwritableOutputDirectoryIsAnInputError) {
    EXPECT_THROW(run::check_output_dir("/proc/particula_cannot_write_here"), InputError);
}

TEST(Convergence, TableHasOrdersFromErrorRatios) {
    run::ConvergenceStudy study;
    for (int k = 0; k < 3; ++k) {
        run::ConvergenceLevel l;
        l.level = k;
        l.particles = 10 * std::ldexp(1.0, k);
        const Real e = std::ldexp(1.0, -4 * k); // fourth order
        l.errors = {{"rho", e, 2 * e, 3 * e}};
        study.levels.push_back(l);
    }
    EXPECT_NEAR(study.order(2, "rho", "Linf"), 4.0, 1e-12);
    EXPECT_TRUE(std::isnan(study.order(0, "rho", "L1")));
    const Table t = study.table();
    EXPECT_NEAR(t.column("rho_L2_order")[1], 4.0, 1e-12);
    EXPECT_EQ(t.column("count")[2], 40);
}

// The recipe "add an output writer" of docs/architecture.md, followed once: a writer of its own
// format (a text file per snapshot with the time and the particle count) and one entry in the
// run's writers; the driver hands it every snapshot and calls finish() once.
namespace {

class CountWriter final : public io::SnapshotWriter {
public:
    explicit CountWriter(fs::path dir) : m_dir(std::move(dir)) {}
    void write(std::size_t index, const Snapshot &s) override {
        std::ofstream(m_dir / (io::snapshot_stem(index) + ".count"))
            << s.time << ' ' << s.size() << '\n';
        ++m_written;
    }
    void finish() override { std::ofstream(m_dir / "count_finished") << m_written << '\n'; }

private:
    fs::path m_dir;
    std::size_t m_written = 0;
};

} // namespace

TEST(Runner, AWriterAddedToTheRunGetsEverySnapshot) {
    auto run = make_run("x = 1\n", 0.03);
    run.writers.push_back([](const fs::path &dir, const io::SnapshotInfo &) {
        return std::unique_ptr<io::SnapshotWriter>(std::make_unique<CountWriter>(dir));
    });
    const fs::path dir = fresh_dir("particula_runner_writer");
    run::RunOptions opt;
    opt.output_dir = dir;
    opt.progress = false;
    run::execute(run, opt);
    EXPECT_EQ(read(dir / "snapshot_0002.count"), "0.5 4\n");
    EXPECT_EQ(read(dir / "snapshot_0003.count"), "1 4\n");
    EXPECT_EQ(read(dir / "count_finished"), "4\n");
    EXPECT_TRUE(fs::exists(dir / "snapshot_0003.h5")); // the other writers still run
    fs::remove_all(dir);
}

TEST(RunDirectoryLock, ASecondLockOnTheSameDirectoryIsRefusedUntilTheFirstIsReleased) {
    const fs::path dir = fs::temp_directory_path() / "particula_runner_lock";
    fs::remove_all(dir);
    {
        const run::DirectoryLock first(dir);
        // flock locks belong to the open file description: a second open in this process
        // conflicts just as another process's would.
        EXPECT_THROW(run::DirectoryLock second(dir), InputError);
    }
    EXPECT_NO_THROW(run::DirectoryLock again(dir));
    fs::remove_all(dir);
}

TEST(Progress, DurationsBeyondIntDoNotOverflow) {
    EXPECT_EQ(run::format_duration(59.94), "59.9 s");
    EXPECT_EQ(run::format_duration(3 * 3600.0 + 120), "3 h 02 min");
    // 2^31 s and more: the hours still count up, never negative.
    EXPECT_EQ(run::format_duration(3e9), "833333 h 20 min");
    EXPECT_EQ(run::format_duration(1e300), "more than 30000 years");
    EXPECT_EQ(run::format_duration(std::nan("")), "more than 30000 years");
}
