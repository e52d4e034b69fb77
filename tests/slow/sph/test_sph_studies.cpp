// Long SPH studies (label slow): the convergence and blast figures of docs/methods/sph.md that
// take minutes on two cores.
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/solver.hpp"
#include "particula/exact/euler_riemann.hpp"
#include "particula/exact/sedov.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

template <int D>
using Cubic = Solver<D, kernels::CubicSpline<D>, neighbours::CellList<D>>;

Real sod_l1(std::size_t count) {
    Settings s;
    s.eta = 1.0;
    const Box<1> box(Vec<1>{{-0.5}}, Vec<1>{{0.5}});
    auto ic = riemann_tube<1>(box, {Boundary::wall}, 0.0, {1, 0, 1}, {0.125, 0, 0.1}, count,
                              Lattice::cubic, Contrast::spacing, s);
    Cubic<1> sim(std::move(ic), s);
    while (sim.time() < 0.2) sim.step(0.2);
    const exact::EulerRiemann ex({1, 0, 1}, {0.125, 0, 0.1}, 1.4, 0.0);
    Real l1 = 0;
    for (std::size_t i = 0; i < sim.size(); ++i)
        l1 += std::abs(sim.rho()[i] - ex.sample(sim.x()[i][0], 0.2).rho);
    return l1 / Real(sim.size());
}

} // namespace

TEST(SphSlow, SodConvergenceFourLevels) {
    // The `particula convergence sod --levels 4` study: 640 -> 5120 particles in the left
    // state; first order at the discontinuities, so each doubling must show order >= 0.8.
    Real prev = 0;
    for (std::size_t n : {640, 1280, 2560, 5120}) {
        const Real l1 = sod_l1(n);
        ASSERT_TRUE(std::isfinite(l1));
        fmt::print("sod {}: L1 rho {:.4e}\n", n, l1);
        if (prev > 0) {
            EXPECT_GE(std::log2(prev / l1), 0.8) << n;
        }
        prev = l1;
    }
}

TEST(SphSlow, Sedov3DEnergyAt32Cubed) {
    // cases/sedov_3d.toml: 32^3, gamma 1.4, E = 1, Cullen-Dehnen, CFL 0.1, t = 0.05.  Phantom's
    // Sedov test holds the total energy to 2e-4 with global steps; so must we.
    Settings s;
    s.gamma = 1.4;
    s.balsara = true;
    s.viscosity_switch = ViscositySwitch::cullen_dehnen;
    s.cfl = 0.1;
    const Box<3> box(Vec<3>::filled(-0.5), Vec<3>::filled(0.5), {true, true, true});
    auto ic = uniform_box<3>(box, {Boundary::periodic, Boundary::periodic, Boundary::periodic}, 32,
                             Lattice::cubic, 1.0, 1e-6 / 0.4, s);
    inject_energy<3, kernels::CubicSpline<3>>(ic, Vec<3>{}, 1.0);
    Cubic<3> sim(std::move(ic), s);
    const Real e0 = sim.kinetic_energy() + sim.thermal_energy();
    while (sim.time() < 0.05) sim.step(0.05);
    const Real e1 = sim.kinetic_energy() + sim.thermal_energy();
    ASSERT_TRUE(std::isfinite(e1));
    fmt::print("sedov 3D 32^3: energy drift {:.3e} in {} steps\n", std::abs(e1 - e0) / e0,
               sim.steps());
    EXPECT_LT(std::abs(e1 - e0) / e0, 2e-4);
    Real scale = 0;
    for (std::size_t i = 0; i < sim.size(); ++i) scale += sim.m()[i] * norm(sim.v()[i]);
    const Vec<3> p = sim.total_momentum();
    for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(p[a]) / scale, 1e-12);
}
