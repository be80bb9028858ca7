// The MPI side of a build without MPI (JAMSIM_MPI=OFF): a world of one rank, and a refusal to
// start as one of several ranks, where each would run the whole study into the same file.
#include <cstdlib>
#include <string>

#include "app/study/mpi_executor.hpp"

namespace jamsim::study {

bool mpi_built() {
  return false;
}

MpiSession::MpiSession() {
  const int ranks = launcher_world_size();
  if (ranks > 1)
    throw MpiLaunchError("started as one of " + std::to_string(ranks) +
                         " MPI ranks, but this jamsim was built without MPI (JAMSIM_MPI=OFF): "
                         "every rank would run the whole study; rebuild with libopenmpi-dev "
                         "installed, or run it without mpirun (-j N for the cores of one machine)");
}

MpiSession::~MpiSession() = default;

bool MpiSession::all_ready(bool ready) const {
  return ready;
}

void MpiSession::abort(int status) const {
  std::exit(status);
}

namespace {
[[noreturn]] void no_mpi() {
  throw std::logic_error("jamsim was built without MPI: there is no MPI executor");
}
}  // namespace

Executor mpi_root_executor(const MpiSession&, const MpiExecuteOptions&) {
  no_mpi();
}

ExecuteCounts mpi_serve(const MpiSession&, const RunSource&, const RunFunction&,
                        const ResultsLayout&) {
  no_mpi();
}

void mpi_release_workers(const MpiSession&) {
  no_mpi();
}

}  // namespace jamsim::study
