#include "toml_limits.hpp"

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::io {

namespace {

/// Skips a string starting at text[i] (a quote); returns the index after it, counting newlines.
std::size_t skip_string(std::string_view text, std::size_t i, std::size_t &line) {
    const char q = text[i];
    const bool multi = text.substr(i, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
    const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
    i += close.size();
    while (i < text.size()) {
        if (q == '"' && text[i] == '\\') {
            i += 2;
            continue;
        }
        if (text[i] == '\n') {
            ++line;
            if (!multi) return i; // an unterminated string: the parser reports it
        }
        if (text.substr(i, close.size()) == close) return i + close.size();
        ++i;
    }
    return i;
}

} // namespace

void check_toml_nesting(std::string_view text, const std::string &source) {
    std::size_t depth = 0, line = 1;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '"' || c == '\'') {
            i = skip_string(text, i, line);
            continue;
        }
        if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
            continue;
        }
        if (c == '\n') ++line;
        if (c == '[' || c == '{') {
            if (++depth > max_toml_nesting)
                throw InputError(fmt::format(
                    "{}:{}: not accepted: arrays or inline tables nested deeper than {} levels",
                    source, line, max_toml_nesting));
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
        ++i;
    }
}

std::string find_long_string(const TomlValue &v, const std::string &prefix) {
    if (v.is_string()) return v.as_string().str.size() > max_string_bytes ? prefix : "";
    if (v.is_array())
        for (const auto &item : v.as_array())
            if (auto k = find_long_string(item, prefix); !k.empty()) return k;
    if (v.is_table())
        for (const auto &[name, child] : v.as_table())
            if (auto k = find_long_string(child, prefix.empty() ? name : prefix + "." + name);
                !k.empty())
                return k;
    return "";
}

} // namespace particula::io
