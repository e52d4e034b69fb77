#pragma once
// Weight functions of the moving-least-squares fit, as functions of the scaled distance
// q = |x_i - x_0| / R in [0, 1], R being the support radius of the fit.
#include <string>
#include <string_view>
#include <vector>

#include "particula/core/types.hpp"

namespace particula::mls {

enum class WeightKind {
    inverse_power, ///< (q + epsilon)^-alpha: the lecture's r^-alpha, regularised at the centre
    exponential,   ///< exp(-alpha q): the lecture's exp(-alpha r), truncated at q = 1
    wendland_c2,   ///< (1 - q)^4 (4 q + 1)
    gaussian,      ///< exp(-alpha q^2), truncated at q = 1 (alpha = 1/sigma^2)
};

/// A weight function with its shape parameter.  alpha is the exponent of the inverse power,
/// the decay rate of the exponential and 1/sigma^2 of the Gaussian; Wendland C2 has none.
/// Distances are scaled by the support radius, so that a stencil does not depend on the
/// particle spacing (the stencil of a scaled point set is the scaled stencil).
struct Weight {
    WeightKind kind = WeightKind::wendland_c2;
    Real alpha = 2;
    Real epsilon = 0.1; ///< regularisation of the inverse power at q = 0

    /// Weight at scaled distance q >= 0; zero for q > 1.
    Real operator()(Real q) const;

    static Weight wendland() { return {WeightKind::wendland_c2, 0, 0}; }
    static Weight inverse_power(Real alpha = 2, Real epsilon = 0.1) {
        return {WeightKind::inverse_power, alpha, epsilon};
    }
    static Weight exponential(Real alpha = 2) { return {WeightKind::exponential, alpha, 0}; }
    static Weight gaussian(Real alpha = 6.25) { return {WeightKind::gaussian, alpha, 0}; }
};

/// Names used in case files: "inverse_power", "exponential", "wendland_c2", "gaussian".
const std::vector<std::string> &weight_kind_names();
/// Parse a name from weight_kind_names(); throws InputError otherwise.
WeightKind weight_kind_from_name(std::string_view name);
std::string to_string(WeightKind kind);

} // namespace particula::mls
