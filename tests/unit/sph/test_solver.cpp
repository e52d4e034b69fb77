// The SPH engine on small problems: uniform states at rest, the h-rho relation, conservation of
// momentum and energy, independence of the thread count, walls, input checks.
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <omp.h>

#include "engine/solver.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"
#include "test_flows.hpp"

using namespace particula;
using namespace particula::sph;
using namespace sph_test;

namespace {

template <int D>
using CubicSolver = Solver<D, kernels::CubicSpline<D>, neighbours::CellList<D>>;

template <int D>
void check_uniform_at_rest(std::size_t count, Lattice kind) {
    Settings s;
    s.eta = 1.2;
    s.h_tolerance = 1e-6; // tighter than the default 1e-4, so the h-rho check below is too
    auto ic = uniform_box<D>(unit_box<D>(), all<D>(Boundary::periodic), count, kind, 2.0, 1.0, s);
    CubicSolver<D> sim(std::move(ic), s);
    const auto rho = sim.rho();
    const auto h = sim.h();
    const auto m = sim.m();
    for (std::size_t i = 0; i < sim.size(); ++i) {
        ASSERT_TRUE(std::isfinite(rho[i]));
        // Every lattice point is equivalent: equal densities to round-off.
        EXPECT_NEAR(rho[i] / rho[0], 1, 1e-12) << i;
        // The summed density of a lattice is close to the nominal one (kernel bias ~1e-2).
        EXPECT_NEAR(rho[i], 2.0, 0.05);
        // h = eta (m/rho)^(1/D) to the tolerance of the solve: it stops when the next Newton
        // step would change h by less than h_tolerance (relative), and a Newton step from there
        // lands within O(tolerance^2) of the root, so |h - h_root|/h < tolerance (+ margin).
        EXPECT_NEAR(h[i] / (s.eta * std::pow(m[i] / rho[i], 1.0 / D)), 1, 2 * s.h_tolerance);
        for (int a = 0; a < D; ++a) EXPECT_NEAR(sim.acceleration()[i][a], 0, 1e-10);
    }
    sim.step(0.05);
    for (std::size_t i = 0; i < sim.size(); ++i)
        for (int a = 0; a < D; ++a) EXPECT_NEAR(sim.v()[i][a], 0, 1e-10);
}

} // namespace

TEST(SphSolver, UniformLatticeAtRest1D) { check_uniform_at_rest<1>(50, Lattice::cubic); }
TEST(SphSolver, UniformLatticeAtRest2D) { check_uniform_at_rest<2>(16, Lattice::cubic); }
TEST(SphSolver, UniformLatticeAtRest3D) { check_uniform_at_rest<3>(8, Lattice::cubic); }
TEST(SphSolver, UniformBccAtRest3D) { check_uniform_at_rest<3>(8, Lattice::bcc); }

TEST(SphSolver, OmegaIsTheDensityDerivative) {
    // Omega = 1 + h/(D rho) d rho/dh at fixed positions: compare with a centred difference of the
    // summed density of one particle of a jittered 2D flow.
    auto ic = random_flow<2>(12, Lattice::cubic, 7);
    const Settings s;
    CubicSolver<2> sim(ic, s);
    using K = kernels::CubicSpline<2>;
    const Box<2> box = sim.box();
    for (std::size_t i : {std::size_t(0), std::size_t(17), std::size_t(100)}) {
        const Real h = sim.h()[i];
        auto rho_at = [&](Real hh) {
            Real r = 0;
            for (std::size_t j = 0; j < sim.size(); ++j)
                r += sim.m()[j] * K::w(norm(box.separation(sim.x()[i], sim.x()[j])), hh);
            return r;
        };
        const Real eps = 1e-6 * h;
        const Real drho = (rho_at(h + eps) - rho_at(h - eps)) / (2 * eps);
        const Real rho = rho_at(h);
        EXPECT_NEAR(sim.rho()[i], rho, 1e-12 * rho);
        EXPECT_NEAR(sim.omega()[i], 1 + h / (2 * rho) * drho, 1e-7);
    }
}

