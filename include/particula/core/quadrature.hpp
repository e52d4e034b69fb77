#pragma once
// Gauss-Legendre quadrature with 8 points, exact for polynomials of degree 15: the rule used to
// integrate exact solutions and error norms over an interval.
#include <array>

#include "particula/core/types.hpp"

namespace particula {

/// Nodes and weights of the symmetric half of the rule on [-1, 1] (the rule is x -> -x symmetric).
inline constexpr std::array<Real, 4> gauss8_nodes{0.1834346424956498, 0.5255324099163290,
                                                  0.7966664774136267, 0.9602898564975363};
inline constexpr std::array<Real, 4> gauss8_weights{0.3626837833783620, 0.3137066458778873,
                                                    0.2223810344533745, 0.1012285362903763};

/// Call f(x, w) for the 8 nodes x on [a, b] with their weights w (sum of w = b - a).
template <class F>
constexpr void for_each_gauss8_point(Real a, Real b, F &&f) {
    const Real m = Real(0.5) * (a + b), h = Real(0.5) * (b - a);
    for (std::size_t k = 0; k < 4; ++k) {
        f(m - h * gauss8_nodes[k], h * gauss8_weights[k]);
        f(m + h * gauss8_nodes[k], h * gauss8_weights[k]);
    }
}

/// The integral of f over [a, b].
template <class F>
constexpr Real integrate_gauss8(Real a, Real b, F &&f) {
    Real s = 0;
    for_each_gauss8_point(a, b, [&](Real x, Real w) { s += w * f(x); });
    return s;
}

} // namespace particula
