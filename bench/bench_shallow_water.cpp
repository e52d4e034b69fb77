// Whole-run cost of the shallow-water methods on the Stoker dam break of
// cases/dam_break_wet.toml (depths 10 | 5, to t = 50 s) against the particle count, with the
// depth L1 error reached, so that cost and accuracy can be read together: both particle schemes
// (shallow_water.scheme = mls, conservative) and, as the reference, a second-order Eulerian
// finite-volume solver written here (HLL fluxes, Harten, Lax & van Leer 1983; MC-limited
// MUSCL reconstruction of h and hu, van Leer 1977; SSP-RK2; reflecting walls; CFL 0.45), in two
// codings of the same scheme: arrays of cell states with branches, and a structure of
// arrays without branches that vectorises.  One thread each.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "particula/core/error_norms.hpp"
#include "particula/exact/shallow_water.hpp"
#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/factory.hpp"

using namespace particula;

namespace {

void dam_break_particles(benchmark::State &state, const char *scheme) {
    const auto n = std::size_t(state.range(0));
    Real l1 = 0;
    std::size_t steps = 0;
    for (auto _ : state) {
        auto cfg =
            io::Config::from_file(std::string(PARTICULA_SOURCE_DIR) + "/cases/dam_break_wet.toml",
                                  {"particles.count=" + std::to_string(n),
                                   std::string("shallow_water.scheme=") + scheme});
        const Real t_end = cfg.real("time.end");
        auto sim = shallow_water::make_shallow_water(cfg);
        steps = 0;
        while (sim->time() < t_end) sim->step(t_end), ++steps;
        for (const auto &e : sim->errors())
            if (e.field == "depth") l1 = e.l1;
    }
    state.counters["steps"] = Real(steps);
    state.counters["depth_L1"] = l1;
    state.counters["ns_per_particle_step"] =
        benchmark::Counter(Real(steps) * Real(n) * Real(state.iterations()) * 1e-9,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// The finite-volume reference: n cells on [0, 2000], h = 10 | 5 at x = 1000, walls.
struct FiniteVolume {
    static constexpr Real g = 9.81, cfl = 0.45;
    std::size_t n;
    Real dx;
    std::vector<std::array<Real, 2>> q, q0, dq, rate;
    std::vector<std::array<Real, 2>> flux;

    explicit FiniteVolume(std::size_t cells)
        : n(cells), dx(2000.0 / Real(cells)), q(cells), q0(cells), dq(cells), rate(cells),
          flux(cells + 1) {
        for (std::size_t i = 0; i < n; ++i) q[i] = {(Real(i) + 0.5) * dx < 1000 ? 10.0 : 5.0, 0};
    }
    static Real mc(Real a, Real b) {
        if (!(a * b > 0)) return 0;
        const Real s = a > 0 ? 1 : -1;
        return s * std::min({2 * std::abs(a), 2 * std::abs(b), 0.5 * std::abs(a + b)});
    }
    static std::array<Real, 2> physical(const std::array<Real, 2> &s) {
        const Real u = s[1] / s[0];
        return {s[1], s[1] * u + 0.5 * g * s[0] * s[0]};
    }
    static std::array<Real, 2> hll(const std::array<Real, 2> &l, const std::array<Real, 2> &r) {
        const Real ul = l[1] / l[0], ur = r[1] / r[0];
        const Real cl = std::sqrt(g * l[0]), cr = std::sqrt(g * r[0]);
        const Real sl = std::min(ul - cl, ur - cr), sr = std::max(ul + cl, ur + cr);
        const auto fl = physical(l), fr = physical(r);
        if (sl >= 0) return fl;
        if (sr <= 0) return fr;
        std::array<Real, 2> f;
        for (int k = 0; k < 2; ++k)
            f[k] = (sr * fl[k] - sl * fr[k] + sl * sr * (r[k] - l[k])) / (sr - sl);
        return f;
    }
    void rates() {
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 2; ++k) {
                // Walls: mirror cells (h even, hu odd).
                const Real left = i > 0 ? q[i - 1][k] : (k == 0 ? q[0][0] : -q[0][1]);
                const Real right = i + 1 < n ? q[i + 1][k] : (k == 0 ? q[n - 1][0] : -q[n - 1][1]);
                dq[i][k] = 0.5 * mc(q[i][k] - left, right - q[i][k]);
            }
        for (std::size_t f = 1; f < n; ++f)
            flux[f] = hll({q[f - 1][0] + dq[f - 1][0], q[f - 1][1] + dq[f - 1][1]},
                          {q[f][0] - dq[f][0], q[f][1] - dq[f][1]});
        const Real h0 = q[0][0] - dq[0][0], hn = q[n - 1][0] + dq[n - 1][0];
        flux[0] = hll({h0, -(q[0][1] - dq[0][1])}, {h0, q[0][1] - dq[0][1]});
        flux[n] = hll({hn, q[n - 1][1] + dq[n - 1][1]}, {hn, -(q[n - 1][1] + dq[n - 1][1])});
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 2; ++k) rate[i][k] = -(flux[i + 1][k] - flux[i][k]) / dx;
    }
    Real step(Real t_left) {
        Real smax = 0;
        for (const auto &s : q) smax = std::max(smax, std::abs(s[1] / s[0]) + std::sqrt(g * s[0]));
        const Real dt = std::min(cfl * dx / smax, t_left);
        q0 = q;
        rates();
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 2; ++k) q[i][k] += dt * rate[i][k];
        rates();
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 2; ++k) q[i][k] = 0.5 * (q0[i][k] + q[i][k] + dt * rate[i][k]);
        return dt;
    }
};

