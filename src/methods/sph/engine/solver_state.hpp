#pragma once
// Checkpoints of the SPH solver: every column of engine::Particles (walked by for_each_column,
// so that a new column is saved with the others), the Verlet lists of the neighbour cache, and
// the scalars that carry from step to step.  Included by solver.hpp after the class.
#include <array>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "engine/particles_state.hpp"
#include "engine/solver.hpp"
#include "particula/io/state.hpp"

namespace particula::sph {

template <int D, class K, class S>
void Solver<D, K, S>::save_state(io::StateWriter &w) const {
    w.value("sph.particles", m_n);
    engine::save_columns(w, m_p);
    m_cache.save_lists(w);
    m_cache.save_force_neighbours(w);
    w.value("sph.time", m_t);
    w.value("sph.dt_next", m_dt_next);
    w.value("sph.step", m_step);
    w.value("sph.h_fixed", m_h_fixed);
    w.value("sph.sort_pending", m_sort_pending);
    w.value("sph.rho_evolved", m_rho_evolved);
    w.value("sph.work", std::array<std::size_t, 3>{m_updates, m_lists_refreshed, m_sorted_at});
    m_bins.save_state(w);
    w.array("sph.source", m_source); // the first step of a block walks it before rebuilding it
    const bool between_blocks = m_set.time_steps == TimeSteps::individual && !m_bins.open();
    m_cache.save_kept(w, between_blocks ? m_n : 0);
}

template <int D, class K, class S>
void Solver<D, K, S>::load_state(io::StateReader &r) {
    const auto n = r.value<std::size_t>("sph.particles");
    m_n = n;
    engine::load_columns(r, m_p);
    if (m_p.x.size() != m_n || m_p.id.size() != m_n)
        throw InputError("sph: the checkpoint's particle columns do not match its count");
    m_cache.load_lists(r);
    m_cache.load_force_neighbours(r, m_n);
    m_t = r.value<Real>("sph.time");
    m_dt_next = r.value<Real>("sph.dt_next");
    m_step = r.value<long>("sph.step");
    m_h_fixed = r.value<Real>("sph.h_fixed");
    m_sort_pending = r.value<bool>("sph.sort_pending");
    m_rho_evolved = r.value<bool>("sph.rho_evolved");
    const auto work = r.value<std::array<std::size_t, 3>>("sph.work");
    m_updates = work[0];
    m_lists_refreshed = work[1];
    m_sorted_at = work[2];
    m_bins.load_state(r);
    r.array_into("sph.source", m_source);
    m_cache.load_kept(r);
}

} // namespace particula::sph
