// Kept apart from flux.cpp so that code using only the built-in fluxes does not pull in the
// expression compiler.
#include <fmt/format.h>

#include "particula/expr/expression.hpp"
#include "particula/flux/flux.hpp"

namespace particula::flux {

namespace {

/// The built-in flux F, given its parameter's value where it has one.
template <class F>
Flux make(std::optional<Real> parameter) {
    if constexpr (requires { F::parameter; })
        return F(parameter.value_or(F::default_parameter));
    else
        return F{};
}

} // namespace

std::optional<FluxParameter> Flux::parameter(std::string_view name) {
    std::optional<FluxParameter> found;
    AllFluxes::for_each([&](auto type) {
        using F = typename decltype(type)::type;
        if constexpr (requires { F::parameter; })
            if (F::name == name) found = FluxParameter{F::parameter, F::default_parameter};
    });
    return found;
}

Flux Flux::from_spec(std::string_view spec, std::optional<Real> parameter) {
    std::optional<Flux> named;
    AllFluxes::for_each([&](auto type) {
        using F = typename decltype(type)::type;
        if (F::name == spec) named = make<F>(parameter);
    });
    if (named) return *named;
    try {
        const expr::Expression e = expr::Expression::parse(spec, {"u"});
        return user([e](Real u) { return e.jet(u); }, std::string(spec));
    } catch (const InputError &err) {
        throw InputError(fmt::format("flux '{}' is neither {} nor an expression in u: {}", spec,
                                     fmt::join(AllFluxes::names, ", "), err.what()));
    }
}

} // namespace particula::flux
