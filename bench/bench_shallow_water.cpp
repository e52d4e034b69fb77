// Whole-run cost of the shallow-water particle method: the Stoker dam break of
// cases/dam_break_wet.toml (to t = 50 s) against the particle count, with the L1 depth error
// reached, so that cost and accuracy can be read together.
#include <benchmark/benchmark.h>

#include <string>

#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/factory.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

using namespace particula;

static void BM_DamBreakWet(benchmark::State &state) {
    const auto n = std::size_t(state.range(0));
    Real l1 = 0;
    std::size_t steps = 0;
    for (auto _ : state) {
        auto cfg =
            io::Config::from_file(std::string(PARTICULA_SOURCE_DIR) + "/cases/dam_break_wet.toml",
                                  {"particles.count=" + std::to_string(n)});
        const Real t_end = cfg.real("time.end");
        auto sim = shallow_water::make_shallow_water(cfg);
        while (sim->time() < t_end) sim->step(t_end);
        const auto &sw = dynamic_cast<const shallow_water::ShallowWaterSimulation &>(*sim);
        steps = sw.solver().steps();
        for (const auto &e : sim->errors())
            if (e.field == "depth") l1 = e.l1;
    }
    state.counters["steps"] = Real(steps);
    state.counters["depth_L1"] = l1;
    state.counters["particle_steps_per_s"] = benchmark::Counter(
        Real(steps) * Real(n) * Real(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_DamBreakWet)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Arg(800)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
