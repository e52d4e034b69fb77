#pragma once
// The operations of the instruction set on plain doubles: what the interpreter runs for values
// and what constant folding evaluates at compile time.
#include <cmath>
#include <limits>

#include "particula/core/error.hpp"

#include "bytecode.hpp"
#include "taylor.hpp" // ipow

namespace particula::expr::detail {

inline Real sign_of(Real x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x); }
inline Real truth(bool b) { return b ? 1.0 : 0.0; }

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
        return ipow(x, in.arg);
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

} // namespace particula::expr::detail
