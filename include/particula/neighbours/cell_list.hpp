#pragma once
// Fixed-radius neighbour search with a cell-linked list (Hockney & Eastwood, "Computer Simulation
// Using Particles", 1988, ch. 8; Allen & Tildesley, "Computer Simulation of Liquids", 1987, §5.3).
//
// The box is cut into row-major cells (axis 0 fastest) of side >= cell_size; the particles are
// counting-sorted by cell into one index array, so a cell is a contiguous range and the three
// cells along axis 0 next to a query are one contiguous range as well.  A query visits the cells
// within reach of the radius and tests the minimum-image separation; callbacks are templates, so
// they inline into the loop and no query allocates.  Periodic axes wrap; on an axis with fewer
// cells than the query reaches, every cell of the axis is visited once, so each particle is
// reported at most once even in tiny periodic boxes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"

namespace particula::neighbours {

namespace detail {

/// Calls f(j, dx) or, when f accepts it, f(j, dx, r2) with r2 = |dx|^2 already computed.
template <int D, class F>
inline void report(F &f, std::size_t j, const Vec<D> &dx, Real r2) {
    if constexpr (std::is_invocable_v<F &, std::size_t, const Vec<D> &, Real>)
        f(j, dx, r2);
    else
        f(j, dx);
}

} // namespace detail

template <int D>
class CellList {
public:
    CellList() = default;

    /// Cells of side >= cell_size over the box (periodic axes wrap; on open axes particles outside
    /// the box are clamped into the boundary cells, never lost).  Borrows the positions: `x` must
    /// outlive the queries, and the positions it holds are the ones the queries measure.  Throws
    /// InputError for a cell size that is not positive and finite, RunError for a non-finite
    /// position.  Reuses its storage, so rebuilding every step does not allocate.
    void build(std::span<const Vec<D>> x, const Box<D> &box, Real cell_size);

    /// Indices of the particles sorted by cell (row-major, axis 0 fastest), by index within a
    /// cell: apply it to every particle array for locality.
    const std::vector<std::size_t> &sorted_order() const { return m_order; }

    /// Calls f(j, dx) for every particle j (including the query particle itself) with
    /// |dx| < radius, where dx = box.separation(xi, x[j]) is the minimum image.  A callback that
    /// takes a third Real argument also receives |dx|^2.  Meant for radius <= cell_size; a larger
    /// radius is still answered exactly, by visiting more cells.
    template <class F>
    void for_each_neighbour(const Vec<D> &xi, Real radius, F &&f) const;

    /// Cell-by-cell traversal (for OpenMP over cells): the number of cells and the particles of
    /// cell c, a contiguous piece of sorted_order().
    std::size_t cell_count() const { return m_start.empty() ? 0 : m_start.size() - 1; }
    std::span<const std::size_t> cell_particles(std::size_t c) const {
        PARTICULA_ASSERT(c + 1 < m_start.size());
        return {m_order.data() + m_start[c], m_start[c + 1] - m_start[c]};
    }

    /// Number of cells along each axis and their side.
    std::array<std::size_t, D> cells_per_axis() const {
        std::array<std::size_t, D> n{};
        for (int a = 0; a < D; ++a) n[std::size_t(a)] = m_n[std::size_t(a)];
        return n;
    }
    Real cell_side(int axis) const { return m_side[std::size_t(axis)]; }
    /// The cell a position falls in (wrapped on periodic axes, clamped on open ones).
    std::size_t cell_of(const Vec<D> &x) const {
        std::size_t c = 0;
        for (int a = D - 1; a >= 0; --a) c = c * m_n[std::size_t(a)] + coord(x[a], a);
        return c;
    }

private:
    // Cell coordinate along one axis; NaN cannot reach here (build rejects it), but a query point
    // far outside an open box must not overflow the integer conversion, hence the clamps in Real.
    std::size_t coord(Real xa, int a) const {
        const auto ua = std::size_t(a);
        Real y = xa - m_box.lo[a];
        if (m_box.periodic[ua]) y -= m_length[ua] * std::floor(y / m_length[ua]);
        Real t = std::floor(y * m_inv_side[ua]);
        const Real top = Real(m_n[ua] - 1);
        if (!(t >= 0)) t = 0;
        if (t > top) t = top;
        return static_cast<std::size_t>(t);
    }

