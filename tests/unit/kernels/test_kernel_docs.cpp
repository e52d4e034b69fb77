// The kernel table of docs/methods/kernels.md against the kernel list: one row per kernel of
// AllKernels in list order, with the kernel's support, sigma in 1/2/3D, default_eta and the
// neighbour number (4 pi / 3)(support eta)^3 that follows from them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "particula/kernels/kernels.hpp"

using namespace particula;
using namespace particula::kernels;

namespace {

std::string trim(const std::string &s) {
    const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// The cells of a Markdown table row "| a | b |".
std::vector<std::string> cells(const std::string &row) {
    std::vector<std::string> out;
    std::size_t at = 1;
    for (std::size_t next; (next = row.find('|', at)) != std::string::npos; at = next + 1)
        out.push_back(trim(row.substr(at, next - at)));
    return out;
}

// The rows of the table whose header starts with "| name | `support` |".
std::vector<std::vector<std::string>> kernel_table() {
    std::ifstream in(std::string(PARTICULA_SOURCE_DIR) + "/docs/methods/kernels.md");
    std::vector<std::vector<std::string>> rows;
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        if (line.rfind("| name | `support` |", 0) == 0) {
            inside = true;
            std::getline(in, line); // the |---| line
            continue;
        }
        if (inside && line.rfind("|", 0) != 0) break;
        if (inside) rows.push_back(cells(line));
    }
    return rows;
}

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
    const auto rows = kernel_table();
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
            ASSERT_TRUE(documented) << name << ": '" << row[3 + d] << "' is not a/b, a/pi, a/(b pi)";
            EXPECT_DOUBLE_EQ(*documented, sigmas[d]) << name << " D=" << d + 1;
        }
        EXPECT_EQ(std::stod(row[6]), eta) << name;
        const Real neighbours = 4 * std::numbers::pi / 3 * std::pow(support * eta, 3);
        EXPECT_EQ(std::stoi(row[7]), std::lround(neighbours)) << name;
    }
}
