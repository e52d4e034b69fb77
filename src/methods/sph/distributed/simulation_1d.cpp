// The distributed SPH method in 1D: every kernel instantiated here.
#include "distributed/simulation.hpp"

namespace particula::sph {

template std::unique_ptr<Simulation> make_distributed_simulation<1>(InitialData<1>,
                                                                    const Settings &,
                                                                    kernels::KernelKind,
                                                                    ExactSolution);

} // namespace particula::sph
