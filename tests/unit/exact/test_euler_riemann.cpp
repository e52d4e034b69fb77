// The exact Euler Riemann solver against Toro's published star states (Riemann Solvers and
// Numerical Methods for Fluid Dynamics, 3rd ed., Table 4.3), the Sod wave positions of the
// reference, and the jump conditions and invariants every solution must satisfy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/exact/euler_riemann.hpp"

using namespace particula;
using namespace particula::exact;

namespace {

// Published values carry 6 significant digits: they are met to half a unit of the last digit,
// or to `rel` relative where the published figure is itself less accurate than its digits.
void expect_published(Real got, Real published, Real last_digit, const char *what, Real rel = 0) {
    ASSERT_TRUE(std::isfinite(got)) << what;
    EXPECT_NEAR(got, published, std::max(0.5 * last_digit * (1 + 1e-9), rel * std::abs(published)))
        << what;
}

struct ToroTest {
    EulerState left, right;
    Real p_star, u_star, rho_l, rho_r;
    Real dp, du, drl, drr; // last published digit of each
    Real rel = 0;
};

// Conservation across a discontinuity moving at speed s between states a and b:
// s [U] = [F(U)] for mass, momentum and energy, to round-off relative to the fluxes.
void expect_rankine_hugoniot(const EulerPoint &a, const EulerPoint &b, Real s, Real g) {
    auto energy = [g](const EulerPoint &w) { return w.p / (g - 1) + w.rho * w.u * w.u / 2; };
    const Real mass = s * (b.rho - a.rho) - (b.rho * b.u - a.rho * a.u);
    const Real mom =
        s * (b.rho * b.u - a.rho * a.u) - (b.rho * b.u * b.u + b.p - a.rho * a.u * a.u - a.p);
    const Real en =
        s * (energy(b) - energy(a)) - ((energy(b) + b.p) * b.u - (energy(a) + a.p) * a.u);
    const Real scale = std::abs(s) * (a.rho + b.rho + std::abs(a.rho * a.u) +
                                      std::abs(b.rho * b.u) + energy(a) + energy(b)) +
                       a.p + b.p + std::abs(a.rho * a.u * a.u) + std::abs(b.rho * b.u * b.u) +
                       1e-300;
    EXPECT_LT(std::abs(mass), 1e-12 * scale);
    EXPECT_LT(std::abs(mom), 1e-12 * scale);
    EXPECT_LT(std::abs(en), 1e-12 * scale);
}

} // namespace

TEST(EulerRiemann, SodStarStateAndWaves) {
    const EulerRiemann rs({1, 0, 1}, {0.125, 0, 0.1}, 1.4, 0.5);
    expect_published(rs.p_star(), 0.30313, 1e-5, "p*");
    expect_published(rs.u_star(), 0.92745, 1e-5, "u*");
    expect_published(rs.rho_star_left(), 0.42632, 1e-5, "rho*_L");
    expect_published(rs.rho_star_right(), 0.26557, 1e-5, "rho*_R");
    expect_published(rs.right_head(), 1.75216, 1e-5, "S_R");
    expect_published(rs.left_head(), -1.18322, 1e-5, "fan head");
    expect_published(rs.left_tail(), -0.07027, 1e-5, "fan tail");
    EXPECT_EQ(rs.left_wave(), EulerWave::rarefaction);
    EXPECT_EQ(rs.right_wave(), EulerWave::shock);
    EXPECT_FALSE(rs.vacuum());
    // positions at t = 0.25 with x0 = 0.5 (reference, mls_swe.md §4.1)
    const Real t = 0.25;
    expect_published(0.5 + rs.left_head() * t, 0.20420, 1e-5, "head");
    expect_published(0.5 + rs.left_tail() * t, 0.48243, 1e-5, "tail");
    expect_published(0.5 + rs.contact_speed() * t, 0.73186, 1e-5, "contact");
    expect_published(0.5 + rs.right_head() * t, 0.93804, 1e-5, "shock");
    // sampled states on either side of each wave
    const auto w = rs.sample(0.6, t);
    EXPECT_DOUBLE_EQ(w.rho, rs.rho_star_left());
    EXPECT_DOUBLE_EQ(w.u, rs.u_star());
    EXPECT_DOUBLE_EQ(rs.sample(0.8, t).rho, rs.rho_star_right());
    EXPECT_DOUBLE_EQ(rs.sample(0.1, t).rho, 1.0);
    EXPECT_DOUBLE_EQ(rs.sample(0.95, t).rho, 0.125);
    EXPECT_DOUBLE_EQ(rs.sample(0.95, t).e, 0.1 / (0.4 * 0.125));
    // before t = 0: the initial data
    EXPECT_DOUBLE_EQ(rs.sample(0.4, 0).p, 1.0);
    EXPECT_DOUBLE_EQ(rs.sample(0.6, 0).p, 0.1);
    EXPECT_LE(rs.iterations(), 10);
}

