#pragma once
// The driver: case file -> validated configuration -> simulation -> stepping loop -> outputs.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"
#include "particula/io/snapshot_writer.hpp"
#include "particula/io/units.hpp"
#include "particula/run/checkpoint.hpp"

namespace particula::run {

/// A case read and validated, its simulation built; nothing written yet.  Built with named
/// fields: `PreparedRun{.config = ..., .sim = ..., .t_end = 1, ...}`.
struct PreparedRun {
    io::Config config;
    std::unique_ptr<Simulation> sim{};
    std::string method{};
    std::string description{};
    Real t_end = 0;
    std::vector<Real> output_times{}; ///< increasing, the last one is t_end
    bool output_initial = true;
    std::int64_t diagnostics_every = 0; ///< 0: a diagnostics row at output times only
    io::UnitSystem units{};             ///< [units]: recorded in the snapshots
    CheckpointEvery checkpoint_every{}; ///< output.checkpoint_every
    /// The formats of the run directory (see io/snapshot_writer.hpp), chosen by prepare().
    std::vector<io::WriterFactory> writers{};
};

/// Read the driver's keys (method, description, time.end, output.*), build the method and reject
/// unknown keys.  Throws InputError.
PreparedRun prepare(io::Config config);

struct RunOptions {
    std::filesystem::path output_dir; ///< empty: write nothing
    bool progress = true;
    int threads = 0;                         ///< recorded in run.json (0: OpenMP's default)
    const std::atomic<bool> *stop = nullptr; ///< set by a signal handler: stop cleanly
    /// Called with every output snapshot (index, snapshot with its step set), whether or not a
    /// run directory is written: a program that keeps the snapshots in memory.
    std::function<void(std::size_t, const Snapshot &)> on_snapshot{};
    /// A rank of a distributed run other than rank 0: it writes nothing, but takes every
    /// snapshot and total that rank 0 takes (the simulation gathers them collectively).
    bool follower = false;
    /// Continue a run from a checkpoint: its driver state (the method's is loaded already,
    /// see resume.hpp).  The run directory's outputs are kept.
    const DriverState *resume = nullptr;
};

struct OutputRecord {
    std::size_t index = 0;
    Real time = 0;
    std::size_t step = 0;
    std::vector<Total> totals;
    std::vector<FieldError> errors;
};

struct RunSummary {
    std::size_t steps = 0;
    double wall_seconds = 0;
    std::size_t particles = 0;
    bool interrupted = false;
    std::vector<OutputRecord> outputs;
};

/// Run to the end; writes the run directory if options.output_dir is set, with checkpoints
/// (checkpoint.hpp) every run.checkpoint_every, at a stop request and at the end.  A RunError
/// from the method is rethrown after the last finite state (as the next snapshot and a
/// checkpoint) and run.json (status "failed") have been written.
RunSummary execute(PreparedRun &run, const RunOptions &options);

/// Make sure `dir` can be created and written before anything runs (InputError otherwise).
void check_output_dir(const std::filesystem::path &dir);

} // namespace particula::run
