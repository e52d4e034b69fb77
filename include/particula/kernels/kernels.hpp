#pragma once
// SPH smoothing kernels of compact support in D = 1, 2, 3 dimensions: cubic (M4) and quintic (M6)
// B-splines (Schoenberg 1946; Monaghan & Lattanzio 1985) and Wendland C2, C4, C6 (Wendland 1995;
// Dehnen & Aly, MNRAS 425 (2012) 1068).  Convention of Price, J. Comput. Phys. 231 (2012) 759 and
// Phantom: h is the smoothing length, q = r/h, W(r, h) = sigma_D f(q) / h^D, support radius
// `support * h` (M4 and Wendland: 2, M6: 3).  Each kernel is a stateless value type, so the hot
// loops take it as a template parameter and inline every call; AllKernels at the end lists them.
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string_view>
#include <type_traits>
#include <utility>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula::kernels {

namespace detail {

template <int D>
constexpr Real pow_d(Real h) {
    if constexpr (D == 1)
        return h;
    else if constexpr (D == 2)
        return h * h;
    else
        return h * h * h;
}
constexpr Real pow4(Real x) { return (x * x) * (x * x); }
constexpr Real pow5(Real x) { return pow4(x) * x; }
/// max(x, 0): the truncated powers below are written with it, so that f and df have no branch
/// and the pair loops vectorise.
constexpr Real pos(Real x) { return x > 0 ? x : Real(0); }

/// The shared members of every kernel, written once from the kernel's f, df and sigma.
template <int D, class K>
struct KernelBase {
    static Real w(Real r, Real h) { return K::sigma() * K::f(r / h) / pow_d<D>(h); }
    static Real dw_dr(Real r, Real h) { return K::sigma() * K::df(r / h) / (pow_d<D>(h) * h); }
    /// (dW/dr)/r, the factor that multiplies the separation vector in a gradient; 0 at r = 0,
    /// where the separation vector itself vanishes.
    static Real grad_factor(Real r, Real h) {
        if (r <= 0) return 0;
        return K::sigma() * K::df(r / h) / (pow_d<D>(h) * h * r);
    }
    static Real dw_dh(Real r, Real h) {
        const Real q = r / h;
        return -K::sigma() * (Real(D) * K::f(q) + q * K::df(q)) / (pow_d<D>(h) * h);
    }
};

/// f(K<D>{}) for the kernel at `index` in the list K, Rest...
template <int D, template <int> class K, template <int> class... Rest, class F>
decltype(auto) visit_kernel(std::size_t index, F &&f) {
    if constexpr (sizeof...(Rest) == 0) {
        if (index != 0) throw InputError("unknown kernel kind");
        return std::forward<F>(f)(K<D>{});
    } else {
        if (index == 0) return std::forward<F>(f)(K<D>{});
        return visit_kernel<D, Rest...>(index - 1, std::forward<F>(f));
    }
}

} // namespace detail

/// A list of kernel templates K<D>; the run-time choice of a kernel is its index in the list.
template <template <int> class... Ks>
struct KernelList {
    static constexpr std::size_t size = sizeof...(Ks);
    /// The kernels' names in list order (a name does not depend on D).
    static constexpr std::array<std::string_view, size> names{std::string_view(Ks<1>::name)...};
    /// Into<Ks<1>..., Ks<2>..., Ks<3>...>: every kernel in every dimension (typed tests).
    template <template <class...> class Into>
    using instances = Into<Ks<1>..., Ks<2>..., Ks<3>...>;

    /// The position of K in the list; a K not in the list does not compile where a constant
    /// is needed (kernel_kind).
    template <template <int> class K>
    static constexpr std::size_t index_of() {
        constexpr std::array<bool, size> same{std::is_same_v<K<1>, Ks<1>>...};
        for (std::size_t i = 0; i < size; ++i)
            if (same[i]) return i;
        throw InputError("kernel not in the list");
    }

