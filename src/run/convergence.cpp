#include "particula/run/convergence.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "particula/io/config.hpp"
#include "particula/run/runner.hpp"

namespace particula::run {

namespace {

Real norm_of(const FieldError &e, const std::string &norm) {
    if (norm == "L1") return e.l1;
    if (norm == "L2") return e.l2;
    return e.linf;
}

const FieldError *find_field(const std::vector<FieldError> &errors, const std::string &field) {
    for (const auto &e : errors)
        if (e.field == field) return &e;
    return nullptr;
}

} // namespace

Real ConvergenceStudy::order(std::size_t k, const std::string &field,
                             const std::string &norm) const {
    if (k == 0 || k >= levels.size()) return std::numeric_limits<Real>::quiet_NaN();
    const FieldError *a = find_field(levels[k - 1].errors, field);
    const FieldError *b = find_field(levels[k].errors, field);
    if (!a || !b) return std::numeric_limits<Real>::quiet_NaN();
    const Real ratio = levels[k].particles / levels[k - 1].particles;
    return std::log(norm_of(*a, norm) / norm_of(*b, norm)) / std::log(ratio);
}

Table ConvergenceStudy::table() const {
    std::vector<std::string> names = {"level", "count", "dt", "particles", "wall_s"};
    const char *norms[] = {"L1", "L2", "Linf"};
    if (!levels.empty())
        for (const auto &e : levels.front().errors)
            for (const char *n : norms) {
                names.push_back(e.field + "_" + n);
                names.push_back(e.field + "_" + n + "_order");
            }
    Table t(names);
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const auto &l = levels[k];
        std::vector<Real> row = {Real(l.level), l.particles,
                                 l.dt ? *l.dt : std::numeric_limits<Real>::quiet_NaN(),
                                 Real(l.particle_count), l.wall_seconds};
        for (const auto &e : levels.front().errors)
            for (const char *n : norms) {
                const FieldError *f = find_field(l.errors, e.field);
                row.push_back(f ? norm_of(*f, n) : std::numeric_limits<Real>::quiet_NaN());
                row.push_back(order(k, e.field, n));
            }
        t.add_row(row);
    }
    return t;
}

ConvergenceStudy run_convergence(const std::filesystem::path &case_file,
                                 const std::vector<std::string> &overrides, int levels,
                                 const std::function<void(const ConvergenceLevel &)> &on_level) {
    if (levels < 2) throw InputError("--levels: a convergence study needs at least 2 levels");
    ConvergenceStudy study;
    Real count0 = 0;
    std::optional<Real> dt0;
    for (int k = 0; k < levels; ++k) {
        std::vector<std::string> ov = overrides;
        if (k > 0) {
            const Real scale = std::ldexp(1.0, k);
            ov.push_back(fmt::format("particles.count={}", std::llround(count0 * scale)));
            if (dt0) ov.push_back(fmt::format("time.dt={:.17g}", *dt0 / scale));
        }
        PreparedRun run = prepare(io::Config::from_file(case_file, ov));
        if (k == 0) {
            study.case_name = run.config.name();
            const auto c = run.config.resolved_real("particles.count");
            if (!c)
                throw InputError(fmt::format("{}: the case has no particles.count to refine",
                                             case_file.string()));
            count0 = *c;
            dt0 = run.config.resolved_real("time.dt");
        }
        RunOptions options;
        options.progress = false;
        const RunSummary summary = execute(run, options);
        ConvergenceLevel level;
        level.level = k;
        level.particles = *run.config.resolved_real("particles.count");
        level.dt = run.config.resolved_real("time.dt");
        level.particle_count = summary.particles;
        level.wall_seconds = summary.wall_seconds;
        level.errors = summary.outputs.back().errors;
        if (level.errors.empty())
            throw InputError(fmt::format("{}: no exact solution is known for this case, so "
                                         "there are no errors to study",
                                         case_file.string()));
        for (const auto &e : level.errors)
            if (!std::isfinite(e.l1) || !std::isfinite(e.l2) || !std::isfinite(e.linf))
                throw RunError(fmt::format("level {}: the error of {} is not finite", k, e.field));
        if (on_level) on_level(level);
        study.levels.push_back(std::move(level));
    }
    return study;
}

std::string format_table(const Table &t) {
    std::vector<std::size_t> width(t.names.size());
    std::vector<std::vector<std::string>> cells(t.rows());
    for (std::size_t c = 0; c < t.names.size(); ++c) width[c] = t.names[c].size();
    for (std::size_t r = 0; r < t.rows(); ++r)
        for (std::size_t c = 0; c < t.names.size(); ++c) {
            const Real v = t.columns[c][r];
            std::string s;
            if (std::isnan(v))
                s = "-";
            else if (v == std::floor(v) && std::abs(v) < 1e9)
                s = fmt::format("{}", (long long)v);
            else
                s = fmt::format("{:.4g}", v);
            width[c] = std::max(width[c], s.size());
            cells[r].push_back(s);
        }
    std::string out;
    for (std::size_t c = 0; c < t.names.size(); ++c)
        out += fmt::format("{}{:>{}}", c ? "  " : "", t.names[c], width[c]);
    out += "\n";
    for (const auto &row : cells) {
        for (std::size_t c = 0; c < row.size(); ++c)
            out += fmt::format("{}{:>{}}", c ? "  " : "", row[c], width[c]);
        out += "\n";
    }
    return out;
}

} // namespace particula::run
