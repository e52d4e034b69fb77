#pragma once
// A second-order finite-volume scheme for u_t + f(u)_x = 0 in 1D, the baseline the particle
// method is compared with: Godunov fluxes (f at x/t = 0 of the exact Riemann solution, by the
// min/max formula), MUSCL reconstruction of cell averages with the minmod or monotonized-central
// (MC) limiter (van Leer 1977; LeVeque, Finite Volume Methods for Hyperbolic Problems, Sect. 6.12),
// and the two-stage strong-stability-preserving Runge-Kutta method (Shu & Osher 1988) with
// dt = cfl dx / max |f'(u)|.
#include <cstddef>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/exact/scalar_problem.hpp"
#include "particula/io/state.hpp"

namespace particula::finite_volume {

enum class Limiter { none, minmod, mc };

class FvSolver {
public:
    /// Cell averages of the initial data by Gauss quadrature split at its jumps.
    FvSolver(exact::ScalarProblem problem, std::size_t cells, Limiter limiter, Real cfl);

    Real time() const { return m_t; }
    std::size_t cells() const { return m_u.size(); }
    Real dx() const { return m_dx; }
    const std::vector<Real> &values() const { return m_u; }
    Real center(std::size_t i) const { return m_problem.xmin + (Real(i) + Real(0.5)) * m_dx; }

    /// One SSP-RK2 step, shortened to land on t_stop; returns dt.
    Real step(Real t_stop);

    Real mass() const;
    /// mass minus what entered through the boundaries: constant to round-off.
    Real mass_balance() const { return mass() - m_inflow; }
    /// dx * sum |u_i - exact cell average_i| (and the L2 and max analogues); NaN without an
    /// exact solution.
    FieldError error() const;

    const exact::ScalarProblem &problem() const { return m_problem; }
    std::size_t steps() const { return m_steps; }

    /// Checkpoints: the cell averages, the time, the inflow and the step count.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);

private:
    /// du/dt of every cell; also returns the net boundary inflow rate.
    Real rhs(const std::vector<Real> &u, std::vector<Real> &dudt);
    Real slope(Real a, Real b) const;

    exact::ScalarProblem m_problem;
    Limiter m_limiter;
    Real m_cfl;
    Real m_dx;
    Real m_t = 0;
    Real m_inflow = 0;
    std::size_t m_steps = 0;
    std::vector<Real> m_u, m_stage, m_k1, m_k2, m_ext, m_face;
};

} // namespace particula::finite_volume
