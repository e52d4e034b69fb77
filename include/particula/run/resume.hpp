#pragma once
// Continuing a run from its newest valid checkpoint (`particula resume RUN_DIR`).
#include <filesystem>
#include <string>
#include <vector>

#include "particula/run/checkpoint.hpp"
#include "particula/run/runner.hpp"

namespace particula::run {

/// A run rebuilt from a checkpoint: its case prepared again, the method's state loaded, and
/// the driver's state for RunOptions::resume.
struct ResumedRun {
    PreparedRun prepared;
    DriverState driver;
    std::filesystem::path checkpoint; ///< the file it continues from
    std::vector<std::string> notes;   ///< damaged checkpoints passed over, version changes
    bool complete = false;            ///< nothing left to run (the end was reached)
};

/// Reads the newest checkpoint of `dir` that is complete and whose checksum matches (an older
/// one when the newest is damaged, with a note saying so), builds its case again with
/// `overrides` (only `time.end=...`, not before the checkpoint's time: anything else is
/// refused) and loads the state.  InputError when there is no usable checkpoint.
ResumedRun prepare_resume(const std::filesystem::path &dir,
                          const std::vector<std::string> &overrides);

} // namespace particula::run
