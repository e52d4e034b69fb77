#pragma once
// Expressions from case files ("1 + 0.5*cos(x)", "u^2/2") compiled once and evaluated fast,
// with exact derivatives by forward-mode automatic differentiation (truncated Taylor
// arithmetic up to third order), so that v', f', f'', f''' are accurate to round-off.
#include <array>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula::expr {

/// A syntax error or an unknown name; what() says what and where ("at column 7: ...").
class ExpressionError : public InputError {
public:
    using InputError::InputError;
};

/// Value and the first three derivatives with respect to one variable.
using Jet = std::array<Real, 4>;

/// Grammar, loosest binding first:
///   c ? a : b (right associative) | || | && | == != | < <= > >= | + - | * / |
///   unary - + ! | ^ (right associative; tighter than unary minus: -x^2 = -(x^2), 2^-1 = 0.5)
/// Numbers 1, 1.5, 1e-3, .5; names are the declared variables, then the caller's constants,
/// then pi and e.  Comparisons and logic give 1 or 0 (derivative 0); a condition is true when
/// it is not 0 (NaN is true), and only the branch taken is evaluated.  Functions: sin cos tan
/// asin acos atan sinh cosh tanh asinh acosh atanh exp log (natural; also ln) log10 log2 sqrt
/// cbrt abs sign floor ceil erf, min max atan2 pow hypot (two arguments) and if(c, a, b).
/// A power with a constant integer exponent is a product (negative bases allowed, exact
/// derivatives); a^b with b depending on the variable of a jet is exp(b log a).
/// Constant subexpressions are folded when parsed.  An Expression is immutable: copies share
/// the compiled program and may be evaluated from several threads at once.
class Expression {
public:
    Expression(); ///< the constant 0, with no variables

    /// Compile `text`.  `variables` are the names the expression may use, in the order in which
    /// their values are passed; `constants` adds named constants beside the built-in pi and e.
    static Expression parse(std::string_view text, std::vector<std::string> variables,
                            const std::map<std::string, Real> &constants = {});

    /// Value at the given variable values (one per declared variable).
    Real operator()(std::span<const Real> values) const;
    Real operator()(Real x) const { return (*this)(std::span<const Real>(&x, 1)); }

    /// Value and derivatives d^k/dv^k, k = 0..3, with respect to variable `wrt`.
    Jet jet(std::span<const Real> values, std::size_t wrt = 0) const;
    Jet jet(Real x) const { return jet(std::span<const Real>(&x, 1), 0); }

    /// True if the expression does not use variable `k`.
    bool independent_of(std::size_t k) const;
    /// True if the expression uses none of its variables (after folding constants).
    bool is_constant() const;

    const std::string &text() const;
    const std::vector<std::string> &variables() const;

private:
    struct Program;
    std::shared_ptr<const Program> m_program;
};

/// Evaluate an expression of constants only ("2*pi", "1/3"); throws ExpressionError.
Real evaluate_constant(std::string_view text, const std::map<std::string, Real> &constants = {});

} // namespace particula::expr
