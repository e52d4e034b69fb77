#pragma once
// The syntax tree the parser builds: nodes are folded as they are made, so that constant
// subtrees become constants and constant exponents select the power rule.
#include <array>
#include <cstdint>
#include <memory>

#include "bytecode.hpp"

namespace particula::expr::detail {

struct Node {
    Op op = Op::Const;
    Real value = 0.0;
    std::int32_t arg = 0;
    std::array<std::unique_ptr<Node>, 3> kid;

    Node() = default;
    Node(const Node &) = delete;
    Node &operator=(const Node &) = delete;
    /// Frees the subtree without recursion (a chain of 100 000 terms is a tree that deep).
    ~Node();

    bool is_const() const { return op == Op::Const; }
};
using NodePtr = std::unique_ptr<Node>;

NodePtr make_const(Real v);
NodePtr make_variable(std::int32_t index);

/// The node `op` over its operands (b and c as the operation needs them), folded: a constant
/// when every operand is one, the branch taken of a constant condition, PowInt or PowConst for
/// a constant exponent.
NodePtr make_node(Op op, NodePtr a, NodePtr b = nullptr, NodePtr c = nullptr);

} // namespace particula::expr::detail
