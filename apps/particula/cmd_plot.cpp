// particula plot RUN_DIR, and the plot scripts that run and convergence call.
#include <fmt/format.h>

#include "commands.hpp"
#include "particula/core/error.hpp"
#include "particula/io/process.hpp"
#include "particula/run/build_info.hpp"

namespace particula::cli {

int run_plot_script(const std::string &script, const std::vector<std::string> &args,
                    const std::string &what) {
    std::vector<std::string> argv = {run::python_interpreter(),
                                     (run::python_dir() / script).string()};
    argv.insert(argv.end(), args.begin(), args.end());
    if (io::run_program(argv) != 0) {
        fmt::print(stderr,
                   "particula: {} failed (is python3-matplotlib installed? scripts/setup "
                   "installs it)\n",
                   what);
        return 1;
    }
    return 0;
}

int plot_run_directory(const std::filesystem::path &dir) {
    return run_plot_script("particula_plot.py", {dir.string()}, "plotting");
}

int cmd_plot(const std::string &run_dir) {
    if (!std::filesystem::is_regular_file(std::filesystem::path(run_dir) / "run.json"))
        throw InputError(fmt::format("{}: not a run directory (no run.json)", run_dir));
    return plot_run_directory(run_dir);
}

} // namespace particula::cli
