#pragma once
// The SPH method behind the Simulation interface: one virtual call per step, the dimension and
// the kernel fixed inside as template arguments.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

/// Build a run from initial data (the factory's generators, or a test's own).
template <int D>
std::unique_ptr<Simulation> make_simulation(InitialData<D> initial, const Settings &settings,
                                            kernels::KernelKind kernel, ExactSolution exact = {});

extern template std::unique_ptr<Simulation> make_simulation<1>(InitialData<1>, const Settings &,
                                                               kernels::KernelKind, ExactSolution);
extern template std::unique_ptr<Simulation> make_simulation<2>(InitialData<2>, const Settings &,
                                                               kernels::KernelKind, ExactSolution);
extern template std::unique_ptr<Simulation> make_simulation<3>(InitialData<3>, const Settings &,
                                                               kernels::KernelKind, ExactSolution);

} // namespace particula::sph
