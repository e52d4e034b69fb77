#pragma once
// Checkpoints of the particle columns, shared by the serial and the distributed solver: the
// number of columns, then each column in the order of Particles::for_each_column.
#include <cstddef>

#include <fmt/format.h>

#include "engine/particles.hpp"
#include "particula/core/error.hpp"
#include "particula/io/state.hpp"

namespace particula::sph::engine {

template <int D>
void save_columns(io::StateWriter &w, const Particles<D> &p) {
    w.value("sph.columns", Particles<D>::column_count);
    std::size_t k = 0;
    const_cast<Particles<D> &>(p).for_each_column(
        [&](const auto &col) { w.array(fmt::format("sph.column.{}", k++), col); });
}

/// Reads what save_columns wrote; refuses a checkpoint of another column layout.
template <int D>
void load_columns(io::StateReader &r, Particles<D> &p) {
    const auto columns = r.value<std::size_t>("sph.columns");
    if (columns != Particles<D>::column_count)
        throw InputError(fmt::format("sph: the checkpoint holds {} particle columns, this "
                                     "version {}",
                                     columns, Particles<D>::column_count));
    std::size_t k = 0;
    p.for_each_column([&](auto &col) { r.array_into(fmt::format("sph.column.{}", k++), col); });
}

} // namespace particula::sph::engine
