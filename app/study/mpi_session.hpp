// The MPI world of a `jamsim sweep` started by mpirun (docs/studies.md, "MPI"): MPI_Init and
// MPI_Finalize as RAII, only when an MPI launcher started the process, so that a plain `jamsim`
// never initialises MPI. A build without MPI (JAMSIM_MPI=OFF) has the same class, always a world
// of one rank, and refuses to start when a launcher says there are more: every rank would run the
// whole study and write the same file.
#pragma once

#include <stdexcept>

namespace jamsim::study {

// Whether this jamsim was built with MPI (CMake option JAMSIM_MPI).
bool mpi_built();

// The number of ranks an MPI launcher's environment announces (OMPI_COMM_WORLD_SIZE of OpenMPI's
// mpirun, PMI_SIZE of MPICH's and Slurm's PMI); 1 without a launcher or when unreadable.
int launcher_world_size();

// Started as one of several MPI ranks by a jamsim built without MPI.
class MpiLaunchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MpiSession {
 public:
  // Under an MPI launcher (built with MPI): MPI_Init_thread(MPI_THREAD_FUNNELED); the thread that
  // makes the session is the one that must run the study. Otherwise a world of one rank. Throws
  // MpiLaunchError when built without MPI and launcher_world_size() > 1, std::runtime_error when
  // MPI cannot be initialised.
  MpiSession();
  // MPI_Finalize. A parallel session whose rank did not take part in a study to its end (an error
  // before run_study_mpi on some rank) would leave the other ranks waiting for it forever, so it
  // calls MPI_Abort instead, which ends the whole job with a non-zero status.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool parallel() const { return size_ > 1; }
  bool root() const { return rank_ == 0; }

  // Every rank calls it once when it has prepared its part of a study (read the study file, built
  // its runs), before run_study_mpi: true when every rank is ready. False on every rank when any
  // was not: none then waits for another, and each leaves with its error (rank 0 says it, or
  // that another rank failed), as a bad study file found by every rank alike does. One rank:
  // `ready` itself.
  bool all_ready(bool ready) const;

  // Ends the whole MPI job now with `status` (MPI_Abort); a world of one rank just exits.
  [[noreturn]] void abort(int status) const;

  // Called by run_study_mpi when this rank has done its part of a study's protocol.
  void study_finished() const { finished_ = true; }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialized_ = false;
  mutable bool finished_ = false;
};

}  // namespace jamsim::study
