// Expressions: the public face of the engine.  The parser (parser.cpp, over lexer.cpp) builds a
// syntax tree folded as it is made (syntax_tree.cpp), the compiler (compiler.cpp) emits a postfix
// program, and one interpreter (interpreter.hpp), templated on the number type, runs the program
// in plain doubles (values) or in third-order Taylor arithmetic (jets).
#include "particula/expr/expression.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include <fmt/format.h>

#include "compiler.hpp"
#include "interpreter.hpp"
#include "lexer.hpp"
#include "parser.hpp"

namespace particula::expr {

namespace {

using detail::Instr;
using detail::Op;

void check_name(const std::string &name, std::string_view what) {
    bool ok = !name.empty() && detail::is_name_start(name[0]);
    for (const char c : name) ok = ok && detail::is_name_char(c);
    if (!ok)
        throw ExpressionError(fmt::format("bad {} name '{}': use letters, digits and '_', "
                                          "starting with a letter",
                                          what, name));
}

void check_count(std::size_t given, const std::string &text,
                 const std::vector<std::string> &variables) {
    if (given != variables.size())
        throw ExpressionError(fmt::format("expression \"{}\" has {} variable{} but {} value{} "
                                          "were given",
                                          text, variables.size(), variables.size() == 1 ? "" : "s",
                                          given, given == 1 ? "" : "s"));
}

} // namespace

struct Expression::Program {
    std::string text;
    std::vector<std::string> variables;
    std::vector<Instr> code;
    std::size_t max_depth = 1;
    std::vector<bool> uses; // uses[k]: variable k occurs in the program
};

Expression::Expression() {
    auto p = std::make_shared<Program>();
    p->text.push_back('0'); // (operator= of a literal trips a false -Wrestrict in g++ 12)
    p->code.push_back({Op::Const, 0, 0.0});
    m_program = std::move(p);
}

Expression Expression::parse(std::string_view text, std::vector<std::string> variables,
                             const std::map<std::string, Real> &constants) {
    for (std::size_t i = 0; i < variables.size(); ++i) {
        check_name(variables[i], "variable");
        for (std::size_t j = 0; j < i; ++j)
            if (variables[j] == variables[i])
                throw ExpressionError(fmt::format("variable '{}' declared twice", variables[i]));
    }
    for (const auto &[name, value] : constants) check_name(name, "constant");

    const detail::NodePtr root = detail::parse_tree(text, variables, constants);
    detail::Bytecode bytecode = detail::compile(*root);

    auto p = std::make_shared<Program>();
    p->text = std::string(text);
    p->code = std::move(bytecode.code);
    p->max_depth = bytecode.max_depth;
    p->uses.assign(variables.size(), false);
    for (const Instr &in : p->code)
        if (in.op == Op::Var) p->uses[static_cast<std::size_t>(in.arg)] = true;
    p->variables = std::move(variables);
    Expression e;
    e.m_program = std::move(p);
    return e;
}

Real Expression::operator()(std::span<const Real> values) const {
    const Program &p = *m_program;
    if (values.size() != p.variables.size()) check_count(values.size(), p.text, p.variables);
    if (p.max_depth <= detail::inline_depth) {
        std::array<Real, detail::inline_depth> stack;
        return detail::run<Real>(p.code, values, 0, stack.data());
    }
    std::vector<Real> stack(p.max_depth);
    return detail::run<Real>(p.code, values, 0, stack.data());
}

Jet Expression::jet(std::span<const Real> values, std::size_t wrt) const {
    const Program &p = *m_program;
    if (values.size() != p.variables.size()) check_count(values.size(), p.text, p.variables);
    if (wrt >= p.variables.size() && !p.variables.empty())
        throw ExpressionError(fmt::format("expression \"{}\": no variable number {} to "
                                          "differentiate by ({} variables)",
                                          p.text, wrt, p.variables.size()));
    detail::Taylor result;
    if (p.max_depth <= detail::inline_depth) {
        std::array<detail::Taylor, detail::inline_depth> stack;
        result = detail::run<detail::Taylor>(p.code, values, wrt, stack.data());
    } else {
        std::vector<detail::Taylor> stack(p.max_depth);
        result = detail::run<detail::Taylor>(p.code, values, wrt, stack.data());
    }
    return result.d;
}

bool Expression::independent_of(std::size_t k) const {
    return k >= m_program->uses.size() || !m_program->uses[k];
}

bool Expression::is_constant() const {
    return std::none_of(m_program->uses.begin(), m_program->uses.end(), [](bool u) { return u; });
}

const std::string &Expression::text() const { return m_program->text; }
const std::vector<std::string> &Expression::variables() const { return m_program->variables; }

Real evaluate_constant(std::string_view text, const std::map<std::string, Real> &constants) {
    return Expression::parse(text, {}, constants)(std::span<const Real>());
}

} // namespace particula::expr
