// Checkpoint files; see checkpoint.hpp.  Layout: a magic line, the records (io/state.hpp) of
// the facts, the driver and the method, then 16 bytes: the records' length and their checksum.
#include "particula/run/checkpoint.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/io/atomic_file.hpp"
#include "particula/parallel/mpi.hpp"

namespace particula::run {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view magic = "particula checkpoint 1\n";
constexpr std::string_view checkpoint_prefix = "checkpoint_";
constexpr std::string_view checkpoint_suffix = ".state";
constexpr std::string_view ranks_record = "distributed.ranks";
constexpr std::string_view rank_record = "distributed.rank_state";

/// The number of a checkpoint file, or 0 for any other name.
std::uint64_t sequence_of(const fs::path &file) {
    const std::string name = file.filename().string();
    if (name.size() <= checkpoint_prefix.size() + checkpoint_suffix.size() ||
        name.rfind(checkpoint_prefix, 0) != 0 || !name.ends_with(checkpoint_suffix))
        return 0;
    const std::string digits =
        name.substr(checkpoint_prefix.size(),
                    name.size() - checkpoint_prefix.size() - checkpoint_suffix.size());
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return 0;
    return std::strtoull(digits.c_str(), nullptr, 10);
}

void write_driver(io::StateWriter &w, const DriverState &d) {
    w.value("driver.steps", d.steps);
    w.value("driver.next_output", d.next_output);
    w.value("driver.next_target", d.next_target);
    w.value("driver.last_dt", d.last_dt);
    w.value("driver.wall_seconds", d.wall_seconds);
    w.value("driver.sequence", d.sequence);
    w.value("driver.finished", d.finished);
    std::string names;
    for (const auto &n : d.diagnostics.names) names += n + '\n';
    w.text("driver.diagnostics_names", names);
    for (const auto &col : d.diagnostics.columns) w.array("driver.diagnostics_column", col);
    std::vector<std::size_t> index;
    std::vector<Real> time;
    for (const auto &[i, t] : d.snapshots) {
        index.push_back(i);
        time.push_back(t);
    }
    w.array("driver.snapshot_index", index);
    w.array("driver.snapshot_time", time);
}

DriverState read_driver(io::StateReader &r) {
    DriverState d;
    d.steps = r.value<std::size_t>("driver.steps");
    d.next_output = r.value<std::size_t>("driver.next_output");
    d.next_target = r.value<std::size_t>("driver.next_target");
    d.last_dt = r.value<Real>("driver.last_dt");
    d.wall_seconds = r.value<double>("driver.wall_seconds");
    d.sequence = r.value<std::uint64_t>("driver.sequence");
    d.finished = r.value<bool>("driver.finished");
    std::istringstream names(r.text("driver.diagnostics_names"));
    std::vector<std::string> columns;
    for (std::string line; std::getline(names, line);) columns.push_back(line);
    if (!columns.empty()) d.diagnostics = Table(columns);
    for (auto &col : d.diagnostics.columns) r.array_into("driver.diagnostics_column", col);
    const auto index = r.array<std::size_t>("driver.snapshot_index");
    const auto time = r.array<Real>("driver.snapshot_time");
    if (index.size() != time.size()) throw InputError("the snapshot list is damaged");
    for (std::size_t k = 0; k < index.size(); ++k) d.snapshots.emplace_back(index[k], time[k]);
    return d;
}

/// The method's state into w (rank 0), or in a distributed run every rank's, gathered on rank
/// 0 (w is null on the others).  The same answer on every rank.
bool save_method_state(io::StateWriter *w, const Simulation &sim) {
    if (!parallel::active()) return sim.save_state(*w);
    io::StateWriter mine;
    if (!sim.save_state(mine)) return false;
    const std::vector<std::string> all = parallel::gather_to_root(mine.bytes());
    if (w == nullptr) return true;
    w->value(ranks_record, int(all.size()));
    for (const std::string &part : all) w->text(rank_record, part);
    return true;
}

std::string read_file(const fs::path &file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError(fmt::format("{}: cannot open: {}", file.string(),
                                     std::generic_category().message(errno)));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

CheckpointEvery parse_checkpoint_every(const std::string &text) {
    CheckpointEvery c;
    if (text.empty() || text == "none") return c;
    const char *begin = text.c_str();
    char *end = nullptr;
    const double value = std::strtod(begin, &end);
    std::string unit(end);
    unit.erase(0, unit.find_first_not_of(' '));
    if (end == begin || !std::isfinite(value) || !(value > 0))
        throw InputError(fmt::format("\"{}\" is not allowed: give \"none\", a positive simulated "
                                     "time (\"0.5\"), steps (\"100 steps\") or wall-clock "
                                     "minutes (\"30 min\")",
                                     text));
    if (unit.empty()) {
        c.kind = CheckpointEvery::Kind::time;
        c.time = value;
    } else if (unit == "steps" || unit == "step") {
        if (value != std::floor(value) || value > 1e18)
            throw InputError(fmt::format("\"{}\": a whole number of steps is needed", text));
        c.kind = CheckpointEvery::Kind::steps;
        c.steps = std::int64_t(value);
    } else if (unit == "min" || unit == "minutes" || unit == "s" || unit == "h") {
        c.kind = CheckpointEvery::Kind::wall;
        c.wall_seconds = value * (unit == "s" ? 1 : unit == "h" ? 3600 : 60);
    } else {
        throw InputError(fmt::format("\"{}\": unknown unit '{}' (steps, s, min or h; none for "
                                     "simulated time)",
                                     text, unit));
    }
    return c;
}

std::string checkpoint_name(std::uint64_t sequence) {
    return fmt::format("{}{:06d}{}", checkpoint_prefix, sequence, checkpoint_suffix);
}

std::vector<fs::path> list_checkpoints(const fs::path &dir) {
    std::vector<std::pair<std::uint64_t, fs::path>> found;
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator(dir, ec))
        if (const auto s = sequence_of(entry.path()); s > 0 && entry.is_regular_file())
            found.emplace_back(s, entry.path());
    std::sort(found.begin(), found.end(),
              [](const auto &a, const auto &b) { return a.first > b.first; });
    std::vector<fs::path> out;
    for (auto &f : found) out.push_back(std::move(f.second));
    return out;
}

bool write_checkpoint(const fs::path &dir, const CheckpointInfo &info, const DriverState &driver,
                      const Simulation &sim) {
    io::StateWriter w;
    w.text("case", info.case_name);
    w.text("method", info.method);
    w.text("resolved_case", info.resolved_case);
    w.text("version", info.version);
    w.text("git_revision", info.git_revision);
    write_driver(w, driver);
    if (!save_method_state(&w, sim)) return false;
    const std::string &body = w.bytes();
    std::string file(magic);
    file += body;
    const std::uint64_t trailer[2] = {body.size(), io::checksum(body)};
    file.append(reinterpret_cast<const char *>(trailer), sizeof trailer);
    io::write_text_atomically(dir / checkpoint_name(driver.sequence), file);
    // The newer is complete: only now may the ones before the previous go.
    for (const fs::path &old : list_checkpoints(dir))
        if (sequence_of(old) + 1 < driver.sequence) {
            std::error_code ec;
            fs::remove(old, ec);
        }
    return true;
}

LoadedCheckpoint read_checkpoint(const fs::path &file) {
    LoadedCheckpoint c;
    c.file = file;
    auto bytes = std::make_shared<std::string>(read_file(file));
    const std::string &b = *bytes;
    auto damaged = [&](std::string_view why) {
        return InputError(fmt::format("{}: {}", file.string(), why));
    };
    constexpr std::size_t trailer_size = 2 * sizeof(std::uint64_t);
    if (b.size() < magic.size() + trailer_size || b.compare(0, magic.size(), magic) != 0)
        throw damaged("not a particula checkpoint (or truncated)");
    std::uint64_t trailer[2];
    std::memcpy(trailer, b.data() + b.size() - trailer_size, trailer_size);
    const std::string_view body(b.data() + magic.size(), b.size() - magic.size() - trailer_size);
    if (trailer[0] != body.size()) throw damaged("truncated (its length does not match)");
    if (trailer[1] != io::checksum(body)) throw damaged("damaged (its checksum does not match)");
    c.bytes = bytes;
    c.method_state = std::make_unique<io::StateReader>(body, file.string());
    io::StateReader &r = *c.method_state;
    c.info.case_name = r.text("case");
    c.info.method = r.text("method");
    c.info.resolved_case = r.text("resolved_case");
    c.info.version = r.text("version");
    c.info.git_revision = r.text("git_revision");
    try {
        c.driver = read_driver(r);
        if (r.next_is(ranks_record)) c.ranks = r.value<int>(ranks_record);
    } catch (const InputError &e) {
        throw damaged(e.what());
    }
    return c;
}

bool send_checkpoint_state(const Simulation &sim) { return save_method_state(nullptr, sim); }

io::StateReader &method_state_of(LoadedCheckpoint &c, std::string &part,
                                 std::unique_ptr<io::StateReader> &reader) {
    const int ranks = parallel::active() ? parallel::size() : 0;
    const std::string name = c.file.filename().string();
    if (c.ranks != ranks && c.ranks == 0)
        throw InputError(fmt::format("{} was written by a run without mpirun: resume it without "
                                     "mpirun (particula resume DIR)",
                                     name));
    if (c.ranks != ranks)
        throw InputError(fmt::format("{} was written by a run on {} MPI ranks: resume it on as "
                                     "many (mpirun -np {} particula resume DIR)",
                                     name, c.ranks, c.ranks));
    if (ranks == 0) return *c.method_state;
    for (int r = 0; r < ranks; ++r) {
        std::string s = c.method_state->text(rank_record);
        if (r == parallel::rank()) part = std::move(s);
    }
    c.method_state->expect_end();
    reader = std::make_unique<io::StateReader>(
        part, fmt::format("{} (rank {})", c.file.string(), parallel::rank()));
    return *reader;
}

} // namespace particula::run
