#pragma once
// A TOML writer whose numbers parse back to the same double (shortest round-trip form).
#include <map>
#include <string>
#include <vector>

#include <toml.hpp>

namespace particula::io {

using TomlValue = toml::basic_value<toml::discard_comments, std::map, std::vector>;

/// `root` (a table) as a TOML document: its scalars and arrays first, then one [section] per
/// sub-table, in key order. Floating-point numbers are written in the shortest form that reads
/// back to the same double, so that the document reproduces the values exactly.
std::string write_toml(const TomlValue &root);

/// One floating-point number as TOML: shortest round-trip digits, always with '.' or an
/// exponent (so that it reads back as a float), inf and nan spelled as TOML spells them.
std::string toml_float(double v);

} // namespace particula::io
