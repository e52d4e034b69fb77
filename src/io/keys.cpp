#include "particula/io/keys.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace particula::io {

namespace {

Key make(std::string name, KeyType type, std::optional<KeyValue> def) {
    Key k;
    k.name = std::move(name);
    k.type = type;
    k.default_value = std::move(def);
    return k;
}

template <class T>
std::optional<KeyValue> wrap(const std::optional<T> &v) {
    return v ? std::optional<KeyValue>(*v) : std::nullopt;
}

const char *type_word(KeyType t) {
    switch (t) {
    case KeyType::real:
        return "a number";
    case KeyType::integer:
        return "an integer";
    case KeyType::boolean:
        return "a boolean";
    case KeyType::string:
        return "a string";
    case KeyType::choice:
        return "a choice";
    case KeyType::reals:
        return "a list of numbers";
    case KeyType::expression:
        return "an expression";
    }
    return "a value";
}

bool clause_holds(const Clause &c, const KeyValues &values) {
    if (c.given) return values.given(c.key) != c.negate;
    const auto v = values.value(c.key);
    if (!v) return false;
    const std::string text = to_text(*v);
    bool in = false;
    for (const auto &s : c.values) in = in || s == text;
    return in != c.negate;
}

} // namespace

std::string or_list(const std::vector<std::string> &items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i)
        out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
    return out;
}

std::vector<std::string> allowed_values(const Clause &c,
                                        const std::vector<const KeyTable *> &tables) {
    if (!c.negate) return c.values;
    for (const KeyTable *t : tables)
        for (const Key *k : t->entries(c.key))
            if (k->type == KeyType::choice) {
                std::vector<std::string> others;
                for (const auto &name : k->choices)
                    if (std::find(c.values.begin(), c.values.end(), name) == c.values.end())
                        others.push_back(name);
                return others;
            }
    return {"not " + or_list(c.values)};
}

Key Key::real(std::string name, std::optional<Real> def, Bounds bounds) {
    Key k = make(std::move(name), KeyType::real, wrap(def));
    k.bounds = bounds;
    return k;
}
Key Key::integer(std::string name, std::optional<std::int64_t> def, Bounds bounds) {
    Key k = make(std::move(name), KeyType::integer, wrap(def));
    k.bounds = bounds;
    return k;
}
Key Key::boolean(std::string name, std::optional<bool> def) {
    return make(std::move(name), KeyType::boolean, wrap(def));
}
Key Key::string(std::string name, std::optional<std::string> def) {
    return make(std::move(name), KeyType::string, wrap(def));
}
Key Key::choice(std::string name, std::vector<std::string> choices,
                std::optional<std::string> def) {
    Key k = make(std::move(name), KeyType::choice, wrap(def));
    k.choices = std::move(choices);
    return k;
}
Key Key::reals(std::string name, std::optional<std::vector<Real>> def, Bounds bounds) {
    Key k = make(std::move(name), KeyType::reals, wrap(def));
    k.bounds = bounds;
    return k;
}
Key Key::expression(std::string name, std::vector<std::string> variables,
                    std::optional<std::string> def) {
    Key k = make(std::move(name), KeyType::expression, wrap(def));
    k.variables = std::move(variables);
    return k;
}

Key &Key::doc(std::string text) {
    description = std::move(text);
    return *this;
}
Key &Key::used_when(std::string key, std::vector<std::string> values) {
    when.push_back({std::move(key), std::move(values), false, false});
    return *this;
}
Key &Key::used_unless(std::string key, std::vector<std::string> values) {
    when.push_back({std::move(key), std::move(values), true, false});
    return *this;
}
Key &Key::used_when_given(std::string key) {
    when.push_back({std::move(key), {}, false, true});
    return *this;
}
Key &Key::used_unless_given(std::string key) {
    when.push_back({std::move(key), {}, true, true});
    return *this;
}
Key &Key::default_from_data(std::string text) {
    data_default = true;
    default_text = std::move(text);
    return *this;
}
Key &Key::default_by(std::function<std::optional<KeyValue>(const KeyValues &)> f,
                     std::string text) {
    default_from = std::move(f);
    default_text = std::move(text);
    return *this;
}
Key &Key::bounds_by(std::function<Bounds(const KeyValues &)> f, std::string text) {
    bounds_from = std::move(f);
    bounds_text = std::move(text);
    return *this;
}
Key &Key::optional_key(std::string meaning) {
    optional = true;
    default_text = std::move(meaning);
    return *this;
}
Key &Key::example_value(KeyValue v) {
    example = std::move(v);
    return *this;
}

