// Recursive descent over the grammar of expression.hpp, one function per precedence level.
#include "parser.hpp"

#include <algorithm>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "functions.hpp"
#include "lexer.hpp"

namespace particula::expr::detail {

namespace {

class Parser {
public:
    Parser(std::string_view text, const std::vector<std::string> &variables,
           const std::map<std::string, Real> &constants)
        : m_lex(text), m_variables(variables), m_constants(constants) {}

    NodePtr parse() {
        m_lex.skip_space();
        if (m_lex.at_end()) m_lex.fail_at(m_lex.pos(), "empty expression");
        NodePtr root = ternary();
        m_lex.skip_space();
        if (!m_lex.at_end())
            m_lex.fail_at(m_lex.pos(), fmt::format("expected an operator or the end but found {}{}",
                                                   m_lex.found(), m_lex.hint()));
        return root;
    }

private:
    Lexer m_lex;
    const std::vector<std::string> &m_variables;
    const std::map<std::string, Real> &m_constants;
    std::size_t m_nesting = 0;

    /// Bounds the recursion, so that "((((...": fails with a message, not a stack overflow.
    class Nest {
    public:
        explicit Nest(Parser &p) : m_parser(p) {
            if (++m_parser.m_nesting > max_nesting)
                m_parser.m_lex.fail_at(m_parser.m_lex.pos(),
                                       fmt::format("nested more than {} levels deep", max_nesting));
        }
        ~Nest() { --m_parser.m_nesting; }
        Nest(const Nest &) = delete;
        Nest &operator=(const Nest &) = delete;

    private:
        Parser &m_parser;
    };
    static constexpr std::size_t max_nesting = 1000;

    bool accept(std::string_view token) { return m_lex.accept(token); }

    NodePtr ternary() {
        const Nest nest(*this);
        NodePtr c = logical_or();
        if (!accept("?")) return c;
        NodePtr a = ternary();
        m_lex.expect(":");
        NodePtr b = ternary();
        return make_node(Op::Select, std::move(c), std::move(a), std::move(b));
    }

    NodePtr logical_or() {
        NodePtr a = logical_and();
        while (accept("||")) a = make_node(Op::Or, std::move(a), logical_and());
        return a;
    }

    NodePtr logical_and() {
        NodePtr a = equality();
        while (accept("&&")) a = make_node(Op::And, std::move(a), equality());
        return a;
    }

    NodePtr equality() {
        NodePtr a = relational();
        for (;;) {
            if (accept("=="))
                a = make_node(Op::Eq, std::move(a), relational());
            else if (accept("!="))
                a = make_node(Op::Ne, std::move(a), relational());
            else
                return a;
        }
    }

    NodePtr relational() {
        NodePtr a = additive();
        for (;;) {
            if (accept("<="))
                a = make_node(Op::Le, std::move(a), additive());
            else if (accept(">="))
                a = make_node(Op::Ge, std::move(a), additive());
            else if (accept("<"))
                a = make_node(Op::Lt, std::move(a), additive());
            else if (accept(">"))
                a = make_node(Op::Gt, std::move(a), additive());
            else
                return a;
        }
    }

    NodePtr additive() {
        NodePtr a = multiplicative();
        for (;;) {
            if (accept("+"))
                a = make_node(Op::Add, std::move(a), multiplicative());
            else if (accept("-"))
                a = make_node(Op::Sub, std::move(a), multiplicative());
            else
                return a;
        }
    }

    NodePtr multiplicative() {
        NodePtr a = prefix();
        for (;;) {
            if (accept("*"))
                a = make_node(Op::Mul, std::move(a), prefix());
            else if (accept("/"))
                a = make_node(Op::Div, std::move(a), prefix());
            else
                return a;
        }
    }

