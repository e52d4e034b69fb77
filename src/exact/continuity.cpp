// Exact solutions of the continuity equation; see include/particula/exact/continuity.hpp.
#include "particula/exact/continuity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::exact {

FlowPoint linear_flow_position(Real a, Real x0, Real t) {
    const Real g = std::exp(a * t);
    return {x0 * g, g};
}

FlowPoint linear_flow_foot(Real a, Real x, Real t) {
    const Real g = std::exp(a * t);
    return {x / g, g};
}

namespace {
// J of the sine flow from the foot x0 after time t.
Real sine_jacobian(Real x0, Real t) {
    const Real c = std::cos(Real(0.5) * x0), s = std::sin(Real(0.5) * x0);
    const Real g = std::exp(t);
    return g / (c * c + g * g * s * s);
}
} // namespace

FlowPoint sine_flow_position(Real x0, Real t) {
    const Real x = 2 * std::atan2(std::sin(Real(0.5) * x0) * std::exp(t), std::cos(Real(0.5) * x0));
    return {x, sine_jacobian(x0, t)};
}

FlowPoint sine_flow_foot(Real x, Real t) {
    // The flow is autonomous: running it for -t gives the foot.
    const Real x0 = sine_flow_position(x, -t).x;
    return {x0, sine_jacobian(x0, t)};
}

Real sine_flow_density(const ScalarField &rho0, Real x, Real t) {
    const Real c = std::cos(Real(0.5) * x), s = std::sin(Real(0.5) * x);
    const Real g = std::exp(-t);
    return rho0(sine_flow_foot(x, t).x) * g / (c * c + g * g * s * s);
}

namespace {
void check_eps(Real eps) {
    if (!(std::abs(eps) < 1))
        throw InputError(
            fmt::format("drift flow v = 1 + eps sin x needs |eps| < 1, got eps = {}", eps));
}
} // namespace

Real drift_time_of_flight(Real eps, Real x) {
    check_eps(eps);
    constexpr Real pi = std::numbers::pi_v<Real>;
    const Real a = std::sqrt(1 - eps * eps);
    // tan(x/2) is finite only on (-pi, pi): shift x into that cell and count whole periods.
    const Real k = std::floor((x + pi) / (2 * pi));
    const Real xr = x - 2 * pi * k;
    return (2 / a) * (std::atan((std::tan(Real(0.5) * xr) + eps) / a) - std::atan(eps / a)) +
           k * (2 * pi / a);
}

FlowPoint drift_flow_position(Real eps, Real x0, Real t) {
    check_eps(eps);
    const auto v = [eps](Real x) { return 1 + eps * std::sin(x); };
    const Real target = drift_time_of_flight(eps, x0) + t;
    // 1/v lies in [1/(1+|eps|), 1/(1-|eps|)], which brackets the distance travelled.
    const Real d1 = t * (1 - std::abs(eps)), d2 = t * (1 + std::abs(eps));
    Real lo = x0 + std::min(d1, d2), hi = x0 + std::max(d1, d2);
    Real x = x0 + t;
    for (int it = 0; it < 200; ++it) {
        const Real g = drift_time_of_flight(eps, x) - target;
        if (g > 0)
            hi = std::min(hi, x);
        else
            lo = std::max(lo, x);
        Real next = x - g * v(x); // Newton: dtau/dx = 1/v
        if (!(next > lo && next < hi)) next = Real(0.5) * (lo + hi);
        const Real dx = next - x;
        x = next;
        if (std::abs(dx) <= 4e-16 * (1 + std::abs(x)) || hi - lo <= 4e-16 * (1 + std::abs(x)))
            break;
    }
    return {x, v(x) / v(x0)};
}

FlowPoint drift_flow_foot(Real eps, Real x, Real t) {
    const Real x0 = drift_flow_position(eps, x, -t).x;
    const Real vx = 1 + eps * std::sin(x), vx0 = 1 + eps * std::sin(x0);
    return {x0, vx / vx0};
}

// ---------------------------------------------------------------------------------------------

ContinuityExact::ContinuityExact(VelocityField velocity, ScalarField rho0, Real tolerance)
    : m_velocity(std::move(velocity)), m_rho0(std::move(rho0)), m_tolerance(tolerance) {
    if (!m_velocity || !m_rho0) throw Error("ContinuityExact: velocity and rho0 must be set");
    if (!(tolerance > 0)) throw Error("ContinuityExact: tolerance must be positive");
}

