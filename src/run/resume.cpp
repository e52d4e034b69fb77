// Continuing a run from a checkpoint; see resume.hpp.
#include "particula/run/resume.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/io/config.hpp"
#include "particula/run/build_info.hpp"

namespace particula::run {

namespace fs = std::filesystem;

namespace {

/// The key of a "section.key=value" override.
std::string override_key(const std::string &text) {
    const auto eq = text.find('=');
    std::string key = text.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    return key;
}

/// The newest checkpoint that reads back, with notes on the damaged ones passed over.
LoadedCheckpoint newest_valid(const fs::path &dir, std::vector<std::string> &notes) {
    const auto files = list_checkpoints(dir);
    if (files.empty())
        throw InputError(
            fmt::format("{}: no checkpoint to resume from (checkpoint_*.state)", dir.string()));
    std::string damaged;
    for (const fs::path &file : files) {
        try {
            LoadedCheckpoint c = read_checkpoint(file);
            if (!damaged.empty())
                notes.push_back(fmt::format("{}; resuming from the older {}", damaged,
                                            file.filename().string()));
            return c;
        } catch (const InputError &e) {
            damaged = damaged.empty() ? e.what() : damaged + "; " + e.what();
        }
    }
    throw InputError(fmt::format("no valid checkpoint: {}", damaged));
}

/// The case file the run was made from, as its resolved case names it in its first line (so
/// that the resolved case written again is the same text), else one named after the run.
std::string case_source(const CheckpointInfo &info, const fs::path &dir) {
    constexpr std::string_view head = "# Resolved configuration of ";
    const std::string &text = info.resolved_case;
    const auto end = text.find(": every key the run read");
    if (text.rfind(head, 0) == 0 && end != std::string::npos && end < text.find('\n'))
        return text.substr(head.size(), end - head.size());
    return (dir / (info.case_name + ".toml")).string();
}

} // namespace

ResumedRun prepare_resume(const fs::path &dir, const std::vector<std::string> &overrides) {
    for (const std::string &o : overrides)
        if (override_key(o) != "time.end")
            throw InputError(fmt::format("--set {}: a resumed run keeps its case; only time.end "
                                         "may change (to extend the run)",
                                         o));
    std::vector<std::string> notes;
    LoadedCheckpoint c = newest_valid(dir, notes);
    if (c.info.git_revision != git_revision() || c.info.version != version())
        notes.push_back(fmt::format("the checkpoint was written by particula {} ({}), this is "
                                    "{} ({}): the continuation may differ from a run of either",
                                    c.info.version, c.info.git_revision, version(),
                                    git_revision()));
    const std::string source = case_source(c.info, dir);
    ResumedRun r{prepare(io::Config::from_string(c.info.resolved_case, source, overrides)),
                 std::move(c.driver), c.file, std::move(notes), false};
    if (r.prepared.method != c.info.method)
        throw InputError(fmt::format("{}: the checkpoint's method {} is not its case's {}",
                                     c.file.string(), c.info.method, r.prepared.method));
    std::string part;
    std::unique_ptr<io::StateReader> reader;
    io::StateReader &state = method_state_of(c, part, reader);
    r.prepared.sim->load_state(state);
    state.expect_end();
    c.method_state->expect_end();
    const Real t = r.prepared.sim->time();
    if (r.prepared.t_end < t)
        throw InputError(fmt::format("--set time.end={}: the checkpoint is at t = {}; a run can "
                                     "only be extended",
                                     r.prepared.t_end, t));
    // A finished run extended to a later end: on to the first output time after its end.
    const auto &times = r.prepared.output_times;
    if (r.driver.finished)
        r.driver.next_target =
            std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    r.complete = r.driver.next_target >= times.size();
    return r;
}

} // namespace particula::run
