#pragma once
// The particle columns as bytes: which columns travel (a bit per column, in the order of
// Particles::for_each_column), packing the entries of a list of particles column by column,
// unpacking them into given places, and selecting or permuting the entries of every column.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "distributed/comm.hpp"
#include "engine/particles.hpp"

namespace particula::sph::distributed {

using ColumnMask = std::uint32_t;

/// The columns with any of the roles, and of those the non-empty ones on some rank
/// (collective: a rank without particles sends the columns the others use).
template <int D>
ColumnMask columns_with(engine::Particles<D> &p, unsigned roles) {
    ColumnMask mask = 0;
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        if ((engine::roles_of<decltype(col)> & roles) != 0 && !col.empty()) mask |= 1u << k;
        ++k;
    });
    return or_all(mask);
}

/// The columns with any of the roles, empty or not (no communication).
template <int D>
ColumnMask columns_with_role(engine::Particles<D> &p, unsigned roles) {
    ColumnMask mask = 0;
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        if ((engine::roles_of<decltype(col)> & roles) != 0) mask |= 1u << k;
        ++k;
    });
    return mask;
}

/// The bit of each column named by its member, for masks made by hand.
template <int D, class Col>
ColumnMask column_bit(engine::Particles<D> &p, const Col &member) {
    ColumnMask bit = 0;
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        if (static_cast<const void *>(&col) == static_cast<const void *>(&member)) bit = 1u << k;
        ++k;
    });
    return bit;
}

/// Bytes per particle of the columns in the mask.
template <int D>
std::size_t record_bytes(engine::Particles<D> &p, ColumnMask mask) {
    std::size_t bytes = 0;
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        using T = typename std::remove_cvref_t<decltype(col)>::value_type;
        if ((mask >> k++) & 1u) bytes += sizeof(T);
    });
    return bytes;
}

/// Appends the entries at `index` of every column in the mask (entry index[k] of column c is
/// at slot(index[k])), column after column.
template <int D, class Slot>
void pack(engine::Particles<D> &p, ColumnMask mask, const std::vector<std::size_t> &index,
          Slot slot, std::vector<char> &out) {
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        using T = typename std::remove_cvref_t<decltype(col)>::value_type;
        if (((mask >> k++) & 1u) == 0) return;
        const std::size_t at = out.size();
        out.resize(at + index.size() * sizeof(T));
        char *dst = out.data() + at;
        for (std::size_t m = 0; m < index.size(); ++m, dst += sizeof(T))
            std::memcpy(dst, &col[slot(index[m])], sizeof(T));
    });
}

/// Writes `count` packed entries (as pack wrote them) of every column in the mask to the
/// entries place(0), ..., place(count - 1); returns the bytes read.
template <int D, class Place>
std::size_t unpack(engine::Particles<D> &p, ColumnMask mask, const char *src, std::size_t count,
                   Place place) {
    const char *start = src;
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        using T = typename std::remove_cvref_t<decltype(col)>::value_type;
        if (((mask >> k++) & 1u) == 0) return;
        for (std::size_t m = 0; m < count; ++m, src += sizeof(T))
            std::memcpy(&col[place(m)], src, sizeof(T));
    });
    return std::size_t(src - start);
}

/// Sizes every column in the mask to n entries and empties the columns outside it.
template <int D>
void resize_columns(engine::Particles<D> &p, ColumnMask mask, std::size_t n) {
    unsigned k = 0;
    p.for_each_column([&](auto &col) {
        if ((mask >> k++) & 1u)
            col.resize(n);
        else
            col.clear();
    });
}

/// new[i] = old[from[i]] in every column that holds `size` entries; the others are emptied.
template <int D>
void select(engine::Particles<D> &p, std::size_t size, const std::vector<std::size_t> &from) {
    p.for_each_column([&](auto &col) {
        using T = typename std::remove_cvref_t<decltype(col)>::value_type;
        if (col.size() != size) {
            col.clear();
            return;
        }
        std::vector<T> out(from.size());
        for (std::size_t i = 0; i < from.size(); ++i) out[i] = col[from[i]];
        col.swap(out);
    });
}

} // namespace particula::sph::distributed
