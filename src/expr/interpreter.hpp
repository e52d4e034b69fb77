#pragma once
// Running a compiled program: one interpreter, templated on the number type, gives values in
// doubles and value plus three derivatives in Taylor arithmetic from the same bytecode.
#include <cstddef>
#include <span>
#include <vector>

#include "bytecode.hpp"
#include "taylor.hpp"

namespace particula::expr::detail {

/// The value of `code` (whose stack gets `max_depth` deep) at the variable values.
Real evaluate(const std::vector<Instr> &code, std::size_t max_depth, std::span<const Real> values);

/// The value and derivatives d^k/dv^k, k = 0..3, with respect to variable `wrt`.
Taylor evaluate_jet(const std::vector<Instr> &code, std::size_t max_depth,
                    std::span<const Real> values, std::size_t wrt);

} // namespace particula::expr::detail
