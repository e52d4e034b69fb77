// Cost of one MLS stencil (fit + weights for value, gradient and second derivatives) per
// centre, on jittered points, for the neighbour counts the methods use.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "particula/mls/fit.hpp"

using namespace particula;

template <int D>
static void BM_Stencil(benchmark::State &state) {
    const int order = int(state.range(0));
    const std::size_t k = std::size_t(state.range(1));
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<Real> u(-1, 1);
    // 64 neighbourhoods of k points in the unit ball, the centre included.
    std::vector<std::vector<Vec<D>>> sets(64);
    for (auto &s : sets) {
        s.push_back(Vec<D>::zero());
        while (s.size() < k) {
            Vec<D> v;
            for (int d = 0; d < D; ++d) v[d] = u(rng);
            if (norm(v) <= 1) s.push_back(v);
        }
    }
    mls::Fitter<D> fitter({order, mls::Weight::wendland(), 1e8});
    mls::Stencil<D> st;
    std::size_t i = 0;
    for (auto _ : state) {
        fitter.fit(sets[i++ % sets.size()], 1.2, st);
        benchmark::DoNotOptimize(st.gradient(0).data());
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()));
    state.SetLabel(std::to_string(D) + "D order " + std::to_string(order) + ", " +
                   std::to_string(k) + " neighbours");
}

BENCHMARK(BM_Stencil<1>)->Args({1, 5})->Args({2, 7})->Args({3, 9});
BENCHMARK(BM_Stencil<2>)->Args({1, 8})->Args({2, 16})->Args({3, 25});
BENCHMARK(BM_Stencil<3>)->Args({1, 12})->Args({2, 30})->Args({3, 50});

BENCHMARK_MAIN();
