// Expressions: values against the C++ library, derivatives to third order against formulas
// derived by hand, precedence, errors, and concurrent evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "particula/expr/expression.hpp"

namespace {

using particula::Real;
using particula::expr::evaluate_constant;
using particula::expr::Expression;
using particula::expr::ExpressionError;
using particula::expr::Jet;

// Derivatives computed by the Taylor arithmetic carry a few rounding errors per operation,
// amplified by at most the condition of the formula; 1e-13 relative is ~500 ulp.
constexpr Real rel_tol = 1e-13;

void expect_close(Real got, Real want, Real tol, const std::string &what) {
    ASSERT_TRUE(std::isfinite(got)) << what << ": got " << got;
    ASSERT_TRUE(std::isfinite(want)) << what << ": reference " << want;
    EXPECT_NEAR(got, want, tol * std::max(1.0, std::abs(want))) << what;
}

void expect_jet(const Jet &got, const Jet &want, const std::string &what, Real tol = rel_tol) {
    for (std::size_t k = 0; k < 4; ++k)
        expect_close(got[k], want[k], tol, what + ", derivative " + std::to_string(k));
}

Real eval(std::string_view text, Real x) { return Expression::parse(text, {"x"})(x); }

std::string message_of(std::string_view text, std::vector<std::string> variables = {"x"}) {
    try {
        Expression::parse(text, std::move(variables));
    } catch (const ExpressionError &e) {
        return e.what();
    }
    return "no error";
}

// ---------------------------------------------------------------------------------------
// Values.

TEST(ExpressionValues, MatchTheStandardLibrary) {
    struct Case {
        const char *text;
        std::function<Real(Real)> f;
    };
    const std::vector<Case> cases = {
        {"1 + 0.5*sin(x)", [](Real x) { return 1 + 0.5 * std::sin(x); }},
        {"cos(x)", [](Real x) { return std::cos(x); }},
        {"tan(x)", [](Real x) { return std::tan(x); }},
        {"asin(x/4)", [](Real x) { return std::asin(x / 4); }},
        {"acos(x/4)", [](Real x) { return std::acos(x / 4); }},
        {"atan(x)", [](Real x) { return std::atan(x); }},
        {"sinh(x)", [](Real x) { return std::sinh(x); }},
        {"cosh(x)", [](Real x) { return std::cosh(x); }},
        {"tanh(x)", [](Real x) { return std::tanh(x); }},
        {"asinh(x)", [](Real x) { return std::asinh(x); }},
        {"acosh(2 + x*x)", [](Real x) { return std::acosh(2 + x * x); }},
        {"atanh(x/4)", [](Real x) { return std::atanh(x / 4); }},
        {"exp(-x*x)", [](Real x) { return std::exp(-x * x); }},
        {"log(1 + x*x)", [](Real x) { return std::log(1 + x * x); }},
        {"log10(3 + x)", [](Real x) { return std::log10(3 + x); }},
        {"log2(3 + x)", [](Real x) { return std::log2(3 + x); }},
        {"sqrt(3 + x)", [](Real x) { return std::sqrt(3 + x); }},
        {"cbrt(x)", [](Real x) { return std::cbrt(x); }},
        {"abs(x)", [](Real x) { return std::abs(x); }},
        {"sign(x)", [](Real x) { return Real(x > 0) - Real(x < 0); }},
        {"floor(x)", [](Real x) { return std::floor(x); }},
        {"ceil(x)", [](Real x) { return std::ceil(x); }},
        {"erf(x)", [](Real x) { return std::erf(x); }},
        {"min(x, 0.3)", [](Real x) { return std::min(x, 0.3); }},
        {"max(x, 0.3)", [](Real x) { return std::max(x, 0.3); }},
        {"atan2(x, 0.7)", [](Real x) { return std::atan2(x, 0.7); }},
        {"hypot(x, 0.7)", [](Real x) { return std::hypot(x, 0.7); }},
        {"pow(3 + x, 0.3)", [](Real x) { return std::pow(3 + x, 0.3); }},
        {"pow(2, x)", [](Real x) { return std::pow(2.0, x); }},
        {"x^5", [](Real x) { return x * x * x * x * x; }},
        {"x^-2", [](Real x) { return 1 / (x * x); }},
        {"(1 - x)/(2 + x*x)", [](Real x) { return (1 - x) / (2 + x * x); }},
        {"x > 0 ? x : -2*x", [](Real x) { return x > 0 ? x : -2 * x; }},
        {"if(x <= 0.5, 1, 2)", [](Real x) { return x <= 0.5 ? 1.0 : 2.0; }},
        {"exp(1)*e - e^2", [](Real) { return std::exp(1.0) * std::numbers::e - std::exp(2.0); }},
        {"x*(x*(x + 2) - 1) + 3", [](Real x) { return x * (x * (x + 2) - 1) + 3; }},
        {"1 + (x > 0 ? x*(x + 1) : (x < -1 ? 2 : x^2))*(x + 2)",
         [](Real x) { return 1 + (x > 0 ? x * (x + 1) : (x < -1 ? 2 : x * x)) * (x + 2); }},
        {"max(min(x, 1), -1) - hypot(x, sin(x))/(2 + atan2(x, 1 + x*x))",
         [](Real x) {
             return std::max(std::min(x, 1.0), -1.0) -
                    std::hypot(x, std::sin(x)) / (2 + std::atan2(x, 1 + x * x));
         }},
    };
    for (const auto &c : cases) {
        const Expression e = Expression::parse(c.text, {"x"});
        for (const Real x : {-2.7, -1.0, -0.3, 0.0, 0.4, 1.0, 2.2}) {
            const Real want = c.f(x);
            const Real got = e(x);
            if (!std::isfinite(want)) continue; // outside the domain (x^-2 at 0)
            // A few ulp: integer powers by repeated squaring round differently from a chain of
            // products, e^2 = e*e differs from exp(2).
            expect_close(got, want, 2e-15, std::string(c.text) + " at x = " + std::to_string(x));
            // The jet's value is the same number.
            EXPECT_EQ(e.jet(x)[0], got) << c.text << " jet value at " << x;
        }
    }
}

TEST(ExpressionValues, Numbers) {
    EXPECT_EQ(evaluate_constant("1"), 1.0);
    EXPECT_EQ(evaluate_constant("1.5"), 1.5);
    EXPECT_EQ(evaluate_constant("1e-3"), 1e-3);
    EXPECT_EQ(evaluate_constant(".5"), 0.5);
    EXPECT_EQ(evaluate_constant("2."), 2.0);
    EXPECT_EQ(evaluate_constant("2.5E+2"), 250.0);
    EXPECT_EQ(evaluate_constant("  7 "), 7.0);
    EXPECT_EQ(evaluate_constant("0.1"), 0.1); // correctly rounded
}

TEST(ExpressionValues, Precedence) {
    EXPECT_EQ(eval("-x^2", 3.0), -9.0);
    EXPECT_EQ(evaluate_constant("-2^2"), -4.0);
    EXPECT_EQ(evaluate_constant("(-2)^2"), 4.0);
    EXPECT_EQ(evaluate_constant("(-2)^3"), -8.0);
    EXPECT_EQ(eval("x^3", -2.0), -8.0);
    EXPECT_EQ(evaluate_constant("2^3^2"), 512.0);
    EXPECT_EQ(eval("x^3^2", 2.0), 512.0);
    EXPECT_EQ(evaluate_constant("2^-1"), 0.5);
    EXPECT_EQ(evaluate_constant("1 - 2 - 3"), -4.0);
    EXPECT_EQ(evaluate_constant("8 / 4 / 2"), 1.0);
    EXPECT_EQ(evaluate_constant("2*3 + 4*5"), 26.0);
    EXPECT_EQ(evaluate_constant("1 + 2*3^2"), 19.0);
    EXPECT_EQ(evaluate_constant("--3"), 3.0);
    EXPECT_EQ(evaluate_constant("+3"), 3.0);
    EXPECT_EQ(evaluate_constant("1 < 2 == 1"), 1.0);
    EXPECT_EQ(evaluate_constant("1 || 0 && 0"), 1.0);
    EXPECT_EQ(evaluate_constant("(1 || 0) && 0"), 0.0);
    EXPECT_EQ(evaluate_constant("!0 + !3"), 1.0);
    EXPECT_EQ(evaluate_constant("2 >= 2") + evaluate_constant("2 > 2"), 1.0);
    EXPECT_EQ(evaluate_constant("3 != 3") + evaluate_constant("3 <= 2"), 0.0);
    EXPECT_EQ(evaluate_constant("0 ? 1 : 0 ? 2 : 3"), 3.0); // right associative
    EXPECT_EQ(evaluate_constant("1 ? 0 ? 4 : 5 : 6"), 5.0);
    EXPECT_EQ(eval("x < 0 ? -1 : x > 0 ? 1 : 0", -4.0), -1.0);
    EXPECT_EQ(eval("x < 0 ? -1 : x > 0 ? 1 : 0", 4.0), 1.0);
    EXPECT_EQ(eval("x < 0 ? -1 : x > 0 ? 1 : 0", 0.0), 0.0);
    EXPECT_EQ(eval("1 + (x > 1) * 2", 3.0), 3.0);
}

TEST(ExpressionValues, Constants) {
    EXPECT_DOUBLE_EQ(evaluate_constant("2*pi"), 2 * std::numbers::pi);
    EXPECT_DOUBLE_EQ(evaluate_constant("e"), std::numbers::e);
    EXPECT_DOUBLE_EQ(evaluate_constant("gamma/(gamma - 1)", {{"gamma", 1.4}}), 1.4 / 0.4);
    // The caller's constants shadow the built-in ones, variables shadow both.
    EXPECT_EQ(evaluate_constant("e", {{"e", 2.0}}), 2.0);
    EXPECT_EQ(Expression::parse("e + a", {"e"}, {{"a", 1.0}})(5.0), 6.0);
    const Expression c = Expression::parse("sin(pi/2) + 1", {"x"});
    EXPECT_TRUE(c.is_constant());
    EXPECT_TRUE(c.independent_of(0));
    EXPECT_EQ(c(123.0), 2.0);
    EXPECT_EQ(c.jet(0.5), (Jet{2.0, 0.0, 0.0, 0.0}));
    // A constant condition keeps only its branch; 0*x still uses x.
    EXPECT_TRUE(Expression::parse("1 < 2 ? 3 : x", {"x"}).is_constant());
    EXPECT_FALSE(Expression::parse("0*x", {"x"}).is_constant());
}

TEST(ExpressionValues, DefaultIsZero) {
    const Expression e;
    EXPECT_EQ(e(std::span<const Real>()), 0.0);
    EXPECT_EQ(e.text(), "0");
    EXPECT_TRUE(e.variables().empty());
    EXPECT_TRUE(e.is_constant());
}

TEST(ExpressionValues, DeepNestingUsesALargerStack) {
    std::string text = "x";
    for (int i = 0; i < 200; ++i) text = "x + (" + text + ")";
    EXPECT_EQ(eval(text, 0.5), 100.5);
    EXPECT_EQ(Expression::parse(text, {"x"}).jet(0.5)[1], 201.0);
}

// ---------------------------------------------------------------------------------------
// Derivatives.

TEST(ExpressionJet, SinSquaredTimesExp) {
    const Expression f = Expression::parse("sin(x)^2*exp(-x)", {"x"});
    for (const Real x : {-1.3, 0.0, 0.2, 1.7, 4.0}) {
        // g = sin^2 = (1 - cos 2x)/2, then Leibniz with e^-x.
        const Real g0 = std::sin(x) * std::sin(x), g1 = std::sin(2 * x), g2 = 2 * std::cos(2 * x),
                   g3 = -4 * std::sin(2 * x), w = std::exp(-x);
        expect_jet(f.jet(x),
                   {g0 * w, (g1 - g0) * w, (g2 - 2 * g1 + g0) * w, (g3 - 3 * g2 + 3 * g1 - g0) * w},
                   "sin(x)^2*exp(-x) at " + std::to_string(x));
    }
}

TEST(ExpressionJet, BuckleyLeverettFlux) {
    const Real a = 0.5;
    const Expression f1 = Expression::parse("u^2/(u^2 + 0.5*(1 - u)^2)", {"u"});
    const Expression f2 = Expression::parse("u^2/(u^2 + a*(1 - u)^2)", {"u"}, {{"a", a}});
    for (const Real u : {0.0, 0.1, 0.5, 0.577, 0.9, 1.0}) {
        // f' = N / D^2 with N = 2a u (1-u), D = u^2 + a (1-u)^2, then the quotient rule.
        const Real D = u * u + a * (1 - u) * (1 - u), D1 = 2 * (1 + a) * u - 2 * a,
                   D2 = 2 * (1 + a);
        const Real N = 2 * a * u * (1 - u), N1 = 2 * a * (1 - 2 * u), N2 = -4 * a;
        const Real d1 = N / (D * D);
        const Real d2 = (N1 * D - 2 * N * D1) / (D * D * D);
        const Real d3 = ((N2 * D - N1 * D1 - 2 * N * D2) * D - 3 * D1 * (N1 * D - 2 * N * D1)) /
                        (D * D * D * D);
        const Jet want{u * u / D, d1, d2, d3};
        expect_jet(f1.jet(u), want, "Buckley-Leverett at " + std::to_string(u));
        expect_jet(f2.jet(u), want, "Buckley-Leverett with a constant at " + std::to_string(u));
    }
}

TEST(ExpressionJet, SqrtOnePlusXSquared) {
    const Expression f = Expression::parse("sqrt(1 + x^2)", {"x"});
    for (const Real x : {-3.0, -0.5, 0.0, 0.5, 10.0}) {
        const Real s = std::sqrt(1 + x * x);
        expect_jet(f.jet(x), {s, x / s, 1 / (s * s * s), -3 * x / std::pow(s, 5)},
                   "sqrt(1+x^2) at " + std::to_string(x));
    }
}

TEST(ExpressionJet, PolynomialsExactlyEvenAtZero) {
    const Expression f = Expression::parse("x^4/4", {"x"});
    for (const Real x : {-2.0, -0.5, 0.0, 1.0, 3.0})
        EXPECT_EQ(f.jet(x), (Jet{x * x * x * x / 4, x * x * x, 3 * x * x, 6 * x}));
    EXPECT_EQ(Expression::parse("x^2", {"x"}).jet(0.0), (Jet{0, 0, 2, 0}));
    EXPECT_EQ(Expression::parse("x^3", {"x"}).jet(-2.0), (Jet{-8, 12, -12, 6}));
    EXPECT_EQ(Expression::parse("u^2/2", {"u"}).jet(0.0), (Jet{0, 0, 1, 0}));
    EXPECT_EQ(Expression::parse("(1 - x)*x", {"x"}).jet(0.25), (Jet{0.1875, 0.5, -2, 0}));
}

TEST(ExpressionJet, Atan2) {
    const Expression f = Expression::parse("atan2(y, x)", {"x", "y"});
    for (const auto &[x, y] : std::vector<std::pair<Real, Real>>{{1, 0.5}, {-0.3, 2}, {-1, -1}}) {
        const Real r2 = x * x + y * y;
        const Real v[] = {x, y};
        expect_jet(f.jet(v, 0),
                   {std::atan2(y, x), -y / r2, 2 * x * y / (r2 * r2),
                    2 * y * (y * y - 3 * x * x) / (r2 * r2 * r2)},
                   "atan2 wrt x");
        expect_jet(f.jet(v, 1),
                   {std::atan2(y, x), x / r2, -2 * x * y / (r2 * r2),
                    2 * x * (3 * y * y - x * x) / (r2 * r2 * r2)},
                   "atan2 wrt y");
    }
    // The angle of a point on the unit circle is the parameter.
    const Expression t = Expression::parse("atan2(3*sin(t), 3*cos(t))", {"t"});
    for (const Real s : {-2.5, 0.1, 1.2}) expect_jet(t.jet(s), {s, 1, 0, 0}, "angle");
}

TEST(ExpressionJet, Powers) {
    const Expression xx = Expression::parse("x^x", {"x"});
    for (const Real x : {0.3, 1.0, 2.5}) {
        // x^x = exp(g), g = x log x.
        const Real f = std::pow(x, x), g1 = std::log(x) + 1, g2 = 1 / x, g3 = -1 / (x * x);
        expect_jet(xx.jet(x),
                   {f, f * g1, f * (g1 * g1 + g2), f * (g1 * g1 * g1 + 3 * g1 * g2 + g3)},
                   "x^x at " + std::to_string(x));
    }
    const Expression p = Expression::parse("pow(x, 2.5)", {"x"});
    for (const Real x : {0.5, 2.0})
        expect_jet(
            p.jet(x),
            {std::pow(x, 2.5), 2.5 * std::pow(x, 1.5), 3.75 * std::sqrt(x), 1.875 / std::sqrt(x)},
            "x^2.5");
    const Expression two = Expression::parse("2^x", {"x"});
    const Real l = std::numbers::ln2;
    for (const Real x : {-1.0, 0.5, 3.0}) {
        const Real f = std::pow(2.0, x);
        expect_jet(two.jet(x), {f, l * f, l * l * f, l * l * l * f}, "2^x");
    }
    // An exponent that does not depend on the variable keeps a negative base usable.
    const Real v[] = {-2.0, 3.0};
    expect_jet(Expression::parse("x^n", {"x", "n"}).jet(v, 0), {-8, 12, -12, 6}, "x^n");
    EXPECT_EQ(Expression::parse("x^-1", {"x"}).jet(2.0), (Jet{0.5, -0.25, 0.25, -0.375}));
}

TEST(ExpressionJet, ChainRuleThirdOrder) {
    const Expression f = Expression::parse("sin(x^2)", {"x"});
    for (const Real x : {-1.1, 0.0, 0.7, 2.0}) {
        const Real s = std::sin(x * x), c = std::cos(x * x);
        expect_jet(f.jet(x), {s, 2 * x * c, 2 * c - 4 * x * x * s, -12 * x * s - 8 * x * x * x * c},
                   "sin(x^2) at " + std::to_string(x));
    }
    const Expression g = Expression::parse("exp(sin(x))", {"x"});
    for (const Real x : {-0.4, 1.3}) {
        const Real s = std::sin(x), c = std::cos(x), w = std::exp(s);
        expect_jet(g.jet(x), {w, c * w, (c * c - s) * w, (c * c * c - 3 * s * c - c) * w},
                   "exp(sin(x))");
    }
}

// Every function's derivatives against a fourth-order central difference of the derivative
// one order below: error ~ h^4 f^(k+5)/30 + eps/h, so 1e-8 is a loose but failing bound.
TEST(ExpressionJet, EveryFunctionAgainstFiniteDifferences) {
    const std::vector<std::pair<const char *, std::vector<Real>>> cases = {
        {"sin(x)", {-2, 0.3, 1}},
        {"cos(x)", {-2, 0.3, 1}},
        {"tan(x)", {-1, 0.3, 1}},
        {"asin(x)", {-0.7, 0, 0.5}},
        {"acos(x)", {-0.7, 0, 0.5}},
        {"atan(x)", {-2, 0, 0.5}},
        {"sinh(x)", {-2, 0, 0.5}},
        {"cosh(x)", {-2, 0, 0.5}},
        {"tanh(x)", {-2, 0, 0.5}},
        {"asinh(x)", {-2, 0, 0.5}},
        {"acosh(x)", {1.5, 3}},
        {"atanh(x)", {-0.6, 0, 0.5}},
        {"exp(x)", {-2, 0, 1.5}},
        {"log(x)", {0.5, 1, 3}},
        {"log10(x)", {0.5, 1, 3}},
        {"log2(x)", {0.5, 1, 3}},
        {"sqrt(x)", {0.5, 1, 3}},
        {"cbrt(x)", {-2, 0.5, 3}},
        {"abs(x)", {-2, 0.5}},
        {"erf(x)", {-1, 0, 0.7}},
        {"1/x", {-2, 0.5}},
        {"3 - x", {-2, 0.5}},
        {"x^7", {-1.2, 0.9}},
        {"x^-3", {-1.2, 0.9}},
        {"x^0.7", {0.4, 2}},
        {"hypot(x, 2)", {-1, 0, 3}},
        {"atan2(1, x)", {-1, 0, 3}},
        {"min(x, 1)*max(x, -1)", {-2, 0.3, 2}},
        {"1/(1 + 25*x^2)", {-0.4, 0}},
        {"x/(1 + x^2)^1.5", {-0.4, 0, 1}},
    };
    const Real h = 1e-3;
    for (const auto &[text, points] : cases) {
        const Expression f = Expression::parse(text, {"x"});
        for (const Real x : points) {
            const Jet j = f.jet(x), m1 = f.jet(x - h), p1 = f.jet(x + h), m2 = f.jet(x - 2 * h),
                      p2 = f.jet(x + 2 * h);
            for (std::size_t k = 1; k < 4; ++k) {
                const Real fd = (8 * (p1[k - 1] - m1[k - 1]) - (p2[k - 1] - m2[k - 1])) / (12 * h);
                expect_close(j[k], fd, 1e-8,
                             std::string(text) + " at " + std::to_string(x) + ", order " +
                                 std::to_string(k));
            }
        }
    }
}

TEST(ExpressionJet, PiecewiseConstantPartsHaveZeroDerivative) {
    expect_jet(Expression::parse("(x > 0)*x^2", {"x"}).jet(1.5), {2.25, 3, 2, 0}, "step");
    expect_jet(Expression::parse("floor(x) + sign(x) + ceil(x)", {"x"}).jet(1.5), {4, 0, 0, 0},
               "floor");
    const Expression t = Expression::parse("x < 0 ? -x^3 : sin(x)", {"x"});
    expect_jet(t.jet(-2.0), {8, -12, 12, -6}, "left branch");
    expect_jet(t.jet(1.0), {std::sin(1.0), std::cos(1.0), -std::sin(1.0), -std::cos(1.0)},
               "right branch");
    // The branch not taken is not evaluated: no NaN from sqrt of a negative number.
    expect_jet(Expression::parse("x > 0 ? sqrt(x) : 0", {"x"}).jet(-1.0), {0, 0, 0, 0}, "guard");
}

TEST(ExpressionJet, SeveralVariables) {
    const Expression f =
        Expression::parse("sin(x - 2*t)*exp(-t) + k*y", {"x", "t", "y"}, {{"k", 3.0}});
    EXPECT_FALSE(f.independent_of(0));
    EXPECT_FALSE(f.independent_of(1));
    EXPECT_FALSE(f.independent_of(2));
    EXPECT_FALSE(f.is_constant());
    EXPECT_EQ(f.variables(), (std::vector<std::string>{"x", "t", "y"}));
    const Real x = 0.7, t = 0.2, y = -1.0;
    const Real v[] = {x, t, y};
    const Real s = std::sin(x - 2 * t), c = std::cos(x - 2 * t), w = std::exp(-t);
    EXPECT_DOUBLE_EQ(f(v), s * w + 3 * y);
    expect_jet(f.jet(v, 0), {s * w + 3 * y, c * w, -s * w, -c * w}, "wrt x");
    // d/dt of sin(a - 2t) e^-t: Leibniz with (sin)^(k) = (-2)^k sin(. + k pi/2), (e^-t)^(k) =
    // (-1)^k e^-t.
    const Real a0 = s, a1 = -2 * c, a2 = -4 * s, a3 = 8 * c;
    expect_jet(
        f.jet(v, 1),
        {s * w + 3 * y, (a1 - a0) * w, (a2 - 2 * a1 + a0) * w, (a3 - 3 * a2 + 3 * a1 - a0) * w},
        "wrt t");
    expect_jet(f.jet(v, 2), {s * w + 3 * y, 3, 0, 0}, "wrt y");

    const Expression g = Expression::parse("x*x", {"x", "unused"});
    EXPECT_FALSE(g.independent_of(0));
    EXPECT_TRUE(g.independent_of(1));
}

// ---------------------------------------------------------------------------------------
// Errors.

TEST(ExpressionErrors, Messages) {
    EXPECT_EQ(message_of("x + y"),
              "in \"x + y\": at column 5: unknown name 'y' (variables: x; constants: pi, e)");
    EXPECT_EQ(message_of("1 + sin(x"),
              "in \"1 + sin(x\": at column 10: expected ')' but found the end of the expression");
    EXPECT_NE(message_of("atan2(x)").find("function 'atan2' takes 2 arguments, got 1"),
              std::string::npos);
    EXPECT_NE(message_of("sin(x, 1)").find("function 'sin' takes 1 argument, got 2"),
              std::string::npos);
    EXPECT_NE(message_of("").find("empty expression"), std::string::npos);
    EXPECT_NE(message_of("   ").find("empty expression"), std::string::npos);
    EXPECT_NE(message_of("foo(x)").find("unknown function 'foo'"), std::string::npos);
    EXPECT_NE(message_of("sin + 1").find("'sin' is a function"), std::string::npos);
    EXPECT_NE(message_of("x(2)").find("'x' is not a function"), std::string::npos);
    EXPECT_NE(message_of("1 2").find("at column 3: expected an operator"), std::string::npos);
    EXPECT_NE(message_of("2x").find("at column 2"), std::string::npos);
    EXPECT_NE(message_of("x & 1").find("did you mean '&&'"), std::string::npos);
    EXPECT_NE(message_of("x = 1").find("did you mean '=='"), std::string::npos);
    EXPECT_NE(message_of("1 +").find("at column 4: expected a number"), std::string::npos);
    EXPECT_NE(message_of("(1 + x))").find("at column 8"), std::string::npos);
    EXPECT_NE(message_of("x ? 1").find("expected ':'"), std::string::npos);
    EXPECT_NE(message_of("1e").find("exponent"), std::string::npos);
    EXPECT_NE(message_of("1e999").find("out of range"), std::string::npos);
    EXPECT_NE(message_of("x # 2").find("'#'"), std::string::npos);
    EXPECT_NE(message_of(std::string(100000, '(')).find("nested more than"), std::string::npos);
    EXPECT_NE(message_of(std::string(100000, '-') + "x").find("nested more than"),
              std::string::npos);
    EXPECT_NE(message_of("2 \u00b7 x").find("found '\u00b7'"), std::string::npos);
    EXPECT_NE(message_of("t + 1", {"x", "v"}).find("(variables: x, v; constants: pi, e)"),
              std::string::npos);
    EXPECT_NE(message_of("x", {"x", "x"}).find("declared twice"), std::string::npos);
    EXPECT_NE(message_of("x", {"2x"}).find("bad variable name"), std::string::npos);
    EXPECT_THROW(evaluate_constant("x"), ExpressionError);
    // An ExpressionError is an InputError: the CLI reports it as bad input.
    EXPECT_THROW(evaluate_constant("(("), particula::InputError);
}

TEST(ExpressionErrors, WrongNumberOfValues) {
    const Expression f = Expression::parse("x + y", {"x", "y"});
    EXPECT_THROW(f(1.0), ExpressionError);
    const Real v[] = {1.0, 2.0};
    EXPECT_THROW(f.jet(v, 2), ExpressionError);
    EXPECT_EQ(f(v), 3.0);
}

// ---------------------------------------------------------------------------------------
// Sharing and speed.

TEST(ExpressionUse, CopiesShareAndThreadsEvaluateConcurrently) {
    const Expression f = Expression::parse("1 + 0.5*sin(x)", {"x"});
    const Expression copy = f; // NOLINT: the copy is the point
    EXPECT_EQ(copy.text(), f.text());
    const int n = 20000;
    std::vector<Real> a(n), b(n);
    auto fill = [&](std::vector<Real> &out) {
        for (int i = 0; i < n; ++i) {
            const Real x = 0.001 * i;
            out[static_cast<std::size_t>(i)] = copy(x) + copy.jet(x)[3];
        }
    };
    std::thread t1(fill, std::ref(a));
    std::thread t2(fill, std::ref(b));
    t1.join();
    t2.join();
    for (int i = 0; i < n; ++i) {
        const Real x = 0.001 * i;
        ASSERT_EQ(a[static_cast<std::size_t>(i)], 1 + 0.5 * std::sin(x) - 0.5 * std::cos(x));
        ASSERT_EQ(b[static_cast<std::size_t>(i)], a[static_cast<std::size_t>(i)]);
    }
}

TEST(ExpressionUse, AMillionEvaluations) {
    // A sanity check of the speed (no assertion on time): 1e6 evaluations run in a few ms.
    const Expression f = Expression::parse("1 + 0.5*sin(x)", {"x"});
    Real sum = 0.0, want = 0.0;
    for (int i = 0; i < 1000000; ++i) {
        const Real x = 1e-6 * i;
        sum += f(x);
        want += 1 + 0.5 * std::sin(x);
    }
    ASSERT_TRUE(std::isfinite(sum));
    EXPECT_EQ(sum, want);
}

} // namespace

TEST(Expression, AFlatChainOfAHundredThousandTermsCompiles) {
    // A flat chain is a tree as deep as it is long: compiling and freeing it must not recurse.
    constexpr int terms = 100000;
    std::string sum = "x", mixed = "x";
    for (int i = 1; i < terms; ++i) {
        sum += "+x";
        mixed += i % 2 ? "*1+x" : "-2+x"; // immediates and plain operands alternate
    }
    EXPECT_EQ(eval(sum, 0.5), 0.5 * terms);
    EXPECT_EQ(eval(mixed, 1.0), Real(terms) - 2.0 * ((terms - 1) / 2));
    EXPECT_EQ(eval("(x > 0 ? " + sum + " : -x)", 0.25), 0.25 * terms);
}
