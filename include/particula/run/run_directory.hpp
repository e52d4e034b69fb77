#pragma once
// The files of a run directory: case.toml, diagnostics.csv, run.json, and whatever its snapshot
// writers write (snapshot_NNNN.h5, .csv, .vtu and snapshots.pvd, <curve>_NNNN.csv: see
// io/snapshot_writer.hpp).  Every file is written atomically.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/core/table.hpp"
#include "particula/io/snapshot_writer.hpp"
#include "particula/run/checkpoint.hpp"

namespace particula::run {

struct RunStatus {
    std::string status; ///< running, completed, interrupted, failed
    std::string error;
    std::size_t steps = 0;
    std::size_t particles = 0;
    double wall_seconds = 0;
    Real time = 0;
};

/// An exclusive lock on a run directory (`flock` on its `.lock` file), held while the object
/// lives and released by the system when the process ends, however it ends.
class DirectoryLock {
public:
    /// InputError (exit 2) when another process holds the lock.
    explicit DirectoryLock(const std::filesystem::path &dir);
    DirectoryLock(const DirectoryLock &) = delete;
    DirectoryLock &operator=(const DirectoryLock &) = delete;
    ~DirectoryLock();

private:
    int m_fd = -1;
};

class RunDirectory {
public:
    /// Creates `dir`, locks it against a second run (InputError if another run holds it),
    /// removes a previous run's outputs there (and temporary files left by a killed run) and
    /// writes case.toml; `writers` make the snapshot writers of the run.  With `resume`, a run
    /// continued from a checkpoint: the outputs stay, and the diagnostics rows and the list of
    /// snapshots are the checkpoint's.
    RunDirectory(std::filesystem::path dir, std::string case_name, std::string method,
                 std::string resolved_case, int threads,
                 const std::vector<io::WriterFactory> &writers, io::UnitSystem units = {},
                 const DriverState *resume = nullptr);

    const std::filesystem::path &path() const { return m_dir; }

    /// Hand output number `index`, taken after `step` steps, to every writer.
    void write_snapshot(std::size_t index, Snapshot s, std::size_t step);
    /// After the last snapshot: lets every writer complete its files.
    void finish_snapshots();
    /// One row of diagnostics.csv, added to the file at once (appended whole).
    void add_diagnostics(Real time, std::size_t step, Real dt, std::size_t particles,
                         const std::vector<Total> &totals, double wall);
    /// Rewrites diagnostics.csv with every row (atomically).
    void flush_diagnostics();
    void write_run_json(const RunStatus &status);

    /// What a checkpoint keeps of the directory: the diagnostics rows and the outputs written.
    const Table &diagnostics() const { return m_diagnostics; }
    const std::vector<std::pair<std::size_t, Real>> &snapshots() const { return m_snapshots; }
    const io::SnapshotInfo &info() const { return m_info; }
    /// Back to the diagnostics rows and outputs of an earlier state of this run.
    void restore(const DriverState &state);

private:
    std::filesystem::path m_dir;
    DirectoryLock m_lock;
    io::SnapshotInfo m_info;
    int m_threads;
    std::vector<std::unique_ptr<io::SnapshotWriter>> m_writers;
    Table m_diagnostics;
    std::vector<std::pair<std::size_t, Real>> m_snapshots;
    std::string m_started;
    std::chrono::steady_clock::time_point m_clock = std::chrono::steady_clock::now();
    RunStatus m_status;                                   ///< as run.json last said
    std::chrono::steady_clock::time_point m_json_written; ///< when run.json was last written
    std::size_t m_rows_on_disk = 0;                       ///< diagnostics rows in the file
};

} // namespace particula::run
