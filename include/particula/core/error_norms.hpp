#pragma once
// Weighted error norms of one field, the way every method reports them:
// L1 = sum w_i |e_i|, L2 = sqrt(sum w_i e_i^2), Linf = max |e_i|.  A non-finite error makes all
// three NaN, so that it can never pass a tolerance (std::max would silently drop a NaN).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "particula/core/simulation.hpp"

namespace particula {

class ErrorNorms {
public:
    explicit ErrorNorms(std::string field) : m_field(std::move(field)) {}

    /// `weight`: the point's share of the domain (a Voronoi length, a quadrature weight, 1/N).
    void add(Real error, Real weight) {
        const Real a = std::abs(error);
        if (!std::isfinite(a) || !std::isfinite(weight)) m_finite = false;
        m_l1 += weight * a;
        m_l2 += weight * a * a;
        m_linf = std::max(m_linf, a);
    }

    FieldError result() const {
        if (!m_finite) {
            const Real nan = std::numeric_limits<Real>::quiet_NaN();
            return {m_field, nan, nan, nan};
        }
        return {m_field, m_l1, std::sqrt(m_l2), m_linf};
    }

private:
    std::string m_field;
    Real m_l1 = 0, m_l2 = 0, m_linf = 0;
    bool m_finite = true;
};

} // namespace particula
