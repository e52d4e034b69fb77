// MLS fits: polynomial reproduction to round-off, moment identities, degenerate
// neighbourhoods, scale invariance, and observed convergence orders on jittered points
// against the theory O(h^(m+1-k)) for the k-th derivative of an order-m fit
// (Mirzaei, Schaback & Dehghan 2012).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "particula/mls/fit.hpp"
#include "particula/mls/neighbours.hpp"

using namespace particula;
using namespace particula::mls;

namespace {

const std::vector<Weight> all_weights{Weight::wendland(), Weight::inverse_power(2, 0.1),
                                      Weight::exponential(2), Weight::gaussian(6.25)};

/// p(x) = sum_a c_a ((x - z)/L)^a over |a| <= order, with value and derivatives.
template <int D>
struct Poly {
    std::vector<std::array<int, D>> e;
    std::vector<Real> c;
    Vec<D> z;
    Real L = 1;

    static Poly random(int order, std::mt19937_64 &rng, Vec<D> z, Real L) {
        Poly p;
        p.z = z;
        p.L = L;
        std::uniform_real_distribution<Real> u(-1, 1);
        std::array<int, D> a{};
        auto rec = [&](auto &&self, int axis, int left) -> void {
            if (axis == D) {
                p.e.push_back(a);
                p.c.push_back(u(rng));
                return;
            }
            for (int k = 0; k <= left; ++k) {
                a[std::size_t(axis)] = k;
                self(self, axis + 1, left - k);
            }
        };
        rec(rec, 0, order);
        return p;
    }
    /// d^da p at x, da = derivative multi-index.
    Real eval(const Vec<D> &x, std::array<int, D> da = {}) const {
        Real s = 0;
        for (std::size_t m = 0; m < e.size(); ++m) {
            Real t = c[m];
            for (int d = 0; d < D; ++d) {
                const int k = e[m][std::size_t(d)], j = da[std::size_t(d)];
                if (j > k) {
                    t = 0;
                    break;
                }
                const Real y = (x[d] - z[d]) / L;
                Real f = 1;
                for (int i = 0; i < j; ++i) f *= Real(k - i);
                t *= f * std::pow(y, k - j) / std::pow(L, j);
            }
            s += t;
        }
        return s;
    }
};

template <int D>
void check_reproduction(int order, const Weight &w, unsigned seed, Real L) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    const int np = basis_size(D, order);
    const std::size_t n = std::size_t(2 * np + 4);
    Vec<D> x0;
    for (int d = 0; d < D; ++d) x0[d] = 10 * L * u(rng);
    std::vector<Vec<D>> off{Vec<D>::zero()};
    while (off.size() < n) {
        Vec<D> o;
        for (int d = 0; d < D; ++d) o[d] = L * u(rng);
        if (norm(o) <= L) off.push_back(o);
    }
    Vec<D> z = x0;
    z[0] += 0.3 * L;
    const Poly<D> p = Poly<D>::random(order, rng, z, L);
    std::vector<Real> vals(n);
    for (std::size_t i = 0; i < n; ++i) vals[i] = p.eval(x0 + off[i]);

    Fitter<D> fitter({order, w, 1e8});
    const Stencil<D> s = fitter.fit(off, support_radius<D>(off, 1.1));
    const std::string what = std::to_string(D) + "D order " + std::to_string(order) + " " +
                             to_string(w.kind) + " L=" + std::to_string(L);
    auto check = [&](std::span<const Real> wts, std::array<int, D> da, int k) {
        const Real approx = Stencil<D>::apply(wts, vals);
        const Real exact = p.eval(x0, da);
        ASSERT_TRUE(std::isfinite(approx)) << what;
        // Derivatives of order k scale like L^-k: compare in those units.
        const Real scale = std::pow(L, k);
        EXPECT_LE(std::abs(approx - exact) * scale, 1e-12 * std::max(1.0, std::abs(exact) * scale))
            << what << " derivative order " << k;
    };
    check(s.value(), {}, 0);
    for (int a = 0; a < D; ++a) {
        std::array<int, D> da{};
        da[std::size_t(a)] = 1;
        check(s.gradient(a), da, 1);
    }
    if (order >= 2)
        for (int a = 0; a < D; ++a)
            for (int b = a; b < D; ++b) {
                std::array<int, D> da{};
                da[std::size_t(a)] += 1;
                da[std::size_t(b)] += 1;
                check(s.second(a, b), da, 2);
            }
}

} // namespace

