#pragma once
// The registry from method name to factory: the one place where a method is chosen at run time.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"
#include "particula/io/keys.hpp"

namespace particula::run {

struct MethodEntry {
    std::string name;
    std::string summary;
    /// Build the simulation from a case; reads its keys through the Config getters.
    std::function<std::unique_ptr<Simulation>(io::Config &)> make;
    /// Every key the method reads (`particula keys METHOD`).
    const io::KeyTable &(*keys)();
};

const std::vector<MethodEntry> &methods();
const MethodEntry &find_method(const std::string &name);

} // namespace particula::run
