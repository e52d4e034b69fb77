#include "particula/exact/scalar_problem.hpp"

#include <algorithm>
#include <cmath>

namespace particula::exact {

namespace {
Real offset(Real x) { return Real(1e-12) * (1 + std::abs(x)); }
} // namespace

Real ScalarProblem::left_limit(Real x) const {
    // Piecewise-linear data: the first point at x (no evaluation beside the jump).
    for (const auto &[px, pu] : points)
        if (px == x) return pu;
    for (Real j : jumps)
        if (j == x) return u0(x - offset(x));
    return u0(x);
}

Real ScalarProblem::right_limit(Real x) const {
    for (auto it = points.rbegin(); it != points.rend(); ++it)
        if (it->first == x) return it->second;
    for (Real j : jumps)
        if (j == x) return u0(x + offset(x));
    return u0(x);
}

Real ScalarProblem::exact(Real x, Real t) const {
    if (riemann) return riemann->value(x, t);
    if (lax_oleinik) return lax_oleinik->value(x, t);
    return NAN;
}

std::vector<Real> ScalarProblem::exact_shocks(Real t) const {
    std::vector<Real> out;
    if (riemann) {
        for (Real s : riemann->shocks(t))
            if (s > xmin && s < xmax) out.push_back(s);
    } else if (lax_oleinik) {
        out = lax_oleinik->shocks(t, xmin, xmax);
    }
    if (t <= 0)
        for (Real j : jumps)
            if (j > xmin && j < xmax) out.push_back(j);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace particula::exact
