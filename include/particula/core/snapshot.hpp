#pragma once
// What a method hands to the output layer at an output time: particle columns in the
// snapshot layout (DESIGN §3) plus named curves (exact solution, interpolant) for plots.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/table.hpp"
#include "particula/core/types.hpp"

namespace particula {

/// One scalar per particle, with its HDF5 dataset name (SWIFT layout, e.g. "Densities")
/// and its CSV column name (e.g. "rho").
struct FieldColumn {
    std::string hdf5_name;
    std::string csv_name;
    std::string description;
    std::vector<Real> values;
};

/// A curve sampled for plotting, written as `<name>_NNNN.csv` beside the snapshot.  Its first
/// column is the abscissa ("x" in 1D, "r" for radial profiles); the others are named like the
/// CSV particle columns they are compared with.
struct Curve {
    std::string name;
    Table table;
};

struct Snapshot {
    Real time = 0;
    int dimension = 1;
    std::array<Real, 3> box_lo{0, 0, 0};
    std::array<Real, 3> box_size{0, 0, 0};
    std::array<bool, 3> periodic{false, false, false};

    std::vector<std::array<Real, 3>> coordinates; ///< N x 3, zero-padded
    std::vector<std::array<Real, 3>> velocities;  ///< N x 3 or empty
    std::vector<ParticleId> ids;                  ///< N, 1-based
    std::vector<FieldColumn> fields;              ///< any number of N-long scalar fields
    std::vector<Curve> curves;
    /// Attributes of the HydroScheme group (scheme name, kernel, gamma...).
    std::vector<std::pair<std::string, std::string>> scheme;

    std::size_t size() const { return coordinates.size(); }
};

} // namespace particula
