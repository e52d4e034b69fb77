#pragma once
// Keys declared once: every key a method reads has one entry in its method's table (name,
// type, default, bounds or choices, a one-line description, and when it is used).  The
// KeyReader reads keys through the Config getters with the table's defaults and bounds;
// Config::check_all_used names the choice that enables a key given but unused; `particula
// keys` prints a table as a commented case file.  Adding a key is one entry.
//
// A key may have several entries with the same name and type when its default or bounds differ
// between choices (initial.p0 of the SPH blast and of the Gresho vortex): each has its own
// condition, and at most one holds.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/io/enum_names.hpp"
#include "particula/io/key_values.hpp"

namespace particula::io {

enum class KeyType { real, integer, boolean, string, choice, reals, expression };

/// One clause of a condition: `key` has one of `values` (or, `negate`d, none of them), or
/// (`given`) the key is present in the case.
struct Clause {
    std::string key;
    std::vector<std::string> values;
    bool negate = false;
    bool given = false;
};

struct Key {
    std::string name; ///< dotted: "sph.viscosity.alpha"
    KeyType type = KeyType::real;
    std::optional<KeyValue> default_value; ///< empty: required (or optional, see below)
    /// A default found from keys read before (empty result: required); `default_text` says how.
    std::function<std::optional<KeyValue>(const KeyValues &)> default_from;
    std::string default_text;
    bool optional = false;     ///< no default: leaving the key out means `default_text`
    bool data_default = false; ///< the reader computes the default from data (`default_text`)
    Bounds bounds;
    std::function<Bounds(const KeyValues &)> bounds_from; ///< bounds found from keys read before
    std::string bounds_text;
    std::vector<std::string> choices;   ///< KeyType::choice
    std::vector<std::string> variables; ///< KeyType::expression
    std::string description;
    std::vector<Clause> when;        ///< every clause must hold for the key to be used
    std::optional<KeyValue> example; ///< required keys: the value `particula keys` prints

    static Key real(std::string name, std::optional<Real> def, Bounds bounds = {});
    static Key integer(std::string name, std::optional<std::int64_t> def, Bounds bounds = {});
    static Key boolean(std::string name, std::optional<bool> def);
    static Key string(std::string name, std::optional<std::string> def);
    static Key choice(std::string name, std::vector<std::string> choices,
                      std::optional<std::string> def);
    template <class E>
    static Key choice(std::string name, const EnumNames<E> &names,
                      std::type_identity_t<std::optional<E>> def) {
        return choice(std::move(name), names.names(),
                      def ? std::optional<std::string>(names.name(*def)) : std::nullopt);
    }
    static Key reals(std::string name, std::optional<std::vector<Real>> def, Bounds bounds = {});
    static Key expression(std::string name, std::vector<std::string> variables,
                          std::optional<std::string> def);

    Key &doc(std::string text);
    /// Used only when `key` is one of `values`.
    Key &used_when(std::string key, std::vector<std::string> values);
    /// Used only when `key` is none of `values`.
    Key &used_unless(std::string key, std::vector<std::string> values);
    /// Used only when `key` is given, or only when it is not.
    Key &used_when_given(std::string key);
    Key &used_unless_given(std::string key);
    Key &default_by(std::function<std::optional<KeyValue>(const KeyValues &)> f, std::string text);
    Key &bounds_by(std::function<Bounds(const KeyValues &)> f, std::string text);
    /// The default comes from the data the reader has built (the initial data at a boundary),
    /// given to KeyReader::real(key, value); `text` says what it is.
    Key &default_from_data(std::string text);
    /// No default: leaving the key out means `meaning` ("the automatic derivative").
    Key &optional_key(std::string meaning);
    Key &example_value(KeyValue v);
};

/// The keys of one method (or of the driver, or of data several methods share).
class KeyTable {
public:
    /// `includes`: tables whose keys are part of this one (listed before its own).
    KeyTable(std::string name, std::vector<Key> keys, std::vector<const KeyTable *> includes = {});

    const std::string &name() const { return m_name; }
    /// Every entry, the included tables' first.
    std::vector<const Key *> keys() const;
    /// The entries named `name` (empty if none).
    std::vector<const Key *> entries(std::string_view name) const;

private:
    std::string m_name;
    std::vector<Key> m_keys;
    std::vector<const KeyTable *> m_includes;
};

/// The driver's keys, common to every case: method, description, time.end, output.*.
const KeyTable &driver_keys();

/// The values a clause allows (a negated clause on a choice lists the other choices).
std::vector<std::string> allowed_values(const Clause &c,
                                        const std::vector<const KeyTable *> &tables);
/// "a, b or c"
std::string or_list(const std::vector<std::string> &items);

/// Whether every clause of `key.when` holds for the values read so far.
bool condition_holds(const Key &key, const KeyValues &values);
/// "sph.viscosity.switch is morris_monaghan or cullen_dehnen (it is none)": the first clause of
/// the entries of `name` that fails, with the value read; empty if no entry is named so.
std::string why_unused(const std::vector<const Key *> &entries, const KeyValues &values,
                       const std::vector<const KeyTable *> &tables);

/// Reads the keys of one table (and the driver's) from a case.  A key whose condition does not
/// hold gives its default without being read (so that a settings struct can be filled in one
/// pass); asking for a key that is not in the table, or an unused key without a fixed default,
/// is a programming error (std::logic_error).
class KeyReader {
public:
    KeyReader(Config &cfg, const KeyTable &table);

    Real real(std::string_view key);
    /// A key whose default the reader computes from its data (Key::default_from_data).
    Real real(std::string_view key, Real data_default);
    std::int64_t integer(std::string_view key);
    bool boolean(std::string_view key);
    std::string string(std::string_view key);
    std::string choice(std::string_view key);
    /// A choice whose names are known only at run time (the registered methods).
    std::string choice(std::string_view key, const std::vector<std::string> &allowed);
    template <class E>
    E choice(std::string_view key, const EnumNames<E> &names) {
        return *names.parse(choice(key));
    }
    std::vector<Real> reals(std::string_view key);
    expr::Expression expression(std::string_view key);

    bool has(std::string_view key) const { return m_cfg.has(key); }
    /// Whether the condition of `key` holds (so that reading it is allowed).
    bool used(std::string_view key) const;
    [[noreturn]] void fail(std::string_view key, std::string_view message) const {
        m_cfg.fail(key, message);
    }
    Config &config() { return m_cfg; }

private:
    struct Found {
        const Key *key;
        bool used; ///< its condition holds
    };
    Found entry(std::string_view key, KeyType type) const;
    /// The default of an entry whose condition does not hold.
    KeyValue unused_default(const Key &k) const;
    std::optional<KeyValue> default_of(const Key &k) const;
    Bounds bounds_of(const Key &k) const;

    Config &m_cfg;
    const KeyTable &m_table;
};

/// A table as a commented TOML case that runs as it is: every key with its default (required
/// ones with their example, marked "required"), choices or bounds and description, grouped by
/// section; keys unused under the printed choices and optional keys commented out.
std::string keys_toml(const KeyTable &table, std::string_view method);

} // namespace particula::io
