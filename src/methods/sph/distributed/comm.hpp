#pragma once
// The few MPI operations the distributed SPH solver needs, over MPI_COMM_WORLD: reductions of
// one value, an exchange of byte buffers between every pair of ranks (MPI_Alltoallv) and the
// collective form of a RunError (a failure on one rank stops every rank with its message).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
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
/// counts exchanged first.  Counts per pair of ranks must fit an int (2 GiB).
inline Received exchange(const std::vector<std::vector<char>> &send) {
    const int ranks = world_size();
    std::vector<int> scount(static_cast<std::size_t>(ranks)),
        rcount(static_cast<std::size_t>(ranks));
    std::vector<int> sdispl(static_cast<std::size_t>(ranks) + 1, 0),
        rdispl(static_cast<std::size_t>(ranks) + 1, 0);
    for (int r = 0; r < ranks; ++r) {
        const std::size_t bytes = send[std::size_t(r)].size();
        if (bytes > std::size_t(INT32_MAX))
            throw RunError("sph: more than 2 GiB of particles for one rank in one exchange");
        scount[std::size_t(r)] = int(bytes);
    }
    MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<char> out;
    for (int r = 0; r < ranks; ++r) {
        sdispl[std::size_t(r) + 1] = sdispl[std::size_t(r)] + scount[std::size_t(r)];
        rdispl[std::size_t(r) + 1] = rdispl[std::size_t(r)] + rcount[std::size_t(r)];
    }
    std::vector<char> packed(std::size_t(sdispl.back()));
    for (int r = 0; r < ranks; ++r)
        std::copy(send[std::size_t(r)].begin(), send[std::size_t(r)].end(),
                  packed.begin() + sdispl[std::size_t(r)]);
    Received got;
    got.bytes.resize(std::size_t(rdispl.back()));
    MPI_Alltoallv(packed.data(), scount.data(), sdispl.data(), MPI_BYTE, got.bytes.data(),
                  rcount.data(), rdispl.data(), MPI_BYTE, MPI_COMM_WORLD);
    got.offset.assign(rdispl.begin(), rdispl.end());
    return got;
}

/// Runs f on every rank; a RunError on any of them is thrown on all, with the message of the
/// lowest rank that failed, so that no rank waits in a collective call for one that left.
template <class F>
void collectively(F &&f) {
    std::string message;
    int failed = world_size();
    try {
        f();
    } catch (const RunError &e) {
        message = e.what();
        failed = world_rank();
    }
    MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (failed == world_size()) return;
    int length = int(message.size());
    MPI_Bcast(&length, 1, MPI_INT, failed, MPI_COMM_WORLD);
    message.resize(std::size_t(length));
    MPI_Bcast(message.data(), length, MPI_CHAR, failed, MPI_COMM_WORLD);
    throw RunError(message);
}

} // namespace particula::sph::distributed
