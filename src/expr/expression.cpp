// Expressions: a recursive-descent parser builds a small tree, folds constant subtrees and
// emits a postfix program; one interpreter, templated on the number type, runs the program
// in plain doubles (values) or in third-order Taylor arithmetic (jets).
#include "particula/expr/expression.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "taylor.hpp"

namespace particula::expr {

namespace {

using detail::Taylor;

// The order matters: unary functions, then binary operators and functions form contiguous
// ranges, which the interpreter uses to dispatch the generic cases.
enum class Op : std::uint8_t {
    // Leaves and control flow.
    Const,
    Var,
    JumpIfZero, // pop; jump to arg if the value is zero
    Jump,
    Select, // tree only: c ? a : b, emitted as jumps
    // Unary.
    Neg,
    Not,
    AddC,  // x + value
    SubC,  // x - value
    RSubC, // value - x
    MulC,  // x * value
    DivC,  // x / value
    RDivC, // value / x
    PowInt,
    PowConst,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Asinh,
    Acosh,
    Atanh,
    Exp,
    Log,
    Log10,
    Log2,
    Sqrt,
    Cbrt,
    Abs,
    Sign,
    Floor,
    Ceil,
    Erf,
    // Binary.
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    Min,
    Max,
    Atan2,
    Hypot,
};

constexpr bool is_unary(Op op) { return op >= Op::Neg && op <= Op::Erf; }
constexpr bool is_binary(Op op) { return op >= Op::Add && op <= Op::Hypot; }

struct Instr {
    Op op;
    std::int32_t arg; // variable index, jump target or integer exponent
    Real value;       // constant or immediate operand
};

struct FunctionInfo {
    std::string_view name;
    Op op;
    int arity;
};

constexpr FunctionInfo functions[] = {
    {"sin", Op::Sin, 1},     {"cos", Op::Cos, 1},     {"tan", Op::Tan, 1},
    {"asin", Op::Asin, 1},   {"acos", Op::Acos, 1},   {"atan", Op::Atan, 1},
    {"sinh", Op::Sinh, 1},   {"cosh", Op::Cosh, 1},   {"tanh", Op::Tanh, 1},
    {"asinh", Op::Asinh, 1}, {"acosh", Op::Acosh, 1}, {"atanh", Op::Atanh, 1},
    {"exp", Op::Exp, 1},     {"log", Op::Log, 1},     {"ln", Op::Log, 1},
    {"log10", Op::Log10, 1}, {"log2", Op::Log2, 1},   {"sqrt", Op::Sqrt, 1},
    {"cbrt", Op::Cbrt, 1},   {"abs", Op::Abs, 1},     {"sign", Op::Sign, 1},
    {"floor", Op::Floor, 1}, {"ceil", Op::Ceil, 1},   {"erf", Op::Erf, 1},
    {"min", Op::Min, 2},     {"max", Op::Max, 2},     {"atan2", Op::Atan2, 2},
    {"pow", Op::Pow, 2},     {"hypot", Op::Hypot, 2}, {"if", Op::Select, 3},
};

const FunctionInfo *find_function(std::string_view name) {
    for (const auto &f : functions)
        if (f.name == name) return &f;
    return nullptr;
}

// ---------------------------------------------------------------------------------------
// Operations on plain doubles.

Real sign_of(Real x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x); }
Real truth(bool b) { return b ? 1.0 : 0.0; }

[[gnu::always_inline]] inline Real unary(const Instr &in, Real x) {
    switch (in.op) {
    case Op::Neg:
        return -x;
    case Op::Not:
        return truth(x == 0.0);
    case Op::AddC:
        return x + in.value;
    case Op::SubC:
        return x - in.value;
    case Op::RSubC:
        return in.value - x;
    case Op::MulC:
        return x * in.value;
    case Op::DivC:
        return x / in.value;
    case Op::RDivC:
        return in.value / x;
    case Op::PowInt:
        return detail::ipow(x, in.arg);
    case Op::PowConst:
        return std::pow(x, in.value);
    case Op::Sin:
        return std::sin(x);
    case Op::Cos:
        return std::cos(x);
    case Op::Tan:
        return std::tan(x);
    case Op::Asin:
        return std::asin(x);
    case Op::Acos:
        return std::acos(x);
    case Op::Atan:
        return std::atan(x);
    case Op::Sinh:
        return std::sinh(x);
    case Op::Cosh:
        return std::cosh(x);
    case Op::Tanh:
        return std::tanh(x);
    case Op::Asinh:
        return std::asinh(x);
    case Op::Acosh:
        return std::acosh(x);
    case Op::Atanh:
        return std::atanh(x);
    case Op::Exp:
        return std::exp(x);
    case Op::Log:
        return std::log(x);
    case Op::Log10:
        return std::log10(x);
    case Op::Log2:
        return std::log2(x);
    case Op::Sqrt:
        return std::sqrt(x);
    case Op::Cbrt:
        return std::cbrt(x);
    case Op::Abs:
        return std::abs(x);
    case Op::Sign:
        return sign_of(x);
    case Op::Floor:
        return std::floor(x);
    case Op::Ceil:
        return std::ceil(x);
    case Op::Erf:
        return std::erf(x);
    default:
        break;
    }
    PARTICULA_ASSERT(false);
    return std::numeric_limits<Real>::quiet_NaN();
}

[[gnu::always_inline]] inline Real binary(Op op, Real a, Real b) {
    switch (op) {
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div:
        return a / b;
    case Op::Pow:
        return std::pow(a, b);
    case Op::Lt:
        return truth(a < b);
    case Op::Le:
        return truth(a <= b);
    case Op::Gt:
        return truth(a > b);
    case Op::Ge:
        return truth(a >= b);
    case Op::Eq:
        return truth(a == b);
    case Op::Ne:
        return truth(a != b);
    case Op::And:
        return truth(a != 0.0 && b != 0.0);
    case Op::Or:
        return truth(a != 0.0 || b != 0.0);
    case Op::Min:
        return b < a ? b : a;
    case Op::Max:
        return b > a ? b : a;
    case Op::Atan2:
        return std::atan2(a, b);
    case Op::Hypot:
        return std::hypot(a, b);
    default:
        break;
    }
    PARTICULA_ASSERT(false);
    return std::numeric_limits<Real>::quiet_NaN();
}

// ---------------------------------------------------------------------------------------
// Operations on Taylor numbers: the value as above, derivatives by the chain rule with
// f', f'', f''' of each elementary function written out.

Taylor unary(const Instr &in, const Taylor &u) {
    const Real x = u.d[0];
    switch (in.op) {
    case Op::Neg:
        return -u;
    case Op::AddC:
        return u + in.value;
    case Op::SubC:
        return u + (-in.value);
    case Op::RSubC:
        return -u + in.value;
    case Op::MulC:
        return u * in.value;
    case Op::DivC:
        return u / in.value;
    case Op::PowInt:
        return detail::pow_constant(u, static_cast<Real>(in.arg));
    case Op::PowConst:
        return detail::pow_constant(u, in.value);
    case Op::Sqrt:
        return detail::sqrt(u);
    default:
        break;
    }
    if (u.is_constant()) return Taylor::constant(unary(in, x));
    switch (in.op) {
    case Op::RDivC: {
        const Real i = 1.0 / x;
        const Real c = in.value;
        return detail::compose(u, c / x, -c * i * i, 2.0 * c * i * i * i, -6.0 * c * i * i * i * i);
    }
    case Op::Sin: {
        const Real s = std::sin(x), c = std::cos(x);
        return detail::compose(u, s, c, -s, -c);
    }
    case Op::Cos: {
        const Real s = std::sin(x), c = std::cos(x);
        return detail::compose(u, c, -s, -c, s);
    }
    case Op::Tan: {
        const Real t = std::tan(x), s2 = 1.0 + t * t;
        return detail::compose(u, t, s2, 2.0 * t * s2, 2.0 * s2 * (s2 + 2.0 * t * t));
    }
    case Op::Asin:
    case Op::Acos: {
        const Real q = 1.0 / (1.0 - x * x), r = std::sqrt(q), r3 = r * r * r;
        const Real sg = in.op == Op::Asin ? 1.0 : -1.0;
        return detail::compose(u, in.op == Op::Asin ? std::asin(x) : std::acos(x), sg * r,
                               sg * x * r3, sg * r3 * (1.0 + 3.0 * x * x * q));
    }
    case Op::Atan: {
        const Real q = 1.0 / (1.0 + x * x);
        return detail::compose(u, std::atan(x), q, -2.0 * x * q * q,
                               q * q * (8.0 * x * x * q - 2.0));
    }
    case Op::Sinh: {
        const Real s = std::sinh(x), c = std::cosh(x);
        return detail::compose(u, s, c, s, c);
    }
    case Op::Cosh: {
        const Real s = std::sinh(x), c = std::cosh(x);
        return detail::compose(u, c, s, c, s);
    }
    case Op::Tanh: {
        const Real t = std::tanh(x), s = 1.0 - t * t;
        return detail::compose(u, t, s, -2.0 * t * s, s * (4.0 * t * t - 2.0 * s));
    }
    case Op::Asinh:
    case Op::Acosh: {
        const Real q = 1.0 / (in.op == Op::Asinh ? x * x + 1.0 : x * x - 1.0);
        const Real r = std::sqrt(q), r3 = r * r * r;
        return detail::compose(u, in.op == Op::Asinh ? std::asinh(x) : std::acosh(x), r, -x * r3,
                               r3 * (3.0 * x * x * q - 1.0));
    }
    case Op::Atanh: {
        const Real q = 1.0 / (1.0 - x * x);
        return detail::compose(u, std::atanh(x), q, 2.0 * x * q * q,
                               q * q * (2.0 + 8.0 * x * x * q));
    }
    case Op::Exp:
        return detail::exp(u);
    case Op::Log:
        return detail::log(u);
    case Op::Log10:
    case Op::Log2: {
        const Real scale = in.op == Op::Log10 ? std::numbers::log10e : std::numbers::log2e;
        Taylor h = detail::log(u) * scale;
        h.d[0] = unary(in, x);
        return h;
    }
    case Op::Cbrt: {
        const Real c = std::cbrt(x), i = 1.0 / c, i2 = i * i, i5 = i2 * i2 * i;
        return detail::compose(u, c, i2 / 3.0, -2.0 * i5 / 9.0, 10.0 * i5 * i2 * i / 27.0);
    }
    case Op::Abs:
        return detail::compose(u, std::abs(x), sign_of(x), 0.0, 0.0);
    case Op::Erf: {
        const Real g = std::numbers::inv_sqrtpi * 2.0 * std::exp(-x * x);
        return detail::compose(u, std::erf(x), g, -2.0 * x * g, (4.0 * x * x - 2.0) * g);
    }
    default:
        // Piecewise constant: Not, Sign, Floor, Ceil.
        return Taylor::constant(unary(in, x));
    }
}

Taylor binary(Op op, const Taylor &a, const Taylor &b) {
    switch (op) {
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div:
        return a / b;
    case Op::Pow:
        return detail::pow(a, b);
    case Op::Min:
        return b.d[0] < a.d[0] ? b : a;
    case Op::Max:
        return b.d[0] > a.d[0] ? b : a;
    case Op::Atan2:
        return detail::atan2(a, b);
    case Op::Hypot:
        return detail::hypot(a, b);
    default:
        // Comparisons and logic: piecewise constant.
        return Taylor::constant(binary(op, a.d[0], b.d[0]));
    }
}

Real value_of(Real x) { return x; }
Real value_of(const Taylor &x) { return x.d[0]; }

template <class T>
T leaf_variable(Real v, bool active) {
    if constexpr (std::is_same_v<T, Real>) {
        (void)active;
        return v;
    } else {
        return active ? Taylor::variable(v) : Taylor::constant(v);
    }
}

template <class T>
T leaf_constant(Real v) {
    if constexpr (std::is_same_v<T, Real>)
        return v;
    else
        return Taylor::constant(v);
}

/// The interpreter.  `stack` has room for the program's maximal depth.
template <class T>
T run(const std::vector<Instr> &code, std::span<const Real> values, std::size_t wrt, T *stack) {
    T *sp = stack; // next free slot
    const std::size_t n = code.size();
    for (std::size_t pc = 0; pc < n; ++pc) {
        const Instr &in = code[pc];
        switch (in.op) {
        case Op::Const:
            *sp++ = leaf_constant<T>(in.value);
            break;
        case Op::Var: {
            const auto k = static_cast<std::size_t>(in.arg);
            *sp++ = leaf_variable<T>(values[k], k == wrt);
            break;
        }
        case Op::JumpIfZero:
            --sp;
            if (value_of(*sp) == 0.0) pc = static_cast<std::size_t>(in.arg) - 1;
            break;
        case Op::Jump:
            pc = static_cast<std::size_t>(in.arg) - 1;
            break;
        case Op::AddC:
            sp[-1] = sp[-1] + in.value;
            break;
        case Op::MulC:
            sp[-1] = sp[-1] * in.value;
            break;
        case Op::Add:
            --sp;
            sp[-1] = sp[-1] + sp[0];
            break;
        case Op::Sub:
            --sp;
            sp[-1] = sp[-1] - sp[0];
            break;
        case Op::Mul:
            --sp;
            sp[-1] = sp[-1] * sp[0];
            break;
        case Op::Div:
            --sp;
            sp[-1] = sp[-1] / sp[0];
            break;
        default:
            if (is_binary(in.op)) {
                --sp;
                sp[-1] = binary(in.op, sp[-1], sp[0]);
            } else {
                PARTICULA_ASSERT(is_unary(in.op));
                sp[-1] = unary(in, sp[-1]);
            }
        }
    }
    PARTICULA_ASSERT(sp == stack + 1);
    return stack[0];
}

/// Depth up to which the evaluation stack lives in the caller's frame; deeper programs
/// (hardly written by hand) fall back to one allocation per evaluation.
constexpr std::size_t inline_depth = 64;

// ---------------------------------------------------------------------------------------
// Parser.

struct Node {
    Op op = Op::Const;
    Real value = 0.0;
    std::int32_t arg = 0;
    std::array<std::unique_ptr<Node>, 3> kid;

