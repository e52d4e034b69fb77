// particula plot RUN_DIR, and the plot scripts that run and convergence call.
#include <cstdlib>
#include <filesystem>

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
    // The plots interpolate with the library's SPH interpolant when the script can import the
    // package: tell it where the build tree keeps it (the environment is inherited).
    std::error_code ec;
    if (const auto pkg = run::python_package_dir();
        std::filesystem::is_directory(pkg / "particula", ec))
        ::setenv("PARTICULA_PACKAGE_DIR", pkg.c_str(), 0);
    if (io::run_program(argv) != 0) {
        fmt::print(stderr,
                   "particula: {} failed (is python3-matplotlib installed? scripts/setup "
                   "installs it)\n",
                   what);
        return 1;
    }
    return 0;
}

int plot_run_directory(const std::filesystem::path &dir, const std::string &fields) {
    std::vector<std::string> args = {dir.string()};
    if (!fields.empty()) args.insert(args.end(), {"--fields", fields});
    return run_plot_script("particula_plot.py", args, "plotting");
}

int cmd_plot(const std::string &run_dir, const std::string &fields) {
    if (!std::filesystem::is_regular_file(std::filesystem::path(run_dir) / "run.json"))
        throw InputError(fmt::format("{}: not a run directory (no run.json)", run_dir));
    return plot_run_directory(run_dir, fields);
}

} // namespace particula::cli
