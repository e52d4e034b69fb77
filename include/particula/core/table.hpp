#pragma once
// A table of named real columns: curves for plots, diagnostics rows, convergence studies.
#include <cstddef>
#include <string>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula {

struct Table {
    std::vector<std::string> names;
    std::vector<std::vector<Real>> columns;

    Table() = default;
    explicit Table(std::vector<std::string> column_names)
        : names(std::move(column_names)), columns(names.size()) {}

    std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }

    void add_row(const std::vector<Real> &row) {
        if (row.size() != names.size()) throw Error("table: row has the wrong number of values");
        for (std::size_t i = 0; i < row.size(); ++i) columns[i].push_back(row[i]);
    }

    /// The column called `name`; throws if there is none.
    const std::vector<Real> &column(const std::string &name) const {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == name) return columns[i];
        throw Error("table: no column '" + name + "'");
    }
};

} // namespace particula
