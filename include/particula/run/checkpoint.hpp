#pragma once
// Checkpoints of a run: the driver's state and the method's (Simulation::save_state), with the
// resolved case, the program version and git revision, in one file checkpoint_NNNNNN.state
// of the run directory, written atomically and closed by its length and a checksum.  The last
// two are kept: the older is removed only once the newer is complete.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/core/table.hpp"
#include "particula/io/state.hpp"

namespace particula::run {

/// When a run writes checkpoints besides at a signal, a failure and its end
/// (`output.checkpoint_every`: "none", a simulated time "0.5", "100 steps", "30 min").
struct CheckpointEvery {
    enum class Kind { none, time, steps, wall };
    Kind kind = Kind::none;
    Real time = 0;           ///< simulated time between checkpoints
    std::int64_t steps = 0;  ///< steps between checkpoints
    double wall_seconds = 0; ///< wall-clock seconds between checkpoints
};

/// Parses `output.checkpoint_every`; InputError (without the key) for text it cannot read.
CheckpointEvery parse_checkpoint_every(const std::string &text);

/// The driver's part of a checkpoint: where the run stands apart from the method (the
/// progress clock excluded).
struct DriverState {
    std::size_t steps = 0;
    std::size_t next_output = 0; ///< index of the next output
    std::size_t next_target = 0; ///< the output time (index) the run is stepping towards
    Real last_dt = 0;
    double wall_seconds = 0;    ///< wall time of the run so far, over all its processes
    std::uint64_t sequence = 0; ///< number of this checkpoint (1, 2, ...)
    bool finished = false;      ///< taken at the end: every output time was reached
    Table diagnostics;          ///< the rows of diagnostics.csv so far
    std::vector<std::pair<std::size_t, Real>> snapshots; ///< outputs written: index, time
};

/// What a checkpoint records of the run that wrote it.
struct CheckpointInfo {
    std::string case_name;
    std::string method;
    std::string resolved_case; ///< case.toml of the run
    std::string version;
    std::string git_revision;
};

/// The file name of checkpoint number `sequence`: "checkpoint_000003.state".
std::string checkpoint_name(std::uint64_t sequence);

/// The checkpoints of a run directory, newest (highest number) first.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path &dir);

/// Writes checkpoint number `driver.sequence` into `dir` atomically, then removes every older
/// one but the previous.  False (nothing written) where the method writes no checkpoints.
/// Throws IoError.  In a run across processes (mpirun) the method's part holds every rank's
/// state, gathered on rank 0 in rank order (`distributed.ranks`, then one record per rank;
/// collective with send_checkpoint_state on the other ranks): it continues on as many ranks.
bool write_checkpoint(const std::filesystem::path &dir, const CheckpointInfo &info,
                      const DriverState &driver, const Simulation &sim);

/// On the ranks other than 0 of a distributed run: their part of checkpoint number N, sent to
/// rank 0 while it writes it (collective with write_checkpoint).  False where the method
/// writes no checkpoints.
bool send_checkpoint_state(const Simulation &sim);

/// A checkpoint read and checked: its facts, the driver's state, and a reader positioned at
/// the method's state (for Simulation::load_state).
struct LoadedCheckpoint {
    std::filesystem::path file;
    CheckpointInfo info;
    DriverState driver;
    std::shared_ptr<const std::string> bytes;
    std::unique_ptr<io::StateReader> method_state;
    int ranks = 0; ///< the ranks that wrote it (0: a run without mpirun)
};

/// The state of this process's method in `c`: `c.method_state` itself, or in a distributed
/// run this rank's part (kept in `part`).  InputError, naming the command that continues it,
/// for a checkpoint of another number of ranks or of a run with or without mpirun when this
/// is the other.
io::StateReader &method_state_of(LoadedCheckpoint &c, std::string &part,
                                 std::unique_ptr<io::StateReader> &reader);

/// Reads `file`; InputError naming the file if it is truncated, damaged (checksum) or not a
/// checkpoint.
LoadedCheckpoint read_checkpoint(const std::filesystem::path &file);

} // namespace particula::run
