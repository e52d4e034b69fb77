#include "particula/parallel/mpi.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>

#ifdef PARTICULA_HAS_MPI
#include <mpi.h>
#endif

namespace particula::parallel {

namespace {
bool g_active = false;
int g_rank = 0;
int g_size = 1;
} // namespace

bool built_with_mpi() {
#ifdef PARTICULA_HAS_MPI
    return true;
#else
    return false;
#endif
}

bool launched_by_mpi() {
    for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(name) != nullptr) return true;
    return false;
}

Session::Session([[maybe_unused]] int &argc, [[maybe_unused]] char **&argv) {
#ifdef PARTICULA_HAS_MPI
    if (!launched_by_mpi()) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    g_active = true;
#endif
}

Session::~Session() {
#ifdef PARTICULA_HAS_MPI
    if (!g_active) return;
    g_active = false;
    MPI_Finalize();
#endif
}

bool active() { return g_active; }

int stop_all(int code) {
#ifdef PARTICULA_HAS_MPI
    if (g_active && g_size > 1) {
        std::fflush(stdout);
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, code);
    }
#endif
    return code;
}
int rank() { return g_rank; }
int size() { return g_size; }

bool any(bool flag) {
#ifdef PARTICULA_HAS_MPI
    if (!g_active) return flag;
    int local = flag ? 1 : 0, global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return global != 0;
#else
    return flag;
#endif
}

unsigned any_bits(unsigned bits) {
#ifdef PARTICULA_HAS_MPI
    if (!g_active) return bits;
    MPI_Allreduce(MPI_IN_PLACE, &bits, 1, MPI_UNSIGNED, MPI_BOR, MPI_COMM_WORLD);
#endif
    return bits;
}

std::vector<std::string> gather_to_root(const std::string &bytes) {
#ifdef PARTICULA_HAS_MPI
    if (!g_active) return {bytes};
    constexpr std::size_t piece = std::size_t(1) << 30;
    // One rank after the other: the size, then the bytes in pieces that fit an int count.
    if (g_rank != 0) {
        const std::uint64_t size = bytes.size();
        MPI_Send(&size, 1, MPI_UINT64_T, 0, 0, MPI_COMM_WORLD);
        for (std::size_t at = 0; at < bytes.size(); at += piece)
            MPI_Send(bytes.data() + at, int(std::min(piece, bytes.size() - at)), MPI_BYTE, 0, 1,
                     MPI_COMM_WORLD);
        return {};
    }
    std::vector<std::string> all(static_cast<std::size_t>(g_size));
    all[0] = bytes;
    for (int r = 1; r < g_size; ++r) {
        std::uint64_t size = 0;
        MPI_Recv(&size, 1, MPI_UINT64_T, r, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::string &s = all[std::size_t(r)];
        s.resize(std::size_t(size));
        for (std::size_t at = 0; at < s.size(); at += piece)
            MPI_Recv(s.data() + at, int(std::min(piece, s.size() - at)), MPI_BYTE, r, 1,
                     MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    return all;
#else
    return {bytes};
#endif
}

} // namespace particula::parallel