/// The same scheme written for the vectoriser: structure of arrays with a mirrored ghost cell at
/// each wall, branch-free MC slopes and HLL fluxes (both wave-speed cases computed, the flux
/// selected), restrict pointers.  The same scheme as FiniteVolume (the update multiplies by
/// dt/dx once).
struct FiniteVolumeSoA {
    static constexpr Real g = 9.81, cfl = 0.45;
    std::size_t n;
    Real dx;
    // Cells at 1..n, ghosts at 0 and n + 1.
    std::vector<Real> h, hu, h0, hu0, sh, shu, fh, fhu;

    explicit FiniteVolumeSoA(std::size_t cells)
        : n(cells), dx(2000.0 / Real(cells)), h(cells + 2), hu(cells + 2, 0), h0(cells + 2),
          hu0(cells + 2), sh(cells + 2), shu(cells + 2), fh(cells + 1), fhu(cells + 1) {
        for (std::size_t i = 0; i < n; ++i) h[i + 1] = (Real(i) + 0.5) * dx < 1000 ? 10.0 : 5.0;
    }
    static Real mc(Real a, Real b) {
        const Real m = std::min(std::min(2 * std::abs(a), 2 * std::abs(b)), 0.5 * std::abs(a + b));
        return a * b > 0 ? std::copysign(m, a) : Real(0);
    }
    static void slopes(std::size_t n, const Real *__restrict q, Real *__restrict s) {
        for (std::size_t i = 1; i <= n; ++i) s[i] = 0.5 * mc(q[i] - q[i - 1], q[i + 1] - q[i]);
    }
    static void fluxes(std::size_t n, const Real *__restrict h, const Real *__restrict hu,
                       const Real *__restrict sh, const Real *__restrict shu, Real *__restrict fh,
                       Real *__restrict fhu) {
        for (std::size_t f = 0; f <= n; ++f) {
            const Real hl = h[f] + sh[f], ql = hu[f] + shu[f];
            const Real hr = h[f + 1] - sh[f + 1], qr = hu[f + 1] - shu[f + 1];
            const Real ul = ql / hl, ur = qr / hr;
            const Real cl = std::sqrt(g * hl), cr = std::sqrt(g * hr);
            const Real sl = std::min(ul - cl, ur - cr), sr = std::max(ul + cl, ur + cr);
            const Real fl0 = ql, fl1 = ql * ul + 0.5 * g * hl * hl;
            const Real fr0 = qr, fr1 = qr * ur + 0.5 * g * hr * hr;
            const Real m0 = (sr * fl0 - sl * fr0 + sl * sr * (hr - hl)) / (sr - sl);
            const Real m1 = (sr * fl1 - sl * fr1 + sl * sr * (qr - ql)) / (sr - sl);
            fh[f] = sl >= 0 ? fl0 : (sr <= 0 ? fr0 : m0);
            fhu[f] = sl >= 0 ? fl1 : (sr <= 0 ? fr1 : m1);
        }
    }
    void rates() {
        h[0] = h[1], hu[0] = -hu[1], h[n + 1] = h[n], hu[n + 1] = -hu[n];
        slopes(n, h.data(), sh.data());
        slopes(n, hu.data(), shu.data());
        // The mirror's slopes: h even (its slope odd), hu odd (its slope even).
        sh[0] = -sh[1], shu[0] = shu[1], sh[n + 1] = -sh[n], shu[n + 1] = shu[n];
        fluxes(n, h.data(), hu.data(), sh.data(), shu.data(), fh.data(), fhu.data());
    }
    Real step(Real t_left) {
        Real smax = 0;
        for (std::size_t i = 1; i <= n; ++i)
            smax = std::max(smax, std::abs(hu[i] / h[i]) + std::sqrt(g * h[i]));
        const Real dt = std::min(cfl * dx / smax, t_left), r = dt / dx;
        h0 = h, hu0 = hu;
        rates();
        for (std::size_t i = 1; i <= n; ++i) h[i] -= r * (fh[i] - fh[i - 1]);
        for (std::size_t i = 1; i <= n; ++i) hu[i] -= r * (fhu[i] - fhu[i - 1]);
        rates();
        for (std::size_t i = 1; i <= n; ++i) h[i] = 0.5 * (h0[i] + h[i] - r * (fh[i] - fh[i - 1]));
        for (std::size_t i = 1; i <= n; ++i)
            hu[i] = 0.5 * (hu0[i] + hu[i] - r * (fhu[i] - fhu[i - 1]));
        return dt;
    }
};

} // namespace

