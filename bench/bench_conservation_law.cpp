// Whole-run benchmark of the scalar conservation-law methods on burgers_sine (to t = 2),
// quartic (to t = 10) and buckley_leverett (u = 1 | 0 across the inflection point, to t = 0.5):
// the particle method with its three shock treatments (merge, envelope,
// shock_particles) against the finite-volume reference, N = 125 ... 1e6 (finite volumes to 16000
// cells, shock particles to 32000).  Each run is one iteration; the counters give the L1 error at
// the final time (computed outside the timed region; not computed above 2^15 particles, where the
// exact solution costs more than the run), the particle count, the steps, the events and the
// solve time per event (the step loop alone, setup excluded), so that
//   bench_conservation_law --benchmark_filter='particles_.*/16000/' --benchmark_repetitions=5
// measures the three treatments' cost per event side by side, with medians.
// bench/plot_conservation_law.py turns
//   bench_conservation_law --benchmark_format=json > cl.json
// into the time-against-error picture and the time each method needs for a given error.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/conservation_law/simulation.hpp"
#include "particula/methods/finite_volume/factory.hpp"

namespace {

using particula::Real;

constexpr long error_max = 1L << 15;

struct Setup {
    const char *name;
    Real t_end;
};
const Setup cases[] = {{"burgers_sine", 2.0}, {"quartic", 10.0}, {"buckley_leverett", 0.5}};
const char *methods[] = {"particles_merge", "particles_envelope", "particles_shock_particles",
                         "finite_volume"};
const char *shock_keys[] = {"merge", "envelope", "shock_particles"};
constexpr long fv = 3;

void run(benchmark::State &state) {
    const Setup &c = cases[state.range(0)];
    const int method = int(state.range(1));
    const long n = state.range(2);
    std::vector<std::string> set{"particles.count=" + std::to_string(n)};
    if (method != fv)
        set.push_back(std::string("conservation_law.shocks=\"") + shock_keys[method] + "\"");
    Real l1 = NAN, solve = 0;
    std::size_t count = 0, steps = 0, events = 0;
    for (auto _ : state) {
        auto cfg = particula::io::Config::from_file(
            std::string(PARTICULA_SOURCE_DIR) + "/cases/" + c.name + ".toml", set);
        auto sim = method == fv ? particula::finite_volume::make_finite_volume(cfg)
                                : particula::conservation_law::make_conservation_law(cfg);
        steps = 0;
        const auto t0 = std::chrono::steady_clock::now();
        while (sim->time() < c.t_end) {
            sim->step(c.t_end);
            ++steps;
        }
        solve = std::chrono::duration<Real>(std::chrono::steady_clock::now() - t0).count();
        state.PauseTiming();
        count = sim->particle_count();
        if (const auto *cl =
                dynamic_cast<const particula::conservation_law::ConservationLawSimulation *>(
                    sim.get()))
            events = cl->solver().counters().events;
        if (n <= error_max) l1 = sim->errors().at(0).l1;
        state.ResumeTiming();
    }
    state.counters["L1"] = l1;
    state.counters["N"] = Real(n);
    state.counters["final_count"] = Real(count);
    state.counters["steps"] = Real(steps);
    state.counters["events"] = Real(events);
    state.counters["us_per_event"] = events > 0 ? 1e6 * solve / Real(events) : NAN;
    state.SetLabel(std::string(c.name) + "/" + methods[method]);
}

} // namespace

int main(int argc, char **argv) {
    for (long ci = 0; ci < long(std::size(cases)); ++ci)
        for (long m = 0; m < 4; ++m)
            // The finite-volume cost grows like N^2 (CFL): stop it at 16000 cells; a shock
            // particle's events cost several times a merge's: stop them at 32000.
            for (long n = 125; n <= (m == fv ? 16000 : (m == 2 ? 32000 : 1024000)); n *= 2) {
                if (m != fv && n > error_max && n < 1024000) continue;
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
