#include <fmt/format.h>

#include "commands.hpp"
#include "particula/core/error.hpp"
#include "particula/io/config.hpp"
#include "particula/run/runner.hpp"

namespace particula::cli {

int cmd_verify(const CaseOptions &opt) {
    const auto file = resolve_case(opt.case_or_file);
    run::PreparedRun prepared = run::prepare(io::Config::from_file(file, opt.overrides));
    // Say so before running: a case without an exact solution has no errors, even at t = 0.
    if (prepared.sim->errors().empty())
        throw InputError(fmt::format(
            "{}: no exact solution is known for this case: nothing to verify (use 'particula run')",
            prepared.config.name()));
    run::RunOptions options;
    if (!opt.output.empty()) {
        run::check_output_dir(opt.output);
        options.output_dir = opt.output;
    }
    options.threads = opt.threads;
    const run::RunSummary summary = run::execute(prepared, options);
    bool any = false;
    fmt::print("{:>12}  {:<10}  {:>12}  {:>12}  {:>12}\n", "time", "field", "L1", "L2", "Linf");
    for (const auto &out : summary.outputs)
        for (const auto &e : out.errors) {
            any = true;
            fmt::print("{:>12.6g}  {:<10}  {:>12.4e}  {:>12.4e}  {:>12.4e}\n", out.time, e.field,
                       e.l1, e.l2, e.linf);
        }
    if (!any) {
        fmt::print(stderr, "particula: {}: no errors were computed\n", prepared.config.name());
        return 1;
    }
    fmt::print("\ntotals:\n");
    for (const auto &out : {summary.outputs.front(), summary.outputs.back()}) {
        fmt::print("  t = {:<10.6g}", out.time);
        for (const auto &[name, value] : out.totals) fmt::print("  {} = {:.17g}", name, value);
        fmt::print("\n");
    }
    return 0;
}

} // namespace particula::cli