TEST(MlsFit, BasisSizes) {
    EXPECT_EQ(basis_size(1, 2), 3);
    EXPECT_EQ(basis_size(2, 2), 6);
    EXPECT_EQ(basis_size(3, 2), 10);
    EXPECT_EQ(basis_size(3, 3), 20);
    EXPECT_EQ(second_index(3, 0, 0), 0);
    EXPECT_EQ(second_index(3, 1, 0), 1);
    EXPECT_EQ(second_index(3, 1, 1), 3);
    EXPECT_EQ(second_index(3, 2, 2), 5);
}

TEST(MlsFit, ReproducesPolynomialsOnRandomPoints) {
    unsigned seed = 1;
    for (const Weight &w : all_weights)
        for (int order = 1; order <= 3; ++order)
            for (Real L : {1.0, 1e-3}) {
                check_reproduction<1>(order, w, seed++, L);
                check_reproduction<2>(order, w, seed++, L);
                check_reproduction<3>(order, w, seed++, L);
            }
}

TEST(MlsFit, MomentIdentities1D) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<Real> jit(-0.3, 0.3);
    std::vector<Vec<1>> off;
    for (int i = -3; i <= 3; ++i) off.push_back(Vec<1>{{(i == 0 ? 0 : i + jit(rng)) * 0.01}});
    Fitter<1> fitter({2, Weight::wendland(), 1e8});
    const auto s = fitter.fit(off, support_radius<1>(off, 1.5));
    Real m[2][3] = {};
    for (std::size_t i = 0; i < off.size(); ++i)
        for (int p = 0; p < 3; ++p) {
            m[0][p] += s.gradient(0)[i] * std::pow(off[i][0], p);
            m[1][p] += s.second(0, 0)[i] * std::pow(off[i][0], p);
        }
    EXPECT_NEAR(m[0][0] * 0.01, 0, 1e-14);
    EXPECT_NEAR(m[0][1], 1, 1e-13);
    EXPECT_NEAR(m[0][2] / 0.01, 0, 1e-13);
    EXPECT_NEAR(m[1][0] * 1e-4, 0, 1e-14);
    EXPECT_NEAR(m[1][1] * 0.01, 0, 1e-13);
    EXPECT_NEAR(m[1][2], 2, 1e-12);
}

TEST(MlsFit, DegenerateNeighbourhoodsAreErrors) {
    Fitter<1> f1({2, Weight::wendland(), 1e8});
    std::vector<Vec<1>> two{Vec<1>{{0}}, Vec<1>{{0.5}}};
    EXPECT_THROW(f1.fit(two, 1), DegenerateNeighbourhood);
    std::vector<Vec<1>> same(6, Vec<1>{{0.25}});
    same[0][0] = 0;
    EXPECT_THROW(f1.fit(same, 1), DegenerateNeighbourhood);

    Fitter<2> f2({2, Weight::wendland(), 1e8});
    std::vector<Vec<2>> line;
    for (int i = -5; i <= 5; ++i) line.push_back(Vec<2>{{0.08 * i, 0.04 * i}});
    EXPECT_THROW(f2.fit(line, 1), DegenerateNeighbourhood);

    Fitter<3> f3({1, Weight::gaussian(), 1e8});
    std::vector<Vec<3>> plane;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j) plane.push_back(Vec<3>{{0.2 * i, 0.2 * j, 0}});
    EXPECT_THROW(f3.fit(plane, 1), DegenerateNeighbourhood);

    // Nearly collinear: rank is full in exact arithmetic, but the condition check catches it.
    std::vector<Vec<2>> almost = line;
    almost[3][1] += 1e-12;
    EXPECT_THROW(f2.fit(almost, 1), DegenerateNeighbourhood);
    EXPECT_THROW(Fitter<2>({4, Weight::wendland(), 1e8}), InputError);
}

