// The Sedov-Taylor solution against the published energy constants and against the integral
// laws it must obey: the swept-up mass is inside the shock and the blast energy is conserved.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "particula/core/error.hpp"
#include "particula/exact/sedov.hpp"

using namespace particula;
using namespace particula::exact;

namespace {

constexpr std::array<double, 5> kGlX{0.14887433898163122, 0.43339539412924721, 0.67940956829902444,
                                     0.86506336668898454, 0.97390652851717174};
constexpr std::array<double, 5> kGlW{0.29552422471475298, 0.26926671930999652, 0.21908636251598201,
                                     0.14945134915058036, 0.066671344308688069};

// Composite Gauss-Legendre of f over [0, b] after r = b y^4, which makes the algebraic behaviour
// of the profiles at the centre (rho ~ r^(j/(gamma-1)), e.g. sqrt(r) for j = 1, gamma = 3) smooth.
Real gauss_graded(const std::function<Real(Real)> &f, Real b, int panels) {
    auto g = [&](Real y) { return f(b * y * y * y * y) * 4 * b * y * y * y; };
    Real sum = 0;
    const Real hw = 1.0 / (2 * panels);
    for (int k = 0; k < panels; ++k) {
        const Real m = (2 * k + 1) * hw;
        for (std::size_t i = 0; i < kGlX.size(); ++i)
            sum += kGlW[i] * (g(m - hw * kGlX[i]) + g(m + hw * kGlX[i]));
    }
    return sum * hw;
}

// Measure of the shell at radius r over the whole space (planar: both sides of the plane).
Real shell(int j, Real r) {
    if (j == 1) return 2;
    if (j == 2) return 2 * std::numbers::pi * r;
    return 4 * std::numbers::pi * r * r;
}

} // namespace

// Kamm & Timmes' alpha for gamma = 1.4 (reference, mls_swe.md §4.2: 6 digits, the spherical one
// matching ExactPack's E0 = 0.851072 for r2 = 1 at t = 1), met to half a unit of the 6th digit.
TEST(Sedov, PublishedEnergyConstants) {
    const std::array<Real, 3> alpha{0.538743, 0.984074, 0.851072};
    for (int j = 1; j <= 3; ++j) {
        const Sedov s(j, 1.4, 1.0, 1.0);
        ASSERT_TRUE(std::isfinite(s.alpha()));
        EXPECT_NEAR(s.alpha(), alpha[std::size_t(j - 1)], 5e-7) << "j = " << j;
    }
    // ExactPack's spherical standard case: r2 = 1 at t = 1 for E0 = alpha, rho0 = 1.
    const Sedov sph(3, 1.4, 0.851072, 1.0);
    EXPECT_NEAR(sph.shock_radius(1.0), 1.0, 1e-6);
    // gamma = 5/3 spherical: the classic xi0 = 1.15167 (5 decimals).
    const Sedov mono(3, 5.0 / 3, 1.0, 1.0);
    EXPECT_NEAR(mono.xi0(), 1.15167, 5e-6);
    EXPECT_NEAR(mono.xi0(), std::pow(mono.alpha(), -0.2), 1e-14);
    // planar: the energy is shared by the two sides, so xi0 = (2 alpha)^(-1/3)
    const Sedov pl(1, 1.4, 1.0, 1.0);
    EXPECT_NEAR(pl.xi0(), std::pow(2 * pl.alpha(), -1.0 / 3), 1e-14);
}

// Strong-shock jumps right behind the front: rho2 = rho0 (g+1)/(g-1), u2 = 2 U/(g+1),
// p2 = 2 rho0 U^2/(g+1), with U = dr2/dt = (2/(j+2)) r2/t.
TEST(Sedov, RankineHugoniotAtTheFront) {
    for (int j = 1; j <= 3; ++j)
        for (Real g : {1.4, 5.0 / 3}) {
            const Real rho0 = 2.5, E = 3.0, t = 0.7;
            const Sedov s(j, g, E, rho0);
            const Real r2 = s.shock_radius(t), U = s.shock_speed(t);
            EXPECT_NEAR(U, 2.0 / (j + 2) * r2 / t, 1e-14 * U);
            const auto w = s.sample(r2 * (1 - 1e-12), t);
            ASSERT_TRUE(std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p));
            EXPECT_NEAR(w.rho, rho0 * (g + 1) / (g - 1), 1e-9 * w.rho);
            EXPECT_NEAR(w.u, 2 * U / (g + 1), 1e-9 * w.u);
            EXPECT_NEAR(w.p, 2 * rho0 * U * U / (g + 1), 1e-9 * w.p);
            EXPECT_NEAR(w.e, w.p / ((g - 1) * w.rho), 1e-14 * w.e);
            const auto ahead = s.sample(r2 * (1 + 1e-12), t);
            EXPECT_EQ(ahead.rho, rho0);
            EXPECT_EQ(ahead.u, 0.0);
            EXPECT_EQ(ahead.p, 0.0);
            // r2 grows like t^(2/(j+2))
            EXPECT_NEAR(s.shock_radius(2 * t) / r2, std::pow(2.0, 2.0 / (j + 2)), 1e-13);
        }
}

