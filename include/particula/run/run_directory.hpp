#pragma once
// The files of a run directory: case.toml, snapshot_NNNN.h5 (+ .csv in 1D, + .vtu and
// snapshots.pvd when asked), <curve>_NNNN.csv, diagnostics.csv and run.json.  Every file is
// written atomically.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/core/table.hpp"
#include "particula/io/hdf5_snapshot.hpp"

namespace particula::run {

struct RunStatus {
    std::string status; ///< running, completed, interrupted, failed
    std::string error;
    std::size_t steps = 0;
    std::size_t particles = 0;
    double wall_seconds = 0;
    Real time = 0;
};

class RunDirectory {
public:
    RunDirectory(std::filesystem::path dir, std::string case_name, std::string method,
                 std::string resolved_case, int threads, bool csv, bool vtk);

    const std::filesystem::path &path() const { return m_dir; }

    void write_snapshot(std::size_t index, const Snapshot &s, std::size_t step);
    void add_diagnostics(Real time, std::size_t step, Real dt, std::size_t particles,
                         const std::vector<Total> &totals, double wall);
    void flush_diagnostics();
    void write_run_json(const RunStatus &status);

private:
    std::filesystem::path m_dir;
    std::string m_case, m_method, m_resolved;
    int m_threads;
    bool m_csv, m_vtk;
    Table m_diagnostics;
    std::vector<std::pair<Real, std::string>> m_pvd;
    std::vector<std::pair<std::size_t, Real>> m_snapshots;
    std::string m_started;
};

} // namespace particula::run
