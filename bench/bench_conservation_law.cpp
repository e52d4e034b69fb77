// Whole-run benchmark of the scalar conservation-law methods on burgers_sine (to t = 2) and
// quartic (to t = 10): the particle method with both shock treatments against the
// finite-volume reference, N = 125 ... 1e6 (finite volumes to 16000 cells).  Each run is one
// iteration; the counters give the L1 error at the final time (computed outside the timed region;
// not computed above PARTICULA_BENCH_ERROR_MAX particles, where the exact-solution quadrature costs
// more than the run), the particle count and the steps.  bench/plot_conservation_law.py turns
//   bench_conservation_law --benchmark_format=json > cl.json
// into the time-against-error picture and the time each method needs for a given error.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/finite_volume/factory.hpp"

namespace {

using particula::Real;

constexpr long error_max = 1L << 15;

struct Setup {
    const char *name;
    Real t_end;
};
const Setup cases[] = {{"burgers_sine", 2.0}, {"quartic", 10.0}};
const char *methods[] = {"particles_merge", "particles_track", "finite_volume"};

void run(benchmark::State &state) {
    const Setup &c = cases[state.range(0)];
    const int method = int(state.range(1));
    const long n = state.range(2);
    std::vector<std::string> set{"particles.count=" + std::to_string(n)};
    if (method == 1) set.push_back("conservation_law.shocks=\"track\"");
    Real l1 = NAN;
    std::size_t count = 0, steps = 0;
    for (auto _ : state) {
        auto cfg = particula::io::Config::from_file(
            std::string(PARTICULA_SOURCE_DIR) + "/cases/" + c.name + ".toml", set);
        auto sim = method == 2 ? particula::finite_volume::make_finite_volume(cfg)
                               : particula::conservation_law::make_conservation_law(cfg);
        steps = 0;
        while (sim->time() < c.t_end) {
            sim->step(c.t_end);
            ++steps;
        }
        state.PauseTiming();
        count = sim->particle_count();
        if (n <= error_max) l1 = sim->errors().at(0).l1;
        state.ResumeTiming();
    }
    state.counters["L1"] = l1;
    state.counters["N"] = Real(n);
    state.counters["final_count"] = Real(count);
    state.counters["steps"] = Real(steps);
    state.SetLabel(std::string(c.name) + "/" + methods[method]);
}

} // namespace

int main(int argc, char **argv) {
    for (long ci = 0; ci < 2; ++ci)
        for (long m = 0; m < 3; ++m)
            // The finite-volume cost grows like N^2 (CFL): stop it at 16000 cells.
            for (long n = 125; n <= (m == 2 ? 16000 : 1024000); n *= 2) {
                if (m < 2 && n > error_max && n < 1024000) continue;
                benchmark::RegisterBenchmark(
                    (std::string(cases[ci].name) + "/" + methods[m] + "/" + std::to_string(n))
                        .c_str(),
                    run)
                    ->Args({ci, m, n})
                    ->Iterations(1)
                    ->Unit(benchmark::kMillisecond);
            }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
