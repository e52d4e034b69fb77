#include "particula/io/units.hpp"

#include <cmath>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "particula/core/error.hpp"

namespace particula::io {

namespace {

struct UnitName {
    std::string_view name;
    double cgs;
};

// The value of each unit in cm, g and s.
constexpr UnitName length_units[] = {
    {"dimensionless", 1},         {"cm", 1}, {"m", 1e2}, {"km", 1e5}, {"au", 1.495978707e13},
    {"pc", 3.0856775814913673e18}};
constexpr UnitName mass_units[] = {
    {"dimensionless", 1}, {"g", 1}, {"kg", 1e3}, {"Msun", 1.98841e33}};
constexpr UnitName time_units[] = {{"dimensionless", 1}, {"s", 1}, {"yr", 3.15576e7}};

template <std::size_t N>
std::vector<std::string> unit_names_of(const UnitName (&units)[N]) {
    std::vector<std::string> out;
    for (const auto &u : units) out.emplace_back(u.name);
    return out;
}

template <std::size_t N>
double unit_cgs_of(const UnitName (&units)[N], const std::string &name, const char *what) {
    for (const auto &u : units)
        if (u.name == name) return u.cgs;
    throw InputError(fmt::format("units.{}: unknown unit '{}' (allowed: {})", what, name,
                                 fmt::join(unit_names_of(units), ", ")));
}

/// " U_L^-3" for the power -3 of "U_L"; nothing for 0, the name alone for 1.
std::string unit_power(std::string_view symbol, float exponent) {
    if (exponent == 0) return "";
    if (exponent == 1) return fmt::format(" {}", symbol);
    return fmt::format(" {}^{:g}", symbol, exponent);
}

} // namespace

const std::vector<std::string> &length_unit_names() {
    static const auto names = unit_names_of(length_units);
    return names;
}
const std::vector<std::string> &mass_unit_names() {
    static const auto names = unit_names_of(mass_units);
    return names;
}
const std::vector<std::string> &time_unit_names() {
    static const auto names = unit_names_of(time_units);
    return names;
}

std::string UnitSystem::describe() const {
    if (dimensionless()) return "dimensionless";
    return fmt::format("{} {} {}", length, mass, time);
}

double UnitSystem::cgs_factor(const Dimensions &d) const {
    return std::pow(mass_cgs, double(d.mass)) * std::pow(length_cgs, double(d.length)) *
           std::pow(time_cgs, double(d.time));
}

std::string UnitSystem::cgs_expression(const Dimensions &d) const {
    std::string symbols =
        unit_power("U_M", d.mass) + unit_power("U_L", d.length) + unit_power("U_t", d.time);
    std::string cgs =
        unit_power("g", d.mass) + unit_power("cm", d.length) + unit_power("s", d.time);
    if (symbols.empty()) return "[ - ]";
    return fmt::format("{}  [{} ]", symbols.substr(1), cgs);
}

UnitSystem make_unit_system(const std::string &length, const std::string &mass,
                            const std::string &time) {
    UnitSystem u{length, mass, time};
    u.length_cgs = unit_cgs_of(length_units, length, "length");
    u.mass_cgs = unit_cgs_of(mass_units, mass, "mass");
    u.time_cgs = unit_cgs_of(time_units, time, "time");
    const int none = int(length == "dimensionless") + int(mass == "dimensionless") +
                     int(time == "dimensionless");
    if (none != 0 && none != 3)
        throw InputError(
            fmt::format("give length, mass and time all in physical units or leave all three "
                        "dimensionless (got length = {}, mass = {}, time = {})",
                        length, mass, time));
    return u;
}

} // namespace particula::io
