#pragma once
// The Lax-Oleinik (Hopf) solution of u_t + f(u)_x = 0 at one time t > 0 for a flux convex (or
// concave) on the data, as the lower (upper) envelope of the characteristic chain.  The data are
// pieces in increasing y: linear pieces, smooth pieces (u0 evaluated where needed) and jumps
// (fans where they spread).  Each piece maps to the curve x = y + t f'(u0(y)); along it the
// functional G = U0(y) + t F(u0(y)), F(u) = u f'(u) - f(u), grows by dG = u dx, and the entropy
// solution at x is the branch with the smallest G there (largest for a concave flux): Evans,
// Partial Differential Equations, Sect. 3.4.  Pieces whose x decreases are middle branches of a
// fold, never minimisers.  The minimising foot is monotone in x, so the envelope is built in one
// sweep over the pieces; its switches between pieces that are not neighbours are the shocks.
// For a linear piece under a quadratic flux, u and G are closed forms in x (u linear, G
// quadratic), so piecewise-linear data are solved without sampling; the shock positions are the
// roots of a difference of such quadratics, found to round-off by bisection.
#include <functional>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/flux/flux.hpp"

namespace particula::exact {

/// A piece of initial data on [ya, yb] (a jump: ya == yb, ua and ub its left and right limits).
struct DataPiece {
    enum class Kind { linear, smooth, jump };
    Kind kind = Kind::linear;
    Real ya = 0, yb = 0;
    Real ua = 0, ub = 0; ///< u0 at ya and yb
};

class LaxOleinikEnvelope {
public:
    /// `u0` evaluates the smooth pieces (may be empty without them); `pieces` contiguous in y.
    LaxOleinikEnvelope(flux::Flux flux, std::function<Real(Real)> u0,
                       const std::vector<DataPiece> &pieces, Real t, bool convex);

    /// The entropy solution at x (clamped to the range the pieces reach).
    Real value(Real x) const;
    /// The shock positions, increasing.
    std::vector<Real> shocks() const;

private:
    struct Branch {
        DataPiece d;
        Real xa, xb; ///< the curve's ends at time t
        Real ga;     ///< G at xa, relative to the first piece
    };
    struct Point {
        Real u, g;
    };
    struct Span {
        std::size_t branch;
        Real xa, xb;
    };

    Point at(const Branch &b, Real x) const;
    Real foot(const Branch &b, Real x) const; ///< y on a linear or smooth piece with x(y) = x
    Real data(const Branch &b, Real y) const; ///< u0 on the piece
    Real primitive(const Branch &b, Real y) const;
    Real d(std::size_t q, std::size_t p, Real x) const;
    void add(std::size_t q);
    bool hidden_left(std::size_t q);
    Real crossing(std::size_t q, std::size_t p, Real l, Real r) const;
    bool joined(const Span &a, const Span &b) const;

    flux::Flux m_flux;
    std::function<Real(Real)> m_u0;
    Real m_t, m_sigma;
    std::vector<Branch> m_b;
    std::vector<Span> m_env;
};

} // namespace particula::exact
