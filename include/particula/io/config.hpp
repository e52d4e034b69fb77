#pragma once
// Case files: TOML (toml11) read through typed getters.  Every key a getter reads is recorded,
// with the default it used, in the resolved configuration (written as case.toml of a run); after
// the method is built, any key nobody read is an error: a key of a declared table (keys.hpp)
// that is unused under the current choices names the choice that enables it, any other is an
// unknown key.  Messages name the file, the line, the key and what is allowed.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"
#include "particula/expr/expression.hpp"
#include "particula/io/key_values.hpp"

namespace particula::io {

/// Allowed range of a number.  Bounds::positive() is (0, inf), Bounds::at_least(1) is [1, inf).
struct Bounds {
    Real lo = -std::numeric_limits<Real>::infinity();
    Real hi = std::numeric_limits<Real>::infinity();
    bool lo_open = false;
    bool hi_open = false;

    static Bounds any() { return {}; }
    static Bounds positive() { return {0, std::numeric_limits<Real>::infinity(), true, false}; }
    static Bounds non_negative() {
        return {0, std::numeric_limits<Real>::infinity(), false, false};
    }
    static Bounds at_least(Real v) {
        return {v, std::numeric_limits<Real>::infinity(), false, false};
    }
    static Bounds above(Real v) { return {v, std::numeric_limits<Real>::infinity(), true, false}; }
    static Bounds between(Real a, Real b) { return {a, b, false, false}; }
    bool contains(Real v) const;
    std::string describe() const; ///< "> 0", "in [0, 1]", ...
};

class KeyTable;

class Config {
public:
    /// Parse a case file; `overrides` are "section.key=value" strings (TOML values; a bare word
    /// that is not valid TOML is taken as a string).  Throws InputError.
    static Config from_file(const std::filesystem::path &file,
                            const std::vector<std::string> &overrides = {});
    static Config from_string(std::string_view toml_text, std::string source_name = "<string>",
                              const std::vector<std::string> &overrides = {});

    Config(Config &&) noexcept;
    Config &operator=(Config &&) noexcept;
    ~Config();

    /// Name of the case: the file's stem.
    const std::string &name() const;
    const std::string &source() const; ///< file path as given

    bool has(std::string_view key) const;

    // Typed getters.  `key` is dotted ("time.end", "initial.left.rho").  Without a default the
    // key is required.  Reals accept integers and constant expressions ("2*pi").
    Real real(std::string_view key, std::optional<Real> def = std::nullopt, Bounds bounds = {});
    std::int64_t integer(std::string_view key, std::optional<std::int64_t> def = std::nullopt,
                         Bounds bounds = {});
    bool boolean(std::string_view key, std::optional<bool> def = std::nullopt);
    std::string string(std::string_view key, std::optional<std::string> def = std::nullopt);
    /// A string that must be one of `allowed`.
    std::string choice(std::string_view key, const std::vector<std::string> &allowed,
                       std::optional<std::string> def = std::nullopt);
    std::vector<Real> reals(std::string_view key,
                            std::optional<std::vector<Real>> def = std::nullopt,
                            Bounds bounds = {});
    /// An expression in the given variables ("sin(x)"); a number is accepted as a constant.
    expr::Expression expression(std::string_view key, const std::vector<std::string> &variables,
                                std::optional<std::string> def = std::nullopt);

    /// Throw InputError naming `key` (with its file and line when it was given).
    [[noreturn]] void fail(std::string_view key, std::string_view message) const;

    /// Throw InputError for the first key that was given but never read.
    void check_all_used() const;

    /// Make the keys of `table` known to check_all_used (a table declared twice counts once;
    /// tables are static, they outlive the Config).
    void declare(const KeyTable &table);
    const std::vector<const KeyTable *> &declared() const;

    /// The value a getter read for `key` (given or default), if it was read.
    std::optional<KeyValue> resolved_value(std::string_view key) const;
    /// The resolved values as KeyValues (for defaults and conditions of a key table).
    const KeyValues &values() const;

    /// The value a getter read for `key` (given or default), if it was read and is a number.
    std::optional<Real> resolved_real(std::string_view key) const;

    /// The resolved configuration (every key read, defaults included) as TOML text.
    std::string resolved_toml() const;

private:
    Config();
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace particula::io
