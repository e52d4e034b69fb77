#include <algorithm>

#include <fmt/format.h>

#include "commands.hpp"
#include "particula/io/keys.hpp"
#include "particula/run/registry.hpp"

namespace particula::cli {

int cmd_keys(const std::string &method, bool names_only) {
    if (method.empty()) {
        if (names_only) {
            for (const io::Key *k : io::driver_keys().keys()) fmt::print("{}\n", k->name);
            return 0;
        }
        fmt::print("Methods (particula keys METHOD prints every key of one as a case file):\n");
        for (const auto &m : run::methods()) fmt::print("  {:<18} {}\n", m.name, m.summary);
        return 0;
    }
    const io::KeyTable &table = run::find_method(method).keys();
    if (names_only) {
        // The method's own keys, each once (the driver's: particula keys --names).
        std::vector<std::string> seen;
        for (const io::Key *k : table.keys())
            if (std::find(seen.begin(), seen.end(), k->name) == seen.end()) {
                seen.push_back(k->name);
                fmt::print("{}\n", k->name);
            }
        return 0;
    }
    fmt::print("{}", io::keys_toml(table, method));
    return 0;
}

} // namespace particula::cli
