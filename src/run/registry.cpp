#include "particula/run/registry.hpp"

#include <fmt/format.h>

// One include and one entry per method; nothing else in the program names a method.

namespace particula::run {

const std::vector<MethodEntry> &methods() {
    static const std::vector<MethodEntry> entries = {
    };
    return entries;
}

const MethodEntry &find_method(const std::string &name) {
    for (const auto &m : methods())
        if (m.name == name) return m;
    std::string names;
    for (const auto &m : methods()) names += (names.empty() ? "" : ", ") + m.name;
    throw InputError(fmt::format("unknown method '{}' (known: {})", name, names));
}

} // namespace particula::run
