#pragma once
// The few MPI operations the distributed SPH solver needs, over MPI_COMM_WORLD: reductions of
// one value, an exchange of byte buffers between every pair of ranks (MPI_Alltoallv) and the
// collective form of a RunError (a failure on one rank stops every rank with its message).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <mpi.h>

#include "particula/core/error.hpp"
#include "particula/core/types.hpp"

namespace particula::sph::distributed {

inline int world_rank() {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}
inline int world_size() {
    int s = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &s);
    return s;
}

/// Minimum and maximum over the ranks (exact: no rounding, so every rank gets the same value).
inline Real min_all(Real v) {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    return v;
}
inline Real max_all(Real v) {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return v;
}
/// Each of the values replaced by its maximum over the ranks.
inline void max_all_n(Real *values, int count) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}
/// Sum of integers over the ranks (exact).
inline std::uint64_t sum_all(std::uint64_t v) {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    return v;
}
inline std::uint64_t max_all_u(std::uint64_t v) {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
    return v;
}
inline std::uint32_t or_all(std::uint32_t v) {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_UINT32_T, MPI_BOR, MPI_COMM_WORLD);
    return v;
}

/// Whether the flag holds on any rank.
inline bool any_all(bool flag) {
    int v = flag ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return v != 0;
}

/// What every rank received from the others: the bytes of rank s at
/// bytes[offset[s], offset[s+1]).
struct Received {
    std::vector<char> bytes;
    std::vector<std::size_t> offset;
};

/// Sends send[r] to rank r (nothing to itself) and receives from every rank, with the byte
/// counts exchanged first (MPI_Alltoall, then MPI_Alltoallv).  Counts per pair of ranks must
/// fit an int (2 GiB).  The buffers are kept from one exchange to the next, so that the
/// exchanges of every step allocate (and fault in) no memory once they have reached their size.
class Exchange {
public:
    /// The buffers to fill, one per rank, emptied (their capacity kept).
    std::vector<std::vector<char>> &buffers() {
        m_send.resize(std::size_t(world_size()));
        for (auto &b : m_send) b.clear();
        return m_send;
    }
    /// Bytes in the buffers.
    std::size_t bytes() const {
        std::size_t total = 0;
        for (const auto &b : m_send) total += b.size();
        return total;
    }
    /// Exchanges the buffers; what came is valid until the next exchange.  With `receive`
    /// (the bytes each rank sends this one, known from an earlier exchange of the same
    /// particles) the counts are not exchanged first.
    const Received &run(const std::vector<int> *receive = nullptr) {
        const auto ranks = std::size_t(world_size());
        m_scount.assign(ranks, 0);
        if (receive != nullptr)
            m_rcount = *receive;
        else
            m_rcount.assign(ranks, 0);
        m_sdispl.assign(ranks + 1, 0);
        m_rdispl.assign(ranks + 1, 0);
        for (std::size_t r = 0; r < ranks; ++r) {
            const std::size_t bytes = m_send[r].size();
            if (bytes > std::size_t(INT32_MAX))
                throw RunError("sph: more than 2 GiB of particles for one rank in one exchange");
            m_scount[r] = int(bytes);
        }
        if (receive == nullptr)
            MPI_Alltoall(m_scount.data(), 1, MPI_INT, m_rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
        for (std::size_t r = 0; r < ranks; ++r) {
            m_sdispl[r + 1] = m_sdispl[r] + m_scount[r];
            m_rdispl[r + 1] = m_rdispl[r] + m_rcount[r];
        }
        m_packed.resize(std::size_t(m_sdispl.back()));
        for (std::size_t r = 0; r < ranks; ++r)
            std::copy(m_send[r].begin(), m_send[r].end(), m_packed.begin() + m_sdispl[r]);
        m_got.bytes.resize(std::size_t(m_rdispl.back()));
        MPI_Alltoallv(m_packed.data(), m_scount.data(), m_sdispl.data(), MPI_BYTE,
                      m_got.bytes.data(), m_rcount.data(), m_rdispl.data(), MPI_BYTE,
                      MPI_COMM_WORLD);
        m_got.offset.assign(m_rdispl.begin(), m_rdispl.end());
        return m_got;
    }

private:
    std::vector<std::vector<char>> m_send;
    std::vector<int> m_scount, m_rcount, m_sdispl, m_rdispl;
    std::vector<char> m_packed;
    Received m_got;
};

/// Runs f on every rank; a RunError on any of them is thrown on all, with the message of the
/// lowest rank that failed, so that no rank waits in a collective call for one that left.
/// Then, in the same reduction, whether holds() is true on every rank.
template <class F, class Holds>
bool collectively_all(F &&f, Holds &&holds) {
    std::string message;
    std::array<int, 2> failed_held{world_size(), 1};
    try {
        f();
        failed_held[1] = holds() ? 1 : 0;
    } catch (const RunError &e) {
        message = e.what();
        failed_held[0] = world_rank();
    }
    MPI_Allreduce(MPI_IN_PLACE, failed_held.data(), 2, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    const int failed = failed_held[0];
    if (failed == world_size()) return failed_held[1] == 1;
    int length = int(message.size());
    MPI_Bcast(&length, 1, MPI_INT, failed, MPI_COMM_WORLD);
    message.resize(std::size_t(length));
    MPI_Bcast(message.data(), length, MPI_CHAR, failed, MPI_COMM_WORLD);
    throw RunError(message);
}
template <class F>
void collectively(F &&f) {
    collectively_all(std::forward<F>(f), [] { return true; });
}

/// The largest of each value over the ranks but the last, which is summed, in one reduction
/// (a few values: MPI reduces them in one piece).  The sum is of integers held exactly in
/// doubles (below 2^53), so that every rank gets the same value whatever the order.
template <std::size_t N>
std::array<Real, N> max_and_sum_all(std::array<Real, N> v) {
    static MPI_Op op = MPI_OP_NULL;
    if (op == MPI_OP_NULL)
        MPI_Op_create(
            [](void *in, void *inout, int *len, MPI_Datatype *) {
                const Real *a = static_cast<const Real *>(in);
                Real *b = static_cast<Real *>(inout);
                for (int k = 0; k + 1 < *len; ++k) b[k] = std::max(a[k], b[k]);
                b[*len - 1] += a[*len - 1];
            },
            1, &op);
    MPI_Allreduce(MPI_IN_PLACE, v.data(), int(N), MPI_DOUBLE, op, MPI_COMM_WORLD);
    return v;
}

} // namespace particula::sph::distributed
