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
    // Per periodic axis: every particle lies inside [lo, hi) there, so that a cell's image shift
    // is the same for all its particles (the fast path of the query).
    std::array<bool, 3> m_inside{false, false, false};
};

template <int D>
template <class F>
void CellList<D>::for_each_neighbour(const Vec<D> &xi, Real radius, F &&f) const {
    PARTICULA_ASSERT(!m_start.empty());
    const Real r2max = radius * radius;
    // Per axis: the query's cell c and its place in it (0..1), the reach in cells, and whether
    // the whole axis is visited (a periodic axis shorter than the reach).  Unused axes (>= D)
    // have one cell and a whole-axis visit.
    std::array<std::size_t, 3> c{0, 0, 0}, reach{0, 0, 0};
    std::array<Real, 3> frac{0, 0, 0};
    std::array<bool, 3> whole{true, true, true};
    // Fast path: along every periodic axis the particles and the query lie inside the box and
    // the window of cells is at most n - 2 wide.  Then a pair whose cell index wrapped is at
    // least half a box apart (Box::separation corrects it by one box length) and every other
    // pair less than half a box apart (no correction), so the correction is one constant per
    // range of cells, applied with the same arithmetic as Box::separation.
    bool fast = true;
    for (int a = 0; a < D; ++a) {
        const auto ua = std::size_t(a);
        const std::size_t n = m_n[ua];
        Real y = xi[a] - m_box.lo[a];
        if (m_box.periodic[ua]) {
            if (!(xi[a] >= m_box.lo[a] && xi[a] < m_box.hi[a])) fast = false;
            y -= m_length[ua] * std::floor(y / m_length[ua]);
        }
        c[ua] = coord(xi[a], a);
        frac[ua] = std::clamp(y * m_inv_side[ua] - Real(c[ua]), Real(0), Real(1));
        // ceil(radius/side) with a margin for the rounding of positions
        const Real rr = std::ceil(radius * m_inv_side[ua] * (1 + Real(1e-9)));
        reach[ua] = rr >= Real(n) ? n : std::max<std::size_t>(1, static_cast<std::size_t>(rr));
        whole[ua] = m_box.periodic[ua] && 2 * reach[ua] + 1 >= n;
        if (m_box.periodic[ua] && (!m_inside[ua] || 2 * reach[ua] + 3 > n)) fast = false;
    }
    // Lower bound of the distance from the query to the cells at offset o along an axis, taken
    // a little short (1e-9 of a cell) so that rounding never prunes a neighbour.
    auto gap = [&](std::size_t ua, std::ptrdiff_t o) -> Real {
        if (o == 0 || whole[ua]) return 0;
        const Real cells = o < 0 ? Real(-o - 1) + frac[ua] : Real(o - 1) + (1 - frac[ua]);
        return std::max<Real>(0, (cells - Real(1e-9)) * m_side[ua]);
    };
    const Real budget = r2max * (1 + Real(4e-9));

    const std::size_t *order = m_order.data();
    const std::size_t *start = m_start.data();
    const Vec<D> *x = m_x.data();
    // The box constants in locals: the callback writes through references the compiler cannot
    // tell apart from the box, which would otherwise be reloaded for every pair.
    const Vec<D> xq = xi;
    std::array<Real, 3> len{0, 0, 0}, half{0, 0, 0};
    std::array<bool, D> per{};
    for (int a = 0; a < D; ++a) {
        const auto ua = std::size_t(a);
        per[ua] = m_box.periodic[ua];
        len[ua] = m_box.hi[a] - m_box.lo[a];
        half[ua] = Real(0.5) * len[ua];
    }
    // Box::separation, same operations in the same order (bitwise the same result).
    auto separation = [&](const Vec<D> &b) {
        Vec<D> d = xq - b;
        for (int a = 0; a < D; ++a) {
            const auto ua = std::size_t(a);
            if (!per[ua]) continue;
            const Real v = d[a];
            d[a] = v > half[ua] ? v - len[ua] : (v < -half[ua] ? v + len[ua] : v);
        }
        return d;
    };
    // The accept test is a coin flip for the branch predictor (about one candidate in five is
    // a neighbour), so candidates are first compacted without branches into a small buffer and
    // the callback runs over the buffer.
    constexpr std::size_t kBuffer = 64;
    std::array<std::size_t, kBuffer> bj;
    std::array<Vec<D>, kBuffer> bdx;
    std::array<Real, kBuffer> br2;
    // Particles of cells [lo, hi) of a row; `shift` is the image correction of the range (fast
    // path) or ignored (general path).
    auto scan = [&](std::size_t row, std::size_t lo, std::size_t hi, const Vec<D> &shift) {
        const std::size_t pe = start[row + hi];
        std::size_t p = start[row + lo];
        while (p < pe) {
            const std::size_t chunk = std::min(kBuffer, pe - p);
            std::size_t m = 0;
            if (fast) {
                for (std::size_t k = 0; k < chunk; ++k) {
                    const std::size_t j = order[p + k];
                    const Vec<D> dx = (xq - x[j]) + shift;
                    const Real r2 = norm2(dx);
                    bj[m] = j;
                    bdx[m] = dx;
                    br2[m] = r2;
                    m += r2 < r2max ? 1 : 0;
                }
            } else {
                for (std::size_t k = 0; k < chunk; ++k) {
                    const std::size_t j = order[p + k];
                    const Vec<D> dx = separation(x[j]);
                    const Real r2 = norm2(dx);
                    bj[m] = j;
                    bdx[m] = dx;
                    br2[m] = r2;
                    m += r2 < r2max ? 1 : 0;
                }
            }
            for (std::size_t k = 0; k < m; ++k) detail::report<D>(f, bj[k], bdx[k], br2[k]);
            p += chunk;
        }
    };
    // Offsets to visit along axis ua: all cells, or -reach..reach (clipped on open axes).
    auto range = [&](std::size_t ua, std::ptrdiff_t &lo, std::ptrdiff_t &hi) {
        const auto n = static_cast<std::ptrdiff_t>(m_n[ua]);
        const auto cc = static_cast<std::ptrdiff_t>(c[ua]);
        if (whole[ua]) {
            lo = -cc;
            hi = n - 1 - cc;
            return;
        }
        lo = -static_cast<std::ptrdiff_t>(reach[ua]);
        hi = static_cast<std::ptrdiff_t>(reach[ua]);
        if (!m_box.periodic[ua]) {
            lo = std::max(lo, -cc);
            hi = std::min(hi, n - 1 - cc);
        }
    };
    // Cell index at offset o, and the image correction of its particles: a cell reached by
    // wrapping below 0 holds particles near the top of the box (+L), above n - 1 near the bottom.
    auto wrap = [&](std::size_t ua, std::ptrdiff_t o, Real &corr) {
        const auto n = static_cast<std::ptrdiff_t>(m_n[ua]);
        std::ptrdiff_t v = static_cast<std::ptrdiff_t>(c[ua]) + o;
        corr = 0;
        if (v < 0) {
            v += n;
            corr = len[ua];
        } else if (v >= n) {
            v -= n;
            corr = -len[ua];
        }
        return static_cast<std::size_t>(v);
    };
    std::ptrdiff_t zlo, zhi, ylo, yhi, xlo, xhi;
    range(2, zlo, zhi);
    range(1, ylo, yhi);
    range(0, xlo, xhi);
    const auto nx = static_cast<std::ptrdiff_t>(m_n[0]);
    const auto cx = static_cast<std::ptrdiff_t>(c[0]);
    Vec<D> shift{};
    for (std::ptrdiff_t oz = zlo; oz <= zhi; ++oz) {
        const Real gz = gap(2, oz);
        const Real bz = budget - gz * gz;
        if (bz < 0) continue;
        Real sz = 0;
        const std::size_t iz = wrap(2, oz, sz);
        if constexpr (D > 2) shift[2] = sz;
        for (std::ptrdiff_t oy = ylo; oy <= yhi; ++oy) {
            const Real gy = gap(1, oy);
            const Real rem = bz - gy * gy;
            if (rem < 0) continue;
            Real sy = 0;
            const std::size_t row = (iz * m_n[1] + wrap(1, oy, sy)) * m_n[0];
            if constexpr (D > 1) shift[1] = sy;
            std::ptrdiff_t lo = xlo, hi = xhi;
            if (!whole[0]) {
                // Along x only the cells within sqrt(rem) of the query.
                const Real reach_x = std::sqrt(rem) * m_inv_side[0];
                const Real left = std::ceil(reach_x - frac[0] + Real(1e-9));
                const Real right = std::ceil(reach_x - (1 - frac[0]) + Real(1e-9));
                lo = std::max(lo, -static_cast<std::ptrdiff_t>(std::max<Real>(0, left)));
                hi = std::min(hi, static_cast<std::ptrdiff_t>(std::max<Real>(0, right)));
            }
            // Contiguous along x, split in two where a periodic row wraps.
            std::ptrdiff_t a0 = cx + lo, a1 = cx + hi + 1;
            if (a0 < 0) {
                shift[0] = len[0];
                scan(row, std::size_t(a0 + nx), std::size_t(nx), shift);
                a0 = 0;
            }
            if (a1 > nx) {
                shift[0] = -len[0];
                scan(row, 0, std::size_t(a1 - nx), shift);
                a1 = nx;
            }
            shift[0] = 0;
            scan(row, std::size_t(a0), std::size_t(a1), shift);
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
