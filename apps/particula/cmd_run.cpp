#include <fmt/format.h>

#include "commands.hpp"
#include "particula/io/config.hpp"
#include "particula/parallel/mpi.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/runner.hpp"

namespace particula::cli {

int cmd_run(const CaseOptions &opt, bool plot, Interrupt &interrupt) {
    const auto file = resolve_case(opt.case_or_file);
    // Everything is validated before anything is written.
    run::PreparedRun prepared = run::prepare(io::Config::from_file(file, opt.overrides));
    const std::filesystem::path out = opt.output.empty()
                                          ? std::filesystem::path("runs") / prepared.config.name()
                                          : std::filesystem::path(opt.output);
    run::check_output_dir(out);
    // A distributed run: rank 0 writes the run directory and speaks, the others follow.
    const bool speaks = parallel::rank() == 0;
    if (speaks)
        fmt::print(stderr, "particula: {} ({}, {} particles{}) -> {}\n", prepared.config.name(),
                   prepared.method, prepared.sim->particle_count(),
                   parallel::active() ? fmt::format(", {} MPI ranks", parallel::size()) : "",
                   out.string());
    run::RunOptions options;
    if (speaks) options.output_dir = out;
    options.progress = speaks;
    options.follower = !speaks;
    options.threads = opt.threads;
    options.stop = &interrupt.stop;
    interrupt.polled.store(true); // from here a signal stops the loop, which writes the state
    const run::RunSummary summary = run::execute(prepared, options);
    interrupt.polled.store(false);
    if (!speaks) return summary.interrupted ? 128 + interrupt.signal.load() : 0;
    if (summary.interrupted) {
        fmt::print(stderr, "particula: interrupted at t = {:.6g}; the state reached is in {}\n",
                   summary.outputs.back().time, out.string());
        return 128 + interrupt.signal.load();
    }
    fmt::print(stderr, "particula: {} steps in {}; {} snapshots in {}\n", summary.steps,
               run::format_duration(summary.wall_seconds), summary.outputs.size(), out.string());
    for (const auto &e : summary.outputs.back().errors)
        fmt::print(stderr, "  {} at t = {:.6g}: L1 {:.3e}  L2 {:.3e}  Linf {:.3e}\n", e.field,
                   summary.outputs.back().time, e.l1, e.l2, e.linf);
    if (plot) return plot_run_directory(out);
    return 0;
}

} // namespace particula::cli
