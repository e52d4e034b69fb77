// Kernel normalisation, derivatives and shape against quadrature and finite differences.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "particula/kernels/kernels.hpp"

using namespace particula;
using namespace particula::kernels;

namespace {

// Gauss-Legendre nodes and weights on [-1, 1], 10 points: exact for polynomials of degree <= 19.
constexpr std::array<double, 5> kGlX{0.14887433898163122, 0.43339539412924721, 0.67940956829902444,
                                     0.86506336668898454, 0.97390652851717174};
constexpr std::array<double, 5> kGlW{0.29552422471475298, 0.26926671930999652, 0.21908636251598201,
                                     0.14945134915058036, 0.066671344308688069};

// Integral of g over [a, b] by 10-point Gauss-Legendre.
template <class G>
Real gauss(G &&g, Real a, Real b) {
    const Real m = (a + b) / 2, hw = (b - a) / 2;
    Real s = 0;
    for (std::size_t i = 0; i < kGlX.size(); ++i)
        s += kGlW[i] * (g(m - hw * kGlX[i]) + g(m + hw * kGlX[i]));
    return s * hw;
}

// Surface measure of the sphere of radius r in D dimensions (the 1D "sphere" is two points).
template <int D>
Real shell(Real r) {
    if constexpr (D == 1)
        return 2;
    else if constexpr (D == 2)
        return 2 * std::numbers::pi * r;
    else
        return 4 * std::numbers::pi * r * r;
}

template <class K>
struct Traits;
template <template <int> class T, int D>
struct Traits<T<D>> {
    static constexpr int dim = D;
};

} // namespace

template <class K>
class KernelTest : public ::testing::Test {};

// Every kernel of the list in every dimension.
using EveryKernel = AllKernels::instances<::testing::Types>;
TYPED_TEST_SUITE(KernelTest, EveryKernel);

// The pieces are polynomials in q of degree <= 11, so Gauss-Legendre on each unit interval of q
// is exact up to round-off: the integral must be 1 to 1e-10 for any h.
TYPED_TEST(KernelTest, NormalisedByRadialQuadrature) {
    using K = TypeParam;
    constexpr int D = Traits<K>::dim;
    for (Real h : {1.0, 0.37, 2.5}) {
        Real total = 0;
        const int pieces = static_cast<int>(K::support);
        for (int k = 0; k < pieces; ++k)
            total += gauss([&](Real r) { return K::w(r, h) * shell<D>(r); }, k * h, (k + 1) * h);
        ASSERT_TRUE(std::isfinite(total));
        EXPECT_NEAR(total, 1.0, 1e-10) << K::name << " D=" << D << " h=" << h;
    }
}

// Central differences with step d have error d^2/6 max|f'''|; with d = 1e-5 h that is ~1e-10
// relative to the kernel scale, far inside the 1e-7 bound.
TYPED_TEST(KernelTest, DerivativesMatchFiniteDifferences) {
    using K = TypeParam;
    constexpr int D = Traits<K>::dim;
    const Real h = 0.8;
    const Real scale = K::w(0, h) / h; // size of dW/dr and dW/dh
    const Real d = 1e-5 * h;
    for (int i = 1; i < 200; ++i) {
        const Real r = K::support * h * i / 200.0 + 1e-3 * h; // off the breakpoints
        const Real fd_r = (K::w(r + d, h) - K::w(r - d, h)) / (2 * d);
        const Real fd_h = (K::w(r, h + d) - K::w(r, h - d)) / (2 * d);
        ASSERT_TRUE(std::isfinite(K::dw_dr(r, h)) && std::isfinite(K::dw_dh(r, h)));
        EXPECT_NEAR(K::dw_dr(r, h), fd_r, 1e-7 * scale) << K::name << " D=" << D << " r=" << r;
        EXPECT_NEAR(K::dw_dh(r, h), fd_h, 1e-7 * scale) << K::name << " D=" << D << " r=" << r;
        EXPECT_NEAR(K::grad_factor(r, h) * r, K::dw_dr(r, h), 1e-14 * scale);
        // f' against f in the dimensionless variable as well.
        const Real dq = 1e-5, q = r / h;
        EXPECT_NEAR(K::df(q), (K::f(q + dq) - K::f(q - dq)) / (2 * dq), 1e-7 * K::f(0));
    }
    EXPECT_EQ(K::grad_factor(0, h), 0.0);
}

// The gradient vector grad W = grad_factor(r) dx against finite differences of W(|x|) in D
// dimensions, including points in every direction.
TYPED_TEST(KernelTest, GradientVectorMatchesFiniteDifferences) {
    using K = TypeParam;
    constexpr int D = Traits<K>::dim;
    const Real h = 1.3, d = 1e-6;
    const Real scale = K::w(0, h) / h;
    for (int i = 0; i < 50; ++i) {
        Real x[3];
        for (int a = 0; a < 3; ++a) x[a] = std::sin(1.7 * i + 2.3 * a) * K::support * h / 1.8;
        auto wx = [&](const Real *y) {
            Real r2 = 0;
            for (int a = 0; a < D; ++a) r2 += y[a] * y[a];
            return K::w(std::sqrt(r2), h);
        };
        Real r2 = 0;
        for (int a = 0; a < D; ++a) r2 += x[a] * x[a];
        const Real g = K::grad_factor(std::sqrt(r2), h);
        for (int a = 0; a < D; ++a) {
            Real xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
            xp[a] += d;
            xm[a] -= d;
            EXPECT_NEAR(g * x[a], (wx(xp) - wx(xm)) / (2 * d), 1e-6 * scale)
                << K::name << " D=" << D << " axis " << a;
        }
    }
}

