#include "particula/mls/weight.hpp"

#include <cmath>

#include "particula/core/error.hpp"

namespace particula::mls {

Real Weight::operator()(Real q) const {
    if (q > 1) return 0;
    switch (kind) {
    case WeightKind::inverse_power:
        return std::pow(q + epsilon, -alpha);
    case WeightKind::exponential:
        return std::exp(-alpha * q);
    case WeightKind::wendland_c2: {
        const Real a = 1 - q;
        return a * a * a * a * (4 * q + 1);
    }
    case WeightKind::gaussian:
        return std::exp(-alpha * q * q);
    }
    return 0;
}

const std::vector<std::string> &weight_kind_names() {
    static const std::vector<std::string> names{"inverse_power", "exponential", "wendland_c2",
                                                "gaussian"};
    return names;
}

WeightKind weight_kind_from_name(std::string_view name) {
    if (name == "inverse_power") return WeightKind::inverse_power;
    if (name == "exponential") return WeightKind::exponential;
    if (name == "wendland_c2") return WeightKind::wendland_c2;
    if (name == "gaussian") return WeightKind::gaussian;
    throw InputError("mls: unknown weight '" + std::string(name) +
                     "'; allowed: inverse_power, exponential, wendland_c2, gaussian");
}

std::string to_string(WeightKind kind) {
    return weight_kind_names()[static_cast<std::size_t>(kind)];
}

} // namespace particula::mls
