#pragma once
// What a method hands to the output layer at an output time: particle columns, each named by
// its descriptor in core/fields.hpp (the layout of the run directory is in README.md, "The run
// directory"), plus named curves (exact solution, interpolant) for plots.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/fields.hpp"
#include "particula/core/table.hpp"
#include "particula/core/types.hpp"

namespace particula {

/// One scalar per particle under the names of its descriptor (hdf5_name, csv_name, ...).
struct FieldColumn : FieldDescriptor {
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
    std::size_t step = 0; ///< steps the run has taken (set by the driver, not the method)
    int dimension = 1;
    std::array<Real, 3> box_lo{0, 0, 0};
    std::array<Real, 3> box_size{0, 0, 0};
    std::array<bool, 3> periodic{false, false, false};
    std::vector<std::array<Real, 3>> coordinates; ///< N x 3, zero-padded (fields::coordinates)
    std::vector<std::array<Real, 3>> velocities;  ///< N x 3 or empty (fields::velocities)
    std::vector<ParticleId> ids;                  ///< N, 1-based (fields::particle_ids)
    std::vector<FieldColumn> fields;              ///< any number of N-long scalar fields
    std::vector<Curve> curves;
    /// Attributes of the HydroScheme group (scheme name, kernel, gamma...).
    std::vector<std::pair<std::string, std::string>> scheme;

    std::size_t size() const { return coordinates.size(); }

    /// Append the scalar field `field` with one value per particle.
    void add(const FieldDescriptor &field, std::vector<Real> values) {
        fields.push_back(FieldColumn{field, std::move(values)});
    }
    /// The values of `field`, or nullptr when the snapshot does not hold it.
    const std::vector<Real> *find(const FieldDescriptor &field) const {
        for (const auto &f : fields)
            if (f.hdf5_name == field.hdf5_name) return &f.values;
        return nullptr;
    }
};

} // namespace particula
