#include "particula/io/config.hpp"

#include <algorithm>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml.hpp>

#include "particula/io/keys.hpp"
#include "toml_limits.hpp"
#include "toml_writer.hpp"

namespace particula::io {

namespace {

using Value = TomlValue;

std::vector<std::string> split_key(std::string_view key) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        parts.emplace_back(
            key.substr(start, dot == std::string_view::npos ? key.size() - start : dot - start));
        if (dot == std::string_view::npos) break;
        start = dot + 1;
    }
    return parts;
}

std::string type_name(const Value &v) {
    switch (v.type()) {
    case toml::value_t::boolean:
        return "a boolean";
    case toml::value_t::integer:
        return "an integer";
    case toml::value_t::floating:
        return "a number";
    case toml::value_t::string:
        return "a string";
    case toml::value_t::array:
        return "an array";
    case toml::value_t::table:
        return "a table";
    default:
        return "a date or time";
    }
}

std::string format_real(Real v) { return fmt::format("{}", v); }

/// `text` for a one-line message: long --set values are cut, with their length given.
std::string abbreviated(std::string_view text) {
    if (text.size() <= 100) return std::string(text);
    return fmt::format("{}... ({} bytes)", text.substr(0, 60), text.size());
}

/// Edit distance (insertions, deletions, substitutions) for close-match suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}

std::optional<KeyValue> to_key_value(const Value &v) {
    if (v.is_boolean()) return v.as_boolean();
    if (v.is_integer()) return std::int64_t(v.as_integer());
    if (v.is_floating()) return Real(v.as_floating());
    if (v.is_string()) return v.as_string().str;
    if (v.is_array()) {
        std::vector<Real> out;
        for (const auto &item : v.as_array()) {
            if (item.is_floating())
                out.push_back(item.as_floating());
            else if (item.is_integer())
                out.push_back(Real(item.as_integer()));
            else if (item.is_string())
                out.push_back(expr::evaluate_constant(item.as_string().str));
            else
                return std::nullopt;
        }
        return out;
    }
    return std::nullopt;
}

} // namespace

bool Bounds::contains(Real v) const {
    if (std::isnan(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
}

std::string Bounds::describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi)
        return fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", format_real(lo), format_real(hi),
                           hi_open ? ")" : "]");
    if (has_lo) return fmt::format("{} {}", lo_open ? ">" : ">=", format_real(lo));
    if (has_hi) return fmt::format("{} {}", hi_open ? "<" : "<=", format_real(hi));
    return "a finite number";
}

struct Config::Impl {
    /// The resolved values seen through KeyValues (defaults and conditions of key tables).
    struct Resolved final : KeyValues {
        const Impl *impl = nullptr;
        std::optional<KeyValue> value(std::string_view key) const override {
            return impl->resolved_value(key);
        }
        bool given(std::string_view key) const override { return impl->find(key) != nullptr; }
    };

    std::string source;
    std::string name;
    Value root = Value(toml::table{});
    Value resolved = Value(toml::table{});
    std::set<std::string> used;
    std::map<std::string, std::string> overrides; ///< key -> the --set text that gave it
    std::vector<const KeyTable *> tables;         ///< declared keys
    Resolved values;

    Impl() { values.impl = this; }

    std::optional<KeyValue> resolved_value(std::string_view key) const {
        const Value *v = &resolved;
        for (const auto &part : split_key(key)) {
            if (!v->is_table()) return std::nullopt;
            auto it = v->as_table().find(part);
            if (it == v->as_table().end()) return std::nullopt;
            v = &it->second;
        }
        try {
            return to_key_value(*v);
        } catch (const expr::ExpressionError &) {
            return std::nullopt;
        }
    }

    /// " (did you mean 'time.end'?)" for the declared key closest to `key`, if close.
    std::string suggestion(const std::string &key) const {
        std::string best;
        std::size_t best_d = std::max<std::size_t>(2, key.size() / 5) + 1;
        for (const KeyTable *t : tables)
            for (const Key *k : t->keys()) {
                const std::size_t d = edit_distance(key, k->name);
                if (d < best_d) best_d = d, best = k->name;
            }
        return best.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", best);
    }

    /// Whether `key` is declared by a table, as a key or as a section holding keys.
    bool declared(const std::string &key) const {
        for (const KeyTable *t : tables)
            for (const Key *k : t->keys())
                if (k->name == key || k->name.rfind(key + ".", 0) == 0) return true;
        return false;
    }

