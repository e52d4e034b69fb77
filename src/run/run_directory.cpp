#include "particula/run/run_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <string_view>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include "particula/core/error.hpp"
#include "particula/io/atomic_file.hpp"
#include "particula/io/csv.hpp"
#include "particula/parallel/mpi.hpp"
#include "particula/run/build_info.hpp"

namespace particula::run {

namespace fs = std::filesystem;

namespace {

std::string json_string(const std::string &s) {
    std::string out = "\"";
    for (char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20)
                out += fmt::format("\\u{:04x}", int(c));
            else
                out += c;
        }
    }
    return out + "\"";
}

std::string now_iso() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

/// `name` is `prefix` + four or more digits + `suffix` (snapshot_0012.h5).
bool numbered(std::string_view name, std::string_view prefix, std::string_view suffix) {
    if (name.size() < prefix.size() + 4 + suffix.size() || !name.starts_with(prefix) ||
        !name.ends_with(suffix))
        return false;
    const auto digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// The files a run writes beside case.toml and run.json, by their exact names (a user's own
/// files, such as snapshot_notes.txt, are none of them): snapshot_NNNN.h5/.csv/.vtu,
/// snapshots.pvd, the curves exact_NNNN.csv and interpolant_NNNN.csv, plot_NNNN.png and
/// diagnostics.csv, and the checkpoints checkpoint_NNNNNN.state.
bool is_run_output(std::string_view name) {
    for (const char *suffix : {".h5", ".csv", ".vtu"})
        if (numbered(name, "snapshot_", suffix)) return true;
    return numbered(name, "exact_", ".csv") || numbered(name, "interpolant_", ".csv") ||
           numbered(name, "plot_", ".png") || numbered(name, "checkpoint_", ".state") ||
           name == "snapshots.pvd" || name == "diagnostics.csv";
}

/// A temporary left by a process that was killed while writing `.NAME.tmpPID` (see
/// io/atomic_file.hpp), for one of the files of a run.
bool is_stale_temporary(std::string_view name) {
    const auto mark = name.rfind(".tmp");
    if (!name.starts_with('.') || mark == std::string_view::npos || mark + 4 == name.size())
        return false;
    const auto pid = name.substr(mark + 4);
    if (!std::all_of(pid.begin(), pid.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return false;
    const auto target = name.substr(1, mark - 1);
    return is_run_output(target) || target == "run.json" || target == "case.toml";
}

/// Removes the temporaries of a killed run and, unless this run continues the previous one,
/// that run's outputs (the directory lock is held, so no other run is writing them).
void remove_previous_outputs(const fs::path &dir, bool keep_outputs) {
    for (const auto &entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() &&
            (is_stale_temporary(name) || (!keep_outputs && is_run_output(name))))
            fs::remove(entry.path());
    }
}

} // namespace

DirectoryLock::DirectoryLock(const fs::path &dir) {
    fs::create_directories(dir);
    const fs::path file = dir / ".lock";
    m_fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (m_fd < 0)
        throw InputError(fmt::format("--output {}: cannot create the lock file: {}", dir.string(),
                                     std::generic_category().message(errno)));
    if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(m_fd);
        m_fd = -1;
        throw InputError(
            err == EWOULDBLOCK
                ? fmt::format("--output {}: another run is writing into this directory",
                              dir.string())
                : fmt::format("--output {}: cannot lock the directory: {}", dir.string(),
                              std::generic_category().message(err)));
    }
}

DirectoryLock::~DirectoryLock() {
    if (m_fd >= 0) ::close(m_fd);
}

RunDirectory::RunDirectory(fs::path dir, std::string case_name, std::string method,
                           std::string resolved_case, int threads,
                           const std::vector<io::WriterFactory> &writers, io::UnitSystem units,
                           const DriverState *resume)
    : m_dir(std::move(dir)),
      m_lock(m_dir), m_info{std::move(method), std::move(case_name), std::move(resolved_case),
                            version(),         git_revision(),       compiler(),
                            std::move(units)},
      m_threads(threads), m_started(now_iso()) {
    // A previous run's outputs would mix with this one's (with or without its run.json),
    // unless this run continues it; temporaries of a killed run are never complete.
    remove_previous_outputs(m_dir, resume != nullptr);
    io::write_text_atomically(m_dir / "case.toml", m_info.resolved_case);
    for (const io::WriterFactory make : writers) m_writers.push_back(make(m_dir, m_info));
    if (resume) restore(*resume);
}

