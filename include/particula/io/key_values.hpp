#pragma once
// The values of keys already read (a Config's resolved keys, or the values `particula keys`
// prints), for defaults, bounds and conditions that depend on other keys.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "particula/core/types.hpp"

namespace particula::io {

/// One value of a key: what a TOML value holds for the key types of a case file.
using KeyValue = std::variant<bool, std::int64_t, Real, std::string, std::vector<Real>>;

/// The value as a case file writes it: 1.5, 3, true, "text", [1, 2].
std::string to_toml(const KeyValue &value);
/// The value as a message shows it: strings without quotes.
std::string to_text(const KeyValue &value);

class KeyValues {
public:
    virtual ~KeyValues() = default;
    /// The value read for `key`, if it was read.
    virtual std::optional<KeyValue> value(std::string_view key) const = 0;
    /// Whether the case gives `key` (rather than leaving it to its default).
    virtual bool given(std::string_view key) const { return value(key).has_value(); }

    // Typed views; a key that was not read gives `fallback`, or throws std::logic_error (a
    // table whose default needs a key it has not read yet).  Numbers may be constant
    // expressions ("2*pi").
    Real real(std::string_view key, std::optional<Real> fallback = std::nullopt) const;
    std::int64_t integer(std::string_view key,
                         std::optional<std::int64_t> fallback = std::nullopt) const;
    bool boolean(std::string_view key, std::optional<bool> fallback = std::nullopt) const;
    std::string string(std::string_view key,
                       std::optional<std::string> fallback = std::nullopt) const;
    std::vector<Real> reals(std::string_view key) const;
};

} // namespace particula::io
