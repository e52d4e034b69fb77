#pragma once
// A scalar conservation-law case as both the particle method and the finite-volume reference
// use it, with its exact solution where one is known.  problems/scalar_problem.hpp reads it from
// a case file.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/exact/scalar_hopf.hpp"
#include "particula/exact/scalar_riemann.hpp"
#include "particula/flux/flux.hpp"

namespace particula::exact {

/// `open` (the default): characteristics that enter carry the initial boundary value, those that
/// leave go (the particle method inserts the value, finite volumes extrapolate).
enum class ScalarBoundary { periodic, open, outflow, inflow };

struct ScalarProblem {
    flux::Flux flux;
    Real xmin = 0, xmax = 1;
    ScalarBoundary left = ScalarBoundary::open, right = ScalarBoundary::open;
    Real left_value = 0, right_value = 0;
    std::function<Real(Real)> u0; ///< initial data (periodic: wrapped into [xmin, xmax))
    std::vector<Real> jumps;      ///< sorted discontinuities of u0
    /// Piecewise-linear data: the vertices (x, u), sorted, two at one x for a jump; empty else.
    std::vector<std::pair<Real, Real>> points;
    std::vector<Real> kinks;   ///< vertices that are not jumps (particles are placed there)
    Real u_min = 0, u_max = 0; ///< range of u0 (sampled, with the jump limits)
    std::optional<ScalarRiemann> riemann;
    std::optional<ScalarHopf> lax_oleinik;

    bool periodic() const { return left == ScalarBoundary::periodic; }
    Real length() const { return xmax - xmin; }
    /// u0 just left and right of x (equal to u0(x) away from the jumps).
    Real left_limit(Real x) const;
    Real right_limit(Real x) const;

    bool has_exact() const { return riemann.has_value() || lax_oleinik.has_value(); }
    Real exact(Real x, Real t) const;
    /// Shock positions of the exact solution in [xmin, xmax] at time t.
    std::vector<Real> exact_shocks(Real t) const;
};

} // namespace particula::exact
