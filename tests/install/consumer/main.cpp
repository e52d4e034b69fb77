// Uses an installed particula: Toro's exact Riemann solver, an SPH kernel chosen by name, and
// the build information of the run module.  Exits with 1 if a value is off.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "particula/exact/euler_riemann.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/run/build_info.hpp"

int main() {
    using namespace particula;
    // Sod's tube: p* = 0.30313, u* = 0.92745 (Toro 2009, Table 4.3, to the five digits given).
    const exact::EulerRiemann sod({1, 0, 1}, {0.125, 0, 0.1}, 1.4);
    const bool sod_ok =
        std::abs(sod.p_star() - 0.30313) < 5e-6 && std::abs(sod.u_star() - 0.92745) < 5e-6;
    // The cubic spline in 3D at r = 0: sigma f(0) / h^3 = 1/pi for h = 1.
    const Real w0 = kernels::with_kernel<3>(kernels::kernel_from_name("cubic"),
                                            [](auto k) { return k.w(0, 1); });
    const bool kernel_ok = w0 == 1 / std::numbers::pi;
    std::printf("particula %s (%s): p* = %.5f, u* = %.5f, W(0) = %.17g\n", run::version().c_str(),
                run::git_revision().c_str(), sod.p_star(), sod.u_star(), w0);
    return sod_ok && kernel_ok ? 0 : 1;
}
