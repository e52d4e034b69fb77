#pragma once
// The unit system of a case ([units] length, mass, time): the numbers of a case file and of its
// outputs are in these units.  Snapshots record it as SWIFT does: the cgs value of each unit in
// /Units and, per dataset, the factor that converts the stored values to cgs.  The default is
// dimensionless: every factor 1, and Header/UnitSystem says "dimensionless".
#include <string>
#include <vector>

#include "particula/core/fields.hpp"

namespace particula::io {

struct UnitSystem {
    std::string length = "dimensionless";
    std::string mass = "dimensionless";
    std::string time = "dimensionless";
    double length_cgs = 1; ///< one length unit in cm
    double mass_cgs = 1;   ///< one mass unit in g
    double time_cgs = 1;   ///< one time unit in s

    bool dimensionless() const { return length == "dimensionless"; }
    /// "dimensionless", or the three names ("m kg s").
    std::string describe() const;
    /// The factor that converts values of dimensions `d` to cgs.
    double cgs_factor(const Dimensions &d) const;
    /// SWIFT's "Expression for physical CGS units": "U_M U_L^-3  [ g cm^-3 ]".
    std::string cgs_expression(const Dimensions &d) const;
};

/// The names accepted for each unit ("dimensionless" first).
const std::vector<std::string> &length_unit_names();
const std::vector<std::string> &mass_unit_names();
const std::vector<std::string> &time_unit_names();

/// The unit system of the given names (each one of the lists above; "dimensionless" for all
/// three or for none).  Throws InputError naming what is wrong.
UnitSystem make_unit_system(const std::string &length, const std::string &mass,
                            const std::string &time);

} // namespace particula::io
