#pragma once
// HDF5 snapshots in the SWIFT layout (see README.md, "The run directory"), readable by h5py,
// yt (SWIFT frontend) and swiftsimio: /Header, /Units, /RuntimePars, /Policy, /Parameters,
// /HydroScheme, /SubgridScheme, /Cosmology, /Code and /PartType0 with Coordinates (N x 3),
// Velocities, ParticleIDs and one dataset per scalar field (named, described and dimensioned by
// its descriptor in core/fields.hpp), each with Fletcher-32 checksums.  As in SWIFT the box is
// [0, BoxSize): Coordinates are stored relative to the attribute Header/BoxOrigin (the lower
// corner of the case's domain), so that yt places the particles in its domain.
#include <filesystem>
#include <memory>

#include "particula/core/snapshot.hpp"
#include "particula/io/snapshot_writer.hpp"

namespace particula::io {

/// Write atomically (temporary name, then rename).  Throws IoError.
void write_snapshot_hdf5(const std::filesystem::path &file, const Snapshot &s,
                         const SnapshotInfo &info);

/// Read a snapshot written by write_snapshot_hdf5 (curves and scheme are not stored).
/// Throws IoError naming the file when it is missing, not a particula snapshot, or holds a
/// dataset that no descriptor in core/fields.hpp names.
Snapshot read_snapshot_hdf5(const std::filesystem::path &file);

/// The run directory's snapshot_NNNN.h5 files.
std::unique_ptr<SnapshotWriter> make_hdf5_writer(const std::filesystem::path &dir,
                                                 const SnapshotInfo &info);

} // namespace particula::io
