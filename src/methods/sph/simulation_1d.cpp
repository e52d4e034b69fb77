// The SPH method in 1D: every kernel instantiated here, so the dimensions compile in parallel.
#include "simulation_impl.hpp"

namespace particula::sph {

template std::unique_ptr<Simulation> make_simulation<1>(InitialData<1>, const Settings &,
                                                        kernels::KernelKind, ExactSolution);

} // namespace particula::sph
