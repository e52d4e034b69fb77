#pragma once
// The functions an expression may call, by name: the operation each one compiles to and the
// number of its arguments.
#include <string_view>

#include "bytecode.hpp"

namespace particula::expr::detail {

struct FunctionInfo {
    std::string_view name;
    Op op;
    int arity;
};

inline constexpr FunctionInfo functions[] = {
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

/// The function called `name`, or nullptr.
inline const FunctionInfo *find_function(std::string_view name) {
    for (const auto &f : functions)
        if (f.name == name) return &f;
    return nullptr;
}

} // namespace particula::expr::detail
