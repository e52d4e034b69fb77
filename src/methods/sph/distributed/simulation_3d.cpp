// The distributed SPH method in 3D: every kernel instantiated here.
#include "distributed/simulation.hpp"

namespace particula::sph {

template std::unique_ptr<Simulation> make_distributed_simulation<3>(InitialData<3>,
                                                                    const Settings &,
                                                                    kernels::KernelKind,
                                                                    ExactSolution);

} // namespace particula::sph