KeyTable::KeyTable(std::string name, std::vector<Key> keys, std::vector<const KeyTable *> includes)
    : m_name(std::move(name)), m_keys(std::move(keys)), m_includes(std::move(includes)) {
    // Entries that share a name must share the type and be told apart by a condition.
    const auto all = this->keys();
    for (std::size_t i = 0; i < all.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (all[i]->name == all[j]->name &&
                (all[i]->type != all[j]->type || all[i]->when.empty() || all[j]->when.empty()))
                throw std::logic_error(
                    fmt::format("key table {}: two unconditional or differently typed entries "
                                "for '{}'",
                                m_name, all[i]->name));
}

std::vector<const Key *> KeyTable::keys() const {
    std::vector<const Key *> out;
    for (const KeyTable *t : m_includes)
        for (const Key *k : t->keys()) out.push_back(k);
    for (const Key &k : m_keys) out.push_back(&k);
    return out;
}

std::vector<const Key *> KeyTable::entries(std::string_view name) const {
    std::vector<const Key *> out;
    for (const Key *k : keys())
        if (k->name == name) out.push_back(k);
    return out;
}

bool condition_holds(const Key &key, const KeyValues &values) {
    for (const Clause &c : key.when)
        if (!clause_holds(c, values)) return false;
    return true;
}

std::string why_unused(const std::vector<const Key *> &entries, const KeyValues &values,
                       const std::vector<const KeyTable *> &tables) {
    // The first failing clause of each entry; entries failing on the same key are merged
    // ("initial.kind is sedov, noh or gresho").
    struct Reason {
        std::string key;
        bool given = false;
        std::vector<std::string> allowed;
    };
    std::vector<Reason> reasons;
    for (const Key *k : entries)
        for (const Clause &c : k->when) {
            if (clause_holds(c, values)) continue;
            auto it = std::find_if(reasons.begin(), reasons.end(), [&](const Reason &r) {
                return r.key == c.key && r.given == c.given;
            });
            if (it == reasons.end()) it = reasons.insert(reasons.end(), {c.key, c.given, {}});
            if (!c.given)
                for (auto &v : allowed_values(c, tables))
                    if (std::find(it->allowed.begin(), it->allowed.end(), v) == it->allowed.end())
                        it->allowed.push_back(v);
            break;
        }
    std::vector<std::string> parts;
    for (const Reason &r : reasons) {
        if (r.given) {
            parts.push_back(fmt::format("{} is {}given", r.key, values.given(r.key) ? "not " : ""));
            continue;
        }
        const auto v = values.value(r.key);
        parts.push_back(fmt::format("{} is {} (it is {})", r.key, or_list(r.allowed),
                                    v ? to_text(*v) : std::string("unused too")));
    }
    return parts.empty() ? std::string("its conditions hold") : or_list(parts);
}

KeyReader::KeyReader(Config &cfg, const KeyTable &table) : m_cfg(cfg), m_table(table) {
    m_cfg.declare(driver_keys());
    m_cfg.declare(table);
}

KeyReader::Found KeyReader::entry(std::string_view key, KeyType type) const {
    auto entries = m_table.entries(key);
    if (entries.empty()) entries = driver_keys().entries(key);
    if (entries.empty())
        throw std::logic_error(
            fmt::format("key '{}' is not in the key table {}", key, m_table.name()));
    if (entries.front()->type != type &&
        !(type == KeyType::string && entries.front()->type == KeyType::choice))
        throw std::logic_error(fmt::format("key '{}' is {} in the key table {}", key,
                                           type_word(entries.front()->type), m_table.name()));
    for (const Key *k : entries)
        if (condition_holds(*k, m_cfg.values())) return {k, true};
    if (entries.size() > 1)
        throw std::logic_error(fmt::format("key '{}' read while none of its entries is used: {}",
                                           key,
                                           why_unused(entries, m_cfg.values(), m_cfg.declared())));
    return {entries.front(), false};
}

KeyValue KeyReader::unused_default(const Key &k) const {
    if (auto d = default_of(k)) return *d;
    throw std::logic_error(fmt::format("key '{}' has no default and is read while unused: {}",
                                       k.name, why_unused({&k}, m_cfg.values(), m_cfg.declared())));
}

std::optional<KeyValue> KeyReader::default_of(const Key &k) const {
    if (k.default_from) return k.default_from(m_cfg.values());
    return k.default_value;
}

Bounds KeyReader::bounds_of(const Key &k) const {
    return k.bounds_from ? k.bounds_from(m_cfg.values()) : k.bounds;
}

bool KeyReader::used(std::string_view key) const {
    auto entries = m_table.entries(key);
    if (entries.empty()) entries = driver_keys().entries(key);
    for (const Key *k : entries)
        if (condition_holds(*k, m_cfg.values())) return true;
    return false;
}

namespace {

template <class T>
std::optional<T> as(const std::optional<KeyValue> &v) {
    if (!v) return std::nullopt;
    if constexpr (std::is_same_v<T, Real>)
        if (const auto *i = std::get_if<std::int64_t>(&*v)) return Real(*i);
    return std::get<T>(*v);
}

} // namespace

Real KeyReader::real(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::real);
    if (!used) return *as<Real>(unused_default(*k));
    return m_cfg.real(key, as<Real>(default_of(*k)), bounds_of(*k));
}

