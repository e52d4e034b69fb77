#pragma once
// The process's place in a distributed run: MPI is initialised only in a program built with it
// (PARTICULA_MPI) and started by an MPI launcher (mpirun, srun); otherwise the process is the
// one rank of a run of one, and every function here answers as such.  This header does not
// include <mpi.h>, so that code built without MPI can ask.
#include <string>
#include <vector>

namespace particula::parallel {

/// Whether the program was built with MPI.
bool built_with_mpi();

/// Whether an MPI launcher started this process (it sets OMPI_COMM_WORLD_SIZE, PMIX_RANK or
/// PMI_RANK in the environment).
bool launched_by_mpi();

/// MPI for the life of the object: initialised (MPI calls from the main thread only, outside
/// the OpenMP loops) when built with MPI and launched by a launcher, finalised at the end.
class Session {
public:
    Session(int &argc, char **&argv);
    ~Session();
    Session(const Session &) = delete;
    Session &operator=(const Session &) = delete;
};

/// Whether a Session initialised MPI: the run is distributed (with one rank or more).
bool active();
/// This process's rank (0 when not active) and the number of ranks (1 when not active).
int rank();
int size();
/// Whether `flag` holds on any rank (the flag itself when not active); collective.
bool any(bool flag);
/// The bitwise or of `bits` over the ranks (the bits themselves when not active); collective.
unsigned any_bits(unsigned bits);
/// Ends the run on every rank after an error that this rank may have met alone (a file rank 0
/// could not write, memory one rank could not get): with more than one rank the others would
/// wait for it in their next collective, so all are stopped (MPI_Abort with `code`, which the
/// launcher returns).  Returns `code` when the run is not distributed over several ranks.
int stop_all(int code);
/// Every rank's `bytes` on rank 0, in rank order (empty elsewhere; `{bytes}` when not
/// active); collective.  Any size: sent in pieces of at most 1 GiB.
std::vector<std::string> gather_to_root(const std::string &bytes);

} // namespace particula::parallel
