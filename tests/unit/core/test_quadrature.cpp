#include "particula/core/quadrature.hpp"

#include <cmath>

#include <gtest/gtest.h>

using namespace particula;

TEST(Quadrature, Gauss8IsExactToDegree15) {
    for (int p = 0; p <= 15; ++p) {
        const Real a = -0.3, b = 1.7;
        const Real exact = (std::pow(b, p + 1) - std::pow(a, p + 1)) / (p + 1);
        EXPECT_NEAR(integrate_gauss8(a, b, [p](Real x) { return std::pow(x, p); }), exact,
                    1e-14 * std::max(1.0, std::abs(exact)))
            << "degree " << p;
    }
    // Degree 16 is not integrated exactly: the rule has 8 points, no more.
    const Real e16 = integrate_gauss8(-1, 1, [](Real x) { return std::pow(x, 16); }) - 2.0 / 17;
    EXPECT_GT(std::abs(e16), 1e-6);
}

TEST(Quadrature, SmoothFunctions) {
    EXPECT_NEAR(integrate_gauss8(0, 1, [](Real x) { return std::exp(x); }), std::exp(1.0) - 1,
                1e-15);
    Real wsum = 0;
    for_each_gauss8_point(2, 5, [&](Real, Real w) { wsum += w; });
    EXPECT_NEAR(wsum, 3.0, 1e-15);
}