Real KeyReader::real(std::string_view key, Real data_default) {
    const auto [k, used] = entry(key, KeyType::real);
    if (!k->data_default)
        throw std::logic_error(fmt::format("key '{}' takes its default from its table", key));
    return used ? m_cfg.real(key, data_default, bounds_of(*k)) : data_default;
}

std::int64_t KeyReader::integer(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::integer);
    if (!used) return *as<std::int64_t>(unused_default(*k));
    return m_cfg.integer(key, as<std::int64_t>(default_of(*k)), bounds_of(*k));
}

bool KeyReader::boolean(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::boolean);
    if (!used) return std::get<bool>(unused_default(*k));
    return m_cfg.boolean(key, as<bool>(default_of(*k)));
}

std::string KeyReader::string(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::string);
    if (k->type == KeyType::choice) return choice(key);
    if (!used) return std::get<std::string>(unused_default(*k));
    return m_cfg.string(key, as<std::string>(default_of(*k)));
}

std::string KeyReader::choice(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::choice);
    return choice(key, k->choices);
}

std::string KeyReader::choice(std::string_view key, const std::vector<std::string> &allowed) {
    const auto [k, used] = entry(key, KeyType::choice);
    if (!used) return std::get<std::string>(unused_default(*k));
    return m_cfg.choice(key, allowed, as<std::string>(default_of(*k)));
}

std::vector<Real> KeyReader::reals(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::reals);
    if (!used) return std::get<std::vector<Real>>(unused_default(*k));
    return m_cfg.reals(key, as<std::vector<Real>>(default_of(*k)), bounds_of(*k));
}

expr::Expression KeyReader::expression(std::string_view key) {
    const auto [k, used] = entry(key, KeyType::expression);
    if (!used)
        return expr::Expression::parse(std::get<std::string>(unused_default(*k)), k->variables);
    return m_cfg.expression(key, k->variables, as<std::string>(default_of(*k)));
}

} // namespace particula::io
