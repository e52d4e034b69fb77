// Cell-list benchmarks on a 3D periodic cubic lattice with the SPH neighbour count: spacing dx,
// h = 1.2 dx, search radius 2h (cubic spline support), 57 neighbours per particle including
// itself.  N = 32^3, 64^3, 128^3.
//
//   BM_Build              build the cell list (cell_size = radius)
//   BM_Sweep              every particle queries its neighbours, particles in cell order
//   BM_SweepUnsorted      the same with the particles in a random order (no reordering)
//   BM_SweepThreads/T     the sorted sweep with OpenMP over particles on T threads
//
// Counters: interactions/s (pairs within the radius per second: CPU time for the single-threaded
// benchmarks, wall time for BM_SweepThreads) and per_core (the same divided by the threads).
// Run, e.g.:
//   bench_neighbours --benchmark_out=neighbours.json --benchmark_out_format=json
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using particula::neighbours::CellList;

namespace {

struct Lattice {
    std::vector<Vec<3>> x;
    Box<3> box;
    Real radius;
};

// A cubic lattice of n^3 points in the unit periodic box, jittered by 1e-3 dx so that no pair
// sits exactly at the search radius; `shuffle` puts the particles in a random order.
Lattice make_lattice(int n, bool shuffle) {
    Lattice l;
    const Real dx = Real(1) / n;
    l.box = Box<3>({0, 0, 0}, {1, 1, 1}, {true, true, true});
    l.radius = 2 * 1.2 * dx;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<Real> jitter(-1e-3 * dx, 1e-3 * dx);
    l.x.reserve(std::size_t(n) * std::size_t(n) * std::size_t(n));
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                l.x.push_back(l.box.wrap(
                    Vec<3>{{(i + Real(0.5)) * dx + jitter(rng), (j + Real(0.5)) * dx + jitter(rng),
                            (k + Real(0.5)) * dx + jitter(rng)}}));
    if (shuffle) std::shuffle(l.x.begin(), l.x.end(), rng);
    return l;
}

// Reorder the positions by cell, as a method does once per rebuild.
void sort_by_cell(Lattice &l) {
    CellList<3> cl;
    cl.build(std::span<const Vec<3>>(l.x), l.box, l.radius);
    std::vector<Vec<3>> y(l.x.size());
    const auto &order = cl.sorted_order();
    for (std::size_t i = 0; i < order.size(); ++i) y[i] = l.x[order[i]];
    l.x.swap(y);
}

// One sweep: every particle sums a kernel-like weight over its neighbours (kept so the loop
// cannot be removed); returns the number of interactions.
std::size_t sweep(const CellList<3> &cl, const Lattice &l, std::vector<Real> &out, int threads) {
    const auto np = static_cast<std::ptrdiff_t>(l.x.size());
    const Real r2max = l.radius * l.radius;
    std::size_t pairs = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : pairs)
    for (std::ptrdiff_t i = 0; i < np; ++i) {
        Real acc = 0;
        std::size_t count = 0;
        cl.for_each_neighbour(l.x[std::size_t(i)], l.radius,
                              [&](std::size_t, const Vec<3> &, Real r2) {
                                  const Real q = 1 - r2 / r2max;
                                  acc += q * q;
                                  ++count;
                              });
        out[std::size_t(i)] = acc;
        pairs += count;
    }
    return pairs;
}

void report(benchmark::State &state, std::size_t pairs_per_sweep, std::size_t np, int threads) {
    const auto sweeps = static_cast<double>(state.iterations());
    state.counters["interactions/s"] =
        benchmark::Counter(sweeps * double(pairs_per_sweep), benchmark::Counter::kIsRate);
    state.counters["per_core"] =
        benchmark::Counter(sweeps * double(pairs_per_sweep) / threads, benchmark::Counter::kIsRate);
    state.counters["neighbours"] = double(pairs_per_sweep) / double(np);
    state.counters["N"] = double(np);
    state.counters["threads"] = threads;
}

void BM_Build(benchmark::State &state) {
    Lattice l = make_lattice(int(state.range(0)), false);
    sort_by_cell(l);
    CellList<3> cl;
    for (auto _ : state) {
        cl.build(std::span<const Vec<3>>(l.x), l.box, l.radius);
        benchmark::DoNotOptimize(cl.sorted_order().data());
    }
    state.counters["particles/s"] = benchmark::Counter(
        double(state.iterations()) * double(l.x.size()), benchmark::Counter::kIsRate);
    state.counters["N"] = double(l.x.size());
}

void run_sweep(benchmark::State &state, bool sorted, int threads) {
    Lattice l = make_lattice(int(state.range(0)), !sorted);
    if (sorted) sort_by_cell(l);
    CellList<3> cl;
    cl.build(std::span<const Vec<3>>(l.x), l.box, l.radius);
    std::vector<Real> out(l.x.size());
    std::size_t pairs = 0;
    for (auto _ : state) {
        pairs = sweep(cl, l, out, threads);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    report(state, pairs, l.x.size(), threads);
}

void BM_Sweep(benchmark::State &state) { run_sweep(state, true, 1); }
void BM_SweepUnsorted(benchmark::State &state) { run_sweep(state, false, 1); }
void BM_SweepThreads(benchmark::State &state) { run_sweep(state, true, int(state.range(1))); }

} // namespace

// Single-threaded runs report rates per CPU second (robust on a shared machine); the threaded
// ones per wall-clock second, the only clock that sees all threads.
BENCHMARK(BM_Build)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sweep)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepUnsorted)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepThreads)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({128, 1})
    ->Args({128, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
