// The SPH interpolant on uniform lattices, away from the boundaries: what each form reproduces
// exactly.  Round-off bound used below: each sum has N <= 100 terms (3D, h = 1.3 dx, support
// 2h: (4 pi / 3) 2.6^3 = 74), each carrying a relative error of a few eps = 2.2e-16, and the
// moment matrix of the linear form, in offsets scaled by h, has a condition number of order
// 10; so |error| <= 10 * 100 * eps * max|f| = 2.2e-13 max|f| for values and the same over h for
// gradients.  The tests allow 1e-12 (a factor 4 above the bound).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/interpolant.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

constexpr Real round_off = 1e-12;

/// A lattice of spacing dx over [0, 1]^D (open box), volumes dx^D, one h for all.
template <int D>
struct Lattice {
    std::vector<Vec<D>> x;
    std::vector<Real> m, rho, h;
    Real dx;
    Box<D> box;

    Lattice(int per_side, Real h_over_dx)
        : dx(1.0 / per_side), box(Vec<D>::filled(0), Vec<D>::filled(1), std::array<bool, D>{}) {
        std::size_t total = 1;
        for (int a = 0; a < D; ++a) total *= std::size_t(per_side);
        for (std::size_t k = 0; k < total; ++k) {
            Vec<D> p;
            std::size_t rest = k;
            for (int a = 0; a < D; ++a) {
                p[a] = (Real(rest % std::size_t(per_side)) + 0.5) * dx;
                rest /= std::size_t(per_side);
            }
            x.push_back(p);
        }
        m.assign(total, 2.0 * std::pow(dx, D)); // rho = 2: m / rho = dx^D
        rho.assign(total, 2.0);
        h.assign(total, h_over_dx * dx);
    }
    ParticleCloud<D> cloud() const { return {box, x, m, rho, h}; }
};

/// f = 0.7 + 1.3 x - 0.4 y + 0.9 z (the axes there are).
template <int D>
Real linear(const Vec<D> &x) {
    const Real b[3] = {1.3, -0.4, 0.9};
    Real f = 0.7;
    for (int a = 0; a < D; ++a) f += b[a] * x[a];
    return f;
}

/// Random points at least 0.3 from every face (beyond the support 2h of the lattices below).
template <int D>
std::vector<Vec<D>> interior_points(std::size_t count, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<Real> u(0.3, 0.7);
    std::vector<Vec<D>> p(count);
    for (auto &q : p)
        for (int a = 0; a < D; ++a) q[a] = u(gen);
    return p;
}

template <int D>
void check_linear_form_reproduces_linear_fields(int per_side) {
    const Lattice<D> lat(per_side, 1.3);
    std::vector<Real> f;
    for (const auto &x : lat.x) f.push_back(linear<D>(x));
    const auto pts = interior_points<D>(50, 3);
    const auto cubic = kernels::kernel_kind<kernels::CubicSpline>;
    const auto r = interpolate<D>(cubic, lat.cloud(), f, pts, InterpolantForm::linear);
    const Real fmax = 0.7 + 1.3 + 0.4 + 0.9;
    const Real b[3] = {1.3, -0.4, 0.9};
    for (std::size_t k = 0; k < pts.size(); ++k) {
        EXPECT_NEAR(r.value[k], linear<D>(pts[k]), round_off * fmax) << k;
        for (int a = 0; a < D; ++a)
            EXPECT_NEAR(r.gradient[k][a], b[a], round_off * fmax / lat.h[0]) << k << " " << a;
    }
}

} // namespace

TEST(SphInterpolant, LinearFormReproducesLinearFields1D) {
    check_linear_form_reproduces_linear_fields<1>(100);
}
TEST(SphInterpolant, LinearFormReproducesLinearFields2D) {
    check_linear_form_reproduces_linear_fields<2>(30);
}
TEST(SphInterpolant, LinearFormReproducesLinearFields3D) {
    check_linear_form_reproduces_linear_fields<3>(16);
}

TEST(SphInterpolant, ShepardFormReproducesConstantsEverywhereLinearsAtLatticePoints) {
    const Lattice<2> lat(30, 1.3);
    const auto cubic = kernels::kernel_kind<kernels::CubicSpline>;
    const std::vector<Real> one(lat.x.size(), 3.0);
    const auto pts = interior_points<2>(50, 5);
    const auto c = interpolate<2>(cubic, lat.cloud(), one, pts, InterpolantForm::shepard);
    for (std::size_t k = 0; k < pts.size(); ++k) {
        EXPECT_NEAR(c.value[k], 3.0, round_off * 3);
        for (int a = 0; a < 2; ++a) EXPECT_NEAR(c.gradient[k][a], 0, round_off * 3 / lat.h[0]);
    }
    // A linear field: exact where the lattice is symmetric about the point (the first moment
    // sum V W (x_i - x) vanishes), not at a generic point.
    std::vector<Real> f;
    for (const auto &x : lat.x) f.push_back(linear<2>(x));
    const std::vector<Vec<2>> at_node{lat.x[15 * 30 + 15]};
    const auto node = interpolate<2>(cubic, lat.cloud(), f, at_node, InterpolantForm::shepard);
    EXPECT_NEAR(node.value[0], linear<2>(at_node[0]), round_off * 3.3);
    const auto gen = interpolate<2>(cubic, lat.cloud(), f, pts, InterpolantForm::shepard);
    Real worst = 0;
    for (std::size_t k = 0; k < pts.size(); ++k)
        worst = std::max(worst, std::abs(gen.value[k] - linear<2>(pts[k])));
    EXPECT_GT(worst, 1e3 * round_off * 3.3);
}

TEST(SphInterpolant, PlainFormIsExactOnlyWhereTheKernelSumsToOne) {
    // 1D cubic B-spline with h = dx: its translates sum to one and reproduce x, so the plain
    // interpolant reproduces linear fields at every point; with h = 1.2 dx the sum of the
    // weights misses one by the lattice bias (between -7.7e-4 and +1.8e-3 across a cell), and so
    // does a constant.
    const auto cubic = kernels::kernel_kind<kernels::CubicSpline>;
    const auto pts = interior_points<1>(50, 7);
    for (Real ratio : {1.0, 1.2}) {
        const Lattice<1> lat(100, ratio);
        std::vector<Real> f;
        for (const auto &x : lat.x) f.push_back(linear<1>(x));
        const auto r = interpolate<1>(cubic, lat.cloud(), f, pts, InterpolantForm::plain);
        Real worst = 0;
        for (std::size_t k = 0; k < pts.size(); ++k)
            worst = std::max(worst, std::abs(r.value[k] - linear<1>(pts[k])));
        if (ratio == 1.0)
            EXPECT_LT(worst, round_off * 2);
        else
            EXPECT_GT(worst, 1e-4);
    }
}

TEST(SphInterpolant, RejectsArraysOfDifferentLengths) {
    const Lattice<1> lat(10, 1.0);
    const std::vector<Real> f(3, 0.0);
    const std::vector<Vec<1>> pts{Vec<1>::filled(0.5)};
    EXPECT_THROW(interpolate<1>(kernels::kernel_kind<kernels::CubicSpline>, lat.cloud(), f, pts,
                                InterpolantForm::plain),
                 InputError);
}
