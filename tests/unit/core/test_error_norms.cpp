#include "particula/core/error_norms.hpp"

#include <cmath>

#include <gtest/gtest.h>

using namespace particula;

TEST(ErrorNorms, WeightedNorms) {
    ErrorNorms n("rho");
    n.add(-2.0, 0.5);
    n.add(1.0, 1.5);
    const FieldError e = n.result();
    EXPECT_EQ(e.field, "rho");
    EXPECT_DOUBLE_EQ(e.l1, 0.5 * 2 + 1.5 * 1);
    EXPECT_DOUBLE_EQ(e.l2, std::sqrt(0.5 * 4 + 1.5 * 1));
    EXPECT_DOUBLE_EQ(e.linf, 2.0);
}

TEST(ErrorNorms, ANonFiniteErrorPoisonsEveryNorm) {
    ErrorNorms n("u");
    n.add(1.0, 1.0);
    n.add(std::nan(""), 1.0);
    n.add(0.5, 1.0);
    const FieldError e = n.result();
    EXPECT_TRUE(std::isnan(e.l1));
    EXPECT_TRUE(std::isnan(e.l2));
    EXPECT_TRUE(std::isnan(e.linf));
}
