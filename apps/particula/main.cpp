// particula: particle methods for partial differential equations.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <fmt/format.h>
#include <omp.h>
#include <poll.h>
#include <unistd.h>

#include "commands.hpp"
#include "particula/core/error.hpp"
#include "particula/parallel/mpi.hpp"
#include "particula/run/build_info.hpp"

namespace {

// The one piece of global state: a signal handler can only talk through globals.
particula::cli::Interrupt g_interrupt;

extern "C" void on_signal(int sig) {
    g_interrupt.signal.store(sig);
    g_interrupt.stop.store(true);
    if (!g_interrupt.polled.load()) {
        // Nothing polls the flag: end now (only async-signal-safe calls here).
        constexpr char msg[] = "particula: interrupted\n";
        [[maybe_unused]] const auto n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
        ::_exit(128 + sig);
    }
}

// The reader of stdout or stderr went away (`particula run ... 2>&1 | head -1`): whatever is
// still to be printed there goes to /dev/null, and the command stops as for SIGHUP (exit 141).
// POLLERR marks the write end of a pipe whose reader has closed it.
extern "C" void on_broken_pipe(int sig) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
        pollfd p{fd, 0, 0};
        if (null >= 0 && ::poll(&p, 1, 0) == 1 && (p.revents & POLLERR) != 0) ::dup2(null, fd);
    }
    if (null >= 0) ::close(null);
    on_signal(sig);
}

void add_case_options(CLI::App *cmd, particula::cli::CaseOptions &opt, bool output = true) {
    cmd->add_option("case", opt.case_or_file,
                    "built-in case name (see 'particula list') or TOML file")
        ->required();
    cmd->add_option("--set", opt.overrides,
                    "override a key of the case file: section.key=value (repeatable)")
        ->type_name("KEY=VALUE")
        ->take_all();
    if (output) cmd->add_option("--output,-o", opt.output, "output directory (default runs/CASE)");
    cmd->add_option("--threads,-j", opt.threads, "OpenMP threads (default: all cores)")
        ->check(CLI::Range(1, 4096));
}

// GCC's OpenMP runtime reads its wait policy once, when it is loaded (before main): by default
// an idle thread spins for some milliseconds before it sleeps, and on a machine busy with other
// work the spinning threads take the cores from the ones that compute. Unless the user chose a
// policy, the program starts itself again with the passive one (idle threads sleep at once).
void wait_passively(char **argv) {
    if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr)
        return;
    if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
    execv("/proc/self/exe", argv); // returns only if it failed: go on with the spinning policy
}

/// One line on stderr when more threads are asked for than there are cores.
void warn_threads(int threads) {
    const int cores = omp_get_num_procs();
    if (threads <= cores) return;
    fmt::print(stderr,
               "particula: warning: --threads {} exceeds the {} cores available: the threads "
               "will take turns on them and wait for each other\n",
               threads, cores);
}

} // namespace

