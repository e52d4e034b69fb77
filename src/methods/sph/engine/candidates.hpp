#pragma once
// The neighbour candidates of one particle, one array per quantity so that the sweeps over them
// vectorise, and the branch-free filter that fills them from an index list.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph::engine {

/// Index, separation x_i - x_j, r^2 then r, 1/r, and (density loop) m_j and v_j - v_i.
/// One per thread, on cache lines of its own.
template <int D>
struct alignas(64) Candidates {
    std::vector<std::uint32_t> j;
    std::array<std::vector<Real>, D> dx, dv;
    std::vector<Real> r, inv_r, m;
    std::size_t n = 0;

    void clear() { n = 0; }
    std::size_t size() const { return n; }
    void grow(std::size_t capacity) {
        if (capacity <= j.size()) return;
        capacity = std::max(capacity, 2 * j.size());
        j.resize(capacity);
        for (auto &col : dx) col.resize(capacity);
        for (auto &col : dv) col.resize(capacity);
        r.resize(capacity);
        inv_r.resize(capacity);
        m.resize(capacity);
    }
    void push(std::uint32_t index, const Vec<D> &sep, Real r2, Real mass, const Vec<D> &dvel) {
        if (n == j.size()) grow(n + 64);
        j[n] = index;
        for (int a = 0; a < D; ++a) {
            dx[std::size_t(a)][n] = sep[a];
            dv[std::size_t(a)][n] = dvel[a];
        }
        r[n] = r2;
        m[n] = mass;
        ++n;
    }
    void push_pair(std::uint32_t index, const Vec<D> &sep, Real r2) {
        if (n == j.size()) grow(n + 64);
        j[n] = index;
        for (int a = 0; a < D; ++a) dx[std::size_t(a)][n] = sep[a];
        r[n] = r2;
        ++n;
    }
    /// r^2 -> r, and 1/r (0 for the particle itself).
    void finish() {
        Real *pr = r.data(), *pinv = inv_r.data();
#pragma omp simd
        for (std::size_t k = 0; k < n; ++k) {
            const Real rk = std::sqrt(pr[k]);
            pr[k] = rk;
            pinv[k] = rk > 0 ? 1 / rk : Real(0);
        }
    }
};

/// Box lengths and half lengths (infinite where not periodic) for the minimum image as
/// branch-free selects in the pair loops: the same arithmetic as Box::separation, so the same
/// separation bit for bit.
template <int D>
struct MinimumImage {
    std::array<Real, D> period{}, half_period{};

    explicit MinimumImage(const Box<D> &box) {
        for (int a = 0; a < D; ++a) {
            const auto k = std::size_t(a);
            period[k] = box.length(a);
            half_period[k] =
                box.periodic[k] ? Real(0.5) * period[k] : std::numeric_limits<Real>::infinity();
        }
    }
};

/// Writes the candidates list[0, count) into c (index, x_i - x_j, r^2) and keeps those for
/// which accept(j, r^2) holds, without a branch on the distance (a coin flip near the edge of
/// the support): every candidate is written, the count advances by the test.
template <int D, class Position, class Accept>
void filter_candidates(const std::uint32_t *list, std::size_t count, const Vec<D> &xi,
                       const MinimumImage<D> &image, Position position, Accept accept,
                       Candidates<D> &c) {
    c.grow(count);
    std::uint32_t *cj = c.j.data();
    Real *cr = c.r.data();
    std::size_t kept = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t j = list[k];
        const Vec<D> &xj = position(j);
        Real r2 = 0;
        for (int a = 0; a < D; ++a) {
            const auto ax = std::size_t(a);
            Real d = xi[a] - xj[a];
            d = d > image.half_period[ax] ? d - image.period[ax] : d;
            d = d < -image.half_period[ax] ? d + image.period[ax] : d;
            c.dx[ax][kept] = d;
            r2 += d * d;
        }
        cj[kept] = j;
        cr[kept] = r2;
        kept += accept(j, r2) ? 1u : 0u;
    }
    c.n = kept;
}

} // namespace particula::sph::engine