TEST(MlsFit, ConditioningIndependentOfSpacing) {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<Real> jit(-0.3, 0.3);
    std::vector<Real> j(7);
    for (auto &v : j) v = jit(rng);
    Real cond1 = 0;
    for (Real dx : {1.0, 1e-2, 1e-4, 1e-6}) {
        std::vector<Vec<1>> off;
        for (int i = -3; i <= 3; ++i)
            off.push_back(Vec<1>{{(i == 0 ? 0 : i + j[std::size_t(i + 3)]) * dx}});
        Fitter<1> f({2, Weight::wendland(), 1e8});
        const auto s = f.fit(off, support_radius<1>(off, 1.2));
        if (dx == 1.0) cond1 = s.condition();
        EXPECT_NEAR(s.condition(), cond1, 1e-8 * cond1) << "dx = " << dx;
        EXPECT_LT(s.condition(), 1e3);
    }
}

namespace {

/// RMS errors of u' and u'' for u = sin(x) on jittered points of [0, 2 pi] (interior centres,
/// k nearest neighbours); returns the least-squares slope of log error against log dx.
std::array<Real, 2> observed_orders_1d(int order, const Weight &w, std::size_t k) {
    std::vector<Real> ldx, le1, le2;
    for (int level = 0; level < 5; ++level) {
        const std::size_t n = std::size_t(40) << level;
        const Real dx = 2 * std::numbers::pi / Real(n);
        std::mt19937_64 rng(100 + unsigned(level));
        std::uniform_real_distribution<Real> jit(-0.3, 0.3);
        std::vector<Real> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = (Real(i) + 0.5 + jit(rng)) * dx;
        Fitter<1> f({order, w, 1e8});
        Real s1 = 0, s2 = 0;
        std::size_t cnt = 0;
        std::vector<Vec<1>> off;
        std::vector<Real> u;
        for (std::size_t c = k; c + k < n; ++c) {
            const Window win = nearest_window(x, c, k);
            off.clear();
            u.clear();
            for (std::size_t i = win.first; i < win.last; ++i) {
                off.push_back(Vec<1>{{x[i] - x[c]}});
                u.push_back(std::sin(x[i]));
            }
            const auto s = f.fit(off, support_radius<1>(off, 1.5));
            const Real e1 = Stencil<1>::apply(s.gradient(0), u) - std::cos(x[c]);
            s1 += e1 * e1;
            if (order >= 2) {
                const Real e2 = Stencil<1>::apply(s.second(0, 0), u) + std::sin(x[c]);
                s2 += e2 * e2;
            }
            ++cnt;
        }
        ldx.push_back(std::log(dx));
        le1.push_back(std::log(std::sqrt(s1 / Real(cnt))));
        le2.push_back(order >= 2 ? std::log(std::sqrt(s2 / Real(cnt))) : 0);
    }
    auto slope = [&](const std::vector<Real> &y) {
        const Real n = Real(ldx.size());
        Real sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (std::size_t i = 0; i < ldx.size(); ++i) {
            sx += ldx[i];
            sy += y[i];
            sxx += ldx[i] * ldx[i];
            sxy += ldx[i] * y[i];
        }
        return (n * sxy - sx * sy) / (n * sxx - sx * sx);
    };
    return {slope(le1), slope(le2)};
}

} // namespace

