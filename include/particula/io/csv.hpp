#pragma once
// CSV output: a header line of column names, then one row per particle or sample, written with
// 17 significant digits so that values round-trip.
#include <filesystem>
#include <memory>
#include <string>

#include "particula/core/snapshot.hpp"
#include "particula/core/table.hpp"
#include "particula/io/snapshot_writer.hpp"

namespace particula::io {

/// Columns x (y, z), vx (vy, vz) when velocities are present, then each field's CSV name
/// (the names come from the descriptors in core/fields.hpp).
std::string snapshot_csv(const Snapshot &s);
std::string table_csv(const Table &t);
/// The rows of `t` from row `first` on, in the format of table_csv (no header).
std::string table_csv_rows(const Table &t, std::size_t first);

void write_snapshot_csv(const std::filesystem::path &file, const Snapshot &s);
void write_table_csv(const std::filesystem::path &file, const Table &t);

/// Read a CSV file of numbers with a header line (used by tests and tools).
Table read_table_csv(const std::filesystem::path &file);

/// The run directory's snapshot_NNNN.csv files.
std::unique_ptr<SnapshotWriter> make_csv_writer(const std::filesystem::path &dir,
                                                const SnapshotInfo &info);
/// The curves of each snapshot as <curve>_NNNN.csv (exact_0001.csv, interpolant_0001.csv, ...).
std::unique_ptr<SnapshotWriter> make_curves_writer(const std::filesystem::path &dir,
                                                   const SnapshotInfo &info);

} // namespace particula::io
