// The recipe "add a flux" of docs/architecture.md, followed once: a new value type (the cubic
// flux f = u^3/3, convex for u > 0 and concave for u < 0) and one entry in a flux list give its
// name, its place in the run-time variant and the typed tests' type list.
#include <array>
#include <string_view>
#include <type_traits>
#include <variant>

#include <gtest/gtest.h>

#include "particula/flux/flux.hpp"

using particula::Real;
using namespace particula::flux;

namespace {

struct CubicFlux {
    static constexpr std::string_view name = "cubic";
    static constexpr bool quadratic = false;
    static constexpr std::array<Real, 1> critical{0};
    static constexpr Jet jet(Real u) { return {u * u * u / 3, u * u, 2 * u, 2}; }
};

using WithCubic = FluxList<Burgers, Traffic, Quartic, BuckleyLeverett, CubicFlux>;

} // namespace

TEST(FluxRecipe, OneEntryGivesNameVariantAndTestTypes) {
    EXPECT_EQ(WithCubic::size, AllFluxes::size + 1);
    EXPECT_EQ(WithCubic::names.back(), "cubic");
    static_assert(WithCubic::contains<CubicFlux> && !AllFluxes::contains<CubicFlux>);
    // The run-time flux is a variant over the list: the new type is one of its alternatives and
    // evaluates through it like the value type.
    using Value = WithCubic::into<std::variant>;
    static_assert(std::variant_size_v<Value> == WithCubic::size);
    const Value v = CubicFlux{};
    const Jet j = std::visit([](const auto &f) { return f.jet(1.5); }, v);
    EXPECT_EQ(j, CubicFlux::jet(1.5));
    EXPECT_EQ(j[0], 1.125);
    // Every type of the list, in order (what the typed tests iterate over).
    std::size_t count = 0;
    bool last_is_cubic = false;
    WithCubic::for_each([&](auto type) {
        ++count;
        last_is_cubic = std::is_same_v<typename decltype(type)::type, CubicFlux>;
    });
    EXPECT_EQ(count, WithCubic::size);
    EXPECT_TRUE(last_is_cubic);
}