// Mass: all the gas the shock has swept, rho0 |B(r2)|, lies inside it.  Energy: kinetic plus
// thermal energy inside the shock equals the blast energy.  These integrate the sampled profiles
// in r, independently of the energy integral in the similarity variable that gives alpha, and
// check the exponents of every profile; gamma = 2 exercises the rewritten removable singularity.
// The quadrature is checked converged to 1e-12 (200 against 400 panels), so 1e-11 is a real test.
TEST(Sedov, MassAndEnergyInsideTheShock) {
    for (int j = 1; j <= 3; ++j)
        for (Real g : {1.2, 1.4, 5.0 / 3, 2.0, 3.0}) {
            SCOPED_TRACE("j = " + std::to_string(j) + " gamma = " + std::to_string(g));
            const Real rho0 = 1.3, E = 0.8, t = 0.5;
            const Sedov s(j, g, E, rho0);
            const Real r2 = s.shock_radius(t);
            auto mass = [&](Real r) { return s.sample(r, t).rho * shell(j, r); };
            auto energy = [&](Real r) {
                const auto w = s.sample(r, t);
                return (0.5 * w.rho * w.u * w.u + w.p / (g - 1)) * shell(j, r);
            };
            const Real m = gauss_graded(mass, r2, 200);
            EXPECT_NEAR(m, gauss_graded(mass, r2, 400), 1e-12 * m); // quadrature converged
            const Real m_swept = rho0 * shell(j, r2) * r2 / j;
            ASSERT_TRUE(std::isfinite(m));
            EXPECT_NEAR(m / m_swept, 1.0, 1e-11);
            const Real e = gauss_graded(energy, r2, 200);
            EXPECT_NEAR(e, gauss_graded(energy, r2, 400), 1e-12 * e);
            ASSERT_TRUE(std::isfinite(e));
            EXPECT_NEAR(e / E, 1.0, 1e-11);
        }
}

// Across gamma = 2 the solution is continuous: the special case of the closed form is removable.
TEST(Sedov, ContinuousThroughGammaTwo) {
    for (int j = 1; j <= 3; ++j) {
        const Sedov lo(j, 2 - 1e-6, 1, 1), mid(j, 2, 1, 1), hi(j, 2 + 1e-6, 1, 1);
        EXPECT_NEAR(mid.alpha(), 0.5 * (lo.alpha() + hi.alpha()), 1e-10);
        EXPECT_GT(std::abs(lo.alpha() - hi.alpha()), 0.0);
        for (Real lam : {0.1, 0.5, 0.9}) {
            const auto a = lo.similarity(lam), b = mid.similarity(lam), c = hi.similarity(lam);
            EXPECT_NEAR(b.rho, 0.5 * (a.rho + c.rho), 1e-9);
            EXPECT_NEAR(b.p, 0.5 * (a.p + c.p), 1e-9);
            EXPECT_NEAR(b.u, 0.5 * (a.u + c.u), 1e-9);
        }
    }
}

// Near the centre the gas is at rest and hot: u ~ r, rho -> 0, p -> a finite p(0) > 0; the
// profiles are monotone between centre and shock for gamma = 1.4.
TEST(Sedov, CentreAndMonotonicity) {
    for (int j = 1; j <= 3; ++j) {
        const Sedov s(j, 1.4, 1, 1);
        const Real t = 1, r2 = s.shock_radius(t);
        const auto c = s.sample(0, t);
        EXPECT_EQ(c.rho, 0.0);
        EXPECT_EQ(c.u, 0.0);
        EXPECT_GT(c.p, 0.0);
        ASSERT_TRUE(std::isfinite(c.p));
        const auto a = s.sample(1e-4 * r2, t), b = s.sample(1e-3 * r2, t);
        EXPECT_NEAR(a.u / (1e-4 * r2), b.u / (1e-3 * r2), 1e-6 * b.u / (1e-3 * r2));
        EXPECT_NEAR(a.p, c.p, 1e-6 * c.p);
        Real prev_rho = 0, prev_u = 0, prev_p = 0;
        for (int i = 1; i < 200; ++i) {
            const auto w = s.sample(r2 * i / 200.0, t);
            EXPECT_GT(w.rho, prev_rho);
            EXPECT_GT(w.u, prev_u);
            EXPECT_GE(w.p, prev_p);
            prev_rho = w.rho;
            prev_u = w.u;
            prev_p = w.p;
        }
        // planar: symmetric in x
        if (j == 1) {
            EXPECT_EQ(s.sample(-0.3 * r2, t).rho, s.sample(0.3 * r2, t).rho);
        }
    }
}

TEST(Sedov, AmbientPressureAndEarlyTimes) {
    const Sedov s(3, 5.0 / 3, 1, 1, 1e-6);
    const auto w = s.sample(10, 0.05);
    EXPECT_EQ(w.p, 1e-6);
    EXPECT_NEAR(w.e, 1e-6 / (2.0 / 3), 1e-20);
    EXPECT_EQ(s.sample(0.1, 0).rho, 1.0);
    EXPECT_EQ(s.shock_radius(0), 0.0);
}

TEST(Sedov, BadInput) {
    EXPECT_THROW(Sedov(0, 1.4, 1, 1), InputError);
    EXPECT_THROW(Sedov(4, 1.4, 1, 1), InputError);
    EXPECT_THROW(Sedov(3, 1.0, 1, 1), InputError);
    EXPECT_THROW(Sedov(3, 7.5, 1, 1), InputError);
    EXPECT_THROW(Sedov(3, 1.4, 0, 1), InputError);
    EXPECT_THROW(Sedov(3, 1.4, 1, -1), InputError);
    EXPECT_THROW(Sedov(3, 1.4, 1, 1, -1e-3), InputError);
    EXPECT_NO_THROW(Sedov(1, 7.5, 1, 1)); // planar: standard case for every gamma
}
