// The kernel table of docs/methods/kernels.md against the kernel list: one row per kernel of
// AllKernels in list order, with the kernel's support, sigma in 1/2/3D, default_eta and the
// neighbour number (4 pi / 3)(support eta)^3 that follows from them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "../../docs_table.hpp"
#include "particula/kernels/kernels.hpp"

using namespace particula;
using namespace particula::kernels;

namespace {

// A normalisation as the table writes it: "2/3", "1/pi", "10/(7 pi)".
std::optional<Real> fraction(const std::string &text) {
    std::smatch m;
    const Real pi = std::numbers::pi;
    if (std::regex_match(text, m, std::regex(R"((\d+)/(\d+))")))
        return std::stod(m[1]) / std::stod(m[2]);
    if (std::regex_match(text, m, std::regex(R"((\d+)/pi)"))) return std::stod(m[1]) / pi;
    if (std::regex_match(text, m, std::regex(R"((\d+)/\((\d+) pi\))")))
        return std::stod(m[1]) / (std::stod(m[2]) * pi);
    return std::nullopt;
}

template <int D>
Real sigma_of(KernelKind kind) {
    return with_kernel<D>(kind, [](auto k) { return decltype(k)::sigma(); });
}

} // namespace

TEST(KernelDocs, TableRowPerKernelOfTheList) {
    const auto rows = docs_test::table("docs/methods/kernels.md", "| name | `support` |");
    ASSERT_EQ(rows.size(), AllKernels::size) << "docs/methods/kernels.md: one row per kernel";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto &row = rows[i];
        const KernelKind kind{i};
        const std::string name(kernel_name(kind));
        ASSERT_EQ(row.size(), 8u) << name;
        EXPECT_EQ(row[0].rfind("`" + name + "`", 0), 0u) << row[0] << " should be " << name;
        const Real support = with_kernel<1>(kind, [](auto k) { return decltype(k)::support; });
        const Real eta = with_kernel<1>(kind, [](auto k) { return decltype(k)::default_eta; });
        EXPECT_EQ(std::stod(row[1]), support) << name;
        const Real sigmas[3] = {sigma_of<1>(kind), sigma_of<2>(kind), sigma_of<3>(kind)};
        for (std::size_t d = 0; d < 3; ++d) {
            const auto documented = fraction(row[3 + d]);
            ASSERT_TRUE(documented)
                << name << ": '" << row[3 + d] << "' is not a/b, a/pi, a/(b pi)";
            EXPECT_DOUBLE_EQ(*documented, sigmas[d]) << name << " D=" << d + 1;
        }
        EXPECT_EQ(std::stod(row[6]), eta) << name;
        const Real neighbours = 4 * std::numbers::pi / 3 * std::pow(support * eta, 3);
        EXPECT_EQ(std::stoi(row[7]), std::lround(neighbours)) << name;
    }
}
