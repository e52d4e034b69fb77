#pragma once
// The subcommands of the particula program, one file each.
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace particula::cli {

/// Options shared by the commands that run a case.
struct CaseOptions {
    std::string case_or_file;
    std::vector<std::string> overrides; ///< --set section.key=value
    std::string output;                 ///< --output DIR
    int threads = 0;                    ///< --threads N
};

/// A built-in case name or a path to a TOML file; InputError if neither exists.
std::filesystem::path resolve_case(const std::string &case_or_file);

/// Run python/<script> with `args` (an argument vector: no shell); on failure say that `what`
/// failed and return 1, else 0.
int run_plot_script(const std::string &script, const std::vector<std::string> &args,
                    const std::string &what);

/// Run the plot script over a run directory; returns 0 or 1 as run_plot_script.
int plot_run_directory(const std::filesystem::path &dir, const std::string &fields = {});

/// What the SIGINT/SIGTERM handler tells the program. While `polled` is false (setting up, a
/// verify or convergence study, a plot) a signal ends the program at once with 128 + signal, as
/// shells expect; while a run loop polls `stop`, the loop stops at the next step and writes the
/// state reached.
struct Interrupt {
    std::atomic<bool> stop{false};
    std::atomic<bool> polled{false};
    std::atomic<int> signal{0};
};

int cmd_list();
/// Returns 128 + the signal when interrupted (130 for SIGINT, 143 for SIGTERM).
int cmd_run(const CaseOptions &opt, bool plot, Interrupt &interrupt);
/// Continues the run in `run_dir` from its newest valid checkpoint (opt: --set time.end=...,
/// --threads); returns as cmd_run.
int cmd_resume(const std::string &run_dir, const CaseOptions &opt, Interrupt &interrupt);
int cmd_verify(const CaseOptions &opt);
int cmd_convergence(const CaseOptions &opt, int levels);
int cmd_plot(const std::string &run_dir, const std::string &fields);
/// Every key of `method` as a commented case file (the methods when empty); `names_only`: one
/// key name per line (without METHOD: the driver's keys).
int cmd_keys(const std::string &method, bool names_only);

} // namespace particula::cli
