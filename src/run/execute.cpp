// The stepping loop of a run: outputs at the output times, diagnostics, checkpoints, a clean
// stop on request, and on a failure the last finite state.  See runner.hpp and checkpoint.hpp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <omp.h>

#include "particula/io/state.hpp"
#include "particula/parallel/mpi.hpp"
#include "particula/run/build_info.hpp"
#include "particula/run/checkpoint.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/run_directory.hpp"
#include "particula/run/runner.hpp"

namespace particula::run {

namespace {

void check_totals(const std::vector<Total> &totals, Real t, std::size_t step) {
    for (const auto &[name, value] : totals)
        if (!std::isfinite(value))
            throw RunError(
                fmt::format("total {} is {} at step {}, t = {:.17g}", name, value, step, t));
}

/// Keeps a copy of the state in memory at the start of every output interval and every few
/// seconds (at least 50 times the copy's own time, so that copying costs at most 2 %), so that
/// a failure can go back to the last finite state: the copy is loaded and stepped again to the
/// step before the one that failed (the steps are deterministic).
struct GoodState {
    std::string method_state;
    std::string spare; ///< the buffer the next copy is written into (its memory reused)
    DriverState driver;
    double wall = -1;
    double interval = 5; ///< seconds between copies
};

class Driver {
public:
    Driver(PreparedRun &run, const RunOptions &options);
    RunSummary run();

private:
    double wall() const {
        return m_wall_before +
               std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }
    DriverState state() const;
    void restore(const DriverState &d);
    void output();
    void step_to(Real target);
    void after_step(Real target);
    /// The stop request (any rank) and, in a distributed run, rank 0's decisions that follow
    /// its clock (a checkpoint or a copy of the state due), agreed by every rank before a
    /// step: one collective.
    unsigned agree_before_step() const;
    bool writes_state() const { return m_dir || m_opt.follower; }
    void checkpoint();
    void keep_good_state();
    void fail(const Error &e);
    void close_directory(const std::string &status, const std::string &error);

    static constexpr std::size_t no_limit = std::numeric_limits<std::size_t>::max();
    static constexpr unsigned stop_bit = 1, checkpoint_bit = 2, copy_bit = 4;

