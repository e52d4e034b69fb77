// Individual (hierarchical) time steps of the SPH engine on small blasts: one bin is the global
// step bit for bit, every particle is synchronised where a step stops, the Sedov blast is right
// with the time-step limiter (and wrong without it) at a fraction of the updates, and the
// results do not depend on the thread count.
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include "engine/solver.hpp"
#include "particula/core/error.hpp"
#include "particula/exact/sedov.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"
#include "test_flows.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

template <int D>
using CubicSolver = Solver<D, kernels::CubicSpline<D>, neighbours::CellList<D>>;

/// The Sedov set-up of cases/sedov_3d.toml (gamma 1.4, E = 1, Cullen-Dehnen, CFL 0.1).
Settings blast_settings(TimeSteps steps) {
    Settings s;
    s.gamma = 1.4;
    s.balsara = true;
    s.viscosity_switch = ViscositySwitch::cullen_dehnen;
    s.cfl = 0.1;
    s.time_steps = steps;
    return s;
}

template <int D>
CubicSolver<D> sedov(std::size_t n, const Settings &s) {
    std::array<bool, D> periodic{};
    periodic.fill(true);
    std::array<Boundary, D> kinds{};
    kinds.fill(Boundary::periodic);
    const Box<D> box(Vec<D>::filled(-0.5), Vec<D>::filled(0.5), periodic);
    auto ic = uniform_box<D>(box, kinds, n, Lattice::cubic, 1.0, 1e-6 / (0.4 * 1.0), s);
    inject_energy<D, kernels::CubicSpline<D>>(ic, Vec<D>{}, 1.0);
    return CubicSolver<D>(std::move(ic), s);
}

template <int D>
Real total_energy(const CubicSolver<D> &sim) {
    return sim.kinetic_energy() + sim.thermal_energy();
}

/// Radius and height of the density peak over radial bins of width dr.
template <int D>
std::pair<Real, Real> density_peak(const CubicSolver<D> &sim, Real dr) {
    std::vector<Real> sum(std::size_t(0.5 / dr) + 1, 0), count(sum.size(), 0);
    for (std::size_t i = 0; i < sim.size(); ++i) {
        const auto k = std::size_t(norm(sim.x()[i]) / dr);
        if (k < sum.size()) sum[k] += sim.rho()[i], count[k] += 1;
    }
    std::size_t best = 0;
    Real height = 0;
    for (std::size_t k = 0; k < sum.size(); ++k)
        if (count[k] > 0 && sum[k] / count[k] > height) best = k, height = sum[k] / count[k];
    return {(Real(best) + 0.5) * dr, height};
}

/// The blast of 2D Sedov at 48^2 to t = 0.05 with the given steps.
struct BlastResult {
    Real energy_drift = 0, momentum = 0, peak_r = 0, peak_rho = 0;
    std::size_t updates = 0;
};
BlastResult blast_2d(const Settings &s) {
    auto sim = sedov<2>(48, s);
    const Real e0 = total_energy(sim);
    while (sim.time() < 0.05) sim.step(0.05);
    BlastResult r;
    r.energy_drift = std::abs(total_energy(sim) - e0) / e0;
    Real scale = 0;
    for (std::size_t i = 0; i < sim.size(); ++i) scale += sim.m()[i] * norm(sim.v()[i]);
    r.momentum = norm(sim.total_momentum()) / scale;
    std::tie(r.peak_r, r.peak_rho) = density_peak(sim, 1.0 / 96);
    r.updates = sim.updates();
    return r;
}

} // namespace

TEST(SphTimeBins, OneBinIsTheGlobalStep) {
    // With one bin every particle steps the smallest criterion: the same arithmetic as the
    // global leapfrog, so the same numbers bit for bit.
    Settings global = blast_settings(TimeSteps::global);
    Settings one = blast_settings(TimeSteps::individual);
    one.time_bins = 1;
    auto a = sedov<2>(24, global);
    auto b = sedov<2>(24, one);
    for (Real t_out : {0.004, 0.01}) {
        while (a.time() < t_out) a.step(t_out);
        while (b.time() < t_out) b.step(t_out);
    }
    EXPECT_EQ(a.steps(), b.steps());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int k = 0; k < 2; ++k) {
            ASSERT_EQ(a.x()[i][k], b.x()[i][k]) << i;
            ASSERT_EQ(a.v()[i][k], b.v()[i][k]) << i;
        }
        ASSERT_EQ(a.e()[i], b.e()[i]) << i;
        ASSERT_EQ(a.alpha()[i], b.alpha()[i]) << i;
    }
}

