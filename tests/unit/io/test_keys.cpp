// Key tables: defaults, bounds and conditions declared once, the message for a key given under
// the wrong choice, and the printed case file.
#include "particula/io/keys.hpp"

#include <functional>
#include <stdexcept>

#include <gtest/gtest.h>

using particula::InputError;
using particula::Real;
using namespace particula::io;

namespace {

enum class Colour { red, green, blue };

const EnumNames<Colour> &colour_names() {
    static const EnumNames<Colour> names{
        {Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}};
    return names;
}

const KeyTable &table() {
    static const KeyTable t(
        "test",
        {
            Key::choice("paint.colour", colour_names(), Colour::red).doc("colour"),
            Key::real("paint.gloss", 0.5, Bounds::between(0, 1))
                .doc("gloss of a green or blue paint")
                .used_unless("paint.colour", {"red"}),
            Key::integer("paint.coats", std::nullopt, Bounds::at_least(1))
                .doc("coats")
                .example_value(std::int64_t(2)),
            Key::real("paint.thickness", std::nullopt)
                .default_by(
                    [](const KeyValues &v) -> std::optional<KeyValue> {
                        return 0.1 * Real(v.integer("paint.coats"));
                    },
                    "0.1 per coat")
                .bounds_by(
                    [](const KeyValues &v) {
                        return Bounds::between(0, Real(v.integer("paint.coats")));
                    },
                    "in [0, paint.coats]")
                .doc("thickness"),
            Key::real("paint.shade", 1.0).doc("shade of red").used_when("paint.colour", {"red"}),
            Key::real("paint.shade", 2.0, Bounds::positive())
                .doc("shade of blue")
                .used_when("paint.colour", {"blue"}),
            Key::expression("paint.pattern", {"x"}, std::nullopt)
                .optional_key("a plain paint")
                .doc("pattern p(x)"),
        });
    return t;
}

std::string message_of(const std::function<void()> &f) {
    try {
        f();
    } catch (const InputError &e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(EnumNames, NamesParseAndListInOneTable) {
    for (Colour c : {Colour::red, Colour::green, Colour::blue})
        EXPECT_EQ(colour_names().parse(colour_names().name(c)), c);
    EXPECT_FALSE(colour_names().parse("mauve").has_value());
    EXPECT_EQ(colour_names().names(), (std::vector<std::string>{"red", "green", "blue"}));
}

TEST(Keys, ReaderTakesDefaultsBoundsAndChoicesFromTheTable) {
    auto cfg = Config::from_string("[paint]\ncolour = \"blue\"\ncoats = 3\n", "case.toml");
    KeyReader r(cfg, table());
    EXPECT_EQ(r.choice("paint.colour", colour_names()), Colour::blue);
    EXPECT_DOUBLE_EQ(r.real("paint.gloss"), 0.5);
    EXPECT_EQ(r.integer("paint.coats"), 3);
    EXPECT_DOUBLE_EQ(r.real("paint.thickness"), 0.1 * 3); // computed from paint.coats
    EXPECT_DOUBLE_EQ(r.real("paint.shade"), 2.0);         // the entry of the blue choice
    EXPECT_NO_THROW(cfg.check_all_used());
    EXPECT_NE(cfg.resolved_toml().find("gloss = 0.5"), std::string::npos);

    auto bad = Config::from_string("[paint]\ncoats = 2\nthickness = 2.5\n", "bad.toml");
    KeyReader rb(bad, table());
    rb.integer("paint.coats");
    const std::string msg = message_of([&] { rb.real("paint.thickness"); });
    EXPECT_NE(msg.find("bad.toml:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("in [0, 2]"), std::string::npos) << msg;
}

TEST(Keys, AnUnusedKeyGivesItsDefaultWithoutBeingRead) {
    auto cfg = Config::from_string("[paint]\ncoats = 1\n", "case.toml");
    KeyReader r(cfg, table());
    EXPECT_EQ(r.choice("paint.colour"), "red");
    EXPECT_FALSE(r.used("paint.gloss"));
    EXPECT_DOUBLE_EQ(r.real("paint.gloss"), 0.5);
    EXPECT_EQ(cfg.resolved_toml().find("gloss"), std::string::npos);
    EXPECT_THROW(r.real("paint.undeclared"), std::logic_error);
    EXPECT_THROW(r.string("paint.coats"), std::logic_error); // an integer in the table
}

TEST(Keys, AKeyOfAnotherChoiceNamesTheChoiceThatEnablesIt) {
    auto cfg = Config::from_string("[paint]\ncoats = 1\ngloss = 0.2\n", "case.toml");
    KeyReader r(cfg, table());
    r.choice("paint.colour");
    r.integer("paint.coats");
    const std::string msg = message_of([&] { cfg.check_all_used(); });
    EXPECT_NE(msg.find("case.toml:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("paint.gloss is used only when paint.colour is green or blue (it is red)"),
              std::string::npos)
        << msg;

    auto green = Config::from_string("[paint]\ncolour = \"green\"\nshade = 3\n", "g.toml");
    KeyReader rg(green, table());
    rg.choice("paint.colour");
    const std::string m2 = message_of([&] { green.check_all_used(); });
    EXPECT_NE(m2.find("paint.colour is red or blue (it is green)"), std::string::npos) << m2;
}

TEST(Keys, TyposAreUnknownKeysWithACloseMatch) {
    auto cfg = Config::from_string("[paint]\ncoats = 1\ncoast = 2\n", "case.toml");
    KeyReader r(cfg, table());
    r.integer("paint.coats");
    const std::string msg = message_of([&] { cfg.check_all_used(); });
    EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'paint.coats'?"), std::string::npos) << msg;
}

TEST(Keys, TwoUnconditionalEntriesOfOneKeyAreRefused) {
    EXPECT_THROW(KeyTable("twice", {Key::real("a.b", 1.0), Key::real("a.b", 2.0)}),
                 std::logic_error);
    EXPECT_THROW(KeyTable("types", {Key::real("a.b", 1.0).used_when("a.c", {"x"}),
                                    Key::integer("a.b", 2).used_when("a.c", {"y"})}),
                 std::logic_error);
}

TEST(Keys, ThePrintedTableIsACaseWithEveryUsedKeyAtItsDefault) {
    const std::string text = keys_toml(table(), "painting");
    auto cfg = Config::from_string(text, "keys.toml");
    KeyReader r(cfg, table());
    EXPECT_EQ(r.choice("method", {"painting"}), "painting");
    EXPECT_EQ(r.choice("paint.colour"), "red");
    EXPECT_EQ(r.integer("paint.coats"), 2); // the example of a required key
    EXPECT_DOUBLE_EQ(r.real("paint.thickness"), 0.2);
    EXPECT_DOUBLE_EQ(r.real("paint.shade"), 1.0);
    EXPECT_DOUBLE_EQ(r.real("time.end"), 0.1);
    EXPECT_EQ(r.reals("output.times"), std::vector<Real>{0.1});
    EXPECT_FALSE(cfg.has("paint.gloss"));   // unused under red: commented out
    EXPECT_FALSE(cfg.has("paint.pattern")); // optional: commented out
    EXPECT_NE(text.find("# gloss = 0.5"), std::string::npos) << text;
    EXPECT_NE(text.find("used when paint.colour is green or blue"), std::string::npos) << text;
    EXPECT_NE(text.find("required"), std::string::npos) << text;
    EXPECT_NE(text.find("default: 0.1 per coat"), std::string::npos) << text;
}