TEST(MlsFit, ObservedOrdersOnJitteredPoints1D) {
    for (const Weight &w : all_weights) {
        const auto q = observed_orders_1d(2, w, 7);
        ASSERT_TRUE(std::isfinite(q[0]) && std::isfinite(q[1]));
        // Quadratic fit: first derivative O(h^2), second O(h) on irregular points.
        EXPECT_NEAR(q[0], 2.0, 0.3) << to_string(w.kind);
        EXPECT_NEAR(q[1], 1.0, 0.3) << to_string(w.kind);
        RecordProperty("order_d1_" + to_string(w.kind), std::to_string(q[0]));
        RecordProperty("order_d2_" + to_string(w.kind), std::to_string(q[1]));
        std::printf("quadratic %-14s: u' order %.3f, u'' order %.3f\n", to_string(w.kind).c_str(),
                    q[0], q[1]);
    }
    const auto lin = observed_orders_1d(1, Weight::wendland(), 5);
    EXPECT_NEAR(lin[0], 1.0, 0.3);
    const auto cub = observed_orders_1d(3, Weight::wendland(), 9);
    EXPECT_NEAR(cub[0], 3.0, 0.3);
    EXPECT_NEAR(cub[1], 2.0, 0.3);
    std::printf("linear u' order %.3f; cubic u' order %.3f, u'' order %.3f\n", lin[0], cub[0],
                cub[1]);
}

TEST(MlsFit, ObservedOrdersOnJitteredPoints2D) {
    // u = sin(x) cos(y) on a jittered grid of [0,1]^2, 16 nearest neighbours.
    std::vector<Real> ldx, le1, le2;
    for (int level = 0; level < 4; ++level) {
        const int n = 12 << level;
        const Real dx = 1.0 / n;
        std::mt19937_64 rng(7 + unsigned(level));
        std::uniform_real_distribution<Real> jit(-0.3, 0.3);
        std::vector<Vec<2>> p;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                p.push_back(Vec<2>{{(i + 0.5 + jit(rng)) * dx, (j + 0.5 + jit(rng)) * dx}});
        Fitter<2> f({2, Weight::wendland(), 1e8});
        Real s1 = 0, s2 = 0;
        std::size_t cnt = 0;
        for (std::size_t c = 0; c < p.size(); c += 3) {
            if (p[c][0] < 0.2 || p[c][0] > 0.8 || p[c][1] < 0.2 || p[c][1] > 0.8) continue;
            const auto nn = k_nearest<2>(p, p[c], 16);
            std::vector<Vec<2>> off;
            std::vector<Real> u;
            for (auto i : nn) {
                off.push_back(p[i] - p[c]);
                u.push_back(std::sin(p[i][0]) * std::cos(p[i][1]));
            }
            const auto s = f.fit(off, support_radius<2>(off, 1.5));
            const Real x = p[c][0], y = p[c][1];
            const Real ex = Stencil<2>::apply(s.gradient(0), u) - std::cos(x) * std::cos(y);
            const Real ey = Stencil<2>::apply(s.gradient(1), u) + std::sin(x) * std::sin(y);
            const Real exy = Stencil<2>::apply(s.second(0, 1), u) + std::cos(x) * std::sin(y);
            s1 += ex * ex + ey * ey;
            s2 += exy * exy;
            ++cnt;
        }
        ldx.push_back(std::log(dx));
        le1.push_back(0.5 * std::log(s1 / Real(cnt)));
        le2.push_back(0.5 * std::log(s2 / Real(cnt)));
    }
    const std::size_t m = ldx.size() - 1;
    const Real q1 = (le1[m] - le1[0]) / (ldx[m] - ldx[0]);
    const Real q2 = (le2[m] - le2[0]) / (ldx[m] - ldx[0]);
    ASSERT_TRUE(std::isfinite(q1) && std::isfinite(q2));
    EXPECT_NEAR(q1, 2.0, 0.3);
    EXPECT_NEAR(q2, 1.0, 0.3);
    std::printf("2D quadratic: gradient order %.3f, u_xy order %.3f\n", q1, q2);
}
