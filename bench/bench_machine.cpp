// What the machine itself gives from 1 to 2 threads, to read the SPH speed-up against: a
// compute-bound loop (independent multiply-add chains in registers, a fixed total amount of
// work split over the threads) and a memory-bound one (a sum over 1 GiB).  On a shared
// virtual machine neither scales by 2, and the SPH loops cannot do better than the first.
// Run with OMP_NUM_THREADS=1 and =2:
//   OMP_NUM_THREADS=1 build/bench/bench_machine; OMP_NUM_THREADS=2 build/bench/bench_machine
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstddef>
#include <vector>

namespace {

void BM_ComputeBound(benchmark::State &state) {
    constexpr long total = 200000000; // iterations of 32 multiply-adds, all threads together
    double checksum = 0;
    for (auto _ : state) {
        double sum = 0;
#pragma omp parallel reduction(+ : sum)
        {
            double a[32];
            for (int k = 0; k < 32; ++k) a[k] = 1 + 1e-3 * k;
            const long mine = total / omp_get_num_threads();
            for (long it = 0; it < mine; ++it) {
#pragma omp simd
                for (int k = 0; k < 32; ++k) a[k] = a[k] * 0.9999999 + 1e-7;
            }
            for (int k = 0; k < 32; ++k) sum += a[k];
        }
        checksum += sum;
    }
    benchmark::DoNotOptimize(checksum);
    state.counters["threads"] = omp_get_max_threads();
    // work_per_s: floating-point operations per second here, bytes per second below (one name,
    // so that the CSV output has the same columns for both).
    state.counters["work_per_s"] = benchmark::Counter(
        64.0 * double(total) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_MemoryBound(benchmark::State &state) {
    const std::size_t n = std::size_t(1) << 27; // 1 GiB of doubles
    std::vector<double> x(n);
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) x[std::size_t(i)] = 1; // first touch per thread
    for (auto _ : state) {
        double sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum)
        for (std::ptrdiff_t i = 0; i < count; ++i) sum += x[std::size_t(i)];
        benchmark::DoNotOptimize(sum);
    }
    state.counters["threads"] = omp_get_max_threads();
    state.counters["work_per_s"] = benchmark::Counter(
        double(n * sizeof(double)) * double(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_ComputeBound)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MemoryBound)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
