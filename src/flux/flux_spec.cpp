// Kept apart from flux.cpp so that code using only the built-in fluxes does not pull in the
// expression compiler.
#include <fmt/format.h>

#include "particula/expr/expression.hpp"
#include "particula/flux/flux.hpp"

namespace particula::flux {

Flux Flux::from_spec(std::string_view spec, Real bl_a) {
    if (spec == "burgers") return burgers();
    if (spec == "traffic") return traffic();
    if (spec == "quartic") return quartic();
    if (spec == "buckley_leverett") return buckley_leverett(bl_a);
    try {
        const expr::Expression e = expr::Expression::parse(spec, {"u"});
        return user([e](Real u) { return e.jet(u); }, std::string(spec));
    } catch (const InputError &err) {
        throw InputError(fmt::format(
            "flux '{}' is neither burgers, traffic, quartic, buckley_leverett nor an expression "
            "in u: {}",
            spec, err.what()));
    }
}

} // namespace particula::flux
