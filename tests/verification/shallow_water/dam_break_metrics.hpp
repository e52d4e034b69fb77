#pragma once
// Measures of a 1D dam break against its exact Riemann solution, shared by the tests of both
// shallow-water schemes: where the bore is, how far it lies from the exact one in local particle
// spacings, and how far the depth overshoots the exact middle state.
#include <algorithm>
#include <cmath>
#include <vector>

#include "particula/exact/shallow_water.hpp"

namespace particula::shallow_water::checks {

struct BoreMeasure {
    Real position = NAN; ///< where the depth crosses (h_star + h_right)/2, interpolated
    Real exact = NAN;
    Real spacing = NAN; ///< distance between the two particles around the crossing
    /// max (h_j - h_star) / (h_star - h_right) over the particles nearer to the bore than to
    /// the rarefaction's tail (where the exact depth is h_star or h_right)
    Real overshoot = NAN;
    Real overshoot_at = NAN; ///< where the largest overshoot is
    Real offset() const { return std::abs(position - exact) / spacing; }
};

/// The right-going bore of `rp` at time t from particles x (increasing) with depths h.
inline BoreMeasure measure_bore(const exact::ShallowWaterRiemann &rp, Real hr, Real t,
                                const std::vector<Real> &x, const std::vector<Real> &h) {
    BoreMeasure m;
    const Real hs = rp.star().depth, mid = 0.5 * (hs + hr);
    m.exact = rp.x0() + rp.right_head() * t;
    for (std::size_t i = x.size() - 1; i > 0; --i)
        if (h[i - 1] >= mid && h[i] < mid) {
            m.position = x[i - 1] + (mid - h[i - 1]) * (x[i] - x[i - 1]) / (h[i] - h[i - 1]);
            m.spacing = x[i] - x[i - 1];
            break;
        }
    const Real from = 0.5 * (rp.x0() + rp.left_tail() * t + m.exact);
    m.overshoot = -1;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] > from && (h[i] - hs) / (hs - hr) > m.overshoot)
            m.overshoot = (h[i] - hs) / (hs - hr), m.overshoot_at = x[i];
    return m;
}

} // namespace particula::shallow_water::checks
