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
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula::flux {

/// f(u), f'(u), f''(u), f'''(u).
using Jet = std::array<Real, 4>;

// A flux type F holds
//   static constexpr std::string_view name   its name in case files (`equation.flux`);
//   static constexpr bool quadratic          f'' constant: every formula of the methods is
//                                            explicit (a(u1, u2) is the arithmetic mean);
//   static constexpr std::array<Real, N> critical   the u where f'(u) = 0 (Godunov's min/max);
//   Jet jet(Real u) const                    (f, f', f'', f''') in closed form;
// and a flux with a parameter also `parameter` (its name: the case key `equation.<parameter>`),
// `default_parameter` and a constructor from the parameter's value (InputError if it is bad).

/// f = u^2/2.
struct Burgers {
    static constexpr std::string_view name = "burgers";
    static constexpr bool quadratic = true;
    static constexpr std::array<Real, 1> critical{0};
    static constexpr Jet jet(Real u) { return {Real(0.5) * u * u, u, 1, 0}; }
};

/// Lighthill-Whitham-Richards traffic flow, f = u (1 - u): concave.
struct Traffic {
    static constexpr std::string_view name = "traffic";
    static constexpr bool quadratic = true;
    static constexpr std::array<Real, 1> critical{0.5};
    static constexpr Jet jet(Real u) { return {u * (1 - u), 1 - 2 * u, -2, 0}; }
};

/// f = u^4/4, the quartic example of Farjoun & Seibold (2009), Sect. 8.
struct Quartic {
    static constexpr std::string_view name = "quartic";
    static constexpr bool quadratic = false;
    static constexpr std::array<Real, 1> critical{0};
    static constexpr Jet jet(Real u) {
        const Real u2 = u * u;
        return {Real(0.25) * u2 * u2, u2 * u, 3 * u2, 6 * u};
    }
};

/// Buckley-Leverett, f = u^2 / (u^2 + a (1 - u)^2): convex below its inflection point and
/// concave above it on [0, 1].
struct BuckleyLeverett {
    static constexpr std::string_view name = "buckley_leverett";
    static constexpr bool quadratic = false;
    // f' = 2 a u (1 - u) / (u^2 + a (1 - u)^2)^2 for every a.
    static constexpr std::array<Real, 2> critical{0, 1};
    static constexpr std::string_view parameter = "a";
    static constexpr Real default_parameter = 0.5;

    Real a = default_parameter;
    BuckleyLeverett() = default;
    explicit BuckleyLeverett(Real a_) : a(a_) {
        if (!(a > 0) || !std::isfinite(a))
            throw InputError("Buckley-Leverett flux: the parameter a must be finite and > 0");
    }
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

/// A list of flux types; a flux chosen at run time is one of them or a user flux.
template <class... Fs>
struct FluxList {
    static constexpr std::size_t size = sizeof...(Fs);
    static constexpr std::array<std::string_view, size> names{Fs::name...};
    template <class F>
    static constexpr bool contains = (std::is_same_v<F, Fs> || ...);
    /// Into<Fs..., Extra...>: std::variant for the run-time flux, ::testing::Types for tests.
    template <template <class...> class Into, class... Extra>
    using into = Into<Fs..., Extra...>;
    /// g(std::type_identity<F>{}) for every F, in list order.
    template <class G>
    static void for_each(G &&g) {
        (g(std::type_identity<Fs>{}), ...);
    }
};

/// Every built-in flux, in the order of `Flux::names()`.  Adding a flux is one value type above
/// and one entry here: its name, `Flux::from_spec`, the typed tests and the check of the flux
/// table in docs/methods/conservation_law.md follow from this list.
using AllFluxes = FluxList<Burgers, Traffic, Quartic, BuckleyLeverett>;

/// A flux given by its jet (an expression in u).
struct UserFlux {
    std::function<Jet(Real)> fn;
    Jet jet(Real u) const { return fn(u); }
};

/// A built-in flux's parameter: its name (the case key `equation.<name>`) and default value.
struct FluxParameter {
    std::string_view name;
    Real default_value;
};

/// Sign of f'' on an interval; `kink`: f' jumps somewhere in it (f is not twice differentiable
/// there, as |u - c| at c), so that no sign of f'' describes it.
enum class Curvature { convex, concave, linear, mixed, kink };

/// A flux chosen at run time: one of AllFluxes or a user flux.  Cheap to copy; one dispatch on
/// the alternative per evaluation.
class Flux {
public:
    Flux() : Flux(Burgers{}) {}
    /// A built-in flux: any type of AllFluxes.
    template <class F>
    requires(AllFluxes::contains<F>) Flux(F flux)
        : m_value(std::move(flux)), m_name(F::name), m_quadratic(F::quadratic) {}
    static Flux burgers() { return Burgers{}; }
    static Flux traffic() { return Traffic{}; }
    static Flux quartic() { return Quartic{}; }
    static Flux buckley_leverett(Real a = BuckleyLeverett::default_parameter) {
        return BuckleyLeverett(a);
    }
    /// A user flux given by its jet; `text` is shown in messages.
    static Flux user(std::function<Jet(Real)> jet, std::string text);

    /// The names accepted by from_spec besides expressions: those of AllFluxes.
    static const std::vector<std::string> &names();
    /// The parameter of the built-in flux `name`, if it has one.
    static std::optional<FluxParameter> parameter(std::string_view name);
    /// A built-in name (`names()`) or an expression in `u` ("u^3/3 + u").  `parameter` is the
    /// value of the named flux's parameter where it has one (its default if not given).
    /// Throws InputError.
    static Flux from_spec(std::string_view spec, std::optional<Real> parameter = std::nullopt);

    Jet jet(Real u) const {
        return std::visit([u](const auto &flux) { return flux.jet(u); }, m_value);
    }
    Real f(Real u) const { return jet(u)[0]; }
    Real df(Real u) const { return jet(u)[1]; }
    Real d2f(Real u) const { return jet(u)[2]; }
    Real d3f(Real u) const { return jet(u)[3]; }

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

    /// Sign of f'' over [lo, hi], from f'' at the ends and at 64 interior points; `kink` where
    /// kink(lo, hi) finds one.
    Curvature curvature(Real lo, Real hi) const;

    /// A piece [a, b] of [lo, hi] (1/65 of it) across which f' changes by more than f''
    /// accounts for: a kink of f there.  Nothing if f' is continuous at the 66 samples' scale.
    std::optional<std::array<Real, 2>> kink(Real lo, Real hi) const;

    /// The points in (lo, hi) where f'' changes sign (bisection to round-off).
    std::vector<Real> inflections(Real lo, Real hi) const;

private:
    Flux(UserFlux flux, std::string text);
    /// Points in (lo, hi) where f' changes sign.
    std::vector<Real> critical_points(Real lo, Real hi) const;

    AllFluxes::into<std::variant, UserFlux> m_value;
    std::string m_name;
    bool m_quadratic = false;
};

} // namespace particula::flux
