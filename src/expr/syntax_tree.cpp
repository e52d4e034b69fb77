// Construction and constant folding of syntax-tree nodes.
#include "syntax_tree.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "real_ops.hpp"

namespace particula::expr::detail {

namespace {

bool is_integer_exponent(Real p) { return p == std::nearbyint(p) && std::abs(p) <= 1024.0; }

/// Evaluate a node whose children are all constants.
Real fold(const Node &n) {
    if (is_binary(n.op)) return binary(n.op, n.kid[0]->value, n.kid[1]->value);
    return unary(Instr{n.op, n.arg, n.value}, n.kid[0]->value);
}

} // namespace

Node::~Node() {
    std::vector<std::unique_ptr<Node>> pending;
    for (auto &k : kid)
        if (k) pending.push_back(std::move(k));
    while (!pending.empty()) {
        std::unique_ptr<Node> n = std::move(pending.back());
        pending.pop_back();
        for (auto &k : n->kid)
            if (k) pending.push_back(std::move(k));
    } // each node is freed with no children left
}

NodePtr make_const(Real v) {
    auto n = std::make_unique<Node>();
    n->op = Op::Const;
    n->value = v;
    return n;
}

NodePtr make_variable(std::int32_t index) {
    auto n = std::make_unique<Node>();
    n->op = Op::Var;
    n->arg = index;
    return n;
}

NodePtr make_node(Op op, NodePtr a, NodePtr b, NodePtr c) {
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

} // namespace particula::expr::detail
