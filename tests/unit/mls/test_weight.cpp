#include <gtest/gtest.h>

#include <cmath>

#include "particula/core/error.hpp"
#include "particula/mls/weight.hpp"

using namespace particula;
using namespace particula::mls;

TEST(MlsWeight, ValuesFromTheirDefinitions) {
    EXPECT_DOUBLE_EQ(Weight::wendland()(0), 1);
    EXPECT_DOUBLE_EQ(Weight::wendland()(0.5), std::pow(0.5, 4) * 3);
    EXPECT_DOUBLE_EQ(Weight::wendland()(1), 0);
    EXPECT_DOUBLE_EQ(Weight::inverse_power(2, 0.1)(0.4), 1 / (0.5 * 0.5));
    EXPECT_DOUBLE_EQ(Weight::exponential(3)(0.5), std::exp(-1.5));
    EXPECT_DOUBLE_EQ(Weight::gaussian(4)(0.5), std::exp(-1.0));
}

TEST(MlsWeight, CompactSupportAndDecreasing) {
    for (const Weight w :
         {Weight::wendland(), Weight::inverse_power(), Weight::exponential(), Weight::gaussian()}) {
        EXPECT_EQ(w(1.0001), 0) << to_string(w.kind);
        Real prev = w(0);
        EXPECT_TRUE(std::isfinite(prev));
        for (int i = 1; i <= 100; ++i) {
            const Real v = w(Real(i) / 100);
            EXPECT_LE(v, prev) << to_string(w.kind) << " at q = " << Real(i) / 100;
            prev = v;
        }
        EXPECT_GT(w(0.99), 0) << to_string(w.kind);
    }
}

TEST(MlsWeight, NamesRoundTrip) {
    for (const auto &name : weight_kind_names())
        EXPECT_EQ(to_string(weight_kind_from_name(name)), name);
    EXPECT_THROW(weight_kind_from_name("cubic"), InputError);
}