    bool is_const() const { return op == Op::Const; }
};
using NodePtr = std::unique_ptr<Node>;

NodePtr make_const(Real v) {
    auto n = std::make_unique<Node>();
    n->op = Op::Const;
    n->value = v;
    return n;
}

bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_integer_exponent(Real p) { return p == std::nearbyint(p) && std::abs(p) <= 1024.0; }

/// Evaluate a node whose children are all constants.
Real fold(const Node &n) {
    if (is_binary(n.op)) return binary(n.op, n.kid[0]->value, n.kid[1]->value);
    return unary(Instr{n.op, n.arg, n.value}, n.kid[0]->value);
}

class Parser {
public:
    Parser(std::string_view text, const std::vector<std::string> &variables,
           const std::map<std::string, Real> &constants)
        : m_text(text), m_variables(variables), m_constants(constants) {}

    NodePtr parse() {
        skip_space();
        if (m_pos == m_text.size()) fail_at(m_pos, "empty expression");
        NodePtr root = ternary();
        skip_space();
        if (m_pos != m_text.size())
            fail_at(m_pos,
                    fmt::format("expected an operator or the end but found {}{}", found(), hint()));
        return root;
    }

    [[noreturn]] void fail_at(std::size_t pos, const std::string &what) const {
        throw ExpressionError(fmt::format("in \"{}\": at column {}: {}", m_text, pos + 1, what));
    }

private:
    std::string_view m_text;
    const std::vector<std::string> &m_variables;
    const std::map<std::string, Real> &m_constants;
    std::size_t m_pos = 0;
    std::size_t m_nesting = 0;

