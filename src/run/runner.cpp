#include "particula/run/runner.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>

#include <fmt/format.h>

#include "particula/io/csv.hpp"
#include "particula/io/hdf5_snapshot.hpp"
#include "particula/io/keys.hpp"
#include "particula/io/memory.hpp"
#include "particula/io/vtk.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/registry.hpp"

namespace particula::run {

namespace fs = std::filesystem;

PreparedRun prepare(io::Config config) {
    PreparedRun run{.config = std::move(config)};
    auto &cfg = run.config;
    io::KeyReader keys(cfg, io::driver_keys());
    std::vector<std::string> names;
    for (const auto &m : methods()) names.push_back(m.name);
    run.method = keys.choice("method", names);
    run.description = keys.string("description");
    run.t_end = keys.real("time.end");
    // A count too large for the machine is refused before the method allocates: about 1 KB a
    // particle (see docs/reliability.md); SPH sizes its lattice itself, derived counts included.
    if (run.method != "sph") io::check_count_memory(cfg, "particles.count", 1024);
    try {
        run.sim = find_method(run.method).make(cfg);
    } catch (const RunError &e) {
        // A state that cannot even start (no finite time step, a non-finite value at t = 0)
        // comes from the input: refuse it as such, before anything is written.
        throw InputError(fmt::format("{}: the case cannot start: {}", cfg.source(), e.what()));
    }

    std::vector<Real> times;
    if (keys.has("output.times") && keys.has("output.every"))
        cfg.fail("output.every", "give either output.times or output.every, not both");
    if (keys.has("output.every")) {
        const Real every = keys.real("output.every");
        // Bound the count before converting it: a tiny interval asks for more files than any
        // run directory should hold (and more than a size_t counts).
        constexpr Real max_outputs = 100000;
        const Real count = std::floor(run.t_end / every * (1 + 1e-12));
        if (!(count <= max_outputs))
            cfg.fail("output.every",
                     fmt::format("{:g} asks for {:.3g} outputs up to time.end = {:g}; at most {:g} "
                                 "are allowed (output.every >= {:g})",
                                 every, count, run.t_end, max_outputs, run.t_end / max_outputs));
        const auto n = static_cast<std::size_t>(count);
        for (std::size_t k = 1; k <= n; ++k) times.push_back(Real(k) * every);
    } else {
        times = keys.reals("output.times");
    }
    for (std::size_t i = 1; i < times.size(); ++i)
        if (!(times[i] > times[i - 1]))
            cfg.fail(cfg.has("output.times") ? "output.times" : "output.every",
                     "output times must increase");
    if (times.empty() || std::abs(times.back() - run.t_end) > 1e-12 * run.t_end)
        times.push_back(run.t_end);
    else
        times.back() = run.t_end;
    run.output_times = times;
    run.output_initial = keys.boolean("output.initial");
    try {
        run.checkpoint_every = parse_checkpoint_every(keys.string("output.checkpoint_every"));
    } catch (const InputError &e) {
        cfg.fail("output.checkpoint_every", e.what());
    }
    run.diagnostics_every = keys.integer("output.diagnostics_every");
    try {
        run.units = io::make_unit_system(keys.choice("units.length"), keys.choice("units.mass"),
                                         keys.choice("units.time"));
    } catch (const InputError &e) {
        cfg.fail(cfg.has("units.length") ? "units.length" : "units.mass", e.what());
    }
    // The snapshot writers: HDF5 and the curves always, CSV and VTK as the case asks.
    run.writers = {io::make_hdf5_writer, io::make_curves_writer};
    if (keys.boolean("output.csv")) run.writers.push_back(io::make_csv_writer);
    if (keys.boolean("output.vtk")) run.writers.push_back(io::make_vtk_writer);
    cfg.check_all_used();
    return run;
}

void check_output_dir(const fs::path &dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw InputError(fmt::format("--output {}: cannot create the output directory ({})",
                                     dir.string(), ec ? ec.message() : "not a directory"));
    const fs::path probe = dir / ".particula-write-test";
    {
        std::ofstream out(probe);
        if (!out)
            throw InputError(
                fmt::format("--output {}: the output directory is not writable", dir.string()));
    }
    fs::remove(probe, ec);
}

} // namespace particula::run
