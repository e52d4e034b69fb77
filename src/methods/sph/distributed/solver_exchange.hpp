#pragma once
// The distributed solver's exchanges (included by solver.hpp): migration of the particles to
// the rank of their key, the halo before the density loop and its refresh after it.
#include "distributed/solver.hpp"

namespace particula::sph::distributed {

namespace detail {

/// The permutation that orders the first `count` particles by (key, identifier).
template <int D>
std::vector<std::size_t> key_order(const engine::Particles<D> &p, std::size_t count,
                                   const Box<D> &box) {
    std::vector<std::uint64_t> key(count);
    for (std::size_t i = 0; i < count; ++i) key[i] = morton_key<D>(p.x[i], box);
    std::vector<std::size_t> perm(count);
    std::iota(perm.begin(), perm.end(), std::size_t(0));
    std::sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) {
        return key[a] != key[b] ? key[a] < key[b] : p.id[a] < p.id[b];
    });
    return perm;
}

/// Unpacks what every rank sent (records of the mask) into the entries place(0), place(1),
/// ... in the order of the sending ranks; returns the count.
template <int D, class Place>
std::size_t unpack_all(engine::Particles<D> &p, ColumnMask mask, const Received &got, Place place) {
    const std::size_t record = record_bytes(p, mask);
    std::size_t done = 0;
    for (std::size_t s = 0; s + 1 < got.offset.size(); ++s) {
        const std::size_t count = (got.offset[s + 1] - got.offset[s]) / record;
        unpack(p, mask, got.bytes.data() + got.offset[s], count,
               [&](std::size_t m) { return place(done + m); });
        done += count;
    }
    return done;
}

} // namespace detail

template <int D, class K>
bool Solver<D, K>::needs_rebuild() {
    // The bounds of the Verlet lists (the engine rebuilds them past a quarter of the skin,
    // from the same displacements) and of the halo's margin for the growth of h; and, in the
    // same reduction, the work of the last step for the balance.
    std::array<Real, 4> most{0, 0, 0, 0};
    const bool kept = m_merged && m_skin > 0;
    for (std::size_t k = 0; kept && k < m_own; ++k) {
        const std::size_t i = m_own_slot[k];
        most[0] = std::max(most[0], norm2(m_box.separation(m_p.x[i], m_x_ref[k])));
        most[1] = std::max(most[1], m_p.h[i] / m_h_sent[k]);
    }
    std::uint64_t mine = 0;
    for (std::size_t k = 0; k < m_own; ++k) mine += m_work[k];
    most[2] = most[3] = Real(mine);
    most = max_and_sum_all(most);
    m_work_most = std::uint64_t(most[2]);
    m_work_total = std::uint64_t(most[3]);
    if (!kept) return true;
    m_disp = std::sqrt(most[0]);
    return 4 * m_disp > m_skin || most[1] > Real(1.1);
}

template <int D, class K>
void Solver<D, K>::measure_balance(bool may_rebalance) {
    const std::uint64_t total = m_work_total, most = m_work_most;
    const int ranks = world_size();
    m_imbalance = total > 0 ? Real(most) * Real(ranks) / Real(total) : 1;
    if (!may_rebalance || ranks == 1 || !(m_imbalance > m_set.rebalance_imbalance)) return;
    std::vector<std::uint64_t> keys(m_own);
    for (std::size_t k = 0; k < m_own; ++k) keys[k] = morton_key<D>(m_p.x[own(k)], m_box);
    m_dec.template rebalance<D>(keys, m_work);
}

template <int D, class K>
void Solver<D, K>::migrate() {
    const auto ranks = std::size_t(world_size());
    const int me = world_rank();
    std::vector<std::vector<std::size_t>> out(ranks);
    std::vector<std::size_t> stay;
    for (std::size_t i = 0; i < m_own; ++i) {
        const int r = m_dec.owner(morton_key<D>(m_p.x[i], m_box));
        (r == me ? stay : out[std::size_t(r)]).push_back(i);
    }
    const ColumnMask mask = columns_with(m_p, engine::sorted);
    auto &send = m_exchange.buffers();
    auto same = [](std::size_t i) { return i; };
    for (std::size_t r = 0; r < ranks; ++r) {
        if (!out[r].empty()) pack(m_p, mask, out[r], same, send[r]);
        m_comm.migrated += out[r].size();
    }
    m_comm.bytes_sent += m_exchange.bytes();
    const Received &got = m_exchange.run();
    select(m_p, m_own, stay);
    const std::size_t kept = stay.size();
    const std::size_t arrived =
        (got.offset.back()) / std::max<std::size_t>(1, record_bytes(m_p, mask));
    resize_columns(m_p, mask, kept + arrived);
    detail::unpack_all(m_p, mask, got, [&](std::size_t m) { return kept + m; });
    m_own = m_n = kept + arrived;
    m_sample_counts.clear();
}