    /// Bounds the recursion, so that "((((...": fails with a message, not a stack overflow.
    class Nest {
    public:
        explicit Nest(Parser &p) : m_parser(p) {
            if (++m_parser.m_nesting > max_nesting)
                m_parser.fail_at(m_parser.m_pos,
                                 fmt::format("nested more than {} levels deep", max_nesting));
        }
        ~Nest() { --m_parser.m_nesting; }
        Nest(const Nest &) = delete;
        Nest &operator=(const Nest &) = delete;

    private:
        Parser &m_parser;
    };
    static constexpr std::size_t max_nesting = 1000;

    void skip_space() {
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' ||
                                         m_text[m_pos] == '\n' || m_text[m_pos] == '\r'))
            ++m_pos;
    }

    /// Consume `token` (after blanks) if it is next; "<" does not match the start of "<=".
    bool accept(std::string_view token) {
        skip_space();
        if (m_text.substr(m_pos, token.size()) != token) return false;
        if (token.size() == 1 && m_pos + 1 < m_text.size()) {
            const char next = m_text[m_pos + 1];
            if ((token == "<" || token == ">" || token == "!") && next == '=') return false;
            if (token == "*" && next == '*') return false;
        }
        m_pos += token.size();
        return true;
    }

    void expect(std::string_view token) {
        if (!accept(token))
            fail_at(m_pos, fmt::format("expected '{}' but found {}", token, found()));
    }

    std::string found() const {
        if (m_pos >= m_text.size()) return "the end of the expression";
        std::size_t end = m_pos + 1;
        auto byte = [&](std::size_t i) { return static_cast<unsigned char>(m_text[i]); };
        if (is_name_char(m_text[m_pos]) || m_text[m_pos] == '.')
            while (end < m_text.size() && (is_name_char(m_text[end]) || m_text[end] == '.')) ++end;
        else if (byte(m_pos) >= 0xC0) // the whole UTF-8 character, not its first byte
            while (end < m_text.size() && (byte(end) & 0xC0) == 0x80) ++end;
        return fmt::format("'{}'", m_text.substr(m_pos, end - m_pos));
    }

    /// '&', '|' and '=' alone are common slips for the C operators.
    std::string hint() const {
        if (m_pos >= m_text.size()) return "";
        const char c = m_text[m_pos];
        if (c == '&' || c == '|' || c == '=') return fmt::format(" (did you mean '{}{}'?)", c, c);
        return "";
    }

    static NodePtr node(Op op, NodePtr a, NodePtr b = nullptr, NodePtr c = nullptr) {
        auto n = std::make_unique<Node>();
        n->op = op;
        n->kid[0] = std::move(a);
        n->kid[1] = std::move(b);
        n->kid[2] = std::move(c);
        if (op == Op::Select) {
            if (n->kid[0]->is_const()) return std::move(n->kid[n->kid[0]->value != 0.0 ? 1 : 2]);
            return n;
        }
        if (op == Op::Pow && n->kid[1]->is_const()) {
            // Constant exponent: power rule (integer powers by multiplication).
            const Real p = n->kid[1]->value;
            n->kid[1].reset();
            if (is_integer_exponent(p)) {
                n->op = Op::PowInt;
                n->arg = static_cast<std::int32_t>(p);
            } else {
                n->op = Op::PowConst;
                n->value = p;
            }
        }
        const bool all_const = n->kid[0]->is_const() && (!n->kid[1] || n->kid[1]->is_const());
        if (all_const) return make_const(fold(*n));
        return n;
    }

    NodePtr ternary() {
        const Nest nest(*this);
        NodePtr c = logical_or();
        if (!accept("?")) return c;
        NodePtr a = ternary();
        expect(":");
        NodePtr b = ternary();
        return node(Op::Select, std::move(c), std::move(a), std::move(b));
    }

    NodePtr logical_or() {
        NodePtr a = logical_and();
        while (accept("||")) a = node(Op::Or, std::move(a), logical_and());
        return a;
    }

    NodePtr logical_and() {
        NodePtr a = equality();
        while (accept("&&")) a = node(Op::And, std::move(a), equality());
        return a;
    }

    NodePtr equality() {
        NodePtr a = relational();
        for (;;) {
            if (accept("=="))
                a = node(Op::Eq, std::move(a), relational());
            else if (accept("!="))
                a = node(Op::Ne, std::move(a), relational());
            else
                return a;
        }
    }

    NodePtr relational() {
        NodePtr a = additive();
        for (;;) {
            if (accept("<="))
                a = node(Op::Le, std::move(a), additive());
            else if (accept(">="))
                a = node(Op::Ge, std::move(a), additive());
            else if (accept("<"))
                a = node(Op::Lt, std::move(a), additive());
            else if (accept(">"))
                a = node(Op::Gt, std::move(a), additive());
            else
                return a;
        }
    }

    NodePtr additive() {
        NodePtr a = multiplicative();
        for (;;) {
            if (accept("+"))
                a = node(Op::Add, std::move(a), multiplicative());
            else if (accept("-"))
                a = node(Op::Sub, std::move(a), multiplicative());
            else
                return a;
        }
    }

    NodePtr multiplicative() {
        NodePtr a = prefix();
        for (;;) {
            if (accept("*"))
                a = node(Op::Mul, std::move(a), prefix());
            else if (accept("/"))
                a = node(Op::Div, std::move(a), prefix());
            else
                return a;
        }
    }

    // Unary minus binds weaker than '^': -x^2 = -(x^2), but 2^-1 = 0.5.
    NodePtr prefix() {
        const Nest nest(*this);
        if (accept("-")) return node(Op::Neg, prefix());
        if (accept("+")) return prefix();
        if (accept("!")) return node(Op::Not, prefix());
        return power();
    }

    NodePtr power() {
        NodePtr base = primary();
        if (accept("^") || accept("**")) return node(Op::Pow, std::move(base), prefix());
        return base;
    }

    NodePtr primary() {
        skip_space();
        const std::size_t start = m_pos;
        if (m_pos == m_text.size())
            fail_at(m_pos, "expected a number, a name or '(' but found the end of the expression");
        const char c = m_text[m_pos];
        if (is_digit(c) || (c == '.' && m_pos + 1 < m_text.size() && is_digit(m_text[m_pos + 1])))
            return number();
        if (is_name_start(c)) return name();
        if (accept("(")) {
            NodePtr inner = ternary();
            expect(")");
            return inner;
        }
        fail_at(start,
                fmt::format("expected a number, a name or '(' but found {}{}", found(), hint()));
    }

    NodePtr number() {
        const std::size_t start = m_pos;
        while (m_pos < m_text.size() && is_digit(m_text[m_pos])) ++m_pos;
        if (m_pos < m_text.size() && m_text[m_pos] == '.') {
            ++m_pos;
            while (m_pos < m_text.size() && is_digit(m_text[m_pos])) ++m_pos;
        }
        if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
            std::size_t p = m_pos + 1;
            if (p < m_text.size() && (m_text[p] == '+' || m_text[p] == '-')) ++p;
            if (p < m_text.size() && is_digit(m_text[p])) {
                while (p < m_text.size() && is_digit(m_text[p])) ++p;
                m_pos = p;
            } else {
                fail_at(m_pos, "expected the digits of an exponent after 'e'");
            }
        }
        if (m_pos < m_text.size() && is_name_start(m_text[m_pos]))
            fail_at(m_pos,
                    fmt::format("unexpected {} after a number (write '*' to multiply)", found()));
        Real v = 0.0;
        const char *first = m_text.data() + start;
        const char *last = m_text.data() + m_pos;
        const auto [ptr, ec] = std::from_chars(first, last, v);
        if (ec == std::errc::result_out_of_range)
            fail_at(start, fmt::format("number '{}' is out of range",
                                       m_text.substr(start, m_pos - start)));
        if (ec != std::errc() || ptr != last)
            fail_at(start, fmt::format("bad number '{}'", m_text.substr(start, m_pos - start)));
        return make_const(v);
    }

    NodePtr name() {
        const std::size_t start = m_pos;
        while (m_pos < m_text.size() && is_name_char(m_text[m_pos])) ++m_pos;
        const std::string id(m_text.substr(start, m_pos - start));
        skip_space();
        const bool call = m_pos < m_text.size() && m_text[m_pos] == '(';
        if (call) return function_call(id, start);

        // Variables shadow the caller's constants, which shadow pi and e.
        const auto v = std::find(m_variables.begin(), m_variables.end(), id);
        if (v != m_variables.end()) {
            auto n = std::make_unique<Node>();
            n->op = Op::Var;
            n->arg = static_cast<std::int32_t>(v - m_variables.begin());
            return n;
        }
        if (const auto k = m_constants.find(id); k != m_constants.end())
            return make_const(k->second);
        if (id == "pi") return make_const(std::numbers::pi);
        if (id == "e") return make_const(std::numbers::e);
        if (find_function(id))
            fail_at(start, fmt::format("'{}' is a function: write {}(...)", id, id));
        fail_at(start, fmt::format("unknown name '{}' ({})", id, known_names()));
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

    NodePtr function_call(const std::string &id, std::size_t start) {
        const FunctionInfo *f = find_function(id);
        if (!f) {
            std::string list;
            for (const auto &g : functions)
                list += (list.empty() ? "" : ", ") + std::string(g.name);
            if (std::find(m_variables.begin(), m_variables.end(), id) != m_variables.end() ||
                m_constants.count(id) || id == "pi" || id == "e")
                fail_at(start, fmt::format("'{}' is not a function (write '*' to multiply)", id));
            fail_at(start, fmt::format("unknown function '{}' (functions: {})", id, list));
        }
        expect("(");
        std::vector<NodePtr> args;
        skip_space();
        if (!accept(")")) {
            do {
                args.push_back(ternary());
            } while (accept(","));
            expect(")");
        }
        if (static_cast<int>(args.size()) != f->arity)
            fail_at(start, fmt::format("function '{}' takes {} argument{}, got {}", id, f->arity,
                                       f->arity == 1 ? "" : "s", args.size()));
        args.resize(3);
        return node(f->op, std::move(args[0]), std::move(args[1]), std::move(args[2]));
    }
};

