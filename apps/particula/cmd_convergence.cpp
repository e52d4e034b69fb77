#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "commands.hpp"
#include "particula/io/csv.hpp"
#include "particula/run/build_info.hpp"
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
    const std::string cmd =
        fmt::format("{} '{}' '{}' '{}'", run::python_interpreter(),
                    (run::python_dir() / "plot_convergence.py").string(),
                    (out / "convergence.csv").string(), (out / "convergence.png").string());
    if (std::system(cmd.c_str()) != 0) {
        fmt::print(stderr, "particula: the convergence plot failed (is python3-matplotlib "
                           "installed? scripts/setup installs it)\n");
        return 1;
    }
    return 0;
}

int plot_run_directory(const std::filesystem::path &dir) {
    const std::string cmd =
        fmt::format("{} '{}' '{}'", run::python_interpreter(),
                    (run::python_dir() / "particula_plot.py").string(), dir.string());
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
        fmt::print(stderr, "particula: plotting failed (is python3-matplotlib installed? "
                           "scripts/setup installs it)\n");
        return 1;
    }
    return 0;
}

int cmd_plot(const std::string &run_dir) {
    if (!std::filesystem::is_regular_file(std::filesystem::path(run_dir) / "run.json"))
        throw InputError(fmt::format("{}: not a run directory (no run.json)", run_dir));
    return plot_run_directory(run_dir);
}

} // namespace particula::cli