TEST(SphTimeBins, EveryParticleIsSynchronisedWhereAStepStops) {
    // The blocks end exactly at the stop time (an output), with every particle's step over,
    // and the blast spread over several bins; inside a block a stop before its end is refused.
    auto sim = sedov<2>(24, blast_settings(TimeSteps::individual));
    for (Real t_out : {0.003, 0.0071, 0.01}) {
        while (sim.time() < t_out) sim.step(t_out);
        EXPECT_EQ(sim.time(), t_out);
        const auto bins = sim.bin_counts();
        ASSERT_EQ(bins.size(), std::size_t(Settings{}.time_bins));
        EXPECT_EQ(std::accumulate(bins.begin(), bins.end(), std::size_t(0)), sim.size());
        std::size_t used = 0;
        for (std::size_t c : bins) used += c > 0 ? 1 : 0;
        EXPECT_GE(used, 3u) << "the hot centre and the cold gas on bins of their own";
    }
    sim.step(0.02);
    EXPECT_LT(sim.time(), 0.02);
    EXPECT_THROW(sim.step(sim.time() + 1e-9), RunError);
    // The velocities are those of the end of every step: kicked, not predicted, so that a
    // uniform cold region far from the blast has not moved.
    for (std::size_t i = 0; i < sim.size(); ++i)
        if (norm(sim.x()[i]) > 0.45) {
            ASSERT_LT(norm(sim.v()[i]), 1e-12) << i;
        }
}

TEST(SphTimeBins, SedovBlastRightWithTheLimiter) {
    // Against the global step on the same blast: the density peak within 3% of the
    // Sedov-Taylor radius and as high as the global step's, the energy within the 2D Sedov
    // test's bound, the momentum zero to round-off (by the symmetry of the set-up: with
    // individual steps a pair's forces act over different steps), with a fraction of the
    // particle updates.
    const BlastResult global = blast_2d(blast_settings(TimeSteps::global));
    const BlastResult individual = blast_2d(blast_settings(TimeSteps::individual));
    const Real r_s = exact::Sedov(2, 1.4, 1.0, 1.0).shock_radius(0.05);
    fmt::print("sedov 2D 48^2: global {} updates, drift {:.2e}, peak {:.4f} (rho {:.3f}); "
               "individual {} updates, drift {:.2e}, peak {:.4f} (rho {:.3f}); exact r_s {:.4f}\n",
               global.updates, global.energy_drift, global.peak_r, global.peak_rho,
               individual.updates, individual.energy_drift, individual.peak_r, individual.peak_rho,
               r_s);
    EXPECT_NEAR(individual.peak_r, r_s, 0.03 * r_s);
    EXPECT_NEAR(individual.peak_rho, global.peak_rho, 0.02 * global.peak_rho);
    EXPECT_LT(individual.energy_drift, 5e-4);
    EXPECT_LT(individual.momentum, 1e-12);
    EXPECT_LT(individual.updates * 4, global.updates);
}

TEST(SphTimeBins, SedovBlastWrongWithoutTheLimiter) {
    // Without the limiter the cold gas sleeps on the longest bin while the shock runs into it:
    // it is kicked only at the end of its step, so the shell is not compressed in time (its
    // density peak 2.64 with the limiter and with the global step) and the energy is far from
    // conserved.
    Settings s = blast_settings(TimeSteps::individual);
    s.limiter = 0;
    const BlastResult r = blast_2d(s);
    fmt::print("sedov 2D 48^2 without the limiter: drift {:.2e}, peak {:.4f} (rho {:.3f})\n",
               r.energy_drift, r.peak_r, r.peak_rho);
    EXPECT_GT(r.energy_drift, 1e-2);
    EXPECT_LT(r.peak_rho, 2.0);
}

