#include "particula/io/csv.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/io/atomic_file.hpp"

namespace particula::io {

namespace {
constexpr const char *axes[] = {"x", "y", "z"};
}

std::string snapshot_csv(const Snapshot &s) {
    const auto d = static_cast<std::size_t>(s.dimension);
    std::string out;
    std::vector<std::string> names;
    for (std::size_t a = 0; a < d; ++a)
        names.push_back(fmt::format("{}{}", fields::coordinates.csv_name, axes[a]));
    if (!s.velocities.empty())
        for (std::size_t a = 0; a < d; ++a)
            names.push_back(fmt::format("{}{}", fields::velocities.csv_name, axes[a]));
    for (const auto &f : s.fields) names.emplace_back(f.csv_name);
    out += fmt::format("{}\n", fmt::join(names, ","));
    fmt::memory_buffer row;
    for (std::size_t i = 0; i < s.size(); ++i) {
        row.clear();
        for (std::size_t a = 0; a < d; ++a)
            fmt::format_to(std::back_inserter(row), "{}{:.17g}", a ? "," : "", s.coordinates[i][a]);
        if (!s.velocities.empty())
            for (std::size_t a = 0; a < d; ++a)
                fmt::format_to(std::back_inserter(row), ",{:.17g}", s.velocities[i][a]);
        for (const auto &f : s.fields)
            fmt::format_to(std::back_inserter(row), ",{:.17g}", f.values[i]);
        row.push_back('\n');
        out.append(row.data(), row.size());
    }
    return out;
}

std::string table_csv_rows(const Table &t, std::size_t first) {
    std::string out;
    for (std::size_t r = first; r < t.rows(); ++r) {
        for (std::size_t c = 0; c < t.columns.size(); ++c)
            out += fmt::format("{}{:.17g}", c ? "," : "", t.columns[c][r]);
        out += '\n';
    }
    return out;
}

std::string table_csv(const Table &t) {
    std::string out = fmt::format("{}\n", fmt::join(t.names, ","));
    out += table_csv_rows(t, 0);
    return out;
}

void write_snapshot_csv(const std::filesystem::path &file, const Snapshot &s) {
    write_text_atomically(file, snapshot_csv(s));
}

void write_table_csv(const std::filesystem::path &file, const Table &t) {
    write_text_atomically(file, table_csv(t));
}

Table read_table_csv(const std::filesystem::path &file) {
    std::ifstream in(file);
    if (!in) throw IoError(fmt::format("{}: cannot open", file.string()));
    std::string line;
    if (!std::getline(in, line)) throw IoError(fmt::format("{}: empty file", file.string()));
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
    Table t(names);
    std::size_t lineno = 1;
    while (std::getline(in, line)) {
        ++lineno;
        if (line.empty()) continue;
        std::vector<Real> row;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) {
            try {
                row.push_back(std::stod(cell));
            } catch (const std::exception &) {
                throw IoError(
                    fmt::format("{}:{}: not a number: '{}'", file.string(), lineno, cell));
            }
        }
        if (row.size() != names.size())
            throw IoError(fmt::format("{}:{}: expected {} values, got {}", file.string(), lineno,
                                      names.size(), row.size()));
        t.add_row(row);
    }
    return t;
}

std::unique_ptr<SnapshotWriter> make_csv_writer(const std::filesystem::path &dir,
                                                const SnapshotInfo &) {
    return simple_writer([dir](std::size_t index, const Snapshot &s) {
        write_snapshot_csv(dir / (snapshot_stem(index) + ".csv"), s);
    });
}

std::unique_ptr<SnapshotWriter> make_curves_writer(const std::filesystem::path &dir,
                                                   const SnapshotInfo &) {
    return simple_writer([dir](std::size_t index, const Snapshot &s) {
        for (const auto &curve : s.curves)
            write_table_csv(dir / fmt::format("{}_{:04}.csv", curve.name, index), curve.table);
    });
}

} // namespace particula::io
