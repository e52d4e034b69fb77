#pragma once
// The keys of a scalar conservation-law case (equation.*, domain.*, initial.*, exact.*), shared
// by the particle method and the finite-volume reference, and their reader.
#include "particula/exact/scalar_problem.hpp"
#include "particula/io/config.hpp"
#include "particula/io/keys.hpp"

namespace particula::problems {

/// The table a method includes in its own.
const io::KeyTable &scalar_problem_keys();

/// Reads the keys of scalar_problem_keys(); throws InputError through cfg.fail with the key and
/// what is allowed.
exact::ScalarProblem read_scalar_problem(io::Config &cfg);

} // namespace particula::problems
