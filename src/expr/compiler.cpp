// Emitting the postfix program of a syntax tree, tracking the stack depth.
#include "compiler.hpp"

#include <algorithm>
#include <utility>

#include "particula/core/error.hpp"

namespace particula::expr::detail {

namespace {

bool is_arithmetic(Op op) {
    return op == Op::Add || op == Op::Sub || op == Op::Mul || op == Op::Div;
}

class Emitter {
public:
    Bytecode out;

    void emit(const Node &n) {
        switch (n.op) {
        case Op::Const:
            push({Op::Const, 0, n.value}, +1);
            return;
        case Op::Var:
            push({Op::Var, n.arg, 0.0}, +1);
            return;
        case Op::Select:
            emit_select(n);
            return;
        default:
            break;
        }
        if (is_unary(n.op)) {
            emit(*n.kid[0]);
            push({n.op, n.arg, n.value}, 0);
            return;
        }
        PARTICULA_ASSERT(is_binary(n.op));
        emit_binary(n);
    }

private:
    std::size_t m_depth = 0;

    void push(Instr in, int change) {
        out.code.push_back(in);
        m_depth = static_cast<std::size_t>(static_cast<long>(m_depth) + change);
        out.max_depth = std::max(out.max_depth, m_depth);
    }

    void emit_select(const Node &n) {
        std::vector<Instr> &code = out.code;
        emit(*n.kid[0]);
        push({Op::JumpIfZero, 0, 0.0}, -1);
        const std::size_t to_else = code.size() - 1;
        emit(*n.kid[1]);
        push({Op::Jump, 0, 0.0}, -1); // the else branch pushes its own value
        const std::size_t to_end = code.size() - 1;
        code[to_else].arg = static_cast<std::int32_t>(code.size());
        emit(*n.kid[2]);
        code[to_end].arg = static_cast<std::int32_t>(code.size());
    }

    void emit_binary(const Node &n) {
        const Node &a = *n.kid[0];
        const Node &b = *n.kid[1];
        // One operand a constant: an immediate operand saves a push and a pop.
        if (b.is_const() && is_arithmetic(n.op)) {
            emit(a);
            const Op op = n.op == Op::Add   ? Op::AddC
                          : n.op == Op::Sub ? Op::SubC
                          : n.op == Op::Mul ? Op::MulC
                                            : Op::DivC;
            push({op, 0, b.value}, 0);
            return;
        }
        if (a.is_const() && is_arithmetic(n.op)) {
            emit(b);
            const Op op = n.op == Op::Add   ? Op::AddC
                          : n.op == Op::Sub ? Op::RSubC
                          : n.op == Op::Mul ? Op::MulC
                                            : Op::RDivC;
            push({op, 0, a.value}, 0);
            return;
        }
        emit(a);
        emit(b);
        push({n.op, 0, 0.0}, -1);
    }
};

} // namespace

Bytecode compile(const Node &root) {
    Emitter emitter;
    emitter.emit(root);
    return std::move(emitter.out);
}

} // namespace particula::expr::detail
