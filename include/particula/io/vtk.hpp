#pragma once
// ParaView output: one .vtu file per snapshot (one vertex cell per particle, binary appended
// data) and a .pvd collection listing them with their times.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/snapshot.hpp"
#include "particula/io/snapshot_writer.hpp"

namespace particula::io {

/// Point-data arrays are named plainly (Density, Mass, SmoothingLength, ...: each descriptor's
/// vtk_name in core/fields.hpp) as ParaView's SPH interpolators expect.
void write_snapshot_vtu(const std::filesystem::path &file, const Snapshot &s);

/// `entries`: (time, file name relative to the .pvd) in order.
void write_pvd(const std::filesystem::path &file,
               const std::vector<std::pair<Real, std::string>> &entries);

/// The run directory's snapshot_NNNN.vtu files and their collection snapshots.pvd.
std::unique_ptr<SnapshotWriter> make_vtk_writer(const std::filesystem::path &dir,
                                                const SnapshotInfo &info);

} // namespace particula::io
