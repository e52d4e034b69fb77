// SPH loops on a 3D lattice (cubic spline, eta 1.2: about 57 neighbours per particle): cell-list
// build, density (h-rho solve) and force loops, whole step.  Counters: neighbour interactions
// per second per core (both loops), particle updates per second per core, the time of each
// phase, and h_sweeps (Newton sweeps of the h-rho solve per particle and step).  Run with
// OMP_NUM_THREADS=1 and =2 for the speed-up.
//   build/bench/bench_sph --benchmark_format=json --benchmark_out=bench_sph.json
#include <benchmark/benchmark.h>
#include <omp.h>

#include "engine/solver.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

using K = kernels::CubicSpline<3>;
using Sim = Solver<3, K, neighbours::CellList<3>>;

InitialData<3> lattice_box(std::size_t n) {
    Settings s;
    const Box<3> box(Vec<3>::filled(0), Vec<3>::filled(1), {true, true, true});
    auto ic = uniform_box<3>(box, {Boundary::periodic, Boundary::periodic, Boundary::periodic}, n,
                             Lattice::cubic, 1.0, 1.0, s);
    // A small velocity field so that the viscosity and conductivity branches run.
    for (std::size_t i = 0; i < ic.x.size(); ++i) {
        ic.v[i][0] = 0.01 * std::sin(6.283185307179586 * ic.x[i][1]);
        ic.e[i] *= 1 + 0.01 * std::sin(6.283185307179586 * ic.x[i][0]);
    }
    return ic;
}

void BM_SphStep(benchmark::State &state) {
    const auto n = std::size_t(state.range(0));
    Settings s;
    s.eta = 1.2;
    Sim sim(lattice_box(n), s);
    // One untimed step first: the first step touches the half-step arrays for the first time
    // (page faults, tens of ms at 128^3, slower with more threads), which no later step does.
    sim.step(1e9);
    double search = 0, density = 0, force = 0;
    std::size_t pairs = 0, steps = 0, iterations = 0, queries = 0;
    for (auto _ : state) {
        sim.step(1e9);
        const auto &st = sim.stats();
        search += st.search_seconds;
        density += st.density_seconds;
        force += st.force_seconds;
        pairs += st.density_pairs + st.force_pairs;
        iterations += st.h_iterations;
        queries += st.force_queries;
        ++steps;
    }
    const double threads = omp_get_max_threads();
    const double particles = double(sim.size());
    state.counters["particles"] = particles;
    state.counters["threads"] = threads;
    state.counters["neighbours"] = double(sim.stats().force_pairs) / particles;
    state.counters["h_sweeps"] = double(iterations) / (particles * double(steps));
    state.counters["force_queries"] = double(queries) / (particles * double(steps));
    state.counters["search_s"] = search / double(steps);
    state.counters["density_s"] = density / double(steps);
    state.counters["force_s"] = force / double(steps);
    state.counters["interactions_per_s_per_core"] =
        benchmark::Counter(double(pairs) / threads, benchmark::Counter::kIsRate);
    state.counters["updates_per_s_per_core"] =
        benchmark::Counter(particles * double(steps) / threads, benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_SphStep)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
