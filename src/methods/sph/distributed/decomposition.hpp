#pragma once
// Domain decomposition of the SPH particles over the ranks: a Morton (Z-order) space-filling
// curve over a fine grid of the box (Warren & Salmon, "A parallel hashed oct-tree N-body
// algorithm", Supercomputing 1993), cut into one contiguous range of keys per rank, balanced
// by the work each particle measured in the last step (its density neighbour candidates).  The
// key is a function of the position alone, so it also orders the particles on every rank the
// same way, whichever rank holds them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <mpi.h>

#include "distributed/comm.hpp"
#include "particula/core/box.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph::distributed {

/// Bits of the key per axis: 62 in 1D, 31 in 2D, 21 in 3D.
template <int D>
inline constexpr int key_bits = D == 1 ? 62 : (D == 2 ? 31 : 21);

/// The Morton key of a position: its cell on a 2^key_bits grid per axis, bits interleaved
/// (axis 0 lowest).  Positions outside the box (and NaN) are clamped into it.
template <int D>
std::uint64_t morton_key(const Vec<D> &x, const Box<D> &box) {
    constexpr int bits = key_bits<D>;
    constexpr Real cells = Real(std::uint64_t(1) << bits);
    std::array<std::uint64_t, D> q{};
    for (int a = 0; a < D; ++a) {
        Real t = (x[a] - box.lo[a]) / box.length(a) * cells;
        if (!(t >= 0)) t = 0;
        if (t > cells - 1) t = cells - 1;
        q[std::size_t(a)] = static_cast<std::uint64_t>(t);
    }
    if constexpr (D == 1) return q[0];
    std::uint64_t key = 0;
    for (int b = bits - 1; b >= 0; --b)
        for (int a = D - 1; a >= 0; --a) key = (key << 1) | ((q[std::size_t(a)] >> b) & 1u);
    return key;
}

/// The ranges of keys: rank r holds the particles with keys in [split[r], split[r+1]).
class Decomposition {
public:
    /// Buckets of the work histogram that places the cuts (the top bits of the key).
    static constexpr int bucket_bits = 16;

    int owner(std::uint64_t key) const {
        const auto it = std::upper_bound(m_split.begin() + 1, m_split.end() - 1, key);
        return int(it - (m_split.begin() + 1));
    }
    std::size_t rebalances() const { return m_rebalances; }
    /// The cuts and the count of rebalances, for checkpoints.
    const std::vector<std::uint64_t> &cuts() const { return m_split; }
    void restore(std::vector<std::uint64_t> cuts, std::size_t rebalances) {
        m_split = std::move(cuts);
        m_rebalances = rebalances;
    }
    /// Rank r's keys are [first_key(r), end_key(r)).
    std::uint64_t first_key(int r) const {
        return std::size_t(r) + 1 < m_split.size() ? m_split[std::size_t(r)] : 0;
    }
    std::uint64_t end_key(int r) const {
        return std::size_t(r) + 1 < m_split.size() ? m_split[std::size_t(r) + 1]
                                                   : ~std::uint64_t(0);
    }

    /// New cuts from the keys of this rank's particles and their work (collective): the work
    /// is summed in 2^16 buckets of the curve over all ranks, and rank r's range starts at the
    /// bucket where the running sum passes r/R of the total.  Integers, so the cuts are the
    /// same on every rank.
    template <int D>
    void rebalance(const std::vector<std::uint64_t> &keys, const std::vector<std::uint64_t> &work) {
        constexpr int shift = D * key_bits<D> - bucket_bits;
        constexpr std::size_t buckets = std::size_t(1) << bucket_bits;
        std::vector<std::uint64_t> hist(buckets, 0);
        for (std::size_t i = 0; i < keys.size(); ++i) hist[keys[i] >> shift] += work[i];
        MPI_Allreduce(MPI_IN_PLACE, hist.data(), int(buckets), MPI_UINT64_T, MPI_SUM,
                      MPI_COMM_WORLD);
        std::uint64_t total = 0;
        for (auto w : hist) total += w;
        const int ranks = world_size();
        m_split.assign(std::size_t(ranks) + 1, 0);
        m_split.back() = ~std::uint64_t(0);
        std::uint64_t running = 0;
        int next = 1;
        for (std::size_t b = 0; b < buckets && next < ranks; ++b) {
            // The first bucket whose start has at least next/R of the work before it.
            while (next < ranks && running * std::uint64_t(ranks) >= total * std::uint64_t(next))
                m_split[std::size_t(next++)] = std::uint64_t(b) << shift;
            running += hist[b];
        }
        while (next < ranks) m_split[std::size_t(next++)] = m_split.back();
        ++m_rebalances;
    }

private:
    std::vector<std::uint64_t> m_split{0, ~std::uint64_t(0)};
    std::size_t m_rebalances = 0;
};

} // namespace particula::sph::distributed