/// Emit the postfix program of a folded tree, tracking the stack depth.
class Emitter {
public:
    std::vector<Instr> code;
    std::size_t max_depth = 0;

    void emit(const Node &n) {
        switch (n.op) {
        case Op::Const:
            push({Op::Const, 0, n.value}, +1);
            return;
        case Op::Var:
            push({Op::Var, n.arg, 0.0}, +1);
            return;
        case Op::Select: {
            emit(*n.kid[0]);
            push({Op::JumpIfZero, 0, 0.0}, -1);
            const std::size_t to_else = code.size() - 1;
            emit(*n.kid[1]);
            push({Op::Jump, 0, 0.0}, -1); // the else branch pushes its own value
            const std::size_t to_end = code.size() - 1;
            code[to_else].arg = static_cast<std::int32_t>(code.size());
            emit(*n.kid[2]);
            code[to_end].arg = static_cast<std::int32_t>(code.size());
            return;
        }
        default:
            break;
        }
        if (is_unary(n.op)) {
            emit(*n.kid[0]);
            push({n.op, n.arg, n.value}, 0);
            return;
        }
        PARTICULA_ASSERT(is_binary(n.op));
        const Node &a = *n.kid[0];
        const Node &b = *n.kid[1];
        // One operand a constant: an immediate operand saves a push and a pop.
        if (b.is_const() &&
            (n.op == Op::Add || n.op == Op::Sub || n.op == Op::Mul || n.op == Op::Div)) {
            emit(a);
            const Op op = n.op == Op::Add   ? Op::AddC
                          : n.op == Op::Sub ? Op::SubC
                          : n.op == Op::Mul ? Op::MulC
                                            : Op::DivC;
            push({op, 0, b.value}, 0);
            return;
        }
        if (a.is_const() &&
            (n.op == Op::Add || n.op == Op::Sub || n.op == Op::Mul || n.op == Op::Div)) {
            emit(b);
            const Op op = n.op == Op::Add   ? Op::AddC
                          : n.op == Op::Sub ? Op::RSubC
                          : n.op == Op::Mul ? Op::MulC
                                            : Op::RDivC;
            push({op, 0, a.value}, 0);
            return;
        }
        emit(a);
        emit(b);
        push({n.op, 0, 0.0}, -1);
    }

private:
    std::size_t m_depth = 0;

