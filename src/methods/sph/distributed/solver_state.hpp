#pragma once
// Checkpoints of the distributed solver (included by solver.hpp): one rank's part of the run.
// The sums of a step run in the order of the array kept since the last rebuild and of the
// Verlet lists over it, so that order is saved as it is (the particles and the halo, every
// column, the lists, which of the entries this rank computes), with what the halo was chosen
// with (the particles sent to each rank and their h and positions then, the reach, the
// margin, the skin) and the cuts of the curve.  A solver built from the same case on the same
// number of ranks and loaded with each rank's part steps on as the saved one would have.
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "distributed/solver.hpp"
#include "engine/particles_state.hpp"
#include "particula/io/state.hpp"

namespace particula::sph::distributed {

template <int D, class K>
void Solver<D, K>::save_state(io::StateWriter &w) const {
    w.value("mpi.counts", std::array<std::size_t, 3>{m_total, m_own, m_n});
    engine::save_columns(w, m_p);
    m_cache.save_lists(w);
    m_cache.save_force_neighbours(w);
    w.array("mpi.computed", m_cache.computed);
    w.array("sph.source", m_source);
    w.array("mpi.cuts", m_dec.cuts());
    w.value("mpi.rebalances", m_dec.rebalances());
    w.array("mpi.work", m_work);
    std::vector<std::size_t> sent_count, sent;
    for (const auto &to : m_sent) {
        sent_count.push_back(to.size());
        sent.insert(sent.end(), to.begin(), to.end());
    }
    w.array("mpi.sent_count", sent_count);
    w.array("mpi.sent", sent);
    w.array("mpi.own_slot", m_own_slot);
    w.array("mpi.halo_slot", m_halo_slot);
    w.array("mpi.halo_from", m_halo_from);
    w.array("mpi.h_sent", m_h_sent);
    w.array("mpi.x_ref", m_x_ref);
    w.array("mpi.reach_of", m_reach_of);
    w.value("mpi.reals",
            std::array<Real, 7>{m_margin, m_skin, m_disp, m_t, m_dt_next, m_h_fixed, m_imbalance});
    w.value("mpi.flags", std::array<bool, 2>{m_merged, m_rho_evolved});
    w.value("sph.step", m_step);
    w.value("mpi.step_stats", m_stats);
    w.value("mpi.comm_stats", m_comm);
}

template <int D, class K>
void Solver<D, K>::load_state(io::StateReader &r) {
    const auto counts = r.value<std::array<std::size_t, 3>>("mpi.counts");
    if (counts[0] != m_total)
        throw InputError(fmt::format("sph: the checkpoint holds a run of {} particles, the case {}",
                                     counts[0], m_total));
    m_own = counts[1];
    m_n = counts[2];
    engine::load_columns(r, m_p);
    if (m_p.x.size() != m_n || m_p.id.size() != m_n || m_own > m_n)
        throw InputError("sph: the checkpoint's particle columns do not match its counts");
    m_cache.load_lists(r);
    m_cache.load_force_neighbours(r, m_n);
    r.array_into("mpi.computed", m_cache.computed);
    r.array_into("sph.source", m_source);
    auto cuts = r.array<std::uint64_t>("mpi.cuts");
    if (cuts.size() != std::size_t(world_size()) + 1)
        throw InputError("sph: the checkpoint's cuts are not those of this number of ranks");
    m_dec.restore(std::move(cuts), r.value<std::size_t>("mpi.rebalances"));
    r.array_into("mpi.work", m_work, m_own);
    const auto sent_count = r.array<std::size_t>("mpi.sent_count");
    const auto sent = r.array<std::size_t>("mpi.sent");
    m_sent.assign(sent_count.size(), {});
    std::size_t begin = 0;
    for (std::size_t to = 0; to < sent_count.size(); ++to) {
        if (sent_count[to] > sent.size() - begin)
            throw InputError("sph: the checkpoint's halo lists do not match their counts");
        m_sent[to].assign(sent.begin() + std::ptrdiff_t(begin),
                          sent.begin() + std::ptrdiff_t(begin + sent_count[to]));
        begin += sent_count[to];
    }
    r.array_into("mpi.own_slot", m_own_slot);
    r.array_into("mpi.halo_slot", m_halo_slot);
    r.array_into("mpi.halo_from", m_halo_from);
    r.array_into("mpi.h_sent", m_h_sent);
    r.array_into("mpi.x_ref", m_x_ref);
    r.array_into("mpi.reach_of", m_reach_of);
    const auto reals = r.value<std::array<Real, 7>>("mpi.reals");
    m_margin = reals[0];
    m_skin = reals[1];
    m_disp = reals[2];
    m_t = reals[3];
    m_dt_next = reals[4];
    m_h_fixed = reals[5];
    m_imbalance = reals[6];
    const auto flags = r.value<std::array<bool, 2>>("mpi.flags");
    m_merged = flags[0];
    m_rho_evolved = flags[1];
    m_step = r.value<long>("sph.step");
    m_stats = r.value<engine::StepStats>("mpi.step_stats");
    m_comm = r.value<CommStats>("mpi.comm_stats");
    // Each rank's share of the median's sample is counted again at the next step.
    m_sample_counts.clear();
}

} // namespace particula::sph::distributed