TEST(SphSolver, MomentumConservedToRoundOff) {
    for (auto scheme : {Scheme::gradh, Scheme::monaghan_1992}) {
        Settings s;
        s.scheme = scheme;
        s.balsara = true;
        s.viscosity_switch = ViscositySwitch::cullen_dehnen;
        CubicSolver<3> sim(random_flow<3>(8, Lattice::bcc, 3), s);
        Real scale = 0;
        for (std::size_t i = 0; i < sim.size(); ++i) scale += sim.m()[i] * norm(sim.v()[i]);
        const Vec<3> p0 = sim.total_momentum();
        for (int k = 0; k < 10; ++k) sim.step(1.0);
        const Vec<3> p1 = sim.total_momentum();
        for (int a = 0; a < 3; ++a) {
            ASSERT_TRUE(std::isfinite(p1[a]));
            EXPECT_LT(std::abs(p1[a] - p0[a]) / scale, 1e-12) << "axis " << a;
        }
    }
}

TEST(SphSolver, EnergyErrorFallsWithTheTimeStep) {
    // Kick-drift-kick is second order: halving the CFL number divides the energy error after a
    // fixed time by about 4 (band [2.5, 6] for the higher-order remainder).
    auto run = [](Real cfl) {
        Settings s;
        s.cfl = cfl;
        s.force_factor = cfl;
        s.alpha_u = 1;
        CubicSolver<2> sim(random_flow<2>(16, Lattice::cubic, 11), s);
        const Real e0 = sim.kinetic_energy() + sim.thermal_energy();
        while (sim.time() < 0.05) sim.step(0.05);
        const Real e1 = sim.kinetic_energy() + sim.thermal_energy();
        EXPECT_TRUE(std::isfinite(e1));
        return std::abs(e1 - e0) / e0;
    };
    const Real a = run(0.2), b = run(0.1);
    EXPECT_LT(a, 1e-3);
    const Real ratio = a / b;
    EXPECT_GT(ratio, 2.5) << a << " " << b;
    EXPECT_LT(ratio, 6.0) << a << " " << b;
}

TEST(SphSolver, ResultsIndependentOfThreadCount) {
    // Gather loops: each particle sums its neighbours in the cell list's order whatever the
    // thread that handles it, so the results agree bit for bit (tolerance 0).
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        Settings s;
        s.viscosity_switch = ViscositySwitch::morris_monaghan;
        s.balsara = true;
        CubicSolver<2> sim(random_flow<2>(40, Lattice::cubic, 5), s);
        for (int k = 0; k < 20; ++k) sim.step(1.0);
        return std::vector<Vec<2>>(sim.x().begin(), sim.x().end());
    };
    const auto one = run(1), two = run(2);
    omp_set_num_threads(omp_get_num_procs());
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i)
        for (int a = 0; a < 2; ++a) EXPECT_EQ(one[i][a], two[i][a]) << i;
}

TEST(SphSolver, ResultsIndependentOfThreadCountInSharedLoops) {
    // The same in 3D with 16^3 particles, where the pair loops really take two threads (one
    // per engine::pairs_per_thread neighbour pairs); the 2D test above runs on one at 40^2.
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        EXPECT_EQ(engine::pair_loop_threads<3>(16 * 16 * 16), threads);
        Settings s;
        s.balsara = true;
        CubicSolver<3> sim(random_flow<3>(16, Lattice::cubic, 7), s);
        for (int k = 0; k < 5; ++k) sim.step(1.0);
        return std::vector<Vec<3>>(sim.x().begin(), sim.x().end());
    };
    const auto one = run(1), two = run(2);
    omp_set_num_threads(omp_get_num_procs());
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i)
        for (int a = 0; a < 3; ++a) EXPECT_EQ(one[i][a], two[i][a]) << i;
}