    void push(Instr in, int change) {
        code.push_back(in);
        m_depth = static_cast<std::size_t>(static_cast<long>(m_depth) + change);
        max_depth = std::max(max_depth, m_depth);
    }
};

void check_name(const std::string &name, std::string_view what) {
    bool ok = !name.empty() && is_name_start(name[0]);
    for (const char c : name) ok = ok && is_name_char(c);
    if (!ok)
        throw ExpressionError(fmt::format("bad {} name '{}': use letters, digits and '_', "
                                          "starting with a letter",
                                          what, name));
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

    Parser parser(text, variables, constants);
    const NodePtr root = parser.parse();
    Emitter emitter;
    emitter.emit(*root);

    auto p = std::make_shared<Program>();
    p->text = std::string(text);
    p->code = std::move(emitter.code);
    p->max_depth = emitter.max_depth;
    p->uses.assign(variables.size(), false);
    for (const Instr &in : p->code)
        if (in.op == Op::Var) p->uses[static_cast<std::size_t>(in.arg)] = true;
    p->variables = std::move(variables);
    Expression e;
    e.m_program = std::move(p);
    return e;
}

namespace {
void check_count(std::size_t given, const std::string &text,
                 const std::vector<std::string> &variables) {
    if (given != variables.size())
        throw ExpressionError(fmt::format("expression \"{}\" has {} variable{} but {} value{} "
                                          "were given",
                                          text, variables.size(), variables.size() == 1 ? "" : "s",
                                          given, given == 1 ? "" : "s"));
}
} // namespace

Real Expression::operator()(std::span<const Real> values) const {
    const Program &p = *m_program;
    if (values.size() != p.variables.size()) check_count(values.size(), p.text, p.variables);
    if (p.max_depth <= inline_depth) {
        std::array<Real, inline_depth> stack;
        return run<Real>(p.code, values, 0, stack.data());
    }
    std::vector<Real> stack(p.max_depth);
    return run<Real>(p.code, values, 0, stack.data());
}

Jet Expression::jet(std::span<const Real> values, std::size_t wrt) const {
    const Program &p = *m_program;
    if (values.size() != p.variables.size()) check_count(values.size(), p.text, p.variables);
    if (wrt >= p.variables.size() && !p.variables.empty())
        throw ExpressionError(fmt::format("expression \"{}\": no variable number {} to "
                                          "differentiate by ({} variables)",
                                          p.text, wrt, p.variables.size()));
    Taylor result;
    if (p.max_depth <= inline_depth) {
        std::array<Taylor, inline_depth> stack;
        result = run<Taylor>(p.code, values, wrt, stack.data());
    } else {
        std::vector<Taylor> stack(p.max_depth);
        result = run<Taylor>(p.code, values, wrt, stack.data());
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
