#pragma once
// Fluxes of scalar conservation laws u_t + f(u)_x = 0 as stateless value types, and a flux
// chosen at run time (a built-in name or a user expression in u).  Every flux returns the jet
// (f, f', f'', f''') exactly: closed forms for the built-in ones, forward-mode automatic
// differentiation (expr::Expression::jet) for user expressions.
//
// The helpers below are the pieces that the particle method of Farjoun & Seibold,
// J. Comput. Phys. 228 (2009) 5298-5315, and the finite-volume reference share: the nonlinear
// average a(u1, u2) of eq. (14), the similarity interpolant of eq. (19)-(20), the
// Rankine-Hugoniot speed and the Godunov flux.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "particula/core/types.hpp"

namespace particula::flux {

/// f(u), f'(u), f''(u), f'''(u).
using Jet = std::array<Real, 4>;

/// f = u^2/2.
struct Burgers {
    static constexpr Jet jet(Real u) { return {Real(0.5) * u * u, u, 1, 0}; }
};

/// Lighthill-Whitham-Richards traffic flow, f = u (1 - u): concave.
struct Traffic {
    static constexpr Jet jet(Real u) { return {u * (1 - u), 1 - 2 * u, -2, 0}; }
};

/// f = u^4/4, the quartic example of Farjoun & Seibold (2009), Sect. 8.
struct Quartic {
    static constexpr Jet jet(Real u) {
        const Real u2 = u * u;
        return {Real(0.25) * u2 * u2, u2 * u, 3 * u2, 6 * u};
    }
};

/// Buckley-Leverett, f = u^2 / (u^2 + a (1 - u)^2): convex below its inflection point and
/// concave above it on [0, 1].
struct BuckleyLeverett {
    Real a = Real(0.5);
    constexpr Jet jet(Real u) const {
        // q = N / D with N = u^2, D = u^2 + a (1-u)^2; differentiate q D = N three times.
        const Real w = 1 - u;
        const Real d0 = u * u + a * w * w;
        const Real d1 = 2 * u - 2 * a * w;
        const Real d2 = 2 + 2 * a;
        const Real q0 = u * u / d0;
        const Real q1 = (2 * u - q0 * d1) / d0;
        const Real q2 = (2 - 2 * q1 * d1 - q0 * d2) / d0;
        const Real q3 = (-3 * q2 * d1 - 3 * q1 * d2) / d0;
        return {q0, q1, q2, q3};
    }
};

/// Sign of f'' on an interval.
enum class Curvature { convex, concave, linear, mixed };

/// A flux chosen at run time.  Cheap to copy; one switch per evaluation.
class Flux {
public:
    enum class Kind { burgers, traffic, quartic, buckley_leverett, user };

    Flux() : Flux(Kind::burgers, "burgers") {}
    static Flux burgers() { return Flux(Kind::burgers, "burgers"); }
    static Flux traffic() { return Flux(Kind::traffic, "traffic"); }
    static Flux quartic() { return Flux(Kind::quartic, "quartic"); }
    static Flux buckley_leverett(Real a = Real(0.5));
    /// A user flux given by its jet; `text` is shown in messages.
    static Flux user(std::function<Jet(Real)> jet, std::string text);

    /// The names accepted by from_spec besides expressions.
    static const std::vector<std::string> &names();
    /// A built-in name ("burgers", "traffic", "quartic", "buckley_leverett") or an expression in
    /// `u` ("u^3/3 + u").  `bl_a` is the parameter of Buckley-Leverett.  Throws InputError.
    static Flux from_spec(std::string_view spec, Real bl_a = Real(0.5));

    Jet jet(Real u) const {
        switch (m_kind) {
        case Kind::burgers:
            return Burgers::jet(u);
        case Kind::traffic:
            return Traffic::jet(u);
        case Kind::quartic:
            return Quartic::jet(u);
        case Kind::buckley_leverett:
            return BuckleyLeverett{m_param}.jet(u);
        case Kind::user:
            break;
        }
        return m_user(u);
    }
    Real f(Real u) const { return jet(u)[0]; }
    Real df(Real u) const { return jet(u)[1]; }
    Real d2f(Real u) const { return jet(u)[2]; }
    Real d3f(Real u) const { return jet(u)[3]; }

    Kind kind() const { return m_kind; }
    const std::string &name() const { return m_name; }
    /// f'' constant: a(u1, u2) is the arithmetic mean and every management formula is explicit.
    bool quadratic() const { return m_quadratic; }

    /// The nonlinear average a(u1, u2) = [f'(u) u - f(u)] / [f'(u)] over [u1, u2] (eq. 14): the
    /// mean value of the similarity interpolant between particles carrying u1 and u2.  Accurate
    /// for u1 close to u2 (integral form by Gauss quadrature there).  f must not change
    /// curvature between u1 and u2.
    Real average(Real u1, Real u2) const;

    /// The v between u1 and u2 with f'(v) = s (f' monotone there); s is clamped to the range.
    Real inverse_speed(Real s, Real u1, Real u2) const;

    /// Value at x of the similarity interpolant between (x1, u1) and (x2, u2): f'(v) is linear
    /// in x (eq. 19-20).  x1 > x2 (an overturned pair) is allowed; x1 == x2 returns u1.
    Real interpolant(Real x, Real x1, Real u1, Real x2, Real u2) const;

    /// Rankine-Hugoniot speed (f(uR) - f(uL)) / (uR - uL), f'(uL) when they coincide.
    Real shock_speed(Real ul, Real ur) const;

    /// Godunov flux: f at x/t = 0 of the exact Riemann solution, by the min/max formula
    /// (min of f over [uL, uR] if uL <= uR, max over [uR, uL] otherwise).
    Real godunov(Real ul, Real ur) const;

    /// Sign of f'' over [lo, hi], from f'' at the ends and at 64 interior points.
    Curvature curvature(Real lo, Real hi) const;

    /// The points in (lo, hi) where f'' changes sign (bisection to round-off).
    std::vector<Real> inflections(Real lo, Real hi) const;

private:
    Flux(Kind kind, std::string name);
    /// Points in (lo, hi) where f' changes sign.
    std::vector<Real> critical_points(Real lo, Real hi) const;

    Kind m_kind;
    std::string m_name;
    Real m_param = 0;
    bool m_quadratic = false;
    std::function<Jet(Real)> m_user;
};

} // namespace particula::flux
