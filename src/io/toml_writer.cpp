#include "toml_writer.hpp"

#include <cmath>

#include <fmt/format.h>

namespace particula::io {

namespace {

/// `s` as a TOML basic string, every control character escaped.
std::string toml_string(const std::string &s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\')
            out += '\\', out += c;
        else if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            out += fmt::format("\\u{:04x}", int(static_cast<unsigned char>(c)));
        else
            out += c;
    }
    return out + "\"";
}

std::string toml_key(const std::string &k) {
    constexpr const char *bare = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-";
    return !k.empty() && k.find_first_not_of(bare) == std::string::npos ? k : toml_string(k);
}

std::string inline_value(const TomlValue &v);

std::string inline_table(const TomlValue &v) {
    std::string out;
    for (const auto &[k, child] : v.as_table())
        out += (out.empty() ? "" : ", ") + toml_key(k) + " = " + inline_value(child);
    return "{" + (out.empty() ? out : " " + out + " ") + "}";
}

std::string inline_value(const TomlValue &v) {
    switch (v.type()) {
    case toml::value_t::boolean:
        return v.as_boolean() ? "true" : "false";
    case toml::value_t::integer:
        return fmt::format("{}", v.as_integer());
    case toml::value_t::floating:
        return toml_float(v.as_floating());
    case toml::value_t::string:
        return toml_string(v.as_string().str);
    case toml::value_t::array: {
        std::string out;
        for (const auto &item : v.as_array()) out += (out.empty() ? "" : ", ") + inline_value(item);
        return "[" + out + "]";
    }
    case toml::value_t::table:
        return inline_table(v);
    default:
        return toml::format(v); // dates and times: toml11's own form is exact
    }
}

void write_table(const TomlValue &t, const std::string &path, std::string &out) {
    std::string body;
    for (const auto &[k, child] : t.as_table())
        if (!child.is_table()) body += toml_key(k) + " = " + inline_value(child) + "\n";
    if (!path.empty() && !body.empty()) out += "\n[" + path + "]\n";
    out += body;
    for (const auto &[k, child] : t.as_table())
        if (child.is_table())
            write_table(child, path.empty() ? toml_key(k) : path + "." + toml_key(k), out);
}

} // namespace

std::string toml_float(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::string s = fmt::format("{}", v); // shortest digits that read back to v
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

std::string write_toml(const TomlValue &root) {
    std::string out;
    write_table(root, "", out);
    return out;
}

} // namespace particula::io
