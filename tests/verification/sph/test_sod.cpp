// Sod's shock tube in 1D against the exact Riemann solution: L1 errors and their convergence.
#include <chrono>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/simulation.hpp"
#include "riemann_reference.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

struct SodResult {
    Real l1_rho = 0, l1_v = 0, l1_p = 0, l1_e = 0;
    double seconds = 0;
    long steps = 0;
};

Settings sod_settings() {
    Settings s;
    s.gamma = 1.4;
    return s;
}

SodResult run_sod(std::size_t count, const Settings &s, Real t_end = 0.2) {
    const Box<1> box(Vec<1>{{-0.5}}, Vec<1>{{0.5}});
    const Primitive l{1, 0, 1}, r{0.125, 0, 0.1};
    auto ic = riemann_tube<1>(box, {Boundary::wall}, 0.0, l, r, count, Lattice::cubic,
                              Contrast::spacing, s);
    auto sim = make_simulation<1>(std::move(ic), s, kernels::KernelKind::cubic,
                                  sph_test::riemann_solution(l, r, s.gamma, 0.0, -0.5, 0.5));
    const auto t0 = std::chrono::steady_clock::now();
    SodResult res;
    while (sim->time() < t_end) {
        sim->step(t_end);
        ++res.steps;
    }
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto &f : sim->errors()) {
        EXPECT_TRUE(std::isfinite(f.l1)) << f.field;
        if (f.field == "rho") res.l1_rho = f.l1;
        if (f.field == "vx") res.l1_v = f.l1;
        if (f.field == "p") res.l1_p = f.l1;
        if (f.field == "e") res.l1_e = f.l1;
    }
    return res;
}

} // namespace

TEST(SphSod, ErrorsAndObservedOrder) {
    const Settings s = sod_settings();
    SodResult prev;
    Real prev_n = 0;
    for (std::size_t n : {100, 200, 400}) {
        const SodResult r = run_sod(n, s);
        fmt::print("sod n_left={} steps={} L1 rho={:.4e} v={:.4e} p={:.4e} e={:.4e} ({:.2f} s)\n",
                   n, r.steps, r.l1_rho, r.l1_v, r.l1_p, r.l1_e, r.seconds);
        if (prev_n > 0) {
            const Real order = std::log(prev.l1_rho / r.l1_rho) / std::log(Real(n) / prev_n);
            fmt::print("  observed order (rho) {:.3f}\n", order);
        }
        prev = r;
        prev_n = Real(n);
    }
}
