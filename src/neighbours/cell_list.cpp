#include "particula/neighbours/cell_list.hpp"

#include <fmt/format.h>

namespace particula::neighbours {

template <int D>
void CellList<D>::build(std::span<const Vec<D>> x, const Box<D> &box, Real cell_size) {
    if (!(cell_size > 0) || !std::isfinite(cell_size))
        throw InputError(
            fmt::format("cell list: the cell size must be positive and finite, got {}", cell_size));
    m_x = x;
    m_box = box;
    const std::size_t np = x.size();

    // Cells per axis: the largest count whose side still exceeds cell_size, with a relative
    // margin of 1e-8 so that rounding of positions never puts two points closer than cell_size
    // two cells apart.  The count is computed in Real so that a tiny cell size cannot overflow.
    std::array<Real, 3> n{1, 1, 1};
    Real total = 1;
    for (int a = 0; a < D; ++a) {
        const Real len = box.length(a);
        n[std::size_t(a)] = std::max<Real>(1, std::floor(len / (cell_size * (1 + Real(1e-8)))));
        total *= n[std::size_t(a)];
    }
    // More cells than a few per particle only costs memory and empty-cell visits: coarsen.
    const Real cap = std::max<Real>(64, 4 * Real(np));
    // An axis pinned at one cell cannot shrink further, so repeat over the remaining axes.
    for (int pass = 0; pass < D + 1 && total > cap; ++pass) {
        int free_axes = 0;
        for (int a = 0; a < D; ++a) free_axes += n[std::size_t(a)] > 1 ? 1 : 0;
        const Real shrink = std::pow(cap / total, Real(1) / Real(free_axes));
        total = 1;
        for (int a = 0; a < D; ++a) {
            n[std::size_t(a)] = std::max<Real>(1, std::floor(n[std::size_t(a)] * shrink));
            total *= n[std::size_t(a)];
        }
    }
    std::size_t ncells = 1;
    for (int a = 0; a < 3; ++a) {
        const auto ua = std::size_t(a);
        m_n[ua] = static_cast<std::size_t>(n[ua]);
        ncells *= m_n[ua];
        if (a < D) {
            m_length[ua] = box.length(a);
            m_side[ua] = m_length[ua] / n[ua];
            m_inv_side[ua] = n[ua] / m_length[ua];
        }
    }

    // Counting sort of the particles by cell; stable, so a cell lists its particles by index.
    m_cell.resize(np);
    m_order.resize(np);
    m_start.assign(ncells + 1, 0);
    for (std::size_t i = 0; i < np; ++i) {
        for (int a = 0; a < D; ++a)
            if (!std::isfinite(x[i][a]))
                throw RunError(fmt::format(
                    "cell list: particle {} has a non-finite coordinate {} = {}", i, a, x[i][a]));
        const std::size_t c = cell_of(x[i]);
        m_cell[i] = c;
        ++m_start[c + 1];
    }
    for (int a = 0; a < 3; ++a) m_inside[std::size_t(a)] = a < D && box.periodic[std::size_t(a)];
    for (std::size_t i = 0; i < np; ++i)
        for (int a = 0; a < D; ++a)
            if (!(x[i][a] >= box.lo[a] && x[i][a] < box.hi[a])) m_inside[std::size_t(a)] = false;
    for (std::size_t c = 0; c < ncells; ++c) m_start[c + 1] += m_start[c];
    // m_start[c] is advanced while filling and restored afterwards by a shift.
    for (std::size_t i = 0; i < np; ++i) m_order[m_start[m_cell[i]]++] = i;
    for (std::size_t c = ncells; c > 0; --c) m_start[c] = m_start[c - 1];
    m_start[0] = 0;
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

} // namespace particula::neighbours
