#pragma once
// ParaView output: one .vtu file per snapshot (one vertex cell per particle, binary appended
// data) and a .pvd collection listing them with their times.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/snapshot.hpp"

namespace particula::io {

/// Point-data arrays are named plainly (Density, Mass, SmoothingLength, ...) as ParaView's SPH
/// interpolators expect.
void write_snapshot_vtu(const std::filesystem::path &file, const Snapshot &s);

/// `entries`: (time, file name relative to the .pvd) in order.
void write_pvd(const std::filesystem::path &file,
               const std::vector<std::pair<Real, std::string>> &entries);

} // namespace particula::io