    /// A required key is missing: when a section on its way holds an undeclared entry close
    /// to the missing component (a typo, "rigth" for "right"), name that entry instead.
    [[noreturn]] void missing(std::string_view key, std::string_view what) const {
        const auto parts = split_key(key);
        const Value *v = &root;
        std::string prefix;
        for (const auto &part : parts) {
            if (!v->is_table()) break;
            const auto &t = v->as_table();
            if (auto it = t.find(part); it != t.end()) {
                prefix += part + ".";
                v = &it->second;
                continue;
            }
            const std::size_t limit = std::max<std::size_t>(2, part.size() / 5);
            for (const auto &[given, child] : t)
                if (edit_distance(given, part) <= limit && !declared(prefix + given))
                    throw InputError(fmt::format("{}: unknown key '{}'; did you mean '{}'?",
                                                 where(prefix + given), given, part));
            break;
        }
        throw InputError(fmt::format("{}: missing required key '{}' ({})", source, key, what));
    }

    const Value *find(std::string_view key) const {
        const Value *v = &root;
        for (const auto &part : split_key(key)) {
            if (!v->is_table()) return nullptr;
            const auto &t = v->as_table();
            auto it = t.find(part);
            if (it == t.end()) return nullptr;
            v = &it->second;
        }
        return v;
    }

    std::string where(std::string_view key) const {
        auto ov = overrides.find(std::string(key));
        if (ov != overrides.end()) return fmt::format("--set {}", abbreviated(ov->second));
        if (const Value *v = find(key)) {
            const auto loc = v->location();
            if (loc.line() > 0 && loc.file_name() != "unknown file")
                return fmt::format("{}:{}", source, loc.line());
        }
        return source;
    }

    [[noreturn]] void fail(std::string_view key, std::string_view message) const {
        throw InputError(fmt::format("{}: key '{}': {}", where(key), key, message));
    }

    void record(std::string_view key, Value v) {
        used.insert(std::string(key));
        Value *t = &resolved;
        const auto parts = split_key(key);
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
            auto &table = t->as_table();
            auto it = table.find(parts[i]);
            if (it == table.end() || !it->second.is_table())
                it = table.insert_or_assign(parts[i], Value(toml::table{})).first;
            t = &it->second;
        }
        t->as_table().insert_or_assign(parts.back(), std::move(v));
    }

    void set(const std::vector<std::string> &parts, Value v, const std::string &text) {
        Value *t = &root;
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
            auto &table = t->as_table();
            auto it = table.find(parts[i]);
            if (it == table.end()) it = table.emplace(parts[i], Value(toml::table{})).first;
            if (!it->second.is_table())
                throw InputError(
                    fmt::format("--set {}: '{}' is not a table in {}", text, parts[i], source));
            t = &it->second;
        }
        t->as_table().insert_or_assign(parts.back(), std::move(v));
    }

    void apply_override(const std::string &text) {
        const auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(fmt::format("--set {}: expected section.key=value", text));
        std::string key = text.substr(0, eq);
        std::string value = text.substr(eq + 1);
        while (!key.empty() && key.back() == ' ') key.pop_back();
        for (const auto &part : split_key(key))
            if (part.empty()) throw InputError(fmt::format("--set {}: empty key component", text));
        Value v;
        check_toml_nesting(value, "--set " + abbreviated(text));
        try {
            std::istringstream in("v = " + value);
            auto parsed = toml::parse<toml::discard_comments, std::map, std::vector>(in, "--set");
            v = parsed.as_table().at("v");
        } catch (const std::exception &) {
            v = Value(value); // a bare word: take it as a string
        }
        set(split_key(key), std::move(v), text);
        overrides[key] = text;
    }

    void collect_unused(const Value &v, const std::string &prefix,
                        std::vector<std::string> &out) const {
        if (v.is_table() && (prefix.empty() || !used.count(prefix))) {
            for (const auto &[k, child] : v.as_table())
                collect_unused(child, prefix.empty() ? k : prefix + "." + k, out);
            return;
        }
        if (!used.count(prefix)) out.push_back(prefix);
    }
};

Config::Config() : m_impl(std::make_unique<Impl>()) {}
Config::Config(Config &&) noexcept = default;
Config &Config::operator=(Config &&) noexcept = default;
Config::~Config() = default;

Config Config::from_file(const std::filesystem::path &file,
                         const std::vector<std::string> &overrides) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the case file", file.string()));
    std::ostringstream text;
    text << in.rdbuf();
    Config c = from_string(text.str(), file.string(), overrides);
    c.m_impl->name = file.stem().string();
    return c;
}

