// The distributed SPH method in 2D: every kernel instantiated here.
#include "distributed/simulation.hpp"

namespace particula::sph {

template std::unique_ptr<Simulation> make_distributed_simulation<2>(InitialData<2>,
                                                                    const Settings &,
                                                                    kernels::KernelKind,
                                                                    ExactSolution);

} // namespace particula::sph
