#pragma once
// Characteristic particles for the continuity equation rho_t + (v(x) rho)_x = 0 in 1D:
// x_j' = v(x_j), rho_j' = -v'(x_j) rho_j, integrated with a fixed-step explicit Runge-Kutta method.
// Source: the lecture on particle methods (MIT OpenCourseWare), example "Continuity equation";
// the mass argument is that of docs/methods/characteristics.md: each particle
// integrates log(rho_j / rho0_j) and log J_j, whose sum is a linear invariant that every
// Runge-Kutta method keeps to round-off, so m_j = rho_j J_j dx0_j is constant.
#include <cstddef>
#include <string>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/exact/continuity.hpp"
#include "particula/integrators/runge_kutta.hpp"

namespace particula::characteristics {

using exact::ScalarField;
using exact::VelocityField;
using exact::VelocitySample;

struct Domain {
    Real xmin = 0;
    Real xmax = 1;
    bool periodic = false;
    Real length() const { return xmax - xmin; }
};

struct Settings {
    Domain domain;
    std::size_t count = 100; ///< particles, placed at the cell centres xmin + (j + 1/2) dx
    Real dt = 0.01;          ///< fixed step; the step that reaches t_stop is shortened
    integrators::Scheme scheme = integrators::Scheme::rk4;
};

/// The run.  Positions are kept unwrapped (continuous in time, so the particle order never
/// changes); output wraps them into [xmin, xmax) on a periodic domain.  On an open domain
/// particles that leave [xmin, xmax] are kept and written like the others.  `velocity` and
/// `rho0` must already be periodic on a periodic domain (the factory wraps their argument).
class CharacteristicSimulation final : public Simulation {
public:
    CharacteristicSimulation(const Settings &settings, VelocityField velocity, ScalarField rho0);

    int dimension() const override { return 1; }
    Real time() const override { return m_time; }
    std::size_t particle_count() const override { return m_n; }
    Real step(Real t_stop) override;
    Snapshot snapshot() const override;
    /// "mass": sum of m_j = rho_j J_j dx0_j (constant to round-off); "mass_trapezoid": the
    /// trapezoid integral of the piecewise linear density through the particles (drifts by the
    /// quadrature error, O(N^-2)).
    std::vector<Total> totals() const override;
    /// "rho": e_j = rho_j - rho(x_j, t); "x": e_j = x_j - X(x0_j, t) (unwrapped), both against
    /// the exact flow map.  L1 = sum |e_j| dx_j, L2 = sqrt(sum e_j^2 dx_j), Linf = max |e_j|,
    /// with dx_j the current Voronoi length of particle j.
    std::vector<FieldError> errors() const override;
    /// The state vector, the time and the step count (the rest follows from the case).
    bool save_state(io::StateWriter &w) const override;
    void load_state(io::StateReader &r) override;

    const Settings &settings() const { return m_settings; }
    std::size_t steps() const { return m_steps; }
    /// Unwrapped positions, in particle order.
    std::vector<Real> positions() const;
    std::vector<Real> densities() const;
    std::vector<Real> jacobians() const;
    std::vector<Real> masses() const;
    /// Current Voronoi lengths: half the distance between the neighbours; on an open domain
    /// an end particle's cell reaches as far outward as inward.
    std::vector<Real> voronoi_lengths() const;
    const exact::ContinuityExact &exact() const { return m_exact; }

private:
    void rhs(const std::vector<Real> &y, std::vector<Real> &dydt) const;
    void check_finite() const;

    Settings m_settings;
    VelocityField m_velocity;
    exact::ContinuityExact m_exact;
    integrators::RungeKutta<std::vector<Real>> m_rk;
    std::size_t m_n;
    std::vector<Real> m_x0;   ///< initial positions
    std::vector<Real> m_rho0; ///< initial densities
    std::vector<Real> m_dx0;  ///< initial Voronoi lengths
    /// [x_j | log(rho_j / rho0_j) | log J_j], each block m_n long.
    std::vector<Real> m_state;
    Real m_time = 0;
    std::size_t m_steps = 0;
};

} // namespace particula::characteristics
