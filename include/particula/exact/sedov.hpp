#pragma once
// The Sedov-Taylor point blast in a uniform ideal gas of density rho0 and zero pressure, planar
// (j = 1), cylindrical (j = 2) or spherical (j = 3): the closed-form similarity solution of
// J. R. Kamm and F. X. Timmes, "On efficient generation of numerically robust Sedov solutions",
// LA-UR-07-2849 (2007), eqs. 29-47, with ambient density exponent omega = 0 (the standard case,
// every gamma > 1 in 1D and 2D, 1 < gamma < 7 in 3D).
//
// Conventions.  `energy` is the whole energy of the blast: for j = 1 it is shared by both sides of
// the plane, so the one-sided energy of Kamm & Timmes is energy/2.  The shock radius is
// r2 = xi0 (E t^2 / rho0)^(1/(j+2)) with xi0 = alpha^(-1/(j+2)) (planar: (2 alpha)^(-1/3)), alpha
// being Kamm & Timmes' energy constant (gamma = 1.4: 0.538743, 0.984074, 0.851072).
//
// Robustness.  Everything is evaluated in logarithms of the similarity variable, with
// s = ln(V - V0) as the parameter, so that the cancellation in V - V0 near the centre and the
// huge exponents near gamma = 2 never under- or overflow; the energy integral is taken in s by
// composite Gauss-Legendre, refined until it settles to 1e-13.  At gamma = 2 Kamm & Timmes'
// exponents a4, a5 have a removable singularity (their special case denom3 = 0); the exponent
// combination they enter is rewritten so that it is finite and accurate through gamma = 2.
#include "particula/core/types.hpp"

namespace particula::exact {

/// Density, radial velocity, pressure and specific internal energy at a radius.
struct SedovPoint {
    Real rho = 0;
    Real u = 0;
    Real p = 0;
    Real e = 0;
};

class Sedov {
public:
    /// Throws InputError for j outside 1..3, gamma <= 1 (or >= 7 for j = 3, the vacuum and
    /// singular cases), energy or rho0 not positive, p_ambient negative.  `p_ambient` is returned
    /// ahead of the shock (the similarity solution itself assumes zero pressure there).
    Sedov(int j, Real gamma, Real energy, Real rho0, Real p_ambient = 0);

    /// Kamm & Timmes' energy constant (planar: one-sided).
    Real alpha() const { return m_alpha; }
    /// r2 = xi0 (E t^2 / rho0)^(1/(j+2)).
    Real xi0() const { return m_xi0; }
    Real shock_radius(Real t) const;
    Real shock_speed(Real t) const;

    /// The state at distance r >= 0 from the centre (|x| in planar geometry) at time t > 0:
    /// the similarity profile behind the shock, the ambient state ahead of it.  At t <= 0 the
    /// ambient state everywhere (the point energy has no finite profile).
    SedovPoint sample(Real r, Real t) const;
    /// The dimensionless profiles rho/rho2, u/u2, p/p2 at lambda = r/r2 in [0, 1].
    SedovPoint similarity(Real lambda) const;

    int geometry() const { return m_j; }
    Real gamma() const { return m_gamma; }
    Real energy() const { return m_energy; }
    Real rho0() const { return m_rho0; }

    /// The constants of the closed form (Kamm & Timmes' notation).
    struct Profile {
        int j = 3;
        Real g = 1.4;
        Real v0 = 0, v2 = 0;
        Real a0 = 0, a1 = 0, a2 = 0, a3 = 0;
        Real denom3 = 0, k1 = 0, dd = 0; // for the gamma = 2 safe form of a4, a5
        Real a = 0, b = 0, c = 0, d = 0, e = 0;
        Real ln_bc = 0, s_max = 0;
        Real alpha = 0;
    };

private:
    int m_j;
    Real m_gamma, m_energy, m_rho0, m_p_ambient;
    Profile m_profile;
    Real m_alpha = 0, m_xi0 = 0;
};

} // namespace particula::exact
