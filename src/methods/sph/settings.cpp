#include "particula/methods/sph/settings.hpp"

#include "particula/methods/sph/keys.hpp"

namespace particula::sph {

std::string to_string(Scheme s) { return scheme_names().name(s); }

std::string to_string(ViscositySwitch s) { return viscosity_switch_names().name(s); }

} // namespace particula::sph
