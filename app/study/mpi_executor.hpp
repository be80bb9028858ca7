// A study's runs spread over MPI ranks with dynamic load balancing (docs/studies.md, "MPI"). Rank
// 0 runs the study as run_study does (manifest, resume, results file, sorted rewrite) with an
// executor that hands run ids out to the other ranks on request and appends the rows they send
// back to the one results file; the other ranks only run ids and write nothing. Rank 0 also runs
// ids itself on a thread of its own, its MPI side polling with short sleeps so that it does not
// take a core from the runs. The finished file is the bytes of `execute` with -j 1.
//
// Protocol (MPI_COMM_WORLD, tag 1 to rank 0, tag 2 back): a worker sends two "ready" requests,
// then one message per run it was given (its formatted row and status, or the error that kept it
// from making one); rank 0 answers each request with one run id or, once, "stop". A worker so
// always holds at most one id besides the run it is running (the next run starts without waiting
// for rank 0), and ends when it was told to stop and has sent every row.
#pragma once

#include <functional>
#include <optional>

#include "app/study/executor.hpp"
#include "app/study/mpi_session.hpp"
#include "app/study/study_runner.hpp"

namespace jamsim::study {

struct MpiExecuteOptions {
  bool root_runs = true;  // rank 0 runs ids too, one at a time, besides handing them out
  // Called once on rank 0 (its MPI thread) when stop_requested turns true while other ranks hold
  // runs. Under mpirun a SIGTERM mostly means the job is being torn down (a rank died, or mpirun
  // itself was interrupted) and mpirun kills rank 0 soon after: the place to say so, and that the
  // rows written stay and --resume completes the study.
  std::function<void()> on_stop;
};

// On every rank of the session, the thread that made it: the study over the MPI world. On rank 0
// the outcome of run_study (with its notes, progress and errors: the same exceptions, thrown
// after every other rank was told to stop); on the other ranks nullopt once rank 0 said stop
// (they write nothing and should print nothing). With a world of one rank (no mpirun, `-n 1`, or
// a build without MPI) it is run_study on threads (`options.execute.jobs`). Every rank must call
// it with the same study (same source, layout and run function).
// On SIGINT/SIGTERM (options.execute.stop_requested) rank 0 stops handing out ids; the ranks finish
// the runs they hold (the one running and the one queued) and write their rows.
std::optional<StudyOutcome> run_study_mpi(const MpiSession& session, StudyRunOptions options,
                                          const ResultsLayout& layout, const StudyIdentity& study,
                                          const RunSource& source, const RunFunction& run,
                                          const MpiExecuteOptions& mpi = {});

// The parts, for tests and for a caller with its own run_study: rank 0's executor (an Executor for
// StudyRunOptions::executor), a worker's loop, and rank 0 telling every worker to stop when it
// fails before its executor ran (each worker must then be waiting for its first id).
Executor mpi_root_executor(const MpiSession& session, const MpiExecuteOptions& mpi = {});
ExecuteCounts mpi_serve(const MpiSession& session, const RunSource& source, const RunFunction& run,
                        const ResultsLayout& layout);
void mpi_release_workers(const MpiSession& session);

}  // namespace jamsim::study
