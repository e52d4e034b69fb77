// `particula keys`: a key table as a commented TOML case that runs as it is.
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "particula/io/keys.hpp"

namespace particula::io {

namespace {

/// The values printed so far (uncommented keys): what later defaults and conditions see.
struct Printed final : KeyValues {
    std::map<std::string, KeyValue, std::less<>> values;
    std::optional<KeyValue> value(std::string_view key) const override {
        auto it = values.find(key);
        if (it == values.end()) return std::nullopt;
        return it->second;
    }
};

std::string quoted_list(const std::vector<std::string> &names) {
    std::string out;
    for (const auto &n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
    return out;
}

std::string condition_text(const Key &k, const std::vector<const KeyTable *> &tables) {
    std::vector<std::string> parts;
    for (const Clause &c : k.when)
        parts.push_back(c.given ? c.key + (c.negate ? " is not given" : " is given")
                                : c.key + " is " + or_list(allowed_values(c, tables)));
    return fmt::format("{}", fmt::join(parts, " and "));
}

/// What the trailing comment says: required, computed default, choices, bounds, condition.
std::string details(const Key &k, bool required, const std::vector<const KeyTable *> &tables) {
    std::vector<std::string> parts;
    if (required) parts.push_back("required");
    if (k.optional) parts.push_back("optional: left out, " + k.default_text);
    if (k.default_from) parts.push_back("default: " + k.default_text);
    if (!k.choices.empty()) parts.push_back("one of " + quoted_list(k.choices));
    if (k.type == KeyType::real || k.type == KeyType::integer || k.type == KeyType::reals) {
        const std::string b = k.bounds_from ? k.bounds_text : k.bounds.describe();
        if (b != "a finite number") parts.push_back(b);
    }
    if (k.type == KeyType::expression)
        parts.push_back("expression in " + fmt::format("{}", fmt::join(k.variables, ", ")));
    if (!k.when.empty()) parts.push_back("used when " + condition_text(k, tables));
    return fmt::format("{}", fmt::join(parts, "; "));
}

struct Line {
    std::string section, text;
};

/// The value printed for `k`: the default (computed from what was printed), else the example.
std::optional<KeyValue> printed_value(const Key &k, const Printed &printed) {
    if (auto v = printed.value(k.name)) return v;
    if (k.default_from) {
        try {
            if (auto v = k.default_from(printed)) return v;
        } catch (const std::exception &) {
            // needs a key that is not printed (unused under the printed choices)
        }
    } else if (k.default_value) {
        return k.default_value;
    }
    return k.example;
}

} // namespace

std::string keys_toml(const KeyTable &table, std::string_view method) {
    const std::vector<const KeyTable *> tables{&driver_keys(), &table};
    std::vector<const Key *> keys = driver_keys().keys();
    for (const Key *k : table.keys()) keys.push_back(k);
    Printed printed;
    printed.values["method"] = std::string(method);
    std::vector<std::string> sections{""};
    std::vector<Line> lines;
    for (const Key *k : keys) {
        const auto dot = k->name.rfind('.');
        const std::string section = dot == std::string::npos ? "" : k->name.substr(0, dot);
        const std::string leaf = dot == std::string::npos ? k->name : k->name.substr(dot + 1);
        if (std::find(sections.begin(), sections.end(), section) == sections.end())
            sections.push_back(section);
        const bool active = !k->optional && condition_holds(*k, printed);
        const auto value = printed_value(*k, printed);
        const bool required =
            !k->optional && !k->default_value && !k->default_from && k->name != "method";
        if (active && !value)
            throw std::logic_error(fmt::format("key {} is required but has no example", k->name));
        std::string text = fmt::format("# {}\n", k->description);
        const std::string assignment =
            fmt::format("{}{} = {}", active ? "" : "# ", leaf, value ? to_toml(*value) : "...");
        const std::string more = details(*k, required, tables);
        text += more.empty() ? assignment + "\n" : fmt::format("{:<32} # {}\n", assignment, more);
        if (active) printed.values[k->name] = *value;
        lines.push_back({section, std::move(text)});
    }
    std::string out = fmt::format(
        "# Every key of the method {} with its default, what is allowed and what it does.\n"
        "# Keys unused under the choices printed here are commented out; required keys carry an\n"
        "# example value.  This file runs as it is: particula run FILE.\n\n",
        method);
    for (const auto &section : sections) {
        if (!section.empty()) out += fmt::format("\n[{}]\n", section);
        for (const auto &line : lines)
            if (line.section == section) out += line.text;
    }
    return out;
}

} // namespace particula::io