    /// f(K<D>{}) for the kernel K at `index`; throws InputError for an index past the end.
    template <int D, class F>
    static decltype(auto) visit(std::size_t index, F &&f) {
        return detail::visit_kernel<D, Ks...>(index, std::forward<F>(f));
    }

    static constexpr bool names_unique() {
        for (std::size_t i = 0; i < size; ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (names[i] == names[j]) return false;
        return true;
    }
};

/// Cubic B-spline M4: f = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), (2 - q)^3 / 4 (q < 2).
template <int D>
struct CubicSpline : detail::KernelBase<D, CubicSpline<D>> {
    static constexpr const char *name = "cubic";
    static constexpr Real support = 2;
    static constexpr Real default_eta = 1.2;
    static constexpr Real sigma() {
        if constexpr (D == 1)
            return Real(2) / 3;
        else if constexpr (D == 2)
            return 10 / (7 * std::numbers::pi);
        else
            return 1 / std::numbers::pi;
    }
    // As truncated powers: f = (2-q)_+^3 / 4 - (1-q)_+^3, the same polynomials piece by piece.
    static constexpr Real f(Real q) {
        const Real t2 = detail::pos(2 - q), t1 = detail::pos(1 - q);
        return Real(0.25) * t2 * t2 * t2 - t1 * t1 * t1;
    }
    static constexpr Real df(Real q) {
        const Real t2 = detail::pos(2 - q), t1 = detail::pos(1 - q);
        return 3 * t1 * t1 - Real(0.75) * t2 * t2;
    }
};

/// Quintic B-spline M6: f = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, each term only where positive.
template <int D>
struct QuinticSpline : detail::KernelBase<D, QuinticSpline<D>> {
    static constexpr const char *name = "quintic";
    static constexpr Real support = 3;
    static constexpr Real default_eta = 1.0;
    static constexpr Real sigma() {
        if constexpr (D == 1)
            return Real(1) / 120;
        else if constexpr (D == 2)
            return 7 / (478 * std::numbers::pi);
        else
            return 1 / (120 * std::numbers::pi);
    }
    static constexpr Real f(Real q) {
        return detail::pow5(detail::pos(3 - q)) - 6 * detail::pow5(detail::pos(2 - q)) +
               15 * detail::pow5(detail::pos(1 - q));
    }
    static constexpr Real df(Real q) {
        return -5 * (detail::pow4(detail::pos(3 - q)) - 6 * detail::pow4(detail::pos(2 - q)) +
                     15 * detail::pow4(detail::pos(1 - q)));
    }
};

// Wendland functions of s = q/2 on [0, 1].  In 1D the functions of the same smoothness have a
// lower polynomial degree (Wendland 1995), so the 1D shape differs from the 2D/3D one.

/// Wendland C2: (1-s)^4 (1+4s) in 2D/3D, (1-s)^3 (1+3s) in 1D.
template <int D>
struct WendlandC2 : detail::KernelBase<D, WendlandC2<D>> {
    static constexpr const char *name = "wendland_c2";
    static constexpr Real support = 2;
    static constexpr Real default_eta = 1.3;
    static constexpr Real sigma() {
        if constexpr (D == 1)
            return Real(5) / 8;
        else if constexpr (D == 2)
            return 7 / (4 * std::numbers::pi);
        else
            return 21 / (16 * std::numbers::pi);
    }
    static constexpr Real f(Real q) {
        const Real s = Real(0.5) * q, t = detail::pos(1 - s);
        if constexpr (D == 1)
            return t * t * t * (1 + 3 * s);
        else
            return detail::pow4(t) * (1 + 4 * s);
    }
    static constexpr Real df(Real q) {
        const Real s = Real(0.5) * q, t = detail::pos(1 - s);
        if constexpr (D == 1)
            return -6 * s * t * t;
        else
            return -10 * s * t * t * t;
    }
};

/// Wendland C4: (1-s)^6 (1 + 6s + 35/3 s^2) in 2D/3D, (1-s)^5 (1 + 5s + 8s^2) in 1D.
template <int D>
struct WendlandC4 : detail::KernelBase<D, WendlandC4<D>> {
    static constexpr const char *name = "wendland_c4";
    static constexpr Real support = 2;
    static constexpr Real default_eta = 1.5;
    static constexpr Real sigma() {
        if constexpr (D == 1)
            return Real(3) / 4;
        else if constexpr (D == 2)
            return 9 / (4 * std::numbers::pi);
        else
            return 495 / (256 * std::numbers::pi);
    }
    static constexpr Real f(Real q) {
        const Real s = Real(0.5) * q, t = detail::pos(1 - s);
        if constexpr (D == 1)
            return detail::pow5(t) * (1 + s * (5 + 8 * s));
        else
            return detail::pow5(t) * t * (1 + s * (6 + Real(35) / 3 * s));
    }
    static constexpr Real df(Real q) {
        const Real s = Real(0.5) * q, t = detail::pos(1 - s);
        if constexpr (D == 1)
            return -7 * s * (1 + 4 * s) * detail::pow4(t);
        else
            return Real(-28) / 3 * s * (1 + 5 * s) * detail::pow5(t);
    }
};

/// Wendland C6: (1-s)^8 (1 + 8s + 25s^2 + 32s^3) in 2D/3D, (1-s)^7 (1 + 7s + 19s^2 + 21s^3) in 1D.
template <int D>
struct WendlandC6 : detail::KernelBase<D, WendlandC6<D>> {
    static constexpr const char *name = "wendland_c6";
    static constexpr Real support = 2;
    static constexpr Real default_eta = 1.6;
    static constexpr Real sigma() {
        if constexpr (D == 1)
            return Real(55) / 64;
        else if constexpr (D == 2)
            return 39 / (14 * std::numbers::pi);
        else
            return 1365 / (512 * std::numbers::pi);
    }
    static constexpr Real f(Real q) {
        const Real s = Real(0.5) * q, t = detail::pos(1 - s);
        const Real t4 = detail::pow4(t);
        if constexpr (D == 1)
            return t4 * t * t * t * (1 + s * (7 + s * (19 + 21 * s)));
        else
            return t4 * t4 * (1 + s * (8 + s * (25 + 32 * s)));
    }
    static constexpr Real df(Real q) {
        const Real s = Real(0.5) * q, t = detail::pos(1 - s);
        if constexpr (D == 1)
            return -3 * s * (3 + s * (18 + 35 * s)) * detail::pow5(t) * t;
        else
            return -11 * s * (1 + s * (7 + 16 * s)) * detail::pow4(t) * t * t * t;
    }
};

/// Every kernel, in the order of `kernel_names()`.  Adding a kernel is one type above and one
/// entry here: its name, the run-time choice, `with_kernel`, the typed tests and the check of
/// the table in docs/methods/kernels.md all follow from this list.
using AllKernels = KernelList<CubicSpline, QuinticSpline, WendlandC2, WendlandC4, WendlandC6>;
static_assert(AllKernels::names_unique(), "two kernels share a name");

/// A kernel chosen at run time: its position in AllKernels.
struct KernelKind {
    std::size_t index = 0;
    friend constexpr bool operator==(KernelKind, KernelKind) = default;
};

/// The KernelKind of the kernel template K, e.g. `kernel_kind<CubicSpline>`.
template <template <int> class K>
inline constexpr KernelKind kernel_kind{AllKernels::index_of<K>()};

/// The kernel named `name` (one of `kernel_names()`); throws InputError listing the allowed names.
KernelKind kernel_from_name(std::string_view name);
std::string_view kernel_name(KernelKind kind);
/// The allowed names, comma separated, for messages.
std::string_view kernel_names();

/// Calls f(K{}) with the kernel type K of `kind` in D dimensions and returns what it returns; the
/// one place where the run-time kernel choice becomes a template argument.
template <int D, class F>
decltype(auto) with_kernel(KernelKind kind, F &&f) {
    return AllKernels::visit<D>(kind.index, std::forward<F>(f));
}

} // namespace particula::kernels
