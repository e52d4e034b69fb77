#pragma once
// The instruction set of compiled expressions: one postfix instruction per operation, run by the
// interpreter (interpreter.hpp) on a stack of numbers.
#include <cstdint>

#include "particula/core/types.hpp"

namespace particula::expr::detail {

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

} // namespace particula::expr::detail
