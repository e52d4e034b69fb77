#pragma once
// HDF5 snapshots in the SWIFT layout (DESIGN §3), readable by h5py, yt (SWIFT frontend) and
// swiftsimio: /Header, /Units, /RuntimePars, /Policy, /Parameters, /HydroScheme,
// /SubgridScheme, /Cosmology, /Code and /PartType0 with Coordinates (N x 3), Velocities,
// ParticleIDs and one dataset per scalar field, each with Fletcher-32 checksums.  As in SWIFT the
// box is [0, BoxSize): Coordinates are stored relative to the attribute Header/BoxOrigin (the
// lower corner of the case's domain), so that yt places the particles in its domain.
#include <filesystem>
#include <string>

#include "particula/core/snapshot.hpp"

namespace particula::io {

struct SnapshotInfo {
    std::string method;        ///< HydroScheme "Scheme"
    std::string run_name;      ///< Header "RunName"
    std::string resolved_case; ///< Parameters "case.toml": the configuration of the run
    std::string version;
    std::string git_revision;
    std::string compiler;
    std::int64_t step = 0;
};

/// Write atomically (temporary name, then rename).  Throws IoError.
void write_snapshot_hdf5(const std::filesystem::path &file, const Snapshot &s,
                         const SnapshotInfo &info);

/// Read a snapshot written by write_snapshot_hdf5 (curves and scheme are not stored).
/// Throws IoError naming the file when it is missing or not a particula snapshot.
Snapshot read_snapshot_hdf5(const std::filesystem::path &file);

} // namespace particula::io