    std::span<const Vec<D>> m_x;
    Box<D> m_box;
    // Three axes always; the axes beyond D have one cell, so one loop nest serves 1D, 2D and 3D.
    std::array<std::size_t, 3> m_n{1, 1, 1};
    std::array<Real, 3> m_side{1, 1, 1};
    std::array<Real, 3> m_inv_side{1, 1, 1};
    std::array<Real, 3> m_length{1, 1, 1};
    std::vector<std::size_t> m_start; // cell c holds m_order[m_start[c] .. m_start[c+1])
    std::vector<std::size_t> m_order;
    std::vector<std::size_t> m_cell; // scratch: cell of each particle
};

template <int D>
template <class F>
void CellList<D>::for_each_neighbour(const Vec<D> &xi, Real radius, F &&f) const {
    PARTICULA_ASSERT(!m_start.empty());
    const Real r2max = radius * radius;
    // Per axis: first cell, number of cells, and whether indices wrap.
    std::array<std::size_t, 3> first{0, 0, 0}, count{1, 1, 1};
    std::array<bool, 3> wraps{false, false, false};
    for (int a = 0; a < D; ++a) {
        const auto ua = std::size_t(a);
        const std::size_t n = m_n[ua];
        const std::size_t c = coord(xi[a], a);
        // Cells within reach: ceil(radius/side) with a margin for the rounding of positions.
        const Real reach_r = std::ceil(radius * m_inv_side[ua] * (1 + Real(1e-9)));
        const std::size_t reach =
            reach_r >= Real(n) ? n : std::max<std::size_t>(1, static_cast<std::size_t>(reach_r));
        if (m_box.periodic[ua]) {
            if (2 * reach + 1 >= n) {
                first[ua] = 0;
                count[ua] = n;
            } else {
                first[ua] = (c + n - reach) % n;
                count[ua] = 2 * reach + 1;
                wraps[ua] = true;
            }
        } else {
            const std::size_t lo = c >= reach ? c - reach : 0;
            const std::size_t hi = std::min(n - 1, c + reach);
            first[ua] = lo;
            count[ua] = hi - lo + 1;
        }
    }
    // Along axis 0 the cells are contiguous: at most two ranges of cells (two when wrapping).
    std::size_t seg_lo[2], seg_hi[2], nseg = 1;
    seg_lo[0] = first[0];
    seg_hi[0] = first[0] + count[0];
    if (seg_hi[0] > m_n[0]) {
        seg_lo[1] = 0;
        seg_hi[1] = seg_hi[0] - m_n[0];
        seg_hi[0] = m_n[0];
        nseg = 2;
    }
    const std::size_t *order = m_order.data();
    const std::size_t *start = m_start.data();
    const Vec<D> *x = m_x.data();
    std::size_t iz = first[2];
    for (std::size_t kz = 0; kz < count[2]; ++kz, ++iz) {
        if (wraps[2] && iz >= m_n[2]) iz -= m_n[2];
        std::size_t iy = first[1];
        for (std::size_t ky = 0; ky < count[1]; ++ky, ++iy) {
            if (wraps[1] && iy >= m_n[1]) iy -= m_n[1];
            const std::size_t row = (iz * m_n[1] + iy) * m_n[0];
            for (std::size_t s = 0; s < nseg; ++s) {
                const std::size_t pe = start[row + seg_hi[s]];
                for (std::size_t p = start[row + seg_lo[s]]; p < pe; ++p) {
                    const std::size_t j = order[p];
                    const Vec<D> dx = m_box.separation(xi, x[j]);
                    const Real r2 = norm2(dx);
                    if (r2 < r2max) detail::report<D>(f, j, dx, r2);
                }
            }
        }
    }
}

extern template class CellList<1>;
extern template class CellList<2>;
extern template class CellList<3>;

/// Reference for tests: the same contract as CellList::for_each_neighbour, by testing every
/// particle.
template <int D, class F>
void brute_force_neighbours(std::span<const Vec<D>> x, const Box<D> &box, const Vec<D> &xi,
                            Real radius, F &&f) {
    const Real r2max = radius * radius;
    for (std::size_t j = 0; j < x.size(); ++j) {
        const Vec<D> dx = box.separation(xi, x[j]);
        const Real r2 = norm2(dx);
        if (r2 < r2max) detail::report<D>(f, j, dx, r2);
    }
}

} // namespace particula::neighbours
