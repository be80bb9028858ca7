// run_study_mpi, in builds with and without MPI: the world of one rank is run_study on threads.
#include <cstdlib>
#include <memory>
#include <string>

#include "app/study/mpi_executor.hpp"

namespace jamsim::study {

int launcher_world_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* text = std::getenv(name);
    if (text == nullptr) continue;
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && n > 1 && n < 1'000'000) return static_cast<int>(n);
  }
  return 1;
}

std::optional<StudyOutcome> run_study_mpi(const MpiSession& session, StudyRunOptions options,
                                          const ResultsLayout& layout, const StudyIdentity& study,
                                          const RunSource& source, const RunFunction& run,
                                          const MpiExecuteOptions& mpi) {
  if (!session.parallel()) {
    session.study_finished();
    return run_study(options, layout, study, source, run);
  }
  if (!session.root()) {
    mpi_serve(session, source, run, layout);
    session.study_finished();
    return std::nullopt;
  }
  // Whether the workers were told to stop depends on whether the executor ran: it tells them
  // itself, also when it fails; an error before it (a results file --resume refuses) must.
  const auto started = std::make_shared<bool>(false);
  const Executor executor = mpi_root_executor(session, mpi);
  options.executor = [&executor, started](const NextId& next, const RunSource& src,
                                          const RunFunction& fn, const ResultsLayout& lay,
                                          ResultsWriter& out, const ExecuteOptions& o) {
    *started = true;
    return executor(next, src, fn, lay, out, o);
  };
  try {
    StudyOutcome outcome = run_study(options, layout, study, source, run);
    session.study_finished();
    return outcome;
  } catch (...) {
    if (!*started) mpi_release_workers(session);
    session.study_finished();
    throw;
  }
}

}  // namespace jamsim::study
