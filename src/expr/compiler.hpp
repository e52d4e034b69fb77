#pragma once
// A folded syntax tree to the postfix program the interpreter runs.
#include <cstddef>
#include <vector>

#include "bytecode.hpp"
#include "syntax_tree.hpp"

namespace particula::expr::detail {

struct Bytecode {
    std::vector<Instr> code;
    std::size_t max_depth = 0; ///< the deepest the evaluation stack gets
};

/// The program of `root`: operands before operators, a conditional as jumps, a constant operand
/// of + - * / as the immediate of a unary instruction.
Bytecode compile(const Node &root);

} // namespace particula::expr::detail
