#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "particula/io/config.hpp"
#include "particula/methods/finite_volume/factory.hpp"
#include "particula/methods/finite_volume/solver.hpp"
#include "particula/problems/scalar_problem.hpp"

using particula::Real;
using namespace particula::finite_volume;

namespace {

FvSolver make(const std::string &u0, std::size_t n, Limiter lim, Real cfl, bool periodic = true) {
    auto cfg = particula::io::Config::from_string(fmt::format(R"toml(
[equation]
flux = "burgers"
[domain]
xmin = -1
xmax = 1
periodic = {}
[initial]
u = "{}"
)toml",
                                                              periodic, u0));
    return FvSolver(particula::problems::read_scalar_problem(cfg), n, lim, cfl);
}

Real run_error(FvSolver s, Real t) {
    while (s.time() < t) s.step(t);
    EXPECT_DOUBLE_EQ(s.time(), t);
    return s.error().l1;
}

} // namespace

TEST(FvSolver, PeriodicMassIsConserved) {
    FvSolver s = make("0.5 + sin(pi*x)", 200, Limiter::minmod, 0.9);
    const Real m0 = s.mass();
    while (s.time() < 1.0) {
        s.step(1.0);
        ASSERT_NEAR(s.mass(), m0, 1e-13 * std::abs(m0));
    }
}

TEST(FvSolver, BoundedMassBalanceIsConserved) {
    FvSolver s = make("1.5 + 0.5*sin(pi*x)", 100, Limiter::mc, 0.45, false);
    const Real b0 = s.mass_balance();
    while (s.time() < 0.5) s.step(0.5);
    EXPECT_NEAR(s.mass_balance(), b0, 1e-13 * std::abs(b0));
}

TEST(FvSolver, SecondOrderOnSmoothDataFirstOrderGodunov) {
    // Smooth Burgers data (breaking at t = 1/(0.1 pi)): order 2 with limiters, 1 without.
    const std::string u0 = "1.5 + 0.1*sin(pi*x)";
    for (auto [lim, cfl, lo, hi] :
         {std::tuple{Limiter::minmod, 0.9, 1.8, 2.3}, std::tuple{Limiter::mc, 0.45, 1.8, 2.3},
          std::tuple{Limiter::none, 0.9, 0.8, 1.2}}) {
        const Real e1 = run_error(make(u0, 400, lim, cfl), 0.5);
        const Real e2 = run_error(make(u0, 800, lim, cfl), 0.5);
        ASSERT_TRUE(std::isfinite(e1) && std::isfinite(e2));
        const Real order = std::log2(e1 / e2);
        EXPECT_GT(order, lo) << int(lim);
        EXPECT_LT(order, hi) << int(lim);
    }
}

TEST(FvSolver, GodunovFluxGivesTheTransonicFan) {
    // uL = -1, uR = 2: without an entropy fix a Roe flux would keep the jump; Godunov does not.
    auto cfg = particula::io::Config::from_string(R"toml(
[domain]
xmin = -3
xmax = 3
[initial]
kind = "riemann"
left = -1
right = 2
x0 = 0
)toml");
    FvSolver s(particula::problems::read_scalar_problem(cfg), 600, Limiter::minmod, 0.9);
    while (s.time() < 1) s.step(1);
    const Real e = s.error().l1;
    ASSERT_TRUE(std::isfinite(e));
    EXPECT_LT(e, 0.02); // an expansion shock would leave an O(1) error over the fan
}

TEST(FvSolver, WithoutAnExactSolutionTheErrorIsNaN) {
    auto cfg = particula::io::Config::from_string(R"toml(
[equation]
flux = "burgers"
[domain]
xmin = -1
xmax = 1
periodic = true
[initial]
u = "sin(pi*x)"
[exact]
kind = "none"
)toml");
    const FvSolver s(particula::problems::read_scalar_problem(cfg), 100, Limiter::minmod, 0.9);
    ASSERT_FALSE(s.problem().has_exact());
    const auto e = s.error();
    EXPECT_TRUE(std::isnan(e.l1) && std::isnan(e.l2) && std::isnan(e.linf));
}
