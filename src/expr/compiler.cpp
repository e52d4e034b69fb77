// Emitting the postfix program of a syntax tree, tracking the stack depth.
#include "compiler.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "particula/core/error.hpp"

namespace particula::expr::detail {

namespace {

bool is_arithmetic(Op op) {
    return op == Op::Add || op == Op::Sub || op == Op::Mul || op == Op::Div;
}

/// Emits a tree without recursion: a flat chain of 100 000 terms is a tree that deep, more
/// than the call stack holds. Each task is a node and the stage reached in it.
class Emitter {
public:
    Bytecode out;

    void emit(const Node &root) {
        m_todo.push_back({&root, 0, 0});
        while (!m_todo.empty()) {
            const Task t = m_todo.back();
            m_todo.pop_back();
            if (t.n->op == Op::Select)
                select(t);
            else if (is_unary(t.n->op) || t.n->op == Op::Const || t.n->op == Op::Var)
                leaf_or_unary(t);
            else
                binary(t);
        }
    }

private:
    struct Task {
        const Node *n;
        int stage;
        std::size_t patch; ///< the jump to patch (Select)
    };
    std::vector<Task> m_todo;
    std::size_t m_depth = 0;

    void push(Instr in, int change) {
        out.code.push_back(in);
        m_depth = static_cast<std::size_t>(static_cast<long>(m_depth) + change);
        out.max_depth = std::max(out.max_depth, m_depth);
    }
    /// Continue with `n` at `stage` after `kid` is emitted.
    void then(const Node &n, int stage, const Node &kid, std::size_t patch = 0) {
        m_todo.push_back({&n, stage, patch});
        m_todo.push_back({&kid, 0, 0});
    }

    void leaf_or_unary(const Task &t) {
        const Node &n = *t.n;
        if (n.op == Op::Const) return push({Op::Const, 0, n.value}, +1);
        if (n.op == Op::Var) return push({Op::Var, n.arg, 0.0}, +1);
        if (t.stage == 0) return then(n, 1, *n.kid[0]);
        push({n.op, n.arg, n.value}, 0);
    }

    void select(const Task &t) {
        const Node &n = *t.n;
        std::vector<Instr> &code = out.code;
        switch (t.stage) {
        case 0:
            return then(n, 1, *n.kid[0]);
        case 1:
            push({Op::JumpIfZero, 0, 0.0}, -1);
            return then(n, 2, *n.kid[1], code.size() - 1);
        case 2:
            push({Op::Jump, 0, 0.0}, -1); // the else branch pushes its own value
            code[t.patch].arg = static_cast<std::int32_t>(code.size());
            return then(n, 3, *n.kid[2], code.size() - 1);
        default:
            code[t.patch].arg = static_cast<std::int32_t>(code.size());
        }
    }

    /// Stage 0 orders the operands; stage 1: `a` emitted, b an immediate; stage 2: `b`
    /// emitted, a an immediate; stage 3: both emitted.
    void binary(const Task &t) {
        const Node &n = *t.n;
        PARTICULA_ASSERT(is_binary(n.op));
        const Node &a = *n.kid[0];
        const Node &b = *n.kid[1];
        const bool arithmetic = is_arithmetic(n.op);
        switch (t.stage) {
        case 0:
            // One operand a constant: an immediate operand saves a push and a pop.
            if (b.is_const() && arithmetic) return then(n, 1, a);
            if (a.is_const() && arithmetic) return then(n, 2, b);
            m_todo.push_back({&n, 3, 0});
            m_todo.push_back({&b, 0, 0});
            m_todo.push_back({&a, 0, 0});
            return;
        case 1:
            return push({immediate(n.op, false), 0, b.value}, 0);
        case 2:
            return push({immediate(n.op, true), 0, a.value}, 0);
        default:
            push({n.op, 0, 0.0}, -1);
        }
    }

    /// The immediate form of an arithmetic `op`; `constant_first`: the constant is its left
    /// operand.
    static Op immediate(Op op, bool constant_first) {
        switch (op) {
        case Op::Add:
            return Op::AddC;
        case Op::Sub:
            return constant_first ? Op::RSubC : Op::SubC;
        case Op::Mul:
            return Op::MulC;
        default:
            return constant_first ? Op::RDivC : Op::DivC;
        }
    }
};

} // namespace

Bytecode compile(const Node &root) {
    Emitter emitter;
    emitter.emit(root);
    return std::move(emitter.out);
}

} // namespace particula::expr::detail