Config Config::from_string(std::string_view toml_text, std::string source_name,
                           const std::vector<std::string> &overrides) {
    Config c;
    c.m_impl->source = source_name;
    c.m_impl->name = std::filesystem::path(source_name).stem().string();
    check_toml_nesting(toml_text, source_name);
    try {
        std::istringstream in{std::string(toml_text)};
        c.m_impl->root =
            toml::parse<toml::discard_comments, std::map, std::vector>(in, source_name);
    } catch (const toml::syntax_error &e) {
        // toml11's message spans several lines; keep its first line and the location.
        std::string msg = e.what();
        std::string first = msg.substr(0, msg.find('\n'));
        const auto loc = e.location();
        throw InputError(fmt::format(
            "{}:{}: not valid TOML: {}", source_name, loc.line(),
            first.substr(first.find(']') == std::string::npos ? 0 : first.find(']') + 1)));
    } catch (const std::exception &e) {
        throw InputError(fmt::format("{}: not valid TOML: {}", source_name, e.what()));
    }
    for (const auto &o : overrides) c.m_impl->apply_override(o);
    if (const std::string key = find_long_string(c.m_impl->root); !key.empty())
        c.fail(key,
               fmt::format("not accepted: strings may hold at most {} bytes", max_string_bytes));
    return c;
}

const std::string &Config::name() const { return m_impl->name; }
const std::string &Config::source() const { return m_impl->source; }

bool Config::has(std::string_view key) const { return m_impl->find(key) != nullptr; }

void Config::fail(std::string_view key, std::string_view message) const {
    m_impl->fail(key, message);
}

namespace {

/// An integer of the file: the parser saturates integers beyond 64 bits to the two extreme
/// values, so both are refused.
std::int64_t checked_integer(const Config &cfg, std::string_view key, const Value &v) {
    const std::int64_t i = v.as_integer();
    if (i == std::numeric_limits<std::int64_t>::max() ||
        i == std::numeric_limits<std::int64_t>::min())
        cfg.fail(key, fmt::format("{} is out of range: integers must lie strictly between -2^63 "
                                  "and 2^63 - 1",
                                  i));
    return i;
}

Real to_real(const Config &cfg, std::string_view key, const Value &v) {
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return static_cast<Real>(checked_integer(cfg, key, v));
    if (v.is_string()) {
        try {
            return expr::evaluate_constant(v.as_string().str);
        } catch (const expr::ExpressionError &e) {
            cfg.fail(key, fmt::format("not a number or constant expression: {}", e.what()));
        }
    }
    cfg.fail(key, fmt::format("expected a number, got {}", type_name(v)));
}

} // namespace

Real Config::real(std::string_view key, std::optional<Real> def, Bounds bounds) {
    const Value *v = m_impl->find(key);
    if (!v) {
        if (!def) m_impl->missing(key, fmt::format("a number {}", bounds.describe()));
        m_impl->record(key, Value(*def));
        return *def;
    }
    const Real r = to_real(*this, key, *v);
    if (!std::isfinite(r) || !bounds.contains(r))
        fail(key, fmt::format("{} is not allowed: must be {}", format_real(r), bounds.describe()));
    m_impl->record(key, *v);
    return r;
}

std::int64_t Config::integer(std::string_view key, std::optional<std::int64_t> def, Bounds bounds) {
    const Value *v = m_impl->find(key);
    if (!v) {
        if (!def) m_impl->missing(key, fmt::format("an integer {}", bounds.describe()));
        m_impl->record(key, Value(*def));
        return *def;
    }
    std::int64_t i = 0;
    if (v->is_integer()) {
        i = checked_integer(*this, key, *v);
    } else if (v->is_floating() && std::floor(v->as_floating()) == v->as_floating() &&
               std::abs(v->as_floating()) < 9e15)
        i = static_cast<std::int64_t>(v->as_floating());
    else
        fail(key, fmt::format("expected an integer, got {}", type_name(*v)));
    if (!bounds.contains(static_cast<Real>(i)))
        fail(key, fmt::format("{} is not allowed: must be {}", i, bounds.describe()));
    m_impl->record(key, Value(i));
    return i;
}

bool Config::boolean(std::string_view key, std::optional<bool> def) {
    const Value *v = m_impl->find(key);
    if (!v) {
        if (!def) m_impl->missing(key, "true or false");
        m_impl->record(key, Value(*def));
        return *def;
    }
    if (!v->is_boolean()) fail(key, fmt::format("expected true or false, got {}", type_name(*v)));
    m_impl->record(key, *v);
    return v->as_boolean();
}

std::string Config::string(std::string_view key, std::optional<std::string> def) {
    const Value *v = m_impl->find(key);
    if (!v) {
        if (!def) m_impl->missing(key, "a string");
        m_impl->record(key, Value(*def));
        return *def;
    }
    if (!v->is_string()) fail(key, fmt::format("expected a string, got {}", type_name(*v)));
    m_impl->record(key, *v);
    return v->as_string().str;
}