    // Unary minus binds weaker than '^': -x^2 = -(x^2), but 2^-1 = 0.5.
    NodePtr prefix() {
        const Nest nest(*this);
        if (accept("-")) return make_node(Op::Neg, prefix());
        if (accept("+")) return prefix();
        if (accept("!")) return make_node(Op::Not, prefix());
        return power();
    }

    NodePtr power() {
        NodePtr base = primary();
        if (accept("^") || accept("**")) return make_node(Op::Pow, std::move(base), prefix());
        return base;
    }

    NodePtr primary() {
        m_lex.skip_space();
        const std::size_t start = m_lex.pos();
        if (m_lex.at_end())
            m_lex.fail_at(start,
                          "expected a number, a name or '(' but found the end of the expression");
        if (m_lex.at_number()) return make_const(m_lex.number());
        if (is_name_start(m_lex.peek())) return name();
        if (accept("(")) {
            NodePtr inner = ternary();
            m_lex.expect(")");
            return inner;
        }
        m_lex.fail_at(start, fmt::format("expected a number, a name or '(' but found {}{}",
                                         m_lex.found(), m_lex.hint()));
    }

    bool is_variable(const std::string &id) const {
        return std::find(m_variables.begin(), m_variables.end(), id) != m_variables.end();
    }

    NodePtr name() {
        const std::size_t start = m_lex.pos();
        const std::string id = m_lex.name();
        m_lex.skip_space();
        const bool call = !m_lex.at_end() && m_lex.peek() == '(';
        if (call) return function_call(id, start);

        // Variables shadow the caller's constants, which shadow pi and e.
        const auto v = std::find(m_variables.begin(), m_variables.end(), id);
        if (v != m_variables.end())
            return make_variable(static_cast<std::int32_t>(v - m_variables.begin()));
        if (const auto k = m_constants.find(id); k != m_constants.end())
            return make_const(k->second);
        if (id == "pi") return make_const(std::numbers::pi);
        if (id == "e") return make_const(std::numbers::e);
        if (find_function(id))
            m_lex.fail_at(start, fmt::format("'{}' is a function: write {}(...)", id, id));
        m_lex.fail_at(start, fmt::format("unknown name '{}' ({})", id, known_names()));
    }

    std::string known_names() const {
        std::string out = "variables: ";
        if (m_variables.empty()) out += "none";
        for (std::size_t i = 0; i < m_variables.size(); ++i)
            out += (i ? ", " : "") + m_variables[i];
        out += "; constants: ";
        for (const auto &[k, value] : m_constants) out += k + ", ";
        out += "pi, e";
        return out;
    }

    [[noreturn]] void unknown_function(const std::string &id, std::size_t start) const {
        std::string list;
        for (const auto &g : functions) list += (list.empty() ? "" : ", ") + std::string(g.name);
        if (is_variable(id) || m_constants.count(id) || id == "pi" || id == "e")
            m_lex.fail_at(start, fmt::format("'{}' is not a function (write '*' to multiply)", id));
        m_lex.fail_at(start, fmt::format("unknown function '{}' (functions: {})", id, list));
    }

    NodePtr function_call(const std::string &id, std::size_t start) {
        const FunctionInfo *f = find_function(id);
        if (!f) unknown_function(id, start);
        m_lex.expect("(");
        std::vector<NodePtr> args;
        m_lex.skip_space();
        if (!accept(")")) {
            do {
                args.push_back(ternary());
            } while (accept(","));
            m_lex.expect(")");
        }
        if (static_cast<int>(args.size()) != f->arity)
            m_lex.fail_at(start, fmt::format("function '{}' takes {} argument{}, got {}", id,
                                             f->arity, f->arity == 1 ? "" : "s", args.size()));
        args.resize(3);
        return make_node(f->op, std::move(args[0]), std::move(args[1]), std::move(args[2]));
    }
};

} // namespace

NodePtr parse_tree(std::string_view text, const std::vector<std::string> &variables,
                   const std::map<std::string, Real> &constants) {
    return Parser(text, variables, constants).parse();
}

} // namespace particula::expr::detail
