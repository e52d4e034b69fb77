#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

std::string to_string(Scheme s) { return s == Scheme::gradh ? "gradh" : "lecture"; }

std::string to_string(ViscositySwitch s) {
    switch (s) {
    case ViscositySwitch::none:
        return "none";
    case ViscositySwitch::morris_monaghan:
        return "morris_monaghan";
    case ViscositySwitch::cullen_dehnen:
        return "cullen_dehnen";
    }
    return "none";
}

} // namespace particula::sph
