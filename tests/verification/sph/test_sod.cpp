// Sod's shock tube in 1D against the exact Riemann solution: L1 errors and their convergence.
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/simulation.hpp"
#include "riemann_reference.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

// NaN until the run reports the field: a field missing from errors() fails every comparison.
constexpr Real missing = std::numeric_limits<Real>::quiet_NaN();

struct SodResult {
    Real l1_rho = missing, l1_v = missing, l1_p = missing, l1_e = missing;
    double seconds = 0;
    long steps = 0;
};

Settings sod_settings() {
    Settings s;
    s.gamma = 1.4;
    return s;
}

SodResult run_sod(std::size_t count, const Settings &s, Real t_end = 0.2,
                  Contrast contrast = Contrast::spacing) {
    const Box<1> box(Vec<1>{{-0.5}}, Vec<1>{{0.5}});
    const Primitive l{1, 0, 1}, r{0.125, 0, 0.1};
    auto ic = riemann_tube<1>(box, {Boundary::wall}, 0.0, l, r, count, Lattice::cubic, contrast, s);
    auto sim = make_simulation<1>(std::move(ic), s, kernels::kernel_kind<kernels::CubicSpline>,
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
    EXPECT_FALSE(std::isnan(res.l1_rho)) << "no density error reported";
    EXPECT_FALSE(std::isnan(res.l1_v)) << "no velocity error reported";
    EXPECT_FALSE(std::isnan(res.l1_p)) << "no pressure error reported";
    EXPECT_FALSE(std::isnan(res.l1_e)) << "no internal energy error reported";
    return res;
}

} // namespace

TEST(SphSod, ObservedOrderOfTheDensityError) {
    // At a shock and a contact every shock-capturing scheme is first order in L1 (the smooth
    // rarefaction converges faster), so the observed order of the density error lies near 1:
    // band [0.8, 1.5] per doubling.
    Settings s = sod_settings();
    s.eta = 1.0; // the case default in 1D for the B-splines (no lattice bias, docs/methods/sph.md)
    SodResult prev;
    Real prev_n = 0;
    for (std::size_t n : {100, 200, 400}) {
        const SodResult r = run_sod(n, s);
        fmt::print("sod n_left={} steps={} L1 rho={:.4e} v={:.4e} p={:.4e} e={:.4e} ({:.2f} s)\n",
                   n, r.steps, r.l1_rho, r.l1_v, r.l1_p, r.l1_e, r.seconds);
        ASSERT_TRUE(std::isfinite(r.l1_rho));
        if (prev_n > 0) {
            const Real order = std::log(prev.l1_rho / r.l1_rho) / std::log(Real(n) / prev_n);
            fmt::print("  observed order (rho) {:.3f}\n", order);
            EXPECT_GE(order, 0.8);
            EXPECT_LE(order, 1.5);
        }
        prev = r;
        prev_n = Real(n);
    }
}

TEST(SphSod, PySphSetUp) {
    // PySPH's sod_shocktube set-up: x in [-0.5, 0.5], 640 | 80 equal-mass particles, t = 0.15.
    // PySPH's grad-h scheme (mpm) reaches L1(rho) = 2.64e-3 there (python/compare_pysph.py,
    // docs/methods/sph.md); ours must be no larger.
    Settings s = sod_settings();
    s.eta = 1.0;
    const SodResult r = run_sod(640, s, 0.15);
    fmt::print("PySPH set-up: L1 rho={:.4e} v={:.4e} p={:.4e} e={:.4e} in {:.2f} s ({} steps)\n",
               r.l1_rho, r.l1_v, r.l1_p, r.l1_e, r.seconds, r.steps);
    ASSERT_TRUE(std::isfinite(r.l1_rho));
    EXPECT_LE(r.l1_rho, 2.64e-3);
}

TEST(SphSod, LectureSchemeConvergesToo) {
    // The lecture's equations (symmetric kernel average, no grad-h terms) on the same tube:
    // the same first-order band, checked over one doubling.
    Settings s = sod_settings();
    s.eta = 1.0;
    s.scheme = Scheme::monaghan_1992;
    const SodResult a = run_sod(100, s), b = run_sod(200, s);
    ASSERT_TRUE(std::isfinite(a.l1_rho) && std::isfinite(b.l1_rho));
    const Real order = std::log(a.l1_rho / b.l1_rho) / std::log(2.0);
    fmt::print("lecture scheme: L1 rho {:.4e} -> {:.4e}, order {:.3f}\n", a.l1_rho, b.l1_rho,
               order);
    EXPECT_GE(order, 0.7);
    EXPECT_LE(order, 1.5);
}

namespace {

/// The observed order of L1(rho) over two doublings, n = 100 with `coarse`, 400 with `fine`.
Real observed_order(const Settings &coarse, const Settings &fine, Contrast contrast,
                    const char *label) {
    const SodResult a = run_sod(100, coarse, 0.2, contrast), b = run_sod(400, fine, 0.2, contrast);
    const Real order = std::log(a.l1_rho / b.l1_rho) / std::log(4.0);
    fmt::print("{}: L1 rho {:.4e} -> {:.4e}, order {:.3f}\n", label, a.l1_rho, b.l1_rho, order);
    return order;
}

} // namespace

TEST(SphSod, ContinuityDensityConverges) {
    // Density by the continuity equation, h from it.  The shock converges at first order; the
    // contact, smeared by the conductivity's diffusion (coefficient ~ h v_sig), has a width
    // ~ sqrt(h t) and an L1 error ~ h^(1/2): the observed order lies in [0.5, 1.5].
    Settings s = sod_settings();
    s.eta = 1.0;
    s.density = Density::continuity;
    const Real order = observed_order(s, s, Contrast::spacing, "continuity density");
    EXPECT_GE(order, 0.5);
    EXPECT_LE(order, 1.5);
}

TEST(SphSod, FixedHConvergesWhenHShrinksSlowerThanTheSpacing) {
    // One fixed h on one lattice (masses in the density ratio: with equal masses the right
    // state has no neighbours at the left's h).  With h/dx fixed the error levels off (the
    // kernel sums' zeroth-order error where the spacing changes against h, docs/methods/sph.md);
    // with h ~ dx^(1/2) the neighbours grow in number and the smoothing error O(h) and the
    // discretisation error O(dx/h) both fall as dx^(1/2): order in [0.4, 1.5].
    Settings coarse = sod_settings();
    coarse.smoothing = SmoothingLength::fixed;
    coarse.h_fixed = 0.01; // 2 dx at n = 100
    Settings fine = coarse;
    fine.h_fixed = 0.005; // 4 dx at n = 400
    const Real order = observed_order(coarse, fine, Contrast::mass, "fixed h ~ dx^(1/2)");
    EXPECT_GE(order, 0.4);
    EXPECT_LE(order, 1.5);
}
