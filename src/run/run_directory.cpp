#include "particula/run/run_directory.hpp"

#include <cerrno>
#include <chrono>
#include <ctime>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include "particula/core/error.hpp"
#include "particula/io/atomic_file.hpp"
#include "particula/io/csv.hpp"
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

/// Files a run writes beside case.toml and run.json: every snapshot writer names its files
/// snapshot*, curves are exact_* and interpolant_*, plots plot_*.
bool is_run_output(const std::string &name) {
    for (const char *prefix : {"snapshot", "exact_", "interpolant_", "plot_", "checkpoint_"})
        if (name.rfind(prefix, 0) == 0) return true;
    return name == "diagnostics.csv";
}

/// A file being written under a temporary name (io/atomic_file.cpp: ".NAME.tmpPID").
bool is_temporary(const std::string &name) {
    const auto tmp = name.rfind(".tmp");
    if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos || tmp + 4 == name.size())
        return false;
    return name.find_first_not_of("0123456789", tmp + 4) == std::string::npos;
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
    // A previous run's outputs would mix with this one's: remove them (only in a run directory),
    // unless this run continues it.  Temporary files of a killed run are never complete.
    const bool fresh = resume == nullptr && fs::exists(m_dir / "run.json");
    for (const auto &entry : fs::directory_iterator(m_dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && (is_temporary(name) || (fresh && is_run_output(name))))
            fs::remove(entry.path());
    }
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
    if (row.size() == m_diagnostics.names.size()) m_diagnostics.add_row(row);
}

void RunDirectory::flush_diagnostics() {
    if (!m_diagnostics.names.empty()) io::write_table_csv(m_dir / "diagnostics.csv", m_diagnostics);
}

void RunDirectory::write_run_json(const RunStatus &st) {
    std::string snaps;
    for (const auto &[i, t] : m_snapshots)
        snaps +=
            fmt::format("{}{{\"index\": {}, \"time\": {:.17g}}}", snaps.empty() ? "" : ", ", i, t);
    const std::string text = fmt::format(
        "{{\n  \"program\": \"particula\",\n  \"version\": {},\n  \"git_revision\": {},\n"
        "  \"compiler\": {},\n  \"case\": {},\n  \"method\": {},\n  \"threads\": {},\n"
        "  \"started\": {},\n  \"status\": {},\n  \"error\": {},\n  \"time\": {:.17g},\n"
        "  \"steps\": {},\n  \"particles\": {},\n  \"wall_time_s\": {:.6f},\n"
        "  \"snapshots\": [{}]\n}}\n",
        json_string(version()), json_string(git_revision()), json_string(compiler()),
        json_string(m_info.run_name), json_string(m_info.method), m_threads, json_string(m_started),
        json_string(st.status), json_string(st.error), st.time, st.steps, st.particles,
        st.wall_seconds, snaps);
    io::write_text_atomically(m_dir / "run.json", text);
}

} // namespace particula::run
