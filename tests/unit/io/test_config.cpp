#include "particula/io/config.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

using particula::InputError;
using particula::io::Bounds;
using particula::io::Config;

namespace {

const char *text = R"toml(
description = "a test case"
method = "characteristics"
[particles]
count = 100
[time]
end = 1.5
dt = "1/64"
[domain]
xmax = "2*pi"
periodic = true
[initial]
rho = "1 + 0.5*cos(x)"
left = { rho = 1.0, p = 2 }
[output]
times = [0.5, 1.0]
)toml";

std::string message_of(const std::function<void()> &f) {
    try {
        f();
    } catch (const InputError &e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(Config, TypedGettersReadValuesAndExpressions) {
    auto c = Config::from_string(text, "case.toml");
    EXPECT_EQ(c.integer("particles.count"), 100);
    EXPECT_DOUBLE_EQ(c.real("time.end"), 1.5);
    EXPECT_DOUBLE_EQ(c.real("time.dt"), 1.0 / 64);
    EXPECT_NEAR(c.real("domain.xmax"), 2 * std::numbers::pi, 1e-15);
    EXPECT_TRUE(c.boolean("domain.periodic"));
    EXPECT_DOUBLE_EQ(c.real("initial.left.rho"), 1.0);
    EXPECT_DOUBLE_EQ(c.real("initial.left.p"), 2.0); // integers are numbers
    EXPECT_EQ(c.reals("output.times"), (std::vector<double>{0.5, 1.0}));
    EXPECT_EQ(c.string("method"), "characteristics");
    const auto rho = c.expression("initial.rho", {"x"});
    EXPECT_NEAR(rho(0.0), 1.5, 1e-15);
}

TEST(Config, DefaultsAreRecordedInTheResolvedFile) {
    auto c = Config::from_string("[time]\nend = 2.0\n", "case.toml");
    EXPECT_DOUBLE_EQ(c.real("time.end"), 2.0);
    EXPECT_DOUBLE_EQ(c.real("time.dt", 0.25), 0.25);
    EXPECT_EQ(c.string("time.integrator", "rk4"), "rk4");
    const std::string resolved = c.resolved_toml();
    EXPECT_NE(resolved.find("dt = 0.25"), std::string::npos) << resolved;
    EXPECT_NE(resolved.find("integrator = \"rk4\""), std::string::npos) << resolved;
    EXPECT_EQ(c.resolved_real("time.dt"), 0.25);
    EXPECT_FALSE(c.resolved_real("time.cfl").has_value());
    // The resolved text is itself a valid case file with the same values.
    auto again = Config::from_string(resolved, "resolved.toml");
    EXPECT_DOUBLE_EQ(again.real("time.dt"), 0.25);
}

TEST(Config, UnknownKeysAreRejectedWithFileLineAndKnownKeys) {
    auto c = Config::from_string("[time]\nend = 2.0\nedn = 3.0\n", "case.toml");
    c.real("time.end");
    const std::string msg = message_of([&] { c.check_all_used(); });
    EXPECT_NE(msg.find("case.toml:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("time.edn"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
    EXPECT_NE(msg.find("end"), std::string::npos) << msg;
}

TEST(Config, WrongTypesAndRangesNameTheKeyAndWhatIsAllowed) {
    auto c = Config::from_string(text, "case.toml");
    std::string msg = message_of([&] { c.integer("time.end"); });
    EXPECT_NE(msg.find("case.toml:7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected an integer"), std::string::npos) << msg;
    msg = message_of([&] { c.real("time.end", std::nullopt, Bounds::between(0, 1)); });
    EXPECT_NE(msg.find("in [0, 1]"), std::string::npos) << msg;
    msg = message_of([&] { c.boolean("particles.count"); });
    EXPECT_NE(msg.find("true or false"), std::string::npos) << msg;
    msg = message_of([&] { c.choice("method", {"sph", "shallow_water"}); });
    EXPECT_NE(msg.find("\"sph\", \"shallow_water\""), std::string::npos) << msg;
    msg = message_of([&] { c.real("time.missing"); });
    EXPECT_NE(msg.find("missing required key 'time.missing'"), std::string::npos) << msg;
    msg = message_of([&] { c.expression("initial.rho", {"y"}); });
    EXPECT_NE(msg.find("initial.rho"), std::string::npos) << msg;
}

TEST(Config, OverridesReplaceAndAddKeysAndAreNamedInErrors) {
    auto c = Config::from_string(text, "case.toml",
                                 {"particles.count=400", "time.integrator=rk2",
                                  "output.times=[0.25]", "time.end=-1", "new.table.key=\"s\""});
    EXPECT_EQ(c.integer("particles.count"), 400);
    EXPECT_EQ(c.string("time.integrator"), "rk2"); // a bare word is a string
    EXPECT_EQ(c.reals("output.times"), (std::vector<double>{0.25}));
    EXPECT_EQ(c.string("new.table.key"), "s");
    const std::string msg =
        message_of([&] { c.real("time.end", std::nullopt, Bounds::positive()); });
    EXPECT_NE(msg.find("--set time.end=-1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
    EXPECT_THROW(Config::from_string(text, "case.toml", {"novalue"}), InputError);
    EXPECT_THROW(Config::from_string(text, "case.toml", {"particles.count.x=1"}), InputError);
}

TEST(Config, SyntaxErrorsAndMissingFiles) {
    std::string msg = message_of([] { Config::from_string("[time\nend = 1", "bad.toml"); });
    EXPECT_NE(msg.find("bad.toml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not valid TOML"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    msg = message_of([] { Config::from_file("/nonexistent/case.toml"); });
    EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(Config, BoundsDescribeThemselves) {
    EXPECT_EQ(Bounds::positive().describe(), "> 0");
    EXPECT_EQ(Bounds::at_least(2).describe(), ">= 2");
    EXPECT_TRUE(Bounds::positive().contains(1e-300));
    EXPECT_FALSE(Bounds::positive().contains(0));
    EXPECT_FALSE(Bounds::any().contains(std::nan("")));
}

TEST(Config, TheResolvedFileReadsBackToTheSameDoubles) {
    // Numbers that six significant digits would round: 5/3, 4/3, 0.1 + 0.2, tiny and huge ones.
    const std::vector<double> values = {
        5.0 / 3.0, 4.0 / 3.0, 0.1 + 0.2,           1e-300, 1.7976931348623157e308, -2.5e-320,
        100.0,     -0.0,      123456789012345678.0};
    Config c = Config::from_string("", "t.toml");
    for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(c.real("a.v" + std::to_string(i), values[i]), values[i]);
    c.string("a.s", std::string("quote \" backslash \\ tab \t newline \n"));
    c.integer("b.n", std::int64_t(-9223372036854775807LL));
    Config back = Config::from_string(c.resolved_toml(), "resolved.toml");
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double r = back.real("a.v" + std::to_string(i));
        EXPECT_EQ(std::memcmp(&r, &values[i], sizeof r), 0) << i << ": " << c.resolved_toml();
    }
    EXPECT_EQ(back.string("a.s"), "quote \" backslash \\ tab \t newline \n");
    EXPECT_EQ(back.integer("b.n"), -9223372036854775807LL);
}
