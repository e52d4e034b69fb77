// The variants of the SPH engine beside its default: density by the continuity equation, one
// fixed global h, and the two pressure terms of the energy equation.
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "engine/solver.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"
#include "test_flows.hpp"

using namespace particula;
using namespace particula::sph;
using sph_test::random_flow;

namespace {

template <int D>
using CubicSolver = Solver<D, kernels::CubicSpline<D>, neighbours::CellList<D>>;

Real max_relative_difference(std::span<const Real> a, std::span<const Real> b) {
    Real d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]) / b[i]);
    return d;
}

} // namespace

TEST(SphVariants, FixedHStaysFixed) {
    // sph.smoothing_length = "fixed", h_fixed = 0: every h is the median of the initial
    // adaptive solve, and stays so while the flow compresses and expands.
    Settings adaptive;
    CubicSolver<2> ref(random_flow<2>(16, Lattice::cubic, 3), adaptive);
    std::vector<Real> h0(ref.h().begin(), ref.h().end());
    std::nth_element(h0.begin(), h0.begin() + std::ptrdiff_t(h0.size() / 2), h0.end());
    Settings s;
    s.smoothing = SmoothingLength::fixed;
    CubicSolver<2> sim(random_flow<2>(16, Lattice::cubic, 3), s);
    for (int k = 0; k < 10; ++k) sim.step(1.0);
    for (Real h : sim.h()) EXPECT_EQ(h, h0[h0.size() / 2]);
    for (Real w : sim.omega()) EXPECT_EQ(w, 1);
}

TEST(SphVariants, ContinuityDensityStartsFromTheSumAndConservesMomentum) {
    for (auto smoothing : {SmoothingLength::adaptive, SmoothingLength::fixed}) {
        Settings sum, cont;
        sum.smoothing = cont.smoothing = smoothing;
        cont.density = Density::continuity;
        CubicSolver<2> a(random_flow<2>(16, Lattice::cubic, 5), sum),
            b(random_flow<2>(16, Lattice::cubic, 5), cont);
        // The first density is the summation; h = eta (m/rho)^(1/D) from it when adaptive.
        for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.rho()[i], b.rho()[i]);
        Real scale = 0;
        for (std::size_t i = 0; i < b.size(); ++i) scale += b.m()[i] * norm(b.v()[i]);
        const Vec<2> p0 = b.total_momentum();
        for (int k = 0; k < 10; ++k) b.step(1.0);
        // The pair forces stay antisymmetric whatever the densities: momentum to round-off.
        const Vec<2> p1 = b.total_momentum();
        for (int a2 = 0; a2 < 2; ++a2) EXPECT_LT(std::abs(p1[a2] - p0[a2]) / scale, 1e-12);
        if (smoothing == SmoothingLength::adaptive) {
            for (std::size_t i = 0; i < b.size(); ++i)
                EXPECT_NEAR(b.h()[i], cont.eta * std::sqrt(b.m()[i] / b.rho()[i]),
                            1e-14 * b.h()[i]);
        }
    }
}

TEST(SphVariants, ContinuityDensityIsTheTimeIntegralOfTheSumAtFixedH) {
    // At one fixed h, drho/dt = sum m_i (v_k - v_i) . grad W_ki is the exact time derivative of
    // the summed density, so the two densities differ only by the time integration: the
    // difference after a fixed time is second order in the step (ratio 4 when the Courant
    // number is halved; band [2.5, 6] for the higher-order remainder, as for the energy).
    auto run = [](Real cfl) {
        Settings sum;
        sum.smoothing = SmoothingLength::fixed;
        sum.cfl = sum.force_factor = cfl;
        sum.dt_max = cfl * 0.01;
        Settings cont = sum;
        cont.density = Density::continuity;
        CubicSolver<2> a(random_flow<2>(16, Lattice::cubic, 7), sum),
            b(random_flow<2>(16, Lattice::cubic, 7), cont);
        while (a.time() < 0.02) a.step(0.02);
        while (b.time() < 0.02) b.step(0.02);
        return max_relative_difference(b.rho(), a.rho());
    };
    const Real coarse = run(0.2), fine = run(0.1);
    EXPECT_LT(coarse, 1e-3);
    EXPECT_GT(coarse / fine, 2.5) << coarse << " " << fine;
    EXPECT_LT(coarse / fine, 6.0) << coarse << " " << fine;
}

TEST(SphVariants, BothEnergyFormsConserveTheTotalEnergy) {
    // sum_k m_k de_k is the same with p_k/rho_k^2 and with the neighbour's p_i/rho_i^2 (swap
    // k and i in the double sum), so both conserve the total energy with the symmetric
    // momentum equation; the rates of single particles differ.
    for (auto scheme : {Scheme::gradh, Scheme::monaghan_1992}) {
        Settings own, nb;
        own.scheme = nb.scheme = scheme;
        own.energy = EnergyForm::own;
        nb.energy = EnergyForm::neighbour;
        CubicSolver<2> a(random_flow<2>(16, Lattice::cubic, 9), own),
            b(random_flow<2>(16, Lattice::cubic, 9), nb);
        Real ta = 0, tb = 0, scale = 0, diff = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            ta += a.m()[i] * a.energy_rate()[i];
            tb += b.m()[i] * b.energy_rate()[i];
            scale += a.m()[i] * std::abs(a.energy_rate()[i]);
            diff = std::max(diff, std::abs(a.energy_rate()[i] - b.energy_rate()[i]));
        }
        // Sums of ~N^2 terms of size <= scale: round-off ~1e-13 of it.
        EXPECT_LT(std::abs(ta - tb), 1e-12 * scale) << to_string(scheme);
        EXPECT_GT(diff, 1e-3 * scale / Real(a.size())) << to_string(scheme);
    }
}

TEST(SphVariants, DefaultEnergyFormIsEachSchemes) {
    Settings s;
    EXPECT_EQ(energy_form(s), EnergyForm::own);
    s.scheme = Scheme::monaghan_1992;
    EXPECT_EQ(energy_form(s), EnergyForm::neighbour);
    s.energy = EnergyForm::own;
    EXPECT_EQ(energy_form(s), EnergyForm::own);
}