TEST(SphSolver, VerletListsGiveTheFreshQueryResults) {
    // The density loop's Verlet lists (reused over steps) against a fresh cell-list query every
    // step (verlet_skin = 0), on a 3D flow that moves enough to rebuild the lists and re-sort.
    // The candidates come in another order, so the sums differ by round-off, which the flow
    // amplifies a little over the steps; a missed neighbour would change the density by
    // m W ~ 1e-3 of it.
    auto run = [](Real skin, int &reused, int &rebuilt) {
        Settings s;
        s.verlet_skin = skin;
        s.sort_every = 8;
        CubicSolver<3> sim(random_flow<3>(12, Lattice::cubic, 11), s); // 1728 > threshold
        reused = rebuilt = 0;
        for (int k = 0; k < 24; ++k) {
            sim.step(1.0);
            reused += sim.stats().lists_reused ? 1 : 0;
            rebuilt += sim.stats().lists_rebuilt ? 1 : 0;
        }
        // In the order of the particle ids (a re-sort may order two runs differently).
        std::vector<Vec<3>> x(sim.size()), v(sim.size());
        std::vector<Real> rho(sim.size());
        for (std::size_t i = 0; i < sim.size(); ++i) {
            const auto k = std::size_t(sim.ids()[i] - 1);
            x[k] = sim.x()[i];
            v[k] = sim.v()[i];
            rho[k] = sim.rho()[i];
        }
        return std::make_tuple(x, v, rho);
    };
    int reused = 0, rebuilt = 0, reused_fresh = 0, rebuilt_fresh = 0;
    const auto [x1, v1, rho1] = run(0.15, reused, rebuilt);
    const auto [x0, v0, rho0] = run(0.0, reused_fresh, rebuilt_fresh);
    EXPECT_GT(reused, 12); // most steps walk the lists...
    EXPECT_GE(rebuilt, 3); // ...rebuilt after each re-sort and when the skin is used up
    EXPECT_EQ(reused_fresh + rebuilt_fresh, 0);
    ASSERT_EQ(x1.size(), x0.size());
    Real dx = 0, dv = 0, drho = 0;
    const Box<3> box = unit_box<3>();
    for (std::size_t i = 0; i < x1.size(); ++i) {
        ASSERT_TRUE(std::isfinite(rho1[i]) && std::isfinite(rho0[i]));
        dx = std::max(dx, norm(box.separation(x1[i], x0[i])));
        dv = std::max(dv, norm(v1[i] - v0[i]));
        drho = std::max(drho, std::abs(rho1[i] / rho0[i] - 1));
    }
    std::printf("Verlet lists vs fresh queries after 24 steps (%d reused, %d rebuilt): "
                "max |drho/rho| %.2e, |dv| %.2e, |dx| %.2e\n",
                reused, rebuilt, drho, dv, dx);
    EXPECT_LT(drho, 1e-10);
    EXPECT_LT(dv, 1e-10);
    EXPECT_LT(dx, 1e-12);
}

TEST(SphSolver, WallsKeepAUniformStateAtRest) {
    // Reflecting walls on x (mirror particles), periodic y: no spurious wall force.
    Settings s;
    const Box<2> box(Vec<2>{{0, 0}}, Vec<2>{{1, 0.25}}, {false, true});
    auto ic =
        uniform_box<2>(box, {Boundary::wall, Boundary::periodic}, 32, Lattice::cubic, 1.0, 2.5, s);
    CubicSolver<2> sim(std::move(ic), s);
    for (int k = 0; k < 30; ++k) sim.step(1.0);
    for (std::size_t i = 0; i < sim.size(); ++i)
        for (int a = 0; a < 2; ++a) EXPECT_NEAR(sim.v()[i][a], 0, 1e-10) << i;
}