std::string Config::choice(std::string_view key, const std::vector<std::string> &allowed,
                           std::optional<std::string> def) {
    std::string list;
    for (const auto &a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    const Value *v = m_impl->find(key);
    if (!v && !def) m_impl->missing(key, "one of " + list);
    const std::string s = string(key, def);
    for (const auto &a : allowed)
        if (a == s) return s;
    fail(key, fmt::format("\"{}\" is not allowed: must be one of {}", s, list));
}

std::vector<Real> Config::reals(std::string_view key, std::optional<std::vector<Real>> def,
                                Bounds bounds) {
    const Value *v = m_impl->find(key);
    if (!v) {
        if (!def) m_impl->missing(key, "a list of numbers");
        toml::array arr;
        for (Real r : *def) arr.push_back(r);
        m_impl->record(key, Value(arr));
        return *def;
    }
    std::vector<Real> out;
    if (v->is_array()) {
        for (const auto &item : v->as_array()) {
            if (item.is_array()) { // a list of rows ([[x0, u0], [x1, u1]]) reads row by row
                for (const auto &e : item.as_array()) out.push_back(to_real(*this, key, e));
            } else {
                out.push_back(to_real(*this, key, item));
            }
        }
    } else {
        out.push_back(to_real(*this, key, *v)); // a single number is a list of one
    }
    for (Real r : out)
        if (!std::isfinite(r) || !bounds.contains(r))
            fail(key, fmt::format("{} is not allowed: every value must be {}", format_real(r),
                                  bounds.describe()));
    m_impl->record(key, *v);
    return out;
}

expr::Expression Config::expression(std::string_view key, const std::vector<std::string> &variables,
                                    std::optional<std::string> def) {
    const Value *v = m_impl->find(key);
    std::string text;
    if (!v) {
        if (!def)
            m_impl->missing(key, fmt::format("an expression in {}", fmt::join(variables, ", ")));
        text = *def;
        m_impl->record(key, Value(text));
    } else {
        if (v->is_string())
            text = v->as_string().str;
        else if (v->is_floating())
            text = fmt::format("{}", v->as_floating());
        else if (v->is_integer())
            text = fmt::format("{}", v->as_integer());
        else
            fail(key, fmt::format("expected an expression string, got {}", type_name(*v)));
        m_impl->record(key, *v);
    }
    try {
        return expr::Expression::parse(text, variables);
    } catch (const expr::ExpressionError &e) {
        fail(key, e.what());
    }
}

void Config::check_all_used() const {
    std::vector<std::string> unused;
    m_impl->collect_unused(m_impl->root, "", unused);
    if (unused.empty()) return;
    const std::string &key = unused.front();
    // A declared key that the current choices leave unused: name the choice that enables it.
    std::vector<const Key *> entries;
    bool used_here = false; // declared and used under these choices, yet nobody read it
    for (const KeyTable *t : m_impl->tables)
        for (const Key *k : t->entries(key)) {
            entries.push_back(k);
            used_here = used_here || condition_holds(*k, m_impl->values);
        }
    if (!entries.empty() && !used_here)
        throw InputError(fmt::format("{}: {} is used only when {}", m_impl->where(key), key,
                                     why_unused(entries, m_impl->values, m_impl->tables)));
    // Name the keys that are read in the same section, to help with typos.
    const auto dot = key.rfind('.');
    const std::string section = dot == std::string::npos ? "" : key.substr(0, dot + 1);
    std::string known;
    for (const auto &u : m_impl->used)
        if (u.rfind(section, 0) == 0 && u.find('.', section.size()) == std::string::npos)
            known += (known.empty() ? "" : ", ") + u.substr(section.size());
    m_impl->fail(key, fmt::format("unknown key{}{}", m_impl->suggestion(key),
                                  known.empty() ? std::string() : " (known here: " + known + ")"));
}

void Config::declare(const KeyTable &table) {
    auto &t = m_impl->tables;
    if (std::find(t.begin(), t.end(), &table) == t.end()) t.push_back(&table);
}

const std::vector<const KeyTable *> &Config::declared() const { return m_impl->tables; }

std::optional<KeyValue> Config::resolved_value(std::string_view key) const {
    return m_impl->resolved_value(key);
}

const KeyValues &Config::values() const { return m_impl->values; }

std::optional<Real> Config::resolved_real(std::string_view key) const {
    const Value *v = &m_impl->resolved;
    for (const auto &part : split_key(key)) {
        if (!v->is_table()) return std::nullopt;
        auto it = v->as_table().find(part);
        if (it == v->as_table().end()) return std::nullopt;
        v = &it->second;
    }
    if (v->is_floating()) return v->as_floating();
    if (v->is_integer()) return static_cast<Real>(v->as_integer());
    if (v->is_string()) {
        try {
            return expr::evaluate_constant(v->as_string().str);
        } catch (const expr::ExpressionError &) {
            return std::nullopt;
        }
    }
    return std::nullopt;
}

std::string Config::resolved_toml() const {
    std::ostringstream out;
    out << "# Resolved configuration of " << m_impl->source
        << ": every key the run read, defaults included.\n";
    out << write_toml(m_impl->resolved);
    return out.str();
}

} // namespace particula::io
