// The error norms of the particle method: the L1 and L2 norms of the function (reconstruction
// minus exact solution) over the domain, and the maximum over the quadrature points.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/simulation.hpp"
#include "particula/problems/scalar_problem.hpp"

using particula::Real;
using namespace particula::conservation_law;

namespace {

// Burgers, u = 1 | 0 at x = 0 on [-1, 1]: a shock at x = t/2.
particula::exact::ScalarProblem shock_problem() {
    auto cfg = particula::io::Config::from_string(R"toml(
[equation]
flux = "burgers"
[domain]
xmin = -1
xmax = 1
[initial]
kind = "riemann"
left = 1
right = 0
x0 = 0
)toml");
    return particula::problems::read_scalar_problem(cfg);
}

// The norms sum at most 8 Gauss points on each of at most 256 pieces (plus the split ones): the
// sum's round-off is bounded by that count times the unit round-off, relative to the result.
constexpr Real round_off = (8 * 260) * std::numeric_limits<Real>::epsilon();

} // namespace

TEST(SolutionError, NormsOfAPiecewiseConstantErrorAreExact) {
    // u = 0 against the shock at x = 0.2 (t = 0.4): |e| = 1 on [-1, 0.2), 0 beyond.  The
    // integration is split at the exact shock, so Gauss-Legendre is exact.
    const auto p = shock_problem();
    const std::vector<Node> zero{{-1, 0}, {1, 0}};
    const auto e = solution_error(p.flux, zero, p, 0.4);
    EXPECT_EQ(e.field, "u");
    EXPECT_NEAR(e.l1, 1.2, 1.2 * round_off);
    EXPECT_NEAR(e.l2, std::sqrt(1.2), std::sqrt(1.2) * round_off);
    EXPECT_EQ(e.linf, 1);
}

TEST(SolutionError, NormsOfTheInterpolantError) {
    // Burgers' interpolant is linear in x: u = (1 - x)/2 on [-1, 1].  Against the shock at 0.2,
    // |e| = (1 + x)/2 left of it and (1 - x)/2 right of it: L1 = 1.2^2/4 + 0.8^2/4 = 0.52,
    // L2^2 = (1.2^3 + 0.8^3)/12; the supremum 0.6 is approached at x = 0.2-, and the Gauss points
    // of the last piece before it (pieces at most L/256 long) come within that piece's length.
    const auto p = shock_problem();
    const std::vector<Node> line{{-1, 1}, {1, 0}};
    const auto e = solution_error(p.flux, line, p, 0.4);
    EXPECT_NEAR(e.l1, 0.52, 0.52 * round_off);
    const Real l2 = std::sqrt((1.2 * 1.2 * 1.2 + 0.8 * 0.8 * 0.8) / 12);
    EXPECT_NEAR(e.l2, l2, l2 * round_off);
    EXPECT_LT(e.linf, 0.6);
    EXPECT_GT(e.linf, 0.6 - 2.0 / 256 / 2);
}

TEST(SolutionError, ANonFiniteValuePoisonsEveryNorm) {
    const auto p = shock_problem();
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    const std::vector<Node> nodes{{-1, 0}, {0.5, 0}, {0.5, nan}, {1, nan}};
    const auto e = solution_error(p.flux, nodes, p, 0.4);
    EXPECT_TRUE(std::isnan(e.l1));
    EXPECT_TRUE(std::isnan(e.l2));
    EXPECT_TRUE(std::isnan(e.linf));
}
