#pragma once
// Conversions between the library's plain data (Snapshot, Table, FieldError, Total) and Python
// objects.  Arrays are NumPy arrays that own the library's vectors (moved, not copied).
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "particula/core/simulation.hpp"
#include "particula/core/snapshot.hpp"
#include "particula/core/table.hpp"
#include "particula/io/units.hpp"

namespace particula::python {

namespace py = pybind11;

/// A NumPy array of shape `shape` over the values of `v`, which it takes over (no copy).
template <class T>
py::array owning_array(std::vector<T> &&v, std::vector<py::ssize_t> shape) {
    auto *owner = new std::vector<T>(std::move(v));
    py::capsule free(owner, [](void *p) { delete static_cast<std::vector<T> *>(p); });
    return py::array_t<T>(shape, owner->data(), free);
}

/// The columns of a table as {name: array}.
py::dict table_dict(Table &&t);

/// A snapshot as a dict: time, step, dimension, box_lo, box_size, periodic, fields {HDF5 name:
/// array} (Coordinates and Velocities N x 3), csv_names {HDF5 name: CSV name} and curves
/// {name: {column: array}}.
py::dict snapshot_dict(Snapshot &&s);

/// {field: {"L1": .., "L2": .., "Linf": ..}}
py::dict errors_dict(const std::vector<FieldError> &errors);

/// {name: value}
py::dict totals_dict(const std::vector<Total> &totals);

/// {"system": "dimensionless" or "m kg s", "length": "m", ..., "length_cgs": 100, ...}
py::dict units_dict(const io::UnitSystem &u);

} // namespace particula::python
