#pragma once
// The distributed SPH simulation (a run started by mpirun), built by make_simulation when MPI
// is active; one file per dimension compiles it.
#include <memory>

#include "particula/core/simulation.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

template <int D>
std::unique_ptr<Simulation>
make_distributed_simulation(InitialData<D> initial, const Settings &settings,
                            kernels::KernelKind kernel, ExactSolution exact);

} // namespace particula::sph
