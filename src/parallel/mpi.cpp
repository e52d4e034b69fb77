#include "particula/parallel/mpi.hpp"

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

} // namespace particula::parallel