FlowPoint ContinuityExact::position(Real x0, Real t) const {
    const FlowPoint r = integrate(x0, std::abs(t), t >= 0 ? 1 : -1);
    // r.jacobian holds exp(int v'), which is J forward and 1/J of the map reaching x0 backward.
    return r;
}

FlowPoint ContinuityExact::foot(Real x, Real t) const {
    const FlowPoint r = integrate(x, std::abs(t), t >= 0 ? -1 : 1);
    return {r.x, 1 / r.jacobian};
}

Real ContinuityExact::density(Real x, Real t) const {
    const FlowPoint f = foot(x, t);
    return m_rho0(f.x) / f.jacobian;
}

// Gragg-Bulirsch-Stoer: the modified midpoint rule has an error expansion in even powers of its
// substep, so Richardson extrapolation over the substep counts 2, 4, 6, ... raises the order by
// two per level.  Steps are halved until the last two diagonal entries agree to the tolerance.
FlowPoint ContinuityExact::integrate(Real x, Real t, Real sign) const {
    using State = std::array<Real, 2>; // x and log J
    constexpr int kmax = 10;
    const auto rhs = [&](const State &y) {
        const VelocitySample s = m_velocity(y[0]);
        return State{sign * s.v, sign * s.dv};
    };

    State y{x, 0};
    Real done = 0;
    Real step = std::min<Real>(t, 0.5);
    const Real min_step = 1e-10 * std::max<Real>(t, 1);
    while (done < t) {
        const bool last = step >= (t - done) * (1 - 1e-12);
        const Real h_big = last ? t - done : step;

        std::array<std::array<State, kmax>, kmax> tab{};
        int accepted_at = -1;
        for (int k = 0; k < kmax; ++k) {
            const int n = 2 * (k + 1);
            const Real h = h_big / n;
            State z0 = y, z1{};
            const State f0 = rhs(z0);
            for (int c = 0; c < 2; ++c)
                z1[std::size_t(c)] = z0[std::size_t(c)] + h * f0[std::size_t(c)];
            for (int m = 1; m < n; ++m) {
                const State fm = rhs(z1);
                State z2{};
                for (std::size_t c = 0; c < 2; ++c) z2[c] = z0[c] + 2 * h * fm[c];
                z0 = z1;
                z1 = z2;
            }
            const State fn = rhs(z1);
            State &t0 = tab[std::size_t(k)][0];
            for (std::size_t c = 0; c < 2; ++c) t0[c] = Real(0.5) * (z1[c] + z0[c] + h * fn[c]);
            for (int j = 1; j <= k; ++j) {
                const Real ratio = Real(n) / Real(2 * (k - j + 1));
                const Real denom = ratio * ratio - 1;
                const State &a = tab[std::size_t(k)][std::size_t(j - 1)];
                const State &b = tab[std::size_t(k - 1)][std::size_t(j - 1)];
                for (std::size_t c = 0; c < 2; ++c)
                    tab[std::size_t(k)][std::size_t(j)][c] = a[c] + (a[c] - b[c]) / denom;
            }
            if (k >= 2) {
                const State &now = tab[std::size_t(k)][std::size_t(k)];
                const State &before = tab[std::size_t(k - 1)][std::size_t(k - 1)];
                Real err = 0;
                bool finite = true;
                for (std::size_t c = 0; c < 2; ++c) {
                    finite = finite && std::isfinite(now[c]) && std::isfinite(before[c]);
                    err = std::max(err, std::abs(now[c] - before[c]) / (1 + std::abs(now[c])));
                }
                if (!finite) break;
                if (err <= m_tolerance) {
                    accepted_at = k;
                    break;
                }
            }
        }
        if (accepted_at < 0) {
            step = Real(0.5) * h_big;
            if (step < min_step)
                throw RunError(
                    fmt::format("exact continuity solution: the characteristic through x = {} "
                                "cannot be integrated to t = {} (is v smooth and finite "
                                "along it?)",
                                x, t));
            continue;
        }
        y = tab[std::size_t(accepted_at)][std::size_t(accepted_at)];
        done = last ? t : done + h_big;
        // Quick convergence means the step could be longer; slow, that it should be shorter.
        if (accepted_at <= 4)
            step = 2 * h_big;
        else if (accepted_at >= 8)
            step = Real(0.7) * h_big;
        else
            step = h_big;
    }
    return {y[0], std::exp(y[1])};
}

} // namespace particula::exact
