#pragma once
// A convergence study as a library routine: the same case at K resolutions, `particles.count`
// doubled and `time.dt` halved (where the case has one) at each level, with the errors at the
// final time and the observed orders log2(e_{k-1} / e_k).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/core/table.hpp"

namespace particula::run {

struct ConvergenceLevel {
    int level = 0;
    Real particles = 0;     ///< the particles.count of the level
    std::optional<Real> dt; ///< time.dt, where the case has it
    std::size_t particle_count = 0;
    double wall_seconds = 0;
    std::vector<FieldError> errors; ///< at the final time
};

struct ConvergenceStudy {
    std::string case_name;
    std::vector<ConvergenceLevel> levels;

    /// Columns level, count, dt, wall_s, then <field>_<norm> and <field>_<norm>_order for
    /// norm in L1, L2, Linf (order NaN on the first level).
    Table table() const;
    /// Observed order between level k-1 and k of one field and norm ("L1", "L2", "Linf").
    Real order(std::size_t k, const std::string &field, const std::string &norm) const;
};

/// Throws InputError if the case has no exact solution (no errors reported).
ConvergenceStudy
run_convergence(const std::filesystem::path &case_file, const std::vector<std::string> &overrides,
                int levels, const std::function<void(const ConvergenceLevel &)> &on_level = {});

/// A fixed-width text table for the terminal.
std::string format_table(const Table &t);

} // namespace particula::run