    PreparedRun &m_run;
    const RunOptions &m_opt;
    Simulation &m_sim;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
    double m_wall_before = 0;
    int m_threads = 0;
    std::optional<RunDirectory> m_dir;
    RunSummary m_summary;
    std::size_t m_index = 0;  ///< the next output
    std::size_t m_target = 0; ///< the output time stepped towards
    Real m_last_dt = 0;
    std::uint64_t m_sequence = 0;
    double m_last_checkpoint = 0;
    Real m_next_checkpoint_time = std::numeric_limits<Real>::infinity();
    std::size_t m_stop_at_step = no_limit; ///< replaying to the last finite state
    bool m_in_step = false;                ///< inside the method's step (a throw leaves it)
    unsigned m_agreed = 0;                 ///< agree_before_step of the step taken last
    GoodState m_good;
    Progress m_progress;
};

Driver::Driver(PreparedRun &run, const RunOptions &options)
    : m_run(run), m_opt(options), m_sim(*run.sim),
      m_threads(options.threads > 0 ? options.threads : omp_get_max_threads()),
      m_progress(run.config.name(), run.sim->time(), run.t_end, options.progress) {
    std::exception_ptr unopened;
    try {
        if (!options.output_dir.empty())
            m_dir.emplace(options.output_dir, run.config.name(), run.method,
                          run.config.resolved_toml(), m_threads, run.writers, run.units,
                          options.resume);
    } catch (const Error &) {
        unopened = std::current_exception();
    }
    // In a distributed run only rank 0 opens the directory: every rank learns if it failed.
    if (parallel::any(unopened != nullptr)) {
        if (unopened) std::rethrow_exception(unopened);
        throw InputError("rank 0 could not open the run directory");
    }
    if (options.resume) restore(*options.resume);
    m_last_checkpoint = wall();
    const CheckpointEvery &every = m_run.checkpoint_every;
    if (every.kind == CheckpointEvery::Kind::time)
        m_next_checkpoint_time = (std::floor(m_sim.time() / every.time) + 1) * every.time;
}

DriverState Driver::state() const {
    DriverState d{m_summary.steps,
                  m_index,
                  m_target,
                  m_last_dt,
                  wall(),
                  m_sequence,
                  m_target >= m_run.output_times.size(),
                  {},
                  {}};
    if (m_dir) {
        d.diagnostics = m_dir->diagnostics();
        d.snapshots = m_dir->snapshots();
    }
    return d;
}

void Driver::restore(const DriverState &d) {
    m_summary.steps = d.steps;
    m_index = d.next_output;
    m_target = d.next_target;
    m_last_dt = d.last_dt;
    m_sequence = d.sequence;
    m_wall_before =
        d.wall_seconds -
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

void Driver::output() {
    OutputRecord rec{m_index, m_sim.time(), m_summary.steps, m_sim.totals(), m_sim.errors()};
    check_totals(rec.totals, m_sim.time(), m_summary.steps);
    // The other ranks of a distributed run take every snapshot too (it is gathered).
    if (m_opt.on_snapshot || m_dir || m_opt.follower) {
        Snapshot s = m_sim.snapshot();
        s.step = m_summary.steps;
        if (m_opt.on_snapshot) m_opt.on_snapshot(m_index, s);
        if (m_dir) m_dir->write_snapshot(m_index, std::move(s), m_summary.steps);
    }
    if (m_dir) {
        m_dir->add_diagnostics(m_sim.time(), m_summary.steps, m_last_dt, m_sim.particle_count(),
                               rec.totals, wall());
        m_dir->flush_diagnostics();
    }
    m_summary.outputs.push_back(std::move(rec));
    ++m_index;
}

void Driver::step_to(Real target) {
    while (m_sim.time() < target) {
        if (m_summary.steps >= m_stop_at_step) return;
        // Every rank of a distributed run stops at the same step.
        m_agreed = agree_before_step();
        if ((m_agreed & stop_bit) != 0) {
            m_summary.interrupted = true;
            return;
        }
        const Real before = m_sim.time();
        m_in_step = true;
        m_last_dt = m_sim.step(target);
        m_in_step = false;
        ++m_summary.steps;
        if (!(m_sim.time() > before))
            throw RunError(fmt::format("the method made no progress at step {}, t = {:.17g}",
                                       m_summary.steps, before));
        after_step(target);
    }
}

unsigned Driver::agree_before_step() const {
    unsigned bits = m_opt.stop && m_opt.stop->load() ? stop_bit : 0;
    if (!parallel::active()) return bits;
    if (m_dir) {
        const bool wall_kind = m_run.checkpoint_every.kind == CheckpointEvery::Kind::wall;
        if (wall_kind && wall() - m_last_checkpoint >= m_run.checkpoint_every.wall_seconds)
            bits |= checkpoint_bit;
        if (wall() - m_good.wall > m_good.interval) bits |= copy_bit;
    }
    return parallel::any_bits(bits);
}

void Driver::after_step(Real target) {
    const std::size_t steps = m_summary.steps;
    if ((m_dir || m_opt.follower) && m_run.diagnostics_every > 0 &&
        steps % std::size_t(m_run.diagnostics_every) == 0 && m_sim.time() < target) {
        auto totals = m_sim.totals(); // summed over the ranks of a distributed run
        check_totals(totals, m_sim.time(), steps);
        if (m_dir)
            m_dir->add_diagnostics(m_sim.time(), steps, m_last_dt, m_sim.particle_count(), totals,
                                   wall());
    }
    if (m_stop_at_step != no_limit) return; // replaying: no checkpoints, no progress
    m_progress.update(m_sim.time(), steps);
    const CheckpointEvery &every = m_run.checkpoint_every;
    bool due = false;
    switch (every.kind) {
    case CheckpointEvery::Kind::none:
        break;
    case CheckpointEvery::Kind::time:
        due = m_sim.time() >= m_next_checkpoint_time;
        if (due) m_next_checkpoint_time = (std::floor(m_sim.time() / every.time) + 1) * every.time;
        break;
    case CheckpointEvery::Kind::steps:
        due = steps % std::uint64_t(every.steps) == 0;
        break;
    case CheckpointEvery::Kind::wall:
        due = parallel::active() ? (m_agreed & checkpoint_bit) != 0
                                 : wall() - m_last_checkpoint >= every.wall_seconds;
        break;
    }
    const bool copy_due = parallel::active() ? (m_agreed & copy_bit) != 0
                                             : m_dir && wall() - m_good.wall > m_good.interval;
    if (due)
        checkpoint();
    else if (copy_due)
        keep_good_state();
}

void Driver::checkpoint() {
    if (!writes_state()) return;
    ++m_sequence;
    // The other ranks of a distributed run send their parts to rank 0, which writes the file.
    if (!m_dir) {
        if (!send_checkpoint_state(m_sim)) --m_sequence;
        keep_good_state();
        return;
    }
    const CheckpointInfo info{m_dir->info().run_name, m_run.method, m_dir->info().resolved_case,
                              version(), git_revision()};
    if (!write_checkpoint(m_dir->path(), info, state(), m_sim)) --m_sequence;
    m_last_checkpoint = wall();
    keep_good_state();
}

void Driver::keep_good_state() {
    if (!writes_state()) return;
    const double start = wall();
    io::StateWriter w(std::move(m_good.spare));
    if (!m_sim.save_state(w)) return;
    m_good.spare = std::exchange(m_good.method_state, w.take());
    m_good.driver = state();
    m_good.wall = wall();
    m_good.interval = std::max(5.0, 50 * (m_good.wall - start));
}

/// Back to the last finite state (if the method keeps states), written as the next snapshot
/// and a checkpoint; then run.json.
void Driver::fail(const Error &e) {
    // A step that threw left the state of the steps before it half changed; a bad total after
    // a step condemns the state of that step.  (Any other error, such as a full disk, leaves
    // the state as it is.)  A failed step fails on every rank of a distributed run together,
    // and its last state is gathered from all of them; any other error there is rank 0's alone.
    const bool bad_state = dynamic_cast<const RunError *>(&e) != nullptr;
    // Any other error of a distributed run is rank 0's alone: no collective step from here.
    const bool together = bad_state || !parallel::active();
    if (!writes_state() || (m_opt.follower && !together)) return;
    try {
        const std::size_t steps = m_summary.steps;
        const std::size_t last_finite = m_in_step || steps == 0 ? steps : steps - 1;
        if (!bad_state) {
            if (together) checkpoint();
        } else if (!m_good.method_state.empty() && last_finite >= m_good.driver.steps) {
            // Every rank of a distributed run goes back to its copy and steps again.
            io::StateReader r(m_good.method_state, "the last finite state");
            m_sim.load_state(r);
            const std::size_t index = m_index;
            restore(m_good.driver);
            if (m_dir) m_dir->restore(m_good.driver);
            m_index = index;
            m_stop_at_step = last_finite;
            step_to(m_run.output_times[m_target]);
            checkpoint();
        }
        if (together) {
            Snapshot s = m_sim.snapshot(); // gathered from every rank of a distributed run
            if (m_dir) m_dir->write_snapshot(m_index, std::move(s), m_summary.steps);
        }
        if (!m_dir) return;
        m_dir->finish_snapshots();
        m_dir->flush_diagnostics();
    } catch (const Error &written) {
        // The state itself may be unwritable; run.json still says what happened.
        fmt::print(stderr, "particula: the last state could not be written: {}\n", written.what());
    }
    try {
        close_directory("failed", e.what());
    } catch (const Error &) {
        // A full disk: the error to report is the first one.
    }
}

void Driver::close_directory(const std::string &status, const std::string &error) {
    if (!m_dir) return;
    if (status != "failed") m_dir->finish_snapshots();
    m_dir->flush_diagnostics();
    m_dir->write_run_json(
        {status, error, m_summary.steps, m_sim.particle_count(), wall(), m_sim.time()});
}

RunSummary Driver::run() {
    if (m_dir)
        m_dir->write_run_json(
            {"running", "", m_summary.steps, m_sim.particle_count(), wall(), m_sim.time()});
    const auto &times = m_run.output_times;
    try {
        if (!m_opt.resume) {
            if (m_run.output_initial)
                output();
            else
                ++m_index;
        }
        for (; m_target < times.size(); ++m_target) {
            keep_good_state(); // between outputs: a failure goes back no further than this
            step_to(times[m_target]);
            if (m_summary.interrupted) break;
            output();
        }
        checkpoint();                        // at the end, or the state reached before a stop
        if (m_summary.interrupted) output(); // the state reached, so that nothing is lost
    } catch (const Error &e) {
        fail(e);
        m_progress.finish(m_sim.time(), m_summary.steps);
        throw;
    }
    m_progress.finish(m_sim.time(), m_summary.steps);
    m_summary.wall_seconds = wall();
    m_summary.particles = m_sim.particle_count();
    close_directory(m_summary.interrupted ? "interrupted" : "completed", "");
    return m_summary;
}

} // namespace

RunSummary execute(PreparedRun &run, const RunOptions &options) {
    return Driver(run, options).run();
}

} // namespace particula::run
