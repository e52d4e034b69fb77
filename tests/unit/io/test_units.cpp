// The unit system of a case: cgs factors of SI and cgs units, the factor of a field from its
// dimensions, SWIFT's unit expression, and the rule "all three physical or all dimensionless".
#include <gtest/gtest.h>

#include "particula/core/error.hpp"
#include "particula/core/fields.hpp"
#include "particula/io/units.hpp"

using namespace particula;

TEST(Units, TheDefaultIsDimensionlessWithFactorsOne) {
    const io::UnitSystem u;
    EXPECT_TRUE(u.dimensionless());
    EXPECT_EQ(u.describe(), "dimensionless");
    EXPECT_EQ(u.cgs_factor(fields::densities.units), 1.0);
    EXPECT_EQ(u.cgs_expression(fields::densities.units), "U_M U_L^-3  [ g cm^-3 ]");
    EXPECT_EQ(u.cgs_expression(fields::jacobians.units), "[ - ]");
}

TEST(Units, SiUnitsConvertByThePowersOfTheirDimensions) {
    const auto si = io::make_unit_system("m", "kg", "s");
    EXPECT_EQ(si.describe(), "m kg s");
    EXPECT_EQ(si.cgs_factor(fields::coordinates.units), 100.0);
    EXPECT_EQ(si.cgs_factor(fields::masses.units), 1000.0);
    EXPECT_DOUBLE_EQ(si.cgs_factor(fields::densities.units), 1e-3);        // kg/m^3 in g/cm^3
    EXPECT_DOUBLE_EQ(si.cgs_factor(fields::internal_energies.units), 1e4); // m^2/s^2
    EXPECT_DOUBLE_EQ(si.cgs_factor(fields::pressures.units), 10.0);        // Pa in Ba
    EXPECT_EQ(si.cgs_factor(fields::viscosity_parameters.units), 1.0);
    EXPECT_EQ(si.cgs_expression(fields::velocities.units), "U_L U_t^-1  [ cm s^-1 ]");
}

TEST(Units, MixingDimensionlessAndPhysicalUnitsIsRefused) {
    EXPECT_THROW(io::make_unit_system("m", "dimensionless", "dimensionless"), InputError);
    EXPECT_THROW(io::make_unit_system("furlong", "kg", "s"), InputError);
    EXPECT_NO_THROW(io::make_unit_system("cm", "g", "s"));
}
