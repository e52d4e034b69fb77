#pragma once
// The operations of the instruction set on Taylor numbers: the value as on doubles, derivatives
// by the chain rule with f', f'', f''' of each elementary function written out.
#include <cmath>
#include <numbers>

#include "bytecode.hpp"
#include "real_ops.hpp"
#include "taylor.hpp"

namespace particula::expr::detail {

/// The trigonometric functions and their inverses at a non-constant argument.
inline Taylor trigonometric(const Instr &in, const Taylor &u) {
    const Real x = u.d[0];
    switch (in.op) {
    case Op::Sin: {
        const Real s = std::sin(x), c = std::cos(x);
        return compose(u, s, c, -s, -c);
    }
    case Op::Cos: {
        const Real s = std::sin(x), c = std::cos(x);
        return compose(u, c, -s, -c, s);
    }
    case Op::Tan: {
        const Real t = std::tan(x), s2 = 1.0 + t * t;
        return compose(u, t, s2, 2.0 * t * s2, 2.0 * s2 * (s2 + 2.0 * t * t));
    }
    case Op::Asin:
    case Op::Acos: {
        const Real q = 1.0 / (1.0 - x * x), r = std::sqrt(q), r3 = r * r * r;
        const Real sg = in.op == Op::Asin ? 1.0 : -1.0;
        return compose(u, in.op == Op::Asin ? std::asin(x) : std::acos(x), sg * r, sg * x * r3,
                       sg * r3 * (1.0 + 3.0 * x * x * q));
    }
    default: { // Op::Atan
        const Real q = 1.0 / (1.0 + x * x);
        return compose(u, std::atan(x), q, -2.0 * x * q * q, q * q * (8.0 * x * x * q - 2.0));
    }
    }
}

/// The hyperbolic functions and their inverses at a non-constant argument.
inline Taylor hyperbolic(const Instr &in, const Taylor &u) {
    const Real x = u.d[0];
    switch (in.op) {
    case Op::Sinh: {
        const Real s = std::sinh(x), c = std::cosh(x);
        return compose(u, s, c, s, c);
    }
    case Op::Cosh: {
        const Real s = std::sinh(x), c = std::cosh(x);
        return compose(u, c, s, c, s);
    }
    case Op::Tanh: {
        const Real t = std::tanh(x), s = 1.0 - t * t;
        return compose(u, t, s, -2.0 * t * s, s * (4.0 * t * t - 2.0 * s));
    }
    case Op::Asinh:
    case Op::Acosh: {
        const Real q = 1.0 / (in.op == Op::Asinh ? x * x + 1.0 : x * x - 1.0);
        const Real r = std::sqrt(q), r3 = r * r * r;
        return compose(u, in.op == Op::Asinh ? std::asinh(x) : std::acosh(x), r, -x * r3,
                       r3 * (3.0 * x * x * q - 1.0));
    }
    default: { // Op::Atanh
        const Real q = 1.0 / (1.0 - x * x);
        return compose(u, std::atanh(x), q, 2.0 * x * q * q, q * q * (2.0 + 8.0 * x * x * q));
    }
    }
}

/// The remaining unary operations at a non-constant argument.
inline Taylor elementary(const Instr &in, const Taylor &u) {
    const Real x = u.d[0];
    switch (in.op) {
    case Op::RDivC: {
        const Real i = 1.0 / x;
        const Real c = in.value;
        return compose(u, c / x, -c * i * i, 2.0 * c * i * i * i, -6.0 * c * i * i * i * i);
    }
    case Op::Exp:
        return exp(u);
    case Op::Log:
        return log(u);
    case Op::Log10:
    case Op::Log2: {
        const Real scale = in.op == Op::Log10 ? std::numbers::log10e : std::numbers::log2e;
        Taylor h = log(u) * scale;
        h.d[0] = unary(in, x);
        return h;
    }
    case Op::Cbrt: {
        const Real c = std::cbrt(x), i = 1.0 / c, i2 = i * i, i5 = i2 * i2 * i;
        return compose(u, c, i2 / 3.0, -2.0 * i5 / 9.0, 10.0 * i5 * i2 * i / 27.0);
    }
    case Op::Abs:
        return compose(u, std::abs(x), sign_of(x), 0.0, 0.0);
    case Op::Erf: {
        const Real g = std::numbers::inv_sqrtpi * 2.0 * std::exp(-x * x);
        return compose(u, std::erf(x), g, -2.0 * x * g, (4.0 * x * x - 2.0) * g);
    }
    default:
        // Piecewise constant: Not, Sign, Floor, Ceil.
        return Taylor::constant(unary(in, x));
    }
}

[[gnu::always_inline]] inline Taylor unary(const Instr &in, const Taylor &u) {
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
        return pow_constant(u, static_cast<Real>(in.arg));
    case Op::PowConst:
        return pow_constant(u, in.value);
    case Op::Sqrt:
        return sqrt(u);
    default:
        break;
    }
    if (u.is_constant()) return Taylor::constant(unary(in, u.d[0]));
    if (in.op >= Op::Sin && in.op <= Op::Atan) return trigonometric(in, u);
    if (in.op >= Op::Sinh && in.op <= Op::Atanh) return hyperbolic(in, u);
    return elementary(in, u);
}

[[gnu::always_inline]] inline Taylor binary(Op op, const Taylor &a, const Taylor &b) {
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
        return pow(a, b);
    case Op::Min:
        return b.d[0] < a.d[0] ? b : a;
    case Op::Max:
        return b.d[0] > a.d[0] ? b : a;
    case Op::Atan2:
        return atan2(a, b);
    case Op::Hypot:
        return hypot(a, b);
    default:
        // Comparisons and logic: piecewise constant.
        return Taylor::constant(binary(op, a.d[0], b.d[0]));
    }
}

} // namespace particula::expr::detail