TYPED_TEST(KernelTest, CompactSupportAndShape) {
    using K = TypeParam;
    EXPECT_EQ(K::f(K::support), 0.0);
    EXPECT_EQ(K::df(K::support), 0.0);
    EXPECT_EQ(K::f(K::support + 0.5), 0.0);
    EXPECT_EQ(K::w(K::support * 0.5, 0.5), 0.0);
    EXPECT_EQ(K::dw_dh(K::support * 0.5, 0.5), 0.0);
    EXPECT_EQ(K::dw_dr(K::support * 0.5, 0.5), 0.0);
    EXPECT_EQ(K::df(0), 0.0); // smooth at the origin: no cusp in the gradient
    EXPECT_GT(K::sigma(), 0.0);
    // Positive and decreasing inside the support.
    Real prev = K::f(0);
    for (int i = 1; i < 1000; ++i) {
        const Real q = K::support * i / 1000.0;
        EXPECT_GT(K::f(q), 0.0) << K::name << " q=" << q;
        EXPECT_LE(K::f(q), prev) << K::name << " q=" << q;
        EXPECT_LE(K::df(q), 0.0) << K::name << " q=" << q;
        prev = K::f(q);
    }
}

// Every kernel here is at least C2: f, f' and f'' have no jump at the breakpoints q = 1, 2 of
// the splines or at the edge of the support.  Across a breakpoint a jump of size J would show
// as J in the difference; a smooth function changes by O(eps) there.
TYPED_TEST(KernelTest, SmoothAcrossBreakpoints) {
    using K = TypeParam;
    const Real eps = 1e-8;
    const Real scale = K::f(0);
    for (Real b = 1; b <= K::support; b += 1) {
        EXPECT_NEAR(K::f(b - eps), K::f(b + eps), 1e-6 * scale) << K::name << " q=" << b;
        EXPECT_NEAR(K::df(b - eps), K::df(b + eps), 1e-6 * scale) << K::name << " q=" << b;
        // second derivative from one-sided differences of f' on each side
        const Real d = 1e-5;
        const Real left = (K::df(b - eps) - K::df(b - eps - d)) / d;
        const Real right = (K::df(b + eps + d) - K::df(b + eps)) / d;
        EXPECT_NEAR(left, right, 1e-3 * scale) << K::name << " q=" << b;
    }
}

TEST(KernelNames, RoundTripAndDispatch) {
    ASSERT_GE(AllKernels::size, 5u);
    for (std::size_t i = 0; i < AllKernels::size; ++i) {
        const KernelKind kind{i};
        EXPECT_EQ(kernel_from_name(kernel_name(kind)), kind);
        EXPECT_EQ(kernel_name(kind), AllKernels::names[i]);
        const std::string_view n1 =
            with_kernel<1>(kind, [](auto k) { return std::string_view(decltype(k)::name); });
        const std::string_view n3 =
            with_kernel<3>(kind, [](auto k) { return std::string_view(decltype(k)::name); });
        EXPECT_EQ(n1, kernel_name(kind));
        EXPECT_EQ(n3, kernel_name(kind));
    }
    EXPECT_EQ(kernel_kind<CubicSpline>, kernel_from_name("cubic"));
    EXPECT_EQ(kernel_kind<WendlandC6>, kernel_from_name("wendland_c6"));
    const Real s = with_kernel<2>(kernel_kind<QuinticSpline>, [](auto k) { return k.support; });
    EXPECT_EQ(s, 3.0);
    // with_kernel returns what f returns, void included.
    int calls = 0;
    with_kernel<3>(kernel_kind<WendlandC2>, [&](auto) { ++calls; });
    EXPECT_EQ(calls, 1);
    EXPECT_THROW(with_kernel<1>(KernelKind{AllKernels::size}, [](auto) {}), InputError);
    EXPECT_THROW(kernel_name(KernelKind{AllKernels::size}), InputError);
}

TEST(KernelNames, UnknownNameListsAllowed) {
    // kernel_names() is the list's names joined by ", ".
    std::vector<std::string> split;
    std::string rest(kernel_names());
    for (std::size_t at; (at = rest.find(", ")) != std::string::npos; rest.erase(0, at + 2))
        split.push_back(rest.substr(0, at));
    split.push_back(rest);
    ASSERT_EQ(split.size(), AllKernels::size) << kernel_names();
    for (std::size_t i = 0; i < split.size(); ++i) EXPECT_EQ(split[i], AllKernels::names[i]);
    try {
        kernel_from_name("gaussian");
        FAIL() << "expected InputError";
    } catch (const InputError &e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("gaussian"), std::string::npos);
        for (std::string_view n : AllKernels::names)
            EXPECT_NE(msg.find(n), std::string::npos) << msg;
    }
}
