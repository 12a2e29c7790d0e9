#include "ensemble_mpi.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef FRACDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace fracdem::runner {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef FRACDEM_HAVE_MPI

namespace {
constexpr int kTag = 1117;  // the queue's messages, both directions
constexpr int kWords = sizeof(QueueMessage) / sizeof(std::int64_t);
static_assert(sizeof(QueueMessage) == kWords * sizeof(std::int64_t));
}  // namespace

bool mpi_built() { return true; }

void mpi_start(int* argc, char*** argv, int& rank, int& size) {
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
}

void mpi_stop() { MPI_Finalize(); }

bool mpi_poll(QueueMessage& m, int& from) {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(MPI_ANY_SOURCE, kTag, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return false;
  MPI_Recv(&m, kWords, MPI_INT64_T, st.MPI_SOURCE, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  from = st.MPI_SOURCE;
  return true;
}

void mpi_send(int to, const QueueMessage& m) {
  MPI_Send(const_cast<QueueMessage*>(&m), kWords, MPI_INT64_T, to, kTag, MPI_COMM_WORLD);
}

QueueMessage mpi_receive_from_coordinator() {
  QueueMessage m;
  MPI_Recv(&m, kWords, MPI_INT64_T, 0, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

#else

namespace {
[[noreturn]] void no_mpi() { throw std::logic_error("fracdem was built without MPI"); }
}  // namespace

bool mpi_built() { return false; }
void mpi_start(int*, char***, int& rank, int& size) { rank = 0, size = 1, no_mpi(); }
void mpi_stop() {}
bool mpi_poll(QueueMessage&, int&) { no_mpi(); }
void mpi_send(int, const QueueMessage&) { no_mpi(); }
QueueMessage mpi_receive_from_coordinator() { no_mpi(); }

#endif

}  // namespace fracdem::runner
