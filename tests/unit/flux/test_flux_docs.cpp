// The flux table of docs/methods/conservation_law.md against the flux list: one row per flux
// of AllFluxes in list order, whose formula (an equation.flux expression, the parameter at its
// default) has the flux's jet, and whose quadratic, f' = 0 and parameter columns are the flux's.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "../../docs_table.hpp"
#include "particula/expr/expression.hpp"
#include "particula/flux/flux.hpp"

using particula::Real;
using namespace particula::flux;
namespace docs_test = particula::docs_test;

namespace {

std::vector<Real> numbers(const std::string &list) {
    std::vector<Real> out;
    std::size_t at = 0;
    while (at < list.size()) {
        std::size_t used = 0;
        out.push_back(std::stod(list.substr(at), &used));
        at += used;
        while (at < list.size() && (list[at] == ',' || list[at] == ' ')) ++at;
    }
    return out;
}

template <class F>
void check_row(const std::vector<std::string> &row) {
    const F flux{};
    ASSERT_EQ(row.size(), 5u) << F::name;
    EXPECT_EQ(docs_test::code(row[0]), F::name);
    std::map<std::string, Real> constants;
    if constexpr (requires { F::parameter; }) {
        constants[std::string(F::parameter)] = F::default_parameter;
        const auto eq = row[4].find('=');
        ASSERT_NE(eq, std::string::npos) << F::name << ": the parameter is written `name` = value";
        EXPECT_EQ(docs_test::code(docs_test::trim(row[4].substr(0, eq))), F::parameter);
        EXPECT_EQ(numbers(row[4].substr(eq + 1)), std::vector{F::default_parameter}) << F::name;
    } else {
        EXPECT_EQ(row[4], "—") << F::name;
    }
    const auto formula =
        particula::expr::Expression::parse(docs_test::code(row[1]), {"u"}, constants);
    for (Real u : {-0.7, 0.1, 0.3, 0.55, 0.8, 1.6}) {
        const auto documented = formula.jet(u);
        const Jet j = flux.jet(u);
        for (std::size_t k = 0; k < 4; ++k)
            EXPECT_NEAR(documented[k], j[k], 1e-13 * (1 + std::abs(j[k])))
                << F::name << " u=" << u << " derivative " << k;
    }
    EXPECT_EQ(row[2], F::quadratic ? "yes" : "no") << F::name;
    EXPECT_EQ(numbers(row[3]), std::vector<Real>(F::critical.begin(), F::critical.end()))
        << F::name;
}

} // namespace

TEST(FluxDocs, TableRowPerFluxOfTheList) {
    const auto rows = docs_test::table("docs/methods/conservation_law.md", "| name | `f(u)` |");
    ASSERT_EQ(rows.size(), AllFluxes::size) << "docs/methods/conservation_law.md: one row per flux";
    std::size_t i = 0;
    AllFluxes::for_each([&](auto type) { check_row<typename decltype(type)::type>(rows[i++]); });
}
