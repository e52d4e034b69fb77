#pragma once
// Exact solutions of the continuity equation rho_t + (v(x) rho)_x = 0 in 1D.
//
// Particles move on characteristics x' = v(x); the Jacobian J = dx/dx0 of the flow map obeys
// J' = v'(x) J, and rho(x(t), t) J(t) = rho0(x0) (Liouville).  Closed forms for v = a x,
// v = sin x and v = 1 + eps sin x follow docs/methods/characteristics.md; the general solver
// follows the characteristic through (x, t) back to its foot x0 by extrapolated
// (Gragg-Bulirsch-Stoer) integration, accurate to about 1e-14.
#include <functional>

#include "particula/core/types.hpp"

namespace particula::exact {

/// One point of the flow map: the other end of the characteristic and J = dx/dx0 there.
struct FlowPoint {
    Real x = 0;        ///< position (forward map) or foot x0 (backward map)
    Real jacobian = 1; ///< J = dx(t)/dx0, always of the forward map
};

/// v and v' at one point.
struct VelocitySample {
    Real v = 0;
    Real dv = 0;
};
using VelocityField = std::function<VelocitySample(Real)>;
using ScalarField = std::function<Real(Real)>;

// ---- v(x) = a x on the whole line: x = x0 e^{a t}, J = e^{a t}.
FlowPoint linear_flow_position(Real a, Real x0, Real t);
FlowPoint linear_flow_foot(Real a, Real x, Real t);

// ---- v(x) = sin x: x = 2 atan2(sin(x0/2) e^t, cos(x0/2)),
// J = e^t / (cos^2(x0/2) + e^{2t} sin^2(x0/2)).  The result lies in (-pi, pi] for x0 there and
// in the same cell between fixed points otherwise (compare modulo 2 pi).
FlowPoint sine_flow_position(Real x0, Real t);
FlowPoint sine_flow_foot(Real x, Real t);
/// rho(x, t) = rho0(x0) e^{-t} / (cos^2(x/2) + e^{-2t} sin^2(x/2)).
Real sine_flow_density(const ScalarField &rho0, Real x, Real t);

// ---- v(x) = 1 + eps sin x, |eps| < 1: no stagnation points, period 2 pi / sqrt(1 - eps^2).
/// Time of flight tau(x) = int_0^x ds / v(s), continuous and increasing on the whole line.
Real drift_time_of_flight(Real eps, Real x);
/// Solves tau(x) = tau(x0) + t (safeguarded Newton); J = v(x) / v(x0).
FlowPoint drift_flow_position(Real eps, Real x0, Real t);
FlowPoint drift_flow_foot(Real eps, Real x, Real t);

/// The exact solution for any smooth v and rho0.  v and rho0 are evaluated wherever the
/// characteristic goes: for a periodic domain, pass callables that wrap their argument.
class ContinuityExact {
public:
    /// `tolerance` bounds the local error of each extrapolated step, relative to 1 + |x|.
    ContinuityExact(VelocityField velocity, ScalarField rho0, Real tolerance = 1e-15);

    /// Position at time t of the particle that started at x0, and J there.
    FlowPoint position(Real x0, Real t) const;
    /// Foot x0 of the characteristic through (x, t), and the J of the forward map.
    FlowPoint foot(Real x, Real t) const;
    /// rho(x, t) = rho0(x0) / J.
    Real density(Real x, Real t) const;

    const VelocityField &velocity() const { return m_velocity; }
    const ScalarField &initial_density() const { return m_rho0; }

private:
    /// Integrate x' = s v(x), (log J)' = s v'(x) over [0, t]; returns x and exp(log J).
    FlowPoint integrate(Real x, Real t, Real sign) const;

    VelocityField m_velocity;
    ScalarField m_rho0;
    Real m_tolerance;
};

} // namespace particula::exact