/// The relative energy change of 3D Sedov at 24^3 to t = 0.001 (the first phase of the
/// blast, where the energy leaves the hot particles) with the given steps.
Real early_blast_energy_change(const Settings &s) {
    auto sim = sedov<3>(24, s);
    const Real e0 = total_energy(sim);
    while (sim.time() < 0.001) sim.step(0.001);
    return (total_energy(sim) - e0) / e0;
}

TEST(SphTimeBins, PressureJumpLimiterKeepsTheEnergyOfTheBlast) {
    // With the limiter factor 2 alone the particles beside the hot ones step twice as long as
    // them while their heating rises: a kick-drift-kick takes that rise at both ends of the
    // long step, and their thermal energy gains what the global step, which halves their
    // step, does not.  With sph.limiter_jump they step with the neighbour whose pressure is
    // more than twice theirs: the energy change is then within the global step's own
    // leapfrog error (twice it, for the other particles' longer steps).
    const Real global = early_blast_energy_change(blast_settings(TimeSteps::global));
    Settings s = blast_settings(TimeSteps::individual);
    s.limiter = 2;
    const Real plain = early_blast_energy_change(s);
    s.limiter_jump = 2;
    const Real jump = early_blast_energy_change(s);
    fmt::print("sedov 3D 24^3 to t = 0.001: energy change global {:.2e}, limiter 2 {:.2e}, "
               "with the pressure jump {:.2e}\n",
               global, plain, jump);
    EXPECT_LT(std::abs(jump), 2 * std::abs(global));
    EXPECT_GT(std::abs(plain), 4 * std::abs(jump));
}

TEST(SphTimeBins, ResultsIndependentOfThreadCount) {
    // 16^3: the block's first and last steps have every particle active and take two threads
    // in the pair loops; the limiter and the wake-ups are serial loops in particle order.
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        Settings s = blast_settings(TimeSteps::individual);
        s.limiter_jump = 2;
        auto sim = sedov<3>(16, s);
        while (sim.time() < 0.01) sim.step(0.01);
        return std::vector<Vec<3>>(sim.x().begin(), sim.x().end());
    };
    const auto one = run(1), two = run(2);
    omp_set_num_threads(omp_get_num_procs());
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i)
        for (int a = 0; a < 3; ++a) ASSERT_EQ(one[i][a], two[i][a]) << i;
}

TEST(SphTimeBins, VerletListsRebuiltOneByOneGiveTheFreshQueryResults) {
    // A random 3D flow with a hot slab, on a few bins, long enough for the lists to fall due many
    // times inside the blocks (each active particle's list is then rebuilt on its own): against a
    // fresh cell-list query every step the same particles are found, so only the order of the sums
    // differs (round-off, as SphSolver.VerletListsGiveTheFreshQueryResults for one step).
    auto run = [](Real skin) {
        Settings s;
        s.time_steps = TimeSteps::individual;
        s.verlet_skin = skin;
        s.sort_every = 0; // keep the lists across the blocks
        auto ic = sph_test::random_flow<3>(10, Lattice::cubic, 3);
        for (std::size_t i = 0; i < ic.x.size(); ++i)
            if (ic.x[i][0] < 0.3) ic.e[i] *= 256; // a hot slab: steps 16 times shorter
        CubicSolver<3> sim(std::move(ic), s);
        std::size_t used = 0;
        while (sim.time() < 0.02) {
            sim.step(0.02);
            std::size_t bins = 0;
            for (std::size_t c : sim.bin_counts()) bins += c > 0 ? 1 : 0;
            used = std::max(used, bins);
        }
        EXPECT_GE(used, 2u);
        if (skin > 0) {
            EXPECT_GT(sim.lists_refreshed(), 0u);
        }
        return std::vector<Vec<3>>(sim.v().begin(), sim.v().end());
    };
    const auto lists = run(0.15), fresh = run(0);
    ASSERT_EQ(lists.size(), fresh.size());
    for (std::size_t i = 0; i < lists.size(); ++i)
        for (int a = 0; a < 3; ++a) ASSERT_NEAR(lists[i][a], fresh[i][a], 1e-10) << i;
}
