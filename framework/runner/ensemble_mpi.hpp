#pragma once
// The MPI side of `fracdem ensemble`: a work queue kept by rank 0. Every rank
// (rank 0 too) runs realisations as child processes; ranks other than 0 ask
// rank 0 for the next realisation each time one of theirs ends and report how
// it ended. Only small fixed-size messages travel: the realisations read the
// scene and write their folders on the file system all ranks share.
// Built with MPI when CMake finds it (FRACDEM_HAVE_MPI); without, a run under
// mpirun is refused with a message that says so.

#include <cstdint>

namespace fracdem::runner {

// True when this process was started by mpirun/mpiexec/srun: the launchers set
// OMPI_COMM_WORLD_SIZE (Open MPI), PMIX_RANK (PMIx) or PMI_RANK (MPICH, Slurm).
bool launched_by_mpi();
// Whether this fracdem was built with MPI.
bool mpi_built();

void mpi_start(int* argc, char*** argv, int& rank, int& size);
void mpi_stop();

// One message of the queue, both ways.
struct QueueMessage {
  enum Kind : std::int64_t { Ask = 0, ResultAndAsk = 1, Result = 2, Bye = 3, Work = 4, NoMoreWork = 5 };
  std::int64_t kind = Ask;
  std::int64_t index = -1;    // the realisation
  std::int64_t restart = 0;   // Work: continue it from its checkpoints
  std::int64_t exited = 0, code = 0, signal = 0;  // Result: how its child ended
  std::int64_t wall_ms = 0;
};

// Rank 0: a waiting message from any rank, without blocking.
bool mpi_poll(QueueMessage& m, int& from);
void mpi_send(int to, const QueueMessage& m);
// Ranks > 0: the next message from rank 0 (blocks).
QueueMessage mpi_receive_from_coordinator();

}  // namespace fracdem::runner
