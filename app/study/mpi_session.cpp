#include "app/study/mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>

namespace jamsim::study {

namespace {

// Set by the launchers that start MPI ranks: OpenMPI's mpirun, MPICH's hydra, Slurm's srun.
bool started_by_a_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace

bool mpi_built() {
  return true;
}

MpiSession::MpiSession() {
  if (!started_by_a_launcher()) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("cannot initialise MPI");
  initialized_ = true;
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    initialized_ = false;
    throw std::runtime_error("this MPI library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (!initialized_) return;
  if (parallel() && !finished_) MPI_Abort(MPI_COMM_WORLD, 1);
  MPI_Finalize();
}

bool MpiSession::all_ready(bool ready) const {
  if (!initialized_) return ready;
  int mine = ready ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  if (all == 0) finished_ = true;
  return all != 0;
}

void MpiSession::abort(int status) const {
  if (initialized_) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

}  // namespace jamsim::study
