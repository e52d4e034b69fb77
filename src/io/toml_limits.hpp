#pragma once
// Limits a case file is checked against before and after parsing, so that hostile or mistaken
// input is refused with a clear message instead of exhausting the parser's stack or failing late.
#include <cstddef>
#include <string>
#include <string_view>

#include "toml_writer.hpp"

namespace particula::io {

/// Arrays and inline tables may nest at most this deep (the parser recurses once per level).
inline constexpr std::size_t max_toml_nesting = 64;
/// Strings may be at most this long (HDF5 attributes, where the resolved case is stored, hold
/// 64 KiB).
inline constexpr std::size_t max_string_bytes = 60000;

/// InputError "<source>:<line>: ... nested deeper than 64 levels" when `text` nests arrays or
/// inline tables deeper than max_toml_nesting (strings and comments skipped). Runs before parsing.
void check_toml_nesting(std::string_view text, const std::string &source);

/// The dotted key of the first string in `root` longer than max_string_bytes, or "".
std::string find_long_string(const TomlValue &root, const std::string &prefix = "");

} // namespace particula::io
