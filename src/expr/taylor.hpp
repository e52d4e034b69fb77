#pragma once
// Truncated Taylor arithmetic of order 3: a number carries its value and its first three
// derivatives with respect to one variable, and every operation applies the Leibniz or the
// chain rule exactly, so the derivatives of a composition are exact up to round-off
// (forward-mode automatic differentiation, Griewank & Walther, "Evaluating Derivatives",
// SIAM 2008, ch. 13).
#include <array>
#include <cmath>
#include <numbers>

#include "particula/core/types.hpp"

namespace particula::expr::detail {

/// d[k] = d^k u / dv^k, k = 0..3 (derivatives, not Taylor coefficients d^k u / k!).
struct Taylor {
    std::array<Real, 4> d;

    static Taylor constant(Real v) { return {{v, 0.0, 0.0, 0.0}}; }
    static Taylor variable(Real v) { return {{v, 1.0, 0.0, 0.0}}; }

    /// No dependence on the variable: functions then need only their value, which also
    /// avoids 0 * inf where f' is singular at a point the variable does not move.
    bool is_constant() const { return d[1] == 0.0 && d[2] == 0.0 && d[3] == 0.0; }
};

inline Taylor operator+(const Taylor &a, const Taylor &b) {
    return {{a.d[0] + b.d[0], a.d[1] + b.d[1], a.d[2] + b.d[2], a.d[3] + b.d[3]}};
}
inline Taylor operator-(const Taylor &a, const Taylor &b) {
    return {{a.d[0] - b.d[0], a.d[1] - b.d[1], a.d[2] - b.d[2], a.d[3] - b.d[3]}};
}
inline Taylor operator-(const Taylor &a) { return {{-a.d[0], -a.d[1], -a.d[2], -a.d[3]}}; }

inline Taylor operator*(const Taylor &a, const Taylor &b) {
    const auto &f = a.d;
    const auto &g = b.d;
    return {{f[0] * g[0], f[1] * g[0] + f[0] * g[1], f[2] * g[0] + 2.0 * f[1] * g[1] + f[0] * g[2],
             f[3] * g[0] + 3.0 * (f[2] * g[1] + f[1] * g[2]) + f[0] * g[3]}};
}

/// h = f / g from h g = f differentiated by Leibniz and solved for the highest derivative.
inline Taylor operator/(const Taylor &a, const Taylor &b) {
    const auto &f = a.d;
    const auto &g = b.d;
    Taylor h;
    h.d[0] = f[0] / g[0];
    h.d[1] = (f[1] - h.d[0] * g[1]) / g[0];
    h.d[2] = (f[2] - 2.0 * h.d[1] * g[1] - h.d[0] * g[2]) / g[0];
    h.d[3] = (f[3] - 3.0 * (h.d[2] * g[1] + h.d[1] * g[2]) - h.d[0] * g[3]) / g[0];
    return h;
}

inline Taylor operator+(const Taylor &a, Real c) { return {{a.d[0] + c, a.d[1], a.d[2], a.d[3]}}; }
inline Taylor operator*(const Taylor &a, Real c) {
    return {{a.d[0] * c, a.d[1] * c, a.d[2] * c, a.d[3] * c}};
}
inline Taylor operator/(const Taylor &a, Real c) {
    return {{a.d[0] / c, a.d[1] / c, a.d[2] / c, a.d[3] / c}};
}

/// f(u) from f(u0), f'(u0), f''(u0), f'''(u0) by the chain rule (Faa di Bruno) to third order.
inline Taylor compose(const Taylor &u, Real f0, Real f1, Real f2, Real f3) {
    const Real u1 = u.d[1];
    const Real u2 = u.d[2];
    const Real u3 = u.d[3];
    return {
        {f0, f1 * u1, f2 * u1 * u1 + f1 * u2, f3 * u1 * u1 * u1 + 3.0 * f2 * u1 * u2 + f1 * u3}};
}

/// x^n for an integer n by repeated squaring: exact signs for negative x, no log.
inline Real ipow(Real x, long n) {
    if (n < 0) return 1.0 / ipow(x, -n);
    Real result = 1.0;
    Real base = x;
    while (n > 0) {
        if (n & 1) result *= base;
        base *= base;
        n >>= 1;
    }
    return result;
}

/// u^p for a constant p; an integer p uses ipow so that negative u is allowed.
inline Taylor pow_constant(const Taylor &u, Real p) {
    const Real x = u.d[0];
    const bool integer = p == std::nearbyint(p) && std::abs(p) < 1024.0;
    auto power = [&](Real q) { return integer ? ipow(x, static_cast<long>(q)) : std::pow(x, q); };
    const Real f0 = power(p);
    if (u.is_constant()) return Taylor::constant(f0);
    // A zero coefficient drops its term, so that x^2 at x = 0 does not meet 0 * x^-1.
    const Real c1 = p;
    const Real c2 = p * (p - 1.0);
    const Real c3 = p * (p - 1.0) * (p - 2.0);
    const Real f1 = c1 == 0.0 ? 0.0 : c1 * power(p - 1.0);
    const Real f2 = c2 == 0.0 ? 0.0 : c2 * power(p - 2.0);
    const Real f3 = c3 == 0.0 ? 0.0 : c3 * power(p - 3.0);
    return compose(u, f0, f1, f2, f3);
}

inline Taylor exp(const Taylor &u) {
    const Real e = std::exp(u.d[0]);
    return compose(u, e, e, e, e);
}

inline Taylor log(const Taylor &u) {
    const Real i = 1.0 / u.d[0];
    return compose(u, std::log(u.d[0]), i, -i * i, 2.0 * i * i * i);
}

inline Taylor sqrt(const Taylor &u) {
    const Real s = std::sqrt(u.d[0]);
    if (u.is_constant()) return Taylor::constant(s);
    const Real i = 1.0 / s;
    const Real i3 = i * i * i;
    return compose(u, s, 0.5 * i, -0.25 * i3, 0.375 * i3 * i * i);
}

/// General a^b = exp(b log a); if b does not depend on the variable, the power rule, which
/// also holds for a < 0 with an integer b.
inline Taylor pow(const Taylor &a, const Taylor &b) {
    Taylor h = b.is_constant() ? pow_constant(a, b.d[0]) : exp(b * log(a));
    h.d[0] = std::pow(a.d[0], b.d[0]);
    return h;
}

/// atan2(y, x): value from std::atan2, derivatives from h' = (x y' - y x') / (x^2 + y^2)
/// evaluated in Taylor arithmetic on the shifted jets (y', y'', y''', ?); the unknown fourth
/// entry only reaches the fourth derivative of h, which is dropped.
inline Taylor atan2(const Taylor &y, const Taylor &x) {
    const Real value = std::atan2(y.d[0], x.d[0]);
    if (y.is_constant() && x.is_constant()) return Taylor::constant(value);
    const Taylor dy{{y.d[1], y.d[2], y.d[3], 0.0}};
    const Taylor dx{{x.d[1], x.d[2], x.d[3], 0.0}};
    const Taylor w = (x * dy - y * dx) / (x * x + y * y);
    return {{value, w.d[0], w.d[1], w.d[2]}};
}

inline Taylor hypot(const Taylor &x, const Taylor &y) {
    const Real value = std::hypot(x.d[0], y.d[0]);
    if (x.is_constant() && y.is_constant()) return Taylor::constant(value);
    Taylor h = sqrt(x * x + y * y);
    h.d[0] = value;
    return h;
}

} // namespace particula::expr::detail
