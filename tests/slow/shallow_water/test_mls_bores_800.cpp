// The MLS scheme's dam breaks at N = 800 (the verification test runs N = 400): every wet ratio
// and the dry bed to the end, the bore within two local spacings; without overshoot (1 %) with
// the TVD-bounded dissipation.
#include <gtest/gtest.h>

#include "../../verification/shallow_water/mls_bores.hpp"

using namespace particula::shallow_water;

TEST(ShallowWaterMlsBoresStudy, DamBreak10To5) { checks::check_mls_wet_dam_break(10, 5, 800); }
TEST(ShallowWaterMlsBoresStudy, DamBreak10To1) { checks::check_mls_wet_dam_break(10, 1, 800); }
TEST(ShallowWaterMlsBoresStudy, DamBreak1To01) { checks::check_mls_wet_dam_break(1, 0.1, 800); }
TEST(ShallowWaterMlsBoresStudy, DryDamBreak) { checks::check_mls_dry_dam_break(800); }

TEST(ShallowWaterMlsBoresStudy, DamBreak10To5WithoutOvershoot) {
    checks::check_mls_wet_dam_break(10, 5, 800, checks::without_overshoot(), 0.01);
}
TEST(ShallowWaterMlsBoresStudy, DamBreak10To1WithoutOvershoot) {
    checks::check_mls_wet_dam_break(10, 1, 800, checks::without_overshoot(), 0.01);
}
TEST(ShallowWaterMlsBoresStudy, DamBreak1To01WithoutOvershoot) {
    checks::check_mls_wet_dam_break(1, 0.1, 800, checks::without_overshoot(), 0.01);
}