void RunDirectory::restore(const DriverState &state) {
    m_diagnostics = state.diagnostics;
    m_snapshots = state.snapshots;
    for (const auto &writer : m_writers) writer->resume(m_snapshots);
}

void RunDirectory::write_snapshot(std::size_t index, Snapshot s, std::size_t step) {
    s.step = step;
    for (const auto &writer : m_writers) writer->write(index, s);
    m_snapshots.emplace_back(index, s.time);
    // While the run goes on, run.json lists the snapshots written so far, so that a run killed
    // outright still says what it left; a run of many small outputs rewrites it at most twice
    // a second after its first 100 snapshots.
    if (m_status.status != "running") return;
    const auto now = std::chrono::steady_clock::now();
    if (m_snapshots.size() > 100 && now - m_json_written < std::chrono::milliseconds(500)) return;
    m_status.time = s.time;
    m_status.steps = step;
    m_status.particles = s.size();
    m_status.wall_seconds = std::chrono::duration<double>(now - m_clock).count();
    write_run_json(m_status);
}

void RunDirectory::finish_snapshots() {
    for (const auto &writer : m_writers) writer->finish();
}

void RunDirectory::add_diagnostics(Real time, std::size_t step, Real dt, std::size_t particles,
                                   const std::vector<Total> &totals, double wall) {
    if (m_diagnostics.names.empty()) {
        std::vector<std::string> names = {"time", "step", "dt", "particles"};
        for (const auto &t : totals) names.push_back(t.first);
        names.push_back("wall_s");
        m_diagnostics = Table(names);
    }
    std::vector<Real> row = {time, Real(step), dt, Real(particles)};
    for (const auto &t : totals) row.push_back(t.second);
    row.push_back(wall);
    if (row.size() != m_diagnostics.names.size()) return;
    m_diagnostics.add_row(row);
    // Each row reaches the file as it is taken, so that a run killed between two outputs keeps
    // its rows: appended whole to the file the last output wrote (or the file written anew).
    if (m_rows_on_disk == 0) {
        flush_diagnostics();
    } else {
        io::append_text(m_dir / "diagnostics.csv",
                        io::table_csv_rows(m_diagnostics, m_rows_on_disk));
        m_rows_on_disk = m_diagnostics.rows();
    }
}

void RunDirectory::flush_diagnostics() {
    if (m_diagnostics.names.empty()) return;
    io::write_table_csv(m_dir / "diagnostics.csv", m_diagnostics);
    m_rows_on_disk = m_diagnostics.rows();
}

void RunDirectory::write_run_json(const RunStatus &st) {
    m_status = st;
    m_json_written = std::chrono::steady_clock::now();
    std::string snaps;
    for (const auto &[i, t] : m_snapshots)
        snaps +=
            fmt::format("{}{{\"index\": {}, \"time\": {:.17g}}}", snaps.empty() ? "" : ", ", i, t);
    const std::string text = fmt::format(
        "{{\n  \"program\": \"particula\",\n  \"version\": {},\n  \"git_revision\": {},\n"
        "  \"compiler\": {},\n  \"case\": {},\n  \"method\": {},\n  \"threads\": {},\n  \"ranks\": "
        "{},\n"
        "  \"started\": {},\n  \"status\": {},\n  \"error\": {},\n  \"time\": {:.17g},\n"
        "  \"steps\": {},\n  \"particles\": {},\n  \"wall_time_s\": {:.6f},\n"
        "  \"snapshots\": [{}]\n}}\n",
        json_string(version()), json_string(git_revision()), json_string(compiler()),
        json_string(m_info.run_name), json_string(m_info.method), m_threads, parallel::size(),
        json_string(m_started), json_string(st.status), json_string(st.error), st.time, st.steps,
        st.particles, st.wall_seconds, snaps);
    io::write_text_atomically(m_dir / "run.json", text);
}

} // namespace particula::run
