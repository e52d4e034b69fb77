#include "particula/run/registry.hpp"

#include <fmt/format.h>

#include "particula/methods/characteristics/factory.hpp"
#include "particula/methods/characteristics/keys.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/conservation_law/keys.hpp"
#include "particula/methods/finite_volume/factory.hpp"
#include "particula/methods/finite_volume/keys.hpp"
#include "particula/methods/shallow_water/factory.hpp"
#include "particula/methods/shallow_water/keys.hpp"
#include "particula/methods/sph/factory.hpp"
#include "particula/methods/sph/keys.hpp"

// One include of its factory and keys and one entry per method; nothing else in the program
// names a method.

namespace particula::run {

const std::vector<MethodEntry> &methods() {
    static const std::vector<MethodEntry> entries = {
        {"characteristics",
         "characteristic particles for the continuity equation rho_t + (v(x) rho)_x = 0 (1D)",
         characteristics::make_characteristics, characteristics::keys},
        {"conservation_law",
         "Farjoun-Seibold exactly conservative particles for u_t + f(u)_x = 0 (1D)",
         conservation_law::make_conservation_law, conservation_law::keys},
        {"finite_volume", "Godunov/MUSCL/SSP-RK2 finite volumes for u_t + f(u)_x = 0 (1D)",
         finite_volume::make_finite_volume, finite_volume::keys},
        {"shallow_water",
         "Lagrangian particles for shallow water (1D): conservative, or MLS derivatives",
         shallow_water::make_shallow_water, shallow_water::keys},
        {"sph", "smoothed particle hydrodynamics for the compressible Euler equations (1D/2D/3D)",
         sph::make_sph, sph::keys},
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
