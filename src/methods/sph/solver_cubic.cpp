// The SPH engine with the cubic spline on the cell list, in 1D, 2D and 3D: compiled once here
// for the method and for the tests and benchmarks that drive the engine directly.
#include "engine/solver.hpp"

namespace particula::sph {

template class Solver<1, kernels::CubicSpline<1>, neighbours::CellList<1>>;
template class Solver<2, kernels::CubicSpline<2>, neighbours::CellList<2>>;
template class Solver<3, kernels::CubicSpline<3>, neighbours::CellList<3>>;

} // namespace particula::sph
