#pragma once
// An axis-aligned box [lo, hi) with per-axis periodicity.
#include <array>

#include "particula/core/error.hpp"
#include "particula/core/vec.hpp"

namespace particula {

template <int D>
struct Box {
    Vec<D> lo{};
    Vec<D> hi{};
    std::array<bool, D> periodic{};

    Box() = default;
    Box(Vec<D> lo_, Vec<D> hi_, std::array<bool, D> periodic_ = {})
        : lo(lo_), hi(hi_), periodic(periodic_) {
        for (int i = 0; i < D; ++i)
            if (!(hi[i] > lo[i])) throw InputError("box: upper bound must exceed lower bound");
    }

    Vec<D> size() const { return hi - lo; }
    Real length(int axis) const { return hi[axis] - lo[axis]; }
    Real volume() const {
        Real v = 1;
        for (int i = 0; i < D; ++i) v *= length(i);
        return v;
    }
    bool contains(const Vec<D> &x) const {
        for (int i = 0; i < D; ++i)
            if (x[i] < lo[i] || x[i] >= hi[i]) return false;
        return true;
    }

    /// Map a position back into the box along periodic axes.
    Vec<D> wrap(Vec<D> x) const {
        for (int i = 0; i < D; ++i) {
            if (!periodic[std::size_t(i)]) continue;
            const Real L = length(i);
            Real y = x[i] - lo[i];
            y -= L * std::floor(y / L);
            if (y >= L) y -= L; // floor rounding at the upper edge
            x[i] = lo[i] + y;
        }
        return x;
    }

    /// Shortest separation a - b under the periodic images.
    Vec<D> separation(const Vec<D> &a, const Vec<D> &b) const {
        Vec<D> d = a - b;
        for (int i = 0; i < D; ++i) {
            if (!periodic[std::size_t(i)]) continue;
            const Real L = length(i);
            if (d[i] > Real(0.5) * L)
                d[i] -= L;
            else if (d[i] < Real(-0.5) * L)
                d[i] += L;
        }
        return d;
    }
};

} // namespace particula