int main(int argc, char **argv) {
    using namespace particula;
    wait_passively(argv);
    // MPI when started by mpirun (and built with it); ends with main.
    const parallel::Session mpi(argc, argv);
    CLI::App app{"particula: particle methods for partial differential equations\n"
                 "(characteristic particles, conservative particles for scalar conservation laws,\n"
                 "shallow water with moving least squares, smoothed particle hydrodynamics)"};
    app.set_version_flag("--version", fmt::format("particula {} ({}, {})", run::version(),
                                                  run::git_revision(), run::compiler()));
    app.require_subcommand(1);

    cli::CaseOptions opt;
    bool plot = false;
    int levels = 4;
    std::string run_dir;

    app.add_subcommand("list", "list the built-in cases and the methods");
    auto *run_cmd = app.add_subcommand("run", "run a case and write its run directory");
    add_case_options(run_cmd, opt);
    run_cmd->add_flag("--plot", plot, "plot the snapshots against the exact solution at the end");
    auto *resume_cmd = app.add_subcommand(
        "resume", "continue a run from its newest valid checkpoint (bit for bit the same run)");
    resume_cmd->add_option("run_dir", run_dir, "run directory")->required();
    resume_cmd
        ->add_option("--set", opt.overrides,
                     "time.end=T: extend the run (no other key of its case may change)")
        ->type_name("KEY=VALUE")
        ->take_all();
    resume_cmd->add_option("--threads,-j", opt.threads, "OpenMP threads (default: all cores)")
        ->check(CLI::Range(1, 4096));
    auto *verify_cmd =
        app.add_subcommand("verify", "run a case and print its errors against the exact solution");
    add_case_options(verify_cmd, opt);
    auto *conv_cmd = app.add_subcommand(
        "convergence", "run a case at several resolutions and report the observed orders");
    add_case_options(conv_cmd, opt);
    conv_cmd->add_option("--levels,-l", levels, "number of resolutions (particles doubled each)")
        ->check(CLI::Range(2, 12));
    auto *plot_cmd = app.add_subcommand("plot", "plot the snapshots of a run directory (PNG)");
    plot_cmd->add_option("run_dir", run_dir, "run directory")->required();
    std::string plot_fields;
    plot_cmd->add_option("--fields", plot_fields,
                         "fields to draw, comma separated (for example rho,p; in 2D and 3D the "
                         "first is the map)");
    std::string keys_method;
    bool key_names = false;
    auto *keys_cmd = app.add_subcommand(
        "keys", "print every key of a method, with defaults, as a case file that runs");
    keys_cmd->add_option("method", keys_method, "method (without: list the methods)");
    keys_cmd->add_flag("--names", key_names, "only the key names, one per line");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp &e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion &e) {
        return app.exit(e);
    } catch (const CLI::ParseError &e) {
        fmt::print(stderr, "particula: error: {} (see 'particula --help')\n", e.what());
        return 2;
    }

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGHUP, on_signal); // a closed terminal: stop as for SIGTERM (exit 129)
    std::signal(SIGPIPE, on_broken_pipe);
    if (opt.threads > 0) {
        warn_threads(opt.threads);
        omp_set_num_threads(opt.threads);
    }
    try {
        if (app.got_subcommand("list")) return cli::cmd_list();
        if (app.got_subcommand(run_cmd)) return cli::cmd_run(opt, plot, g_interrupt);
        if (app.got_subcommand(resume_cmd)) return cli::cmd_resume(run_dir, opt, g_interrupt);
        if (app.got_subcommand(verify_cmd)) return cli::cmd_verify(opt);
        if (app.got_subcommand(conv_cmd)) return cli::cmd_convergence(opt, levels);
        if (app.got_subcommand(plot_cmd)) return cli::cmd_plot(run_dir, plot_fields);
        if (app.got_subcommand(keys_cmd)) return cli::cmd_keys(keys_method, key_names);
    } catch (const InputError &e) {
        // Every rank of a distributed run refuses the same input: reported once.
        if (parallel::rank() == 0) fmt::print(stderr, "particula: error: {}\n", e.what());
        return 2;
    } catch (const RunError &e) {
        if (parallel::rank() == 0) fmt::print(stderr, "particula: the run failed: {}\n", e.what());
        return 3;
    } catch (const IoError &e) {
        // An output that cannot be written (a full disk, a directory made unwritable during the
        // run): the files written before are complete, none is left half written.  Rank 0
        // writes alone: the other ranks are stopped too.
        fmt::print(stderr, "particula: error: {}\n", e.what());
        return parallel::stop_all(4);
    } catch (const Error &e) {
        fmt::print(stderr, "particula: error: {}\n", e.what());
        return parallel::stop_all(1);
    } catch (const std::filesystem::filesystem_error &e) {
        // A path the system refuses (a name longer than NAME_MAX, a path beyond PATH_MAX, a
        // directory that cannot be listed): the input names it.
        fmt::print(stderr, "particula: error: {}: {}\n", e.path1().string(), e.code().message());
        return parallel::stop_all(2);
    } catch (const std::system_error &e) {
        // A message that could not be printed: its reader went away (SIGPIPE, see above).
        if (g_interrupt.signal.load() == SIGPIPE) return parallel::stop_all(128 + SIGPIPE);
        fmt::print(stderr, "particula: error: {}\n", e.what());
        return parallel::stop_all(1);
    } catch (const std::bad_alloc &) {
        fmt::print(stderr, "particula: error: not enough memory for this case (make it smaller, "
                           "e.g. particles.count)\n");
        return parallel::stop_all(2);
    } catch (const std::length_error &e) {
        fmt::print(stderr, "particula: error: a size derived from the case is too large ({})\n",
                   e.what());
        return parallel::stop_all(2);
    }
    return 0;
}
