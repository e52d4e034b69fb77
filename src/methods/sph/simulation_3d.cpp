// The SPH method in 3D: every kernel instantiated here, so the dimensions compile in parallel.
#include "simulation_impl.hpp"

namespace particula::sph {

template std::unique_ptr<Simulation> make_simulation<3>(InitialData<3>, const Settings &,
                                                        kernels::KernelKind, ExactSolution);

} // namespace particula::sph
