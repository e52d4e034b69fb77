#pragma once
// Running a compiled program: one interpreter, templated on the number type, gives values in
// doubles and value plus three derivatives in Taylor arithmetic from the same bytecode.  It is
// a header, included by expression.cpp only, so that the loop and the operations inline into
// Expression::operator() and Expression::jet (measured: the same instruction count as one file).
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "particula/core/error.hpp"

#include "bytecode.hpp"
#include "real_ops.hpp"
#include "taylor.hpp"
#include "taylor_ops.hpp"

namespace particula::expr::detail {

inline Real value_of(Real x) { return x; }
inline Real value_of(const Taylor &x) { return x.d[0]; }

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
inline constexpr std::size_t inline_depth = 64;

} // namespace particula::expr::detail
