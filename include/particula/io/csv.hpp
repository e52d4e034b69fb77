#pragma once
// CSV output: a header line of column names, then one row per particle or sample, written with
// 17 significant digits so that values round-trip.
#include <filesystem>
#include <string>

#include "particula/core/snapshot.hpp"
#include "particula/core/table.hpp"

namespace particula::io {

/// Columns x (y, z), vx (vy, vz) when velocities are present, then each field's CSV name.
std::string snapshot_csv(const Snapshot &s);
std::string table_csv(const Table &t);

void write_snapshot_csv(const std::filesystem::path &file, const Snapshot &s);
void write_table_csv(const std::filesystem::path &file, const Table &t);

/// Read a CSV file of numbers with a header line (used by tests and tools).
Table read_table_csv(const std::filesystem::path &file);

} // namespace particula::io
