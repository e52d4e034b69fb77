#pragma once
// The formats a run directory is written in.  Each format is one SnapshotWriter: the driver
// hands it every snapshot, in order, and calls finish() once at the end.  A writer is made by a
// WriterFactory from the run directory and the facts of the run; run::prepare chooses the
// factories of a run (HDF5 and the curves always, CSV and VTK as the case asks).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/snapshot.hpp"
#include "particula/io/units.hpp"

namespace particula::io {

/// What a snapshot file may record about the run that wrote it.
struct SnapshotInfo {
    std::string method;        ///< HydroScheme "Scheme"
    std::string run_name;      ///< Header "RunName"
    std::string resolved_case; ///< Parameters "case.toml": the configuration of the run
    std::string version;
    std::string git_revision;
    std::string compiler;
    UnitSystem units{}; ///< /Units and each dataset's conversion factor to cgs
};

class SnapshotWriter {
public:
    virtual ~SnapshotWriter() = default;
    /// Write output number `index` (files snapshot_NNNN.*, or others named after the snapshot).
    /// Throws IoError.
    virtual void write(std::size_t index, const Snapshot &s) = 0;
    /// After the last snapshot, whether the run completed, was interrupted or failed.
    virtual void finish() {}
    /// A run continued from a checkpoint: the outputs (index, time) its earlier processes
    /// wrote, for a format that lists them (the files themselves are already there).
    virtual void resume(const std::vector<std::pair<std::size_t, Real>> & /*written*/) {}
};

/// Makes the writer of one format for the run directory `dir`.
using WriterFactory = std::unique_ptr<SnapshotWriter> (*)(const std::filesystem::path &dir,
                                                          const SnapshotInfo &info);

/// A writer that only calls `write` for each snapshot (formats that keep no state between
/// snapshots; what `write` needs, it captures).
std::unique_ptr<SnapshotWriter>
simple_writer(std::function<void(std::size_t index, const Snapshot &s)> write);

/// The file name stem of output number `index`: "snapshot_0007".
std::string snapshot_stem(std::size_t index);

} // namespace particula::io
