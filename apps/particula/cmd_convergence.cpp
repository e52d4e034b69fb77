#include <fmt/format.h>

#include "commands.hpp"
#include "particula/io/csv.hpp"
#include "particula/run/convergence.hpp"
#include "particula/run/progress.hpp"
#include "particula/run/runner.hpp"

namespace particula::cli {

int cmd_convergence(const CaseOptions &opt, int levels) {
    const auto file = resolve_case(opt.case_or_file);
    const std::filesystem::path out =
        opt.output.empty() ? std::filesystem::path("runs") / (file.stem().string() + "_convergence")
                           : std::filesystem::path(opt.output);
    run::check_output_dir(out);
    const auto study = run::run_convergence(file, opt.overrides, levels, [](const auto &level) {
        fmt::print(stderr, "particula: level {} ({} particles{}) done in {}\n", level.level,
                   level.particle_count,
                   level.dt ? fmt::format(", dt = {:.4g}", *level.dt) : std::string(),
                   run::format_duration(level.wall_seconds));
    });
    const Table table = study.table();
    fmt::print("Convergence of {} ({} levels; errors at the final time, orders per doubling)\n\n",
               study.case_name, levels);
    fmt::print("{}", run::format_table(table));
    io::write_table_csv(out / "convergence.csv", table);
    fmt::print("\nwrote {}\n", (out / "convergence.csv").string());
    return run_plot_script("plot_convergence.py",
                           {(out / "convergence.csv").string(), (out / "convergence.png").string()},
                           "the convergence plot");
}

} // namespace particula::cli
