#pragma once
// SPH smoothing kernels of compact support in D = 1, 2, 3 dimensions: cubic (M4) and quintic (M6)
// B-splines (Schoenberg 1946; Monaghan & Lattanzio 1985) and Wendland C2, C4, C6 (Wendland 1995;
// Dehnen & Aly, MNRAS 425 (2012) 1068).  Convention of Price, J. Comput. Phys. 231 (2012) 759 and
// Phantom: h is the smoothing length, q = r/h, W(r, h) = sigma_D f(q) / h^D, support radius
// `support * h` (M4 and Wendland: 2, M6: 3).  Each kernel is a stateless value type, so the hot
// loops take it as a template parameter and inline every call.
#include <cmath>
#include <numbers>
#include <string_view>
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

} // namespace detail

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

enum class KernelKind { cubic, quintic, wendland_c2, wendland_c4, wendland_c6 };

/// The kernel named `name` ("cubic", "quintic", "wendland_c2", "wendland_c4", "wendland_c6");
/// throws InputError listing the allowed names.
KernelKind kernel_from_name(std::string_view name);
std::string_view kernel_name(KernelKind kind);
/// The allowed names, comma separated, for messages.
std::string_view kernel_names();

/// Calls f(K{}) with the kernel type K of `kind` in D dimensions and returns what it returns; the
/// one place where the run-time kernel choice becomes a template argument.
template <int D, class F>
decltype(auto) with_kernel(KernelKind kind, F &&f) {
    switch (kind) {
    case KernelKind::cubic:
        return std::forward<F>(f)(CubicSpline<D>{});
    case KernelKind::quintic:
        return std::forward<F>(f)(QuinticSpline<D>{});
    case KernelKind::wendland_c2:
        return std::forward<F>(f)(WendlandC2<D>{});
    case KernelKind::wendland_c4:
        return std::forward<F>(f)(WendlandC4<D>{});
    case KernelKind::wendland_c6:
        return std::forward<F>(f)(WendlandC6<D>{});
    }
    throw InputError("unknown kernel kind");
}

} // namespace particula::kernels
