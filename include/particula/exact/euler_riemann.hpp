#pragma once
// The exact solution of the Riemann problem for the 1D Euler equations of an ideal gas,
// p = (gamma - 1) rho e (E. F. Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics,
// 3rd ed., Springer 2009, ch. 4): the pressure function f(p) = f_L(p) + f_R(p) + u_R - u_L, Newton
// for the star pressure p* (safeguarded by bisection on a bracket), the star state and the wave
// speeds, and the self-similar sampling in xi = (x - x0)/t.  The vacuum cases of Toro §4.6 are
// handled, not rejected: a vacuum on either side (rho = p = 0), and the vacuum that opens between
// two rarefactions when (2/(gamma-1)) (c_L + c_R) <= u_R - u_L; vacuum() reports them, and a
// vacuum point samples as rho = u = p = e = 0.  A cold gas (p = 0, rho > 0) is allowed on either
// side, as in Noh's problem.
#include "particula/core/types.hpp"

namespace particula::exact {

struct EulerState {
    Real rho = 0;
    Real u = 0;
    Real p = 0;
};

/// A sampled point: density, velocity, pressure and specific internal energy p/((gamma-1) rho).
struct EulerPoint {
    Real rho = 0;
    Real u = 0;
    Real p = 0;
    Real e = 0;
};

enum class EulerWave { shock, rarefaction };

class EulerRiemann {
public:
    /// Throws InputError for gamma <= 1, negative or non-finite states, a pressure without
    /// density, or vacuum on both sides.  `tolerance` is the relative change of p* that ends
    /// Newton's iteration.
    EulerRiemann(EulerState left, EulerState right, Real gamma, Real x0 = 0,
                 Real tolerance = 1e-14);

    /// The state at (x, t); for t <= 0 the initial data (left for x < x0).
    EulerPoint sample(Real x, Real t) const;
    /// The state at xi = (x - x0)/t.
    EulerPoint sample_xi(Real xi) const;

    Real p_star() const { return m_p_star; }
    Real u_star() const { return m_u_star; }
    /// Density left and right of the contact (0 on a vacuum side).
    Real rho_star_left() const { return m_rho_star_l; }
    Real rho_star_right() const { return m_rho_star_r; }
    EulerWave left_wave() const { return m_left_wave; }
    EulerWave right_wave() const { return m_right_wave; }
    /// True when a vacuum is present at any t > 0 (given or generated).
    bool vacuum() const { return m_vacuum; }

    /// Edges of the left wave in xi: head (outer edge) and tail (inner edge), equal for a
    /// shock.  Next to a vacuum the tail is the vacuum front u_L + 2 c_L/(gamma-1).
    Real left_head() const { return m_left_head; }
    Real left_tail() const { return m_left_tail; }
    /// Edges of the right wave: tail (inner) and head (outer), equal for a shock.
    Real right_tail() const { return m_right_tail; }
    Real right_head() const { return m_right_head; }
    /// Speed of the contact (u*; undefined in a vacuum: the midpoint of the two fronts).
    Real contact_speed() const { return m_u_star; }

    Real gamma() const { return m_gamma; }
    Real x0() const { return m_x0; }
    EulerState left() const { return m_l; }
    EulerState right() const { return m_r; }
    /// Newton iterations used for p* (0 when a vacuum made the iteration unnecessary).
    int iterations() const { return m_iterations; }

    /// The pressure function f(p) and its derivative, for tests of the star state.
    Real pressure_function(Real p) const;

private:
    EulerPoint point(Real rho, Real u, Real p) const;
    EulerPoint left_fan(Real xi) const;
    EulerPoint right_fan(Real xi) const;

    EulerState m_l, m_r;
    Real m_gamma, m_x0;
    Real m_cl = 0, m_cr = 0;
    Real m_p_star = 0, m_u_star = 0, m_rho_star_l = 0, m_rho_star_r = 0;
    EulerWave m_left_wave = EulerWave::rarefaction, m_right_wave = EulerWave::rarefaction;
    bool m_vacuum = false;
    Real m_left_head = 0, m_left_tail = 0, m_right_tail = 0, m_right_head = 0;
    int m_iterations = 0;
};

} // namespace particula::exact