template <int D, class K>
void Solver<D, K>::receive_halo(Real search_h, Real widen, Real h_cell) {
    const Real support = K::support;
    m_margin = Real(1.25) * widen;
    // Between rebuilds a particle and its neighbours close in by up to half the skin.
    m_skin = m_set.verlet_skin * support * h_cell;
    m_disp = 0;
    // Each particle's gather radius for this halo; the reach of each of this rank's boxes is
    // the largest of its particles'.
    std::vector<Real> radius(m_own);
    for (std::size_t i = 0; i < m_own; ++i)
        radius[i] =
            support * std::min(search_h, m_margin * engine::gather_factor * m_p.h[i]) + m_skin;
    const int me_rank = world_rank();
    std::vector<std::size_t> cell;
    const auto mine = cell_boxes<D>(m_p.x, radius, m_own, m_box, m_dec.first_key(me_rank),
                                    m_dec.end_key(me_rank), cells_per_rank, &cell);
    m_reach_of.resize(m_own);
    for (std::size_t i = 0; i < m_own; ++i) m_reach_of[i] = mine[cell[i]].reach;
    const auto regions = all_regions(mine);
    const auto ranks = std::size_t(world_size()), me = std::size_t(me_rank);
    // Each rank's boxes together, to pass over the ranks out of reach at once.
    std::vector<Region<D>> hull(ranks);
    for (std::size_t r = 0; r < ranks; ++r)
        if (!regions[r].empty()) hull[r] = enclosing(regions[r]);
    m_sent.assign(ranks, {});
    m_h_sent.assign(m_p.h.begin(), m_p.h.begin() + std::ptrdiff_t(m_own));
    m_x_ref.assign(m_p.x.begin(), m_p.x.begin() + std::ptrdiff_t(m_own));
    // The neighbouring ranks, listed once: those whose boxes together lie within the larger
    // reach of this rank's boxes together (no particle of it is nearer to another rank's box
    // than its own enclosing box is).
    const Real most_reach = m_margin * support * engine::max_h(m_p, m_own) + m_skin;
    std::vector<std::size_t> neighbours;
    for (std::size_t r = 0; r < ranks; ++r) {
        const Real reach = Real(1.02) * std::max(hull[r].reach, most_reach);
        if (r != me && hull[r].occupied != 0 && hull[me].occupied != 0 &&
            distance2(hull[me], hull[r], m_box) < reach * reach)
            neighbours.push_back(r);
    }
    for (std::size_t i = 0; i < m_own; ++i) {
        const Real own_reach = m_margin * support * m_p.h[i] + m_skin;
        // A little wider than needed: a particle too many changes no sum.
        auto near = [&](const Region<D> &b) {
            const Real reach = Real(1.01) * std::max(b.reach, own_reach);
            return distance2(m_p.x[i], b, m_box) < reach * reach;
        };
        for (const std::size_t r : neighbours) {
            if (!near(hull[r])) continue;
            if (std::any_of(regions[r].begin(), regions[r].end(), near)) m_sent[r].push_back(i);
        }
    }
    const ColumnMask mask = column_bit(m_p, m_p.x) | column_bit(m_p, m_p.v) |
                            column_bit(m_p, m_p.m) | column_bit(m_p, m_p.id);
    auto &send = m_exchange.buffers();
    auto same = [](std::size_t i) { return i; };
    for (std::size_t r = 0; r < ranks; ++r)
        if (!m_sent[r].empty()) pack(m_p, mask, m_sent[r], same, send[r]);
    m_comm.bytes_sent += m_exchange.bytes();
    ++m_comm.halo_rounds;
    const Received &got = m_exchange.run();
    const std::size_t halo = got.offset.back() / record_bytes(m_p, mask);
    m_halo_from.resize(ranks);
    for (std::size_t r = 0; r < ranks; ++r)
        m_halo_from[r] = (got.offset[r + 1] - got.offset[r]) / record_bytes(m_p, mask);
    m_n = m_own + halo;
    resize_columns(m_p, columns_with(m_p, engine::sorted), m_n);
    detail::unpack_all(m_p, mask, got, [&](std::size_t m) { return m_own + m; });
    // One order for the particles and the halo: the cell list reports each cell's particles
    // in it, whichever rank they belong to.
    const auto perm = detail::key_order(m_p, m_n, m_box);
    select(m_p, m_n, perm);
    m_own_slot.resize(m_own);
    m_halo_slot.resize(halo);
    m_cache.computed.assign(m_n, 0);
    for (std::size_t k = 0; k < m_n; ++k) {
        if (perm[k] < m_own) {
            m_own_slot[perm[k]] = k;
            m_cache.computed[k] = 1;
        } else {
            m_halo_slot[perm[k] - m_own] = k;
        }
    }
    // New indices: the Verlet lists are built again.
    m_cache.invalidate();
    m_merged = true;
}

template <int D, class K>
bool Solver<D, K>::halo_covered() const {
    // Every particle within a gather of one of this rank's particles was, at the rebuild,
    // within that gather plus twice the displacement since of the particle's box.
    for (std::size_t k = 0; k < m_own; ++k) {
        const std::size_t i = m_own_slot[k];
        if (m_cache.kept_radius(i) + 2 * m_disp > m_reach_of[k]) return false;
        if (m_p.h[i] > m_margin * m_h_sent[k]) return false;
    }
    return true;
}

template <int D, class K>
void Solver<D, K>::refresh_halo(ColumnMask mask) {
    const auto ranks = std::size_t(world_size());
    auto &send = m_exchange.buffers();
    auto slot = [&](std::size_t i) { return m_own_slot[i]; };
    for (std::size_t r = 0; r < ranks; ++r)
        if (!m_sent[r].empty()) pack(m_p, mask, m_sent[r], slot, send[r]);
    m_comm.bytes_sent += m_exchange.bytes();
    // The same particles as at the rebuild come from each rank: the counts are known.
    const std::size_t record = record_bytes(m_p, mask);
    m_refresh_bytes.resize(ranks);
    for (std::size_t r = 0; r < ranks; ++r) m_refresh_bytes[r] = int(m_halo_from[r] * record);
    const Received &got = m_exchange.run(&m_refresh_bytes);
    detail::unpack_all(m_p, mask, got, [&](std::size_t m) { return m_halo_slot[m]; });
}

template <int D, class K>
void Solver<D, K>::drop_halo() {
    engine::drop_ghosts(m_p, m_n);
    if (!m_merged) return;
    select(m_p, m_n, m_own_slot);
    m_n = m_own;
    m_cache.computed.clear();
    m_merged = false;
}

} // namespace particula::sph::distributed
