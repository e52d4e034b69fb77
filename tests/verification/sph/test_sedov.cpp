// The Sedov-Taylor blast in 2D on a small lattice: shock radius from the density peak against
// r_s = xi0 (E t^2 / rho)^(1/4), energy and momentum conservation.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/solver.hpp"
#include "particula/exact/sedov.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using namespace particula::sph;

TEST(SphSedov, ShockRadiusAndConservation2D) {
    Settings s;
    s.gamma = 1.4;
    s.balsara = true;
    s.viscosity_switch = ViscositySwitch::cullen_dehnen;
    s.cfl = 0.1;
    const std::size_t n = 48;
    const Box<2> box(Vec<2>::filled(-0.5), Vec<2>::filled(0.5), {true, true});
    auto ic = uniform_box<2>(box, {Boundary::periodic, Boundary::periodic}, n, Lattice::cubic, 1.0,
                             1e-6 / (0.4 * 1.0), s);
    using K = kernels::CubicSpline<2>;
    inject_energy<2, K>(ic, Vec<2>{}, 1.0);
    Solver<2, K, neighbours::CellList<2>> sim(std::move(ic), s);
    const Real e0 = sim.kinetic_energy() + sim.thermal_energy();
    const Real t_end = 0.05;
    while (sim.time() < t_end) sim.step(t_end);
    const Real e1 = sim.kinetic_energy() + sim.thermal_energy();
    ASSERT_TRUE(std::isfinite(e1));
    // Global-step leapfrog: Phantom's Sedov test holds 2e-4; at 48^2 with CFL 0.1 we ask 5e-4.
    EXPECT_LT(std::abs(e1 - e0) / e0, 5e-4);
    Real scale = 0;
    for (std::size_t i = 0; i < sim.size(); ++i) scale += sim.m()[i] * norm(sim.v()[i]);
    const Vec<2> p = sim.total_momentum();
    EXPECT_LT(std::abs(p[0]) / scale, 1e-12);
    EXPECT_LT(std::abs(p[1]) / scale, 1e-12);
    // Shock radius: the density peak of a radial histogram (bins of dx).
    const Real dx = 1.0 / Real(n);
    std::vector<Real> sum(std::size_t(0.5 / dx) + 1, 0), cnt(sum.size(), 0);
    for (std::size_t i = 0; i < sim.size(); ++i) {
        const auto k = std::size_t(norm(sim.x()[i]) / dx);
        if (k < sum.size()) sum[k] += sim.rho()[i], cnt[k] += 1;
    }
    std::size_t kmax = 0;
    for (std::size_t k = 0; k < sum.size(); ++k)
        if (cnt[k] > 0 && sum[k] / cnt[k] > sum[kmax] / std::max(cnt[kmax], Real(1))) kmax = k;
    const Real r_peak = (Real(kmax) + 0.5) * dx;
    const exact::Sedov exact(2, 1.4, 1.0, 1.0);
    const Real r_s = exact.shock_radius(t_end);
    fmt::print("sedov 2D {}^2: energy drift {:.2e}, peak at r = {:.4f}, exact shock {:.4f}\n", n,
               std::abs(e1 - e0) / e0, r_peak, r_s);
    // The SPH shock is smeared over ~2h behind the front, so the density peak trails it by about
    // h; allow 2 smoothing lengths (2 x 1.2 dx / 4^(1/2) in the compressed shell, ~1.2 dx).
    EXPECT_NEAR(r_peak, r_s, 2.5 * dx);
}
