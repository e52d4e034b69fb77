#pragma once
// Exact solutions of the 1D shallow-water equations h_t + (h u)_x = 0,
// u_t + u u_x + g (h + b)_x = 0, used by tests, `verify` and plots.
//
// - The Riemann problem on a flat bed, wet or dry (E. F. Toro, Shock-Capturing Methods for
//   Free-Surface Shallow Flows, Wiley 2001, ch. 5): Stoker's wet-bed dam break (J. J. Stoker,
//   Water Waves, 1957) and Ritter's dry-bed dam break (A. Ritter, Z. Ver. Deutsch. Ing. 36, 1892)
//   are special cases.
// - The nonlinear simple wave before breaking: u - 2 sqrt(g h) constant, h constant along the
//   straight characteristics x = xi + (3 c0(xi) - 2 c_bar) t.
// - Thacker's planar oscillation in a parabolic bowl (W. C. Thacker, J. Fluid Mech. 107 (1981)
//   499; the 1D form of Delestre et al., SWASHES, Int. J. Numer. Meth. Fluids 72 (2013) 269).
#include <functional>
#include <utility>

#include "particula/core/types.hpp"

namespace particula::exact {

struct ShallowWaterState {
    Real depth = 0;
    Real velocity = 0;
};

/// The exact Riemann solution for the states left | right meeting at x0 at t = 0 on a flat bed.
/// Either side may be dry (depth 0); when the two sides move apart fast enough
/// (2 (c_L + c_R) <= u_R - u_L) a dry region opens between two rarefactions.
class ShallowWaterRiemann {
public:
    ShallowWaterRiemann(ShallowWaterState left, ShallowWaterState right, Real g, Real x0 = 0);

    /// The state at (x, t); for t <= 0 the initial data (left for x < x0).
    ShallowWaterState sample(Real x, Real t) const;
    /// The same as a function of xi = (x - x0)/t.
    ShallowWaterState sample_xi(Real xi) const;

    /// Middle state (depth 0 when a dry region separates the waves).
    ShallowWaterState star() const { return m_star; }
    bool left_is_bore() const { return m_left_bore; }
    bool right_is_bore() const { return m_right_bore; }
    /// Edges of the left wave in xi: head (outer edge) and tail (inner edge); equal for a bore.
    /// With a dry right side the left tail is the wet/dry front u_L + 2 c_L.
    Real left_head() const { return m_left_head; }
    Real left_tail() const { return m_left_tail; }
    /// Edges of the right wave: tail (inner edge) and head (outer edge); equal for a bore.
    Real right_tail() const { return m_right_tail; }
    Real right_head() const { return m_right_head; }
    Real x0() const { return m_x0; }
    Real gravity() const { return m_g; }

private:
    ShallowWaterState m_left, m_right, m_star;
    Real m_g, m_x0;
    bool m_left_bore = false, m_right_bore = false;
    Real m_left_head = 0, m_left_tail = 0, m_right_tail = 0, m_right_head = 0;
};

/// The simple wave carried by the characteristic family x' = u + c: initial depth h0(x) with
/// u0 = 2 (sqrt(g h0) - sqrt(g H)), so that u - 2 sqrt(g h) = -2 sqrt(g H) everywhere.  Exact
/// until the characteristics cross at the breaking time.  For a periodic problem pass an h0
/// that is periodic.
class SimpleWave {
public:
    /// h0 and its derivative dh0; H is the reference depth of the Riemann invariant.
    SimpleWave(std::function<Real(Real)> h0, std::function<Real(Real)> dh0, Real g, Real H);

    Real initial_velocity(Real x) const;
    /// 1 / max(-3 c0'(xi)) over xi in [lo, hi] (infinite if the wave never breaks there).
    Real breaking_time(Real lo, Real hi) const;
    /// The state at (x, t): h = h0(xi) where xi solves x = xi + (3 c0(xi) - 2 c_bar) t.
    ShallowWaterState sample(Real x, Real t) const;
    /// The foot xi of the characteristic through (x, t).
    Real foot(Real x, Real t) const;

private:
    std::function<Real(Real)> m_h0, m_dh0;
    Real m_g, m_cbar;
};

/// Thacker's planar oscillation in the bowl b(x) = h0 x^2 / a^2: u = B sin(omega t) on the wet
/// region, h = h0 - (h0/a^2) (x + (B/omega) cos(omega t))^2 where positive, omega =
/// sqrt(2 g h0)/a.  Every fluid particle translates rigidly by (B/omega)(1 - cos(omega t)) and
/// keeps its depth.
class ThackerBowl {
public:
    ThackerBowl(Real a, Real h0, Real B, Real g);

    Real omega() const { return m_omega; }
    Real period() const;
    Real bed(Real x) const { return m_h0 * x * x / (m_a * m_a); }
    ShallowWaterState sample(Real x, Real t) const;
    /// Wet interval (left and right shorelines) at time t.
    std::pair<Real, Real> shorelines(Real t) const;
    /// Displacement of every particle since t = 0.
    Real displacement(Real t) const;

private:
    Real m_a, m_h0, m_B, m_g, m_omega;
};

} // namespace particula::exact
