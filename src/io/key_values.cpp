#include "particula/io/key_values.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "particula/expr/expression.hpp"

namespace particula::io {

namespace {

/// Shortest text that reads back as the same double, always with a point or an exponent so
/// that TOML reads it as a float.
std::string real_text(Real v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

std::string quoted(const std::string &s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

[[noreturn]] void not_read(std::string_view key, const char *what) {
    throw std::logic_error(fmt::format("key '{}' ({}) is needed before it was read", key, what));
}

} // namespace

std::string to_toml(const KeyValue &value) {
    struct Visitor {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(Real r) const { return real_text(r); }
        std::string operator()(const std::string &s) const { return quoted(s); }
        std::string operator()(const std::vector<Real> &v) const {
            std::string out = "[";
            for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + real_text(v[i]);
            return out + "]";
        }
    };
    return std::visit(Visitor{}, value);
}

std::string to_text(const KeyValue &value) {
    if (const auto *s = std::get_if<std::string>(&value)) return *s;
    if (const auto *r = std::get_if<Real>(&value)) return fmt::format("{}", *r);
    return to_toml(value);
}

Real KeyValues::real(std::string_view key, std::optional<Real> fallback) const {
    const auto v = value(key);
    if (!v) {
        if (fallback) return *fallback;
        not_read(key, "a number");
    }
    if (const auto *r = std::get_if<Real>(&*v)) return *r;
    if (const auto *i = std::get_if<std::int64_t>(&*v)) return Real(*i);
    if (const auto *s = std::get_if<std::string>(&*v)) return expr::evaluate_constant(*s);
    not_read(key, "a number");
}

std::int64_t KeyValues::integer(std::string_view key, std::optional<std::int64_t> fallback) const {
    const auto v = value(key);
    if (!v) {
        if (fallback) return *fallback;
        not_read(key, "an integer");
    }
    if (const auto *i = std::get_if<std::int64_t>(&*v)) return *i;
    if (const auto *r = std::get_if<Real>(&*v)) return std::int64_t(*r);
    not_read(key, "an integer");
}

bool KeyValues::boolean(std::string_view key, std::optional<bool> fallback) const {
    const auto v = value(key);
    if (v)
        if (const auto *b = std::get_if<bool>(&*v)) return *b;
    if (fallback) return *fallback;
    not_read(key, "a boolean");
}

std::string KeyValues::string(std::string_view key, std::optional<std::string> fallback) const {
    const auto v = value(key);
    if (v) return to_text(*v);
    if (fallback) return *fallback;
    not_read(key, "a string");
}

std::vector<Real> KeyValues::reals(std::string_view key) const {
    const auto v = value(key);
    if (v) {
        if (const auto *list = std::get_if<std::vector<Real>>(&*v)) return *list;
        return {real(key)}; // a single number is a list of one
    }
    not_read(key, "a list of numbers");
}

} // namespace particula::io
