// Expression evaluation: particula's bytecode interpreter against muparser's on the same
// velocity field, with the compiled C++ function as the floor.  Each iteration evaluates a
// whole array of points, as a method does for its particles.
// muparser's bulk mode runs on OpenMP threads: compare one core with OMP_NUM_THREADS=1.
//   OMP_NUM_THREADS=1 bench_expression --benchmark_format=json > bench_expression.json
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <muParser.h>

#include "particula/expr/expression.hpp"

namespace {

constexpr const char *field = "1 + 0.5*sin(x)";

std::vector<double> points(benchmark::State &state) {
    std::vector<double> x(static_cast<std::size_t>(state.range(0)));
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 6.0 * static_cast<double>(i) / 1000.0;
    return x;
}

void finish(benchmark::State &state, double sum) {
    benchmark::DoNotOptimize(sum);
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void bm_native(benchmark::State &state) {
    const auto x = points(state);
    double sum = 0.0;
    for (auto _ : state) {
        for (const double xi : x) sum += 1 + 0.5 * std::sin(xi);
        benchmark::ClobberMemory();
    }
    finish(state, sum);
}

void bm_particula(benchmark::State &state) {
    const auto x = points(state);
    const auto e = particula::expr::Expression::parse(field, {"x"});
    double sum = 0.0;
    for (auto _ : state) {
        for (const double xi : x) sum += e(xi);
        benchmark::ClobberMemory();
    }
    finish(state, sum);
}

// Value and three derivatives: the cost of the Taylor arithmetic.
void bm_particula_jet(benchmark::State &state) {
    const auto x = points(state);
    const auto e = particula::expr::Expression::parse(field, {"x"});
    double sum = 0.0;
    for (auto _ : state) {
        for (const double xi : x) sum += e.jet(xi)[1];
        benchmark::ClobberMemory();
    }
    finish(state, sum);
}

void bm_muparser(benchmark::State &state) {
    const auto x = points(state);
    mu::Parser parser;
    double xv = 0.0;
    parser.DefineVar("x", &xv);
    parser.SetExpr(field);
    double sum = 0.0;
    for (auto _ : state) {
        for (const double xi : x) {
            xv = xi;
            sum += parser.Eval();
        }
        benchmark::ClobberMemory();
    }
    finish(state, sum);
}

// muparser's bulk mode: the variable is an array and Eval fills a result array.
void bm_muparser_bulk(benchmark::State &state) {
    auto x = points(state);
    std::vector<double> y(x.size());
    mu::Parser parser;
    parser.DefineVar("x", x.data());
    parser.SetExpr(field);
    double sum = 0.0;
    for (auto _ : state) {
        parser.Eval(y.data(), static_cast<int>(y.size()));
        sum += y[0];
        benchmark::ClobberMemory();
    }
    finish(state, sum);
}

} // namespace

BENCHMARK(bm_native)->Arg(1000);
BENCHMARK(bm_particula)->Arg(1000);
BENCHMARK(bm_particula_jet)->Arg(1000);
BENCHMARK(bm_muparser)->Arg(1000);
BENCHMARK(bm_muparser_bulk)->Arg(1000);

BENCHMARK_MAIN();