TEST(EulerRiemann, ToroTests1To5) {
    const std::vector<ToroTest> tests = {
        {{1, 0, 1}, {0.125, 0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557, 1e-5, 1e-5, 1e-5, 1e-5},
        {{1, -2, 0.4}, {1, 2, 0.4}, 0.00189, 0.0, 0.02185, 0.02185, 1e-5, 1e-5, 1e-5, 1e-5},
        {{1, 0, 1000}, {1, 0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924, 1e-3, 1e-4, 1e-5, 1e-5},
        {{1, 0, 0.01}, {1, 0, 100}, 46.0950, -6.19633, 5.99242, 0.57511, 1e-4, 1e-5, 1e-5, 1e-5},
        {{5.99924, 19.5975, 460.894},
         {5.99242, -6.19633, 46.0950},
         1691.64,
         8.68975,
         14.2823,
         31.0426,
         1e-2,
         1e-5,
         1e-4,
         1e-4,
         // Toro's table comes from Newton stopped at a relative change of 1e-6 (his TOL); in this
         // stiff test that leaves p* and u* about 4e-6 and 3e-6 off the converged root (checked
         // with an independent Brent solve), so it is met to 1e-5 relative.
         1e-5},
    };
    int k = 1;
    for (const auto &c : tests) {
        SCOPED_TRACE("Toro test " + std::to_string(k++));
        const EulerRiemann rs(c.left, c.right, 1.4);
        expect_published(rs.p_star(), c.p_star, c.dp, "p*", c.rel);
        expect_published(rs.u_star(), c.u_star, c.du, "u*", c.rel);
        expect_published(rs.rho_star_left(), c.rho_l, c.drl, "rho*_L", c.rel);
        expect_published(rs.rho_star_right(), c.rho_r, c.drr, "rho*_R", c.rel);
        EXPECT_LT(std::abs(rs.pressure_function(rs.p_star())), 1e-12 * (1 + std::abs(rs.u_star())));
        EXPECT_LT(rs.iterations(), 30);
    }
}

// Every wave of every test: shocks satisfy the Rankine-Hugoniot conditions, rarefactions keep
// the entropy p/rho^gamma and the Riemann invariant u +- 2c/(gamma-1) constant through the fan,
// and the sampled solution is continuous at the edges of the fans.
TEST(EulerRiemann, JumpConditionsAndInvariants) {
    const Real g = 1.4;
    const std::vector<std::pair<EulerState, EulerState>> cases = {
        {{1, 0, 1}, {0.125, 0, 0.1}},
        {{1, -2, 0.4}, {1, 2, 0.4}},
        {{1, 0, 1000}, {1, 0, 0.01}},
        {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}},
        {{3.857143, -0.810631, 10.33333}, {1, -3.44, 1}},     // slow shock
        {{1, 0.5, 1}, {1.25, -0.5, 1}},                       // shock-contact-shock
        {{1, 0, 2.0 / 3 * 1e-1}, {1e-2, 0, 2.0 / 3 * 1e-10}}, // LeBlanc (gamma 5/3 below)
    };
    for (std::size_t k = 0; k < cases.size(); ++k) {
        SCOPED_TRACE("case " + std::to_string(k));
        const Real gk = k + 1 == cases.size() ? 5.0 / 3 : g;
        const EulerRiemann rs(cases[k].first, cases[k].second, gk);
        const Real eps = 1e-9 * (1 + std::abs(rs.left_head()) + std::abs(rs.right_head()));
        // contact: pressure and velocity continuous
        const auto cl = rs.sample_xi(rs.u_star() - eps), cr = rs.sample_xi(rs.u_star() + eps);
        EXPECT_DOUBLE_EQ(cl.p, cr.p);
        EXPECT_DOUBLE_EQ(cl.u, cr.u);
        if (rs.left_wave() == EulerWave::shock) {
            const Real s = rs.left_head();
            expect_rankine_hugoniot(rs.sample_xi(s - eps), rs.sample_xi(s + eps), s, gk);
        } else {
            const auto l = rs.left();
            const Real cL = std::sqrt(gk * l.p / l.rho);
            for (int i = 0; i <= 10; ++i) {
                const Real xi = rs.left_head() + (rs.left_tail() - rs.left_head()) * i / 10.0;
                const auto w = rs.sample_xi(xi);
                const Real c = std::sqrt(gk * w.p / w.rho);
                EXPECT_NEAR(w.u + 2 * c / (gk - 1), l.u + 2 * cL / (gk - 1),
                            1e-12 * (1 + cL + std::abs(l.u)));
                EXPECT_NEAR(w.p / std::pow(w.rho, gk), l.p / std::pow(l.rho, gk),
                            1e-12 * l.p / std::pow(l.rho, gk));
                // inside a fan the characteristic u - c passes through the point
                EXPECT_NEAR(w.u - c, xi, 1e-12 * (1 + std::abs(xi) + cL));
            }
            // continuous at head and tail
            EXPECT_NEAR(rs.sample_xi(rs.left_tail() - eps).rho, rs.rho_star_left(),
                        1e-6 * rs.rho_star_left());
        }
        if (rs.right_wave() == EulerWave::shock) {
            const Real s = rs.right_head();
            expect_rankine_hugoniot(rs.sample_xi(s - eps), rs.sample_xi(s + eps), s, gk);
        } else {
            const auto r = rs.right();
            const Real cR = std::sqrt(gk * r.p / r.rho);
            for (int i = 0; i <= 10; ++i) {
                const Real xi = rs.right_tail() + (rs.right_head() - rs.right_tail()) * i / 10.0;
                const auto w = rs.sample_xi(xi);
                const Real c = std::sqrt(gk * w.p / w.rho);
                EXPECT_NEAR(w.u - 2 * c / (gk - 1), r.u - 2 * cR / (gk - 1),
                            1e-12 * (1 + cR + std::abs(r.u)));
                EXPECT_NEAR(w.u + c, xi, 1e-12 * (1 + std::abs(xi) + cR));
            }
        }
    }
}

// Swapping the sides and the sign of the velocities mirrors the solution.
TEST(EulerRiemann, MirrorSymmetry) {
    const EulerRiemann a({1, 0.3, 1}, {0.125, -0.2, 0.1}, 1.4);
    const EulerRiemann b({0.125, 0.2, 0.1}, {1, -0.3, 1}, 1.4);
    EXPECT_NEAR(a.p_star(), b.p_star(), 1e-14);
    EXPECT_NEAR(a.u_star(), -b.u_star(), 1e-14);
    for (Real xi = -2; xi <= 2; xi += 0.01) {
        if (std::abs(xi - a.u_star()) < 1e-9) continue;
        const auto wa = a.sample_xi(xi), wb = b.sample_xi(-xi);
        EXPECT_NEAR(wa.rho, wb.rho, 1e-12);
        EXPECT_NEAR(wa.u, -wb.u, 1e-12);
        EXPECT_NEAR(wa.p, wb.p, 1e-12);
    }
}

// Toro §4.6: two rarefactions that open a vacuum, and a gas expanding into vacuum.
TEST(EulerRiemann, VacuumGeneratedAndGiven) {
    const Real g = 1.4, c = std::sqrt(1.4 * 0.4);
    {
        const EulerRiemann rs({1, -4, 0.4}, {1, 4, 0.4}, g); // 2(cL + cR)/(g-1) = 7.48 < 8
        EXPECT_TRUE(rs.vacuum());
        EXPECT_NEAR(rs.left_tail(), -4 + 5 * c, 1e-14);
        EXPECT_NEAR(rs.right_tail(), 4 - 5 * c, 1e-14);
        const auto mid = rs.sample_xi(0);
        EXPECT_EQ(mid.rho, 0.0);
        EXPECT_EQ(mid.p, 0.0);
        EXPECT_DOUBLE_EQ(rs.sample_xi(-10).rho, 1.0);
        // density falls continuously to zero at the vacuum front
        EXPECT_LT(rs.sample_xi(rs.left_tail() - 1e-6).rho, 1e-10);
        EXPECT_GT(rs.sample_xi(rs.left_tail() - 1e-2).rho, 0.0);
    }
    {
        const EulerRiemann rs({1, 0, 1}, {0, 0, 0}, g);
        const Real cl = std::sqrt(1.4);
        EXPECT_TRUE(rs.vacuum());
        EXPECT_NEAR(rs.left_head(), -cl, 1e-14);
        EXPECT_NEAR(rs.left_tail(), 5 * cl, 1e-14);
        EXPECT_EQ(rs.sample_xi(6 * cl).rho, 0.0);
        const auto w = rs.sample_xi(cl);
        const Real cw = std::sqrt(g * w.p / w.rho);
        EXPECT_NEAR(w.u + 5 * cw, 5 * cl, 1e-12); // Riemann invariant through the fan
    }
    {
        const EulerRiemann rs({0, 0, 0}, {1, 0, 1}, g);
        EXPECT_TRUE(rs.vacuum());
        EXPECT_NEAR(rs.right_tail(), -5 * std::sqrt(1.4), 1e-14);
        EXPECT_EQ(rs.sample_xi(-8).rho, 0.0);
        EXPECT_DOUBLE_EQ(rs.sample_xi(2).rho, 1.0);
    }
}

// Noh's problem as a Riemann problem: cold gas colliding at u = +-1 forms two strong shocks with
// the strong-shock density ratio (gamma+1)/(gamma-1) and speed (gamma-1)/2 (Noh 1987).
TEST(EulerRiemann, ColdGasCollisionIsNoh) {
    const Real g = 5.0 / 3;
    const EulerRiemann rs({1, 1, 0}, {1, -1, 0}, g);
    EXPECT_EQ(rs.left_wave(), EulerWave::shock);
    EXPECT_EQ(rs.right_wave(), EulerWave::shock);
    EXPECT_NEAR(rs.u_star(), 0, 1e-14);
    EXPECT_NEAR(rs.rho_star_left(), (g + 1) / (g - 1), 1e-12);
    EXPECT_NEAR(rs.right_head(), (g - 1) / 2, 1e-12);
    EXPECT_NEAR(rs.p_star(), (g + 1) / 2, 1e-12); // rho1 u (u + S) with u = 1
}

TEST(EulerRiemann, BadInput) {
    EXPECT_THROW(EulerRiemann({1, 0, 1}, {1, 0, 1}, 1.0), InputError);
    EXPECT_THROW(EulerRiemann({-1, 0, 1}, {1, 0, 1}, 1.4), InputError);
    EXPECT_THROW(EulerRiemann({1, 0, -1}, {1, 0, 1}, 1.4), InputError);
    EXPECT_THROW(EulerRiemann({0, 0, 1}, {1, 0, 1}, 1.4), InputError);
    EXPECT_THROW(EulerRiemann({0, 0, 0}, {0, 0, 0}, 1.4), InputError);
    EXPECT_THROW(EulerRiemann({1, std::nan(""), 1}, {1, 0, 1}, 1.4), InputError);
}

// Random states over twelve decades of density and pressure: Newton must converge (or a vacuum
// be reported) with f(p*) = 0 to round-off, and the sampled solution must be finite everywhere.
TEST(EulerRiemann, RandomStatesConverge) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<Real> lg(-6, 6), uu(-20, 20), gg(1.05, 3.0);
    int vacua = 0;
    for (int k = 0; k < 2000; ++k) {
        const EulerState l{std::pow(10.0, lg(rng)), uu(rng), std::pow(10.0, lg(rng))};
        const EulerState r{std::pow(10.0, lg(rng)), uu(rng), std::pow(10.0, lg(rng))};
        const Real g = gg(rng);
        const EulerRiemann rs(l, r, g);
        if (rs.vacuum()) {
            ++vacua;
            EXPECT_LE(rs.left_tail(), rs.right_tail());
            continue;
        }
        ASSERT_TRUE(std::isfinite(rs.p_star()) && rs.p_star() > 0) << k;
        const Real cl = std::sqrt(g * l.p / l.rho), cr = std::sqrt(g * r.p / r.rho);
        // f is a sum of terms of size |u| and c: its zero is resolved to round-off of those
        EXPECT_LT(std::abs(rs.pressure_function(rs.p_star())),
                  1e-10 * (cl + cr + std::abs(l.u) + std::abs(r.u)))
            << k;
        EXPECT_LE(rs.left_head(), rs.left_tail());
        EXPECT_LE(rs.left_tail(), rs.u_star() + 1e-12 * (1 + std::abs(rs.u_star())));
        EXPECT_LE(rs.u_star(), rs.right_tail() + 1e-12 * (1 + std::abs(rs.u_star())));
        EXPECT_LE(rs.right_tail(), rs.right_head());
        for (Real xi : {rs.left_head() - 1, 0.5 * (rs.left_head() + rs.left_tail()), rs.u_star(),
                        0.5 * (rs.right_head() + rs.right_tail()), rs.right_head() + 1}) {
            const auto w = rs.sample_xi(xi);
            ASSERT_TRUE(std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p) &&
                        std::isfinite(w.e))
                << k;
            EXPECT_GT(w.rho, 0.0);
            EXPECT_GT(w.p, 0.0);
        }
    }
    EXPECT_GT(vacua, 0); // the sample covers the vacuum branch too
}
