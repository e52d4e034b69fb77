// particula resume RUN_DIR: continue a run from its newest valid checkpoint.
#include <fmt/format.h>

#include "commands.hpp"
#include "particula/parallel/mpi.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/resume.hpp"
#include "particula/run/runner.hpp"

namespace particula::cli {

int cmd_resume(const std::string &run_dir, const CaseOptions &opt, Interrupt &interrupt) {
    const std::filesystem::path dir(run_dir);
    run::ResumedRun resumed = run::prepare_resume(dir, opt.overrides);
    // A distributed run (mpirun): every rank loads its part, rank 0 writes and speaks.
    const bool speaks = parallel::rank() == 0;
    if (speaks)
        for (const auto &note : resumed.notes) fmt::print(stderr, "particula: note: {}\n", note);
    run::PreparedRun &prepared = resumed.prepared;
    // A complete run (killed, perhaps, before its run.json said so) is only closed again.
    if (speaks && resumed.complete)
        fmt::print(stderr,
                   "particula: {} is complete at t = {:.6g}: nothing to run (--set time.end=... "
                   "extends it)\n",
                   dir.string(), prepared.sim->time());
    else if (speaks)
        fmt::print(stderr, "particula: {} resumed from {} at t = {:.6g}, step {} -> {}\n",
                   prepared.config.name(), resumed.checkpoint.filename().string(),
                   prepared.sim->time(), resumed.driver.steps, dir.string());
    run::RunOptions options;
    if (speaks) options.output_dir = dir;
    options.progress = speaks;
    options.follower = !speaks;
    options.threads = opt.threads;
    options.stop = &interrupt.stop;
    options.resume = &resumed.driver;
    interrupt.polled.store(true);
    const run::RunSummary summary = run::execute(prepared, options);
    interrupt.polled.store(false);
    if (!speaks) return summary.interrupted ? 128 + interrupt.signal.load() : 0;
    if (summary.interrupted) {
        fmt::print(stderr,
                   "particula: interrupted at t = {:.6g}; resume it again with "
                   "'particula resume {}'\n",
                   prepared.sim->time(), dir.string());
        return 128 + interrupt.signal.load();
    }
    fmt::print(stderr, "particula: {} steps in all, {} in this part ({}); outputs in {}\n",
               summary.steps, summary.steps - resumed.driver.steps,
               run::format_duration(summary.wall_seconds), dir.string());
    return 0;
}

} // namespace particula::cli
