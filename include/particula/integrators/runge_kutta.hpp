#pragma once
// Explicit Runge-Kutta steppers with a fixed step: forward Euler, the explicit midpoint rule and
// Heun's method (order 2), and the classical fourth-order method.  Every explicit Runge-Kutta
// method preserves linear invariants of the ODE to round-off, which the particle methods use to
// conserve mass (see docs/methods/characteristics.md).
//
// The state is any random-access container of Real (std::vector<Real>, std::array<Real, n>,
// an Eigen vector); the right-hand side is a callable f(t, y, dydt) that writes dy/dt into dydt.
#include <concepts>
#include <cstddef>
#include <string_view>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula::integrators {

template <class S>
concept RealState = std::copy_constructible<S> && requires(S s, const S c, std::size_t i) {
    { c.size() } -> std::convertible_to<std::size_t>;
    { s[i] } -> std::same_as<Real &>;
};

template <class F, class S>
concept RightHandSide = requires(F f, Real t, const S &y, S &dydt) {
    f(t, y, dydt);
};

enum class Scheme {
    euler,        ///< forward Euler, order 1
    rk2_midpoint, ///< explicit midpoint rule, order 2
    rk2_heun,     ///< Heun's method (explicit trapezoid), order 2
    rk4,          ///< classical Runge-Kutta, order 4
};

constexpr int order(Scheme s) {
    switch (s) {
    case Scheme::euler:
        return 1;
    case Scheme::rk2_midpoint:
        return 2;
    case Scheme::rk2_heun:
        return 2;
    case Scheme::rk4:
        return 4;
    }
    return 0;
}

constexpr std::string_view name(Scheme s) {
    switch (s) {
    case Scheme::euler:
        return "euler";
    case Scheme::rk2_midpoint:
        return "rk2_midpoint";
    case Scheme::rk2_heun:
        return "rk2_heun";
    case Scheme::rk4:
        return "rk4";
    }
    return "";
}

/// A fixed-step explicit Runge-Kutta stepper.  It owns its stage buffers, so a step allocates
/// nothing once the first step has sized them.
template <RealState S>
class RungeKutta {
public:
    explicit RungeKutta(Scheme scheme = Scheme::rk4) : m_scheme(scheme) {}

    Scheme scheme() const { return m_scheme; }
    int order() const { return integrators::order(m_scheme); }

    /// Advance y from t to t + dt.
    template <RightHandSide<S> F>
    void step(F &&f, Real t, S &y, Real dt) {
        size_like(y);
        const std::size_t n = y.size();
        switch (m_scheme) {
        case Scheme::euler:
            f(t, y, m_k1);
            for (std::size_t i = 0; i < n; ++i) y[i] += dt * m_k1[i];
            return;
        case Scheme::rk2_midpoint:
            f(t, y, m_k1);
            for (std::size_t i = 0; i < n; ++i) m_tmp[i] = y[i] + Real(0.5) * dt * m_k1[i];
            f(t + Real(0.5) * dt, m_tmp, m_k2);
            for (std::size_t i = 0; i < n; ++i) y[i] += dt * m_k2[i];
            return;
        case Scheme::rk2_heun:
            f(t, y, m_k1);
            for (std::size_t i = 0; i < n; ++i) m_tmp[i] = y[i] + dt * m_k1[i];
            f(t + dt, m_tmp, m_k2);
            for (std::size_t i = 0; i < n; ++i) y[i] += Real(0.5) * dt * (m_k1[i] + m_k2[i]);
            return;
        case Scheme::rk4: {
            const Real half = Real(0.5) * dt;
            f(t, y, m_k1);
            for (std::size_t i = 0; i < n; ++i) m_tmp[i] = y[i] + half * m_k1[i];
            f(t + half, m_tmp, m_k2);
            for (std::size_t i = 0; i < n; ++i) m_tmp[i] = y[i] + half * m_k2[i];
            f(t + half, m_tmp, m_k3);
            for (std::size_t i = 0; i < n; ++i) m_tmp[i] = y[i] + dt * m_k3[i];
            f(t + dt, m_tmp, m_k4);
            const Real sixth = dt / Real(6);
            for (std::size_t i = 0; i < n; ++i)
                y[i] += sixth * (m_k1[i] + Real(2) * (m_k2[i] + m_k3[i]) + m_k4[i]);
            return;
        }
        }
        throw Error("RungeKutta: unknown scheme");
    }

private:
    void size_like(const S &y) {
        if (m_k1.size() == y.size()) return;
        m_k1 = y;
        m_k2 = y;
        m_k3 = y;
        m_k4 = y;
        m_tmp = y;
    }

    Scheme m_scheme;
    S m_k1{}, m_k2{}, m_k3{}, m_k4{}, m_tmp{};
};

} // namespace particula::integrators
