#include "particula/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <omp.h>

#include "particula/io/csv.hpp"
#include "particula/io/hdf5_snapshot.hpp"
#include "particula/io/keys.hpp"
#include "particula/io/memory.hpp"
#include "particula/io/vtk.hpp"
#include "particula/parallel/mpi.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/registry.hpp"
#include "particula/run/run_directory.hpp"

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

namespace {

void check_totals(const std::vector<Total> &totals, Real t, std::size_t step) {
    for (const auto &[name, value] : totals)
        if (!std::isfinite(value))
            throw RunError(
                fmt::format("total {} is {} at step {}, t = {:.17g}", name, value, step, t));
}

/// The output snapshot `index`, taken once, to the callback and the run directory (either may
/// be absent).
void hand_out_snapshot(const Simulation &sim, std::size_t index, std::size_t steps,
                       const RunOptions &options, std::optional<RunDirectory> &dir) {
    if (!options.on_snapshot && !dir && !options.follower) return;
    Snapshot s = sim.snapshot();
    s.step = steps;
    if (options.on_snapshot) options.on_snapshot(index, s);
    if (dir) dir->write_snapshot(index, std::move(s), steps);
}

} // namespace

RunSummary execute(PreparedRun &run, const RunOptions &options) {
    Simulation &sim = *run.sim;
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    std::optional<RunDirectory> dir;
    std::exception_ptr unopened;
    try {
        if (!options.output_dir.empty())
            dir.emplace(options.output_dir, run.config.name(), run.method,
                        run.config.resolved_toml(), threads, run.writers, run.units);
    } catch (const Error &) {
        unopened = std::current_exception();
    }
    // In a distributed run only rank 0 opens the directory: every rank learns if it failed.
    if (parallel::any(unopened != nullptr)) {
        if (unopened) std::rethrow_exception(unopened);
        throw InputError("rank 0 could not open the run directory");
    }

    RunSummary summary;
    RunStatus status{"running", "", 0, sim.particle_count(), 0, sim.time()};
    if (dir) dir->write_run_json(status);

    std::size_t index = 0;
    Real last_dt = 0;
    auto output = [&] {
        OutputRecord rec{index, sim.time(), summary.steps, sim.totals(), sim.errors()};
        check_totals(rec.totals, sim.time(), summary.steps);
        hand_out_snapshot(sim, index, summary.steps, options, dir);
        if (dir) {
            dir->add_diagnostics(sim.time(), summary.steps, last_dt, sim.particle_count(),
                                 rec.totals, wall());
            dir->flush_diagnostics();
        }
        summary.outputs.push_back(std::move(rec));
        ++index;
    };

    Progress progress(run.config.name(), sim.time(), run.t_end, options.progress);
    try {
        if (run.output_initial)
            output();
        else
            ++index;
        for (const Real target : run.output_times) {
            while (sim.time() < target) {
                // Every rank of a distributed run stops at the same step.
                if (parallel::any(options.stop && options.stop->load())) {
                    summary.interrupted = true;
                    break;
                }
                const Real before = sim.time();
                last_dt = sim.step(target);
                ++summary.steps;
                if (!(sim.time() > before))
                    throw RunError(
                        fmt::format("the method made no progress at step {}, t = {:.17g}",
                                    summary.steps, before));
                if ((dir || options.follower) && run.diagnostics_every > 0 &&
                    summary.steps % std::size_t(run.diagnostics_every) == 0 &&
                    sim.time() < target) {
                    auto totals = sim.totals();
                    check_totals(totals, sim.time(), summary.steps);
                    if (dir)
                        dir->add_diagnostics(sim.time(), summary.steps, last_dt,
                                             sim.particle_count(), totals, wall());
                }
                progress.update(sim.time(), summary.steps);
            }
            if (summary.interrupted) break;
            output();
        }
        if (summary.interrupted) output(); // the state reached, so that nothing is lost
    } catch (const Error &e) {
        status.status = "failed";
        status.error = e.what();
        // A failed step fails on every rank together (the last state is gathered from all of
        // them); any other error of a distributed run is rank 0's alone.
        const bool together = dynamic_cast<const RunError *>(&e) != nullptr;
        if (options.follower && together) (void)sim.snapshot();
        if (dir) {
            try {
                if (together || !parallel::active())
                    dir->write_snapshot(index, sim.snapshot(), summary.steps);
                dir->finish_snapshots();
                dir->flush_diagnostics();
            } catch (const Error &) {
                // The state itself may be unwritable; run.json still says what happened.
            }
            status.steps = summary.steps;
            status.wall_seconds = wall();
            status.time = sim.time();
            try {
                dir->write_run_json(status);
            } catch (const Error &) {
                // A full disk: the error to report is the first one.
            }
        }
        progress.finish(sim.time(), summary.steps);
        throw;
    }
    progress.finish(sim.time(), summary.steps);
    summary.wall_seconds = wall();
    summary.particles = sim.particle_count();
    if (dir) {
        status.status = summary.interrupted ? "interrupted" : "completed";
        status.steps = summary.steps;
        status.particles = summary.particles;
        status.wall_seconds = summary.wall_seconds;
        status.time = sim.time();
        dir->finish_snapshots();
        dir->flush_diagnostics();
        dir->write_run_json(status);
    }
    return summary;
}

} // namespace particula::run
