#pragma once
// The one table between an enum and the names a case file uses for it: to_string, parsing and
// the choices of a key all come from it.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace particula::io {

template <class E>
class EnumNames {
public:
    EnumNames(std::initializer_list<std::pair<E, const char *>> entries) {
        for (const auto &[value, name] : entries) m_entries.emplace_back(value, name);
    }

    /// The name of `value` (the first one listed for it).
    const std::string &name(E value) const {
        for (const auto &[v, n] : m_entries)
            if (v == value) return n;
        return m_entries.front().second; // unreachable for a complete table
    }

    std::optional<E> parse(std::string_view name) const {
        for (const auto &[v, n] : m_entries)
            if (n == name) return v;
        return std::nullopt;
    }

    /// The names in the order listed: the choices of a key.
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto &entry : m_entries) out.push_back(entry.second);
        return out;
    }

private:
    std::vector<std::pair<E, std::string>> m_entries;
};

} // namespace particula::io
