// cases/sedov_3d.toml as shipped (32^3, gamma 1.4, E = 1, Cullen-Dehnen, CFL 0.1, individual
// time steps with the limiter factor 2) to t = 0.05: the energy within 2e-4 (Phantom's bound
// for its Sedov test) and the density peak within 3% of the Sedov-Taylor shock radius.
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/solver.hpp"
#include "particula/exact/sedov.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using namespace particula::sph;

TEST(SphSlow, Sedov3DWithIndividualStepsAt32Cubed) {
    Settings s;
    s.gamma = 1.4;
    s.balsara = true;
    s.viscosity_switch = ViscositySwitch::cullen_dehnen;
    s.cfl = 0.1;
    s.time_steps = TimeSteps::individual;
    s.limiter = 2;
    const std::size_t n = 32;
    const Box<3> box(Vec<3>::filled(-0.5), Vec<3>::filled(0.5), {true, true, true});
    auto ic = uniform_box<3>(box, {Boundary::periodic, Boundary::periodic, Boundary::periodic}, n,
                             Lattice::cubic, 1.0, 1e-6 / 0.4, s);
    inject_energy<3, kernels::CubicSpline<3>>(ic, Vec<3>{}, 1.0);
    Solver<3, kernels::CubicSpline<3>, neighbours::CellList<3>> sim(std::move(ic), s);
    const Real e0 = sim.kinetic_energy() + sim.thermal_energy();
    while (sim.time() < 0.05) sim.step(0.05);
    const Real e1 = sim.kinetic_energy() + sim.thermal_energy();
    ASSERT_TRUE(std::isfinite(e1));
    // Density peak over radial bins of dx/2.
    const Real dr = 0.5 / Real(n);
    std::vector<Real> sum(std::size_t(0.5 / dr) + 1, 0), count(sum.size(), 0);
    for (std::size_t i = 0; i < sim.size(); ++i) {
        const auto k = std::size_t(norm(sim.x()[i]) / dr);
        if (k < sum.size()) sum[k] += sim.rho()[i], count[k] += 1;
    }
    std::size_t best = 0;
    for (std::size_t k = 0; k < sum.size(); ++k)
        if (count[k] > 0 && sum[k] / count[k] > sum[best] / std::max(count[best], Real(1)))
            best = k;
    const Real r_peak = (Real(best) + 0.5) * dr;
    const Real r_s = exact::Sedov(3, 1.4, 1.0, 1.0).shock_radius(0.05);
    fmt::print("sedov 3D 32^3, individual steps: energy drift {:.3e}, {} particle updates, "
               "density peak at r = {:.4f} against r_s = {:.4f}\n",
               std::abs(e1 - e0) / e0, sim.updates(), r_peak, r_s);
    EXPECT_LT(std::abs(e1 - e0) / e0, 2e-4);
    EXPECT_NEAR(r_peak, r_s, 0.03 * r_s);
}