TEST(SphSolver, RejectsBadInput) {
    Settings s;
    auto ic = uniform_box<1>(unit_box<1>(), {Boundary::periodic}, 20, Lattice::cubic, 1, 1, s);
    {
        auto bad = ic;
        bad.x[3][0] = 1.5;
        EXPECT_THROW((CubicSolver<1>(bad, s)), InputError);
    }
    {
        auto bad = ic;
        bad.m[0] = -1;
        EXPECT_THROW((CubicSolver<1>(bad, s)), InputError);
    }
    {
        auto bad = ic;
        bad.e[5] = std::nan("");
        try {
            CubicSolver<1> sim(bad, s);
            FAIL() << "a NaN energy was accepted";
        } catch (const Error &e) {
            EXPECT_NE(std::string(e.what()).find("particle 6"), std::string::npos) << e.what();
        }
    }
}

TEST(SphSolver, NonFiniteStateStopsTheRun) {
    Settings s;
    auto ic = uniform_box<1>(unit_box<1>(), {Boundary::periodic}, 20, Lattice::cubic, 1, 1, s);
    ic.e[4] = 1e308; // overflows the pressure force
    ic.v[4][0] = 1e308;
    try {
        CubicSolver<1> sim(ic, s);
        for (int k = 0; k < 5; ++k) sim.step(1.0);
        FAIL() << "no error";
    } catch (const RunError &e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
        EXPECT_NE(msg.find("step"), std::string::npos) << msg;
    }
}

TEST(SphInitial, LatticesAndSedovInjection) {
    Settings s;
    const auto box = unit_box<3>();
    auto ic = uniform_box<3>(box, all<3>(Boundary::periodic), 8, Lattice::bcc, 2.0, 0.1, s);
    EXPECT_EQ(ic.x.size(), 2u * 6 * 6 * 6); // bcc cells of side dx 2^(1/3): round(8/1.26) = 6
    Real mass = 0;
    for (Real m : ic.m) mass += m;
    EXPECT_NEAR(mass, 2.0, 1e-12);
    for (const auto &x : ic.x) EXPECT_TRUE(box.contains(x));
    Real e0 = 0;
    for (std::size_t i = 0; i < ic.x.size(); ++i) e0 += ic.m[i] * ic.e[i];
    inject_energy<3, kernels::CubicSpline<3>>(ic, Vec<3>::filled(0.5), 3.0);
    Real e1 = 0;
    for (std::size_t i = 0; i < ic.x.size(); ++i) e1 += ic.m[i] * ic.e[i];
    EXPECT_NEAR(e1 - e0, 3.0, 1e-12);
}

TEST(SphSolver, ConductivitySwitchActsOnlyAtAContact) {
    // Price (2008) switch: its source h |lap u| / sqrt(u) vanishes where u is uniform, so
    // alpha_u (starting at 0) rises at a contact at rest (rho 1 | 0.5, p = 1) and stays at 0
    // (up to round-off) beyond the distance sound and the kernel reach in a few steps.
    Settings s;
    s.eta = 1.0;
    s.conductivity_switch = true;
    const Box<1> box(Vec<1>{{-0.5}}, Vec<1>{{0.5}});
    auto ic = riemann_tube<1>(box, {Boundary::wall}, 0.0, {1, 0, 1}, {0.5, 0, 1}, 100,
                              Lattice::cubic, Contrast::spacing, s);
    CubicSolver<1> sim(std::move(ic), s);
    for (int k = 0; k < 5; ++k) sim.step(1.0);
    ASSERT_LT(sim.time(), 0.05);
    Real near = 0, far = 0;
    for (std::size_t i = 0; i < sim.size(); ++i) {
        const Real a = sim.alpha_u()[i];
        ASSERT_TRUE(std::isfinite(a));
        EXPECT_GE(a, 0);
        EXPECT_LE(a, s.alpha_u);
        const Real x = std::abs(sim.x()[i][0]);
        if (x < 0.05) near = std::max(near, a);
        if (x > 0.25) far = std::max(far, a);
    }
    EXPECT_GT(near, 0.1);
    EXPECT_LT(far, 1e-6);
}