static void BM_DamBreakMls(benchmark::State &state) { dam_break_particles(state, "mls"); }
static void BM_DamBreakConservative(benchmark::State &state) {
    dam_break_particles(state, "conservative");
}

template <class Scheme>
void dam_break_finite_volume(benchmark::State &state, Real (*depth)(const Scheme &, std::size_t)) {
    const auto n = std::size_t(state.range(0));
    const exact::ShallowWaterRiemann rp({10, 0}, {5, 0}, 9.81, 1000);
    Real l1 = 0;
    std::size_t steps = 0;
    for (auto _ : state) {
        Scheme fv(n);
        Real t = 0;
        steps = 0;
        while (t < 50) t += fv.step(50 - t), ++steps;
        ErrorNorms e("depth");
        for (std::size_t i = 0; i < n; ++i)
            e.add(depth(fv, i) - rp.sample((Real(i) + 0.5) * fv.dx, 50).depth, fv.dx);
        l1 = e.result().l1;
    }
    state.counters["steps"] = Real(steps);
    state.counters["depth_L1"] = l1;
    state.counters["ns_per_particle_step"] =
        benchmark::Counter(Real(steps) * Real(n) * Real(state.iterations()) * 1e-9,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

static void BM_DamBreakFiniteVolume(benchmark::State &state) {
    dam_break_finite_volume<FiniteVolume>(
        state, [](const FiniteVolume &fv, std::size_t i) { return fv.q[i][0]; });
}
static void BM_DamBreakFiniteVolumeSoA(benchmark::State &state) {
    dam_break_finite_volume<FiniteVolumeSoA>(
        state, [](const FiniteVolumeSoA &fv, std::size_t i) { return fv.h[i + 1]; });
}

BENCHMARK(BM_DamBreakMls)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Arg(800)
    ->Arg(1600)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_DamBreakConservative)
    ->RangeMultiplier(2)
    ->Range(100, 6400)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);
BENCHMARK(BM_DamBreakFiniteVolume)
    ->RangeMultiplier(2)
    ->Range(100, 6400)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);
BENCHMARK(BM_DamBreakFiniteVolumeSoA)
    ->RangeMultiplier(2)
    ->Range(100, 6400)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);

BENCHMARK_MAIN();
