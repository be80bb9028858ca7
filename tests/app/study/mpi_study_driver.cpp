// The program test_study_mpi starts under `mpirun -n 2` (and bench/study_mpi.sh under any -n): a
// fake study (fake_study.hpp) run by run_study_mpi on every rank, as `jamsim sweep` will.
//   mpi_study_driver same OUT             the study of test_study_mpi, runs of a few hundred us
//   mpi_study_driver kill OUT K           rank 1 kills itself (SIGKILL) before its K-th run
//   mpi_study_driver resume-refused OUT   --resume of a file without a manifest: exit 2
//   mpi_study_driver unready OUT          rank 1 fails to prepare the study: exit 2 everywhere
//   mpi_study_driver bench OUT N MS JOBS [noroot]  N runs of MS ms of CPU each (JOBS threads
//                                         without MPI; noroot: rank 0 only hands out ids)
// Prints "rank R ran K" for each rank (to stdout) and exits as jamsim sweep would.
#include <time.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>

#include "app/errors/exit_status.hpp"
#include "app/study/exit_rule.hpp"
#include "app/study/fake_study.hpp"
#include "app/study/mpi_executor.hpp"
#include "app/study/stop_signals.hpp"

namespace {

using jamsim::study::RunPoint;
using jamsim::study::RunResult;

// The study test_study_mpi compares with `execute` -j 1 (keep the two equal).
jamsim::test::FakeStudy same_study() {
  return {{{"attacker.period", {"1", "2", "3", "4"}}, {"defender.period", {"1", "2", "3"}}}, 4};
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

// Burns `ms` of this thread's CPU time, so a run costs the same on a loaded machine.
void burn(double ms) {
  const double end = thread_cpu_ms() + ms;
  volatile unsigned x = 1;
  while (thread_cpu_ms() < end)
    for (int i = 0; i < 1000; ++i) x = x * 1664525u + 1013904223u;
}

int run(int argc, char** argv) {
  const jamsim::study::MpiSession session;
  const std::string mode = argc > 1 ? argv[1] : "";
  const std::string out = argc > 2 ? argv[2] : "out.csv";
  const long k = argc > 3 ? std::atol(argv[3]) : 0;
  jamsim::test::FakeStudy study = same_study();
  jamsim::study::StudyRunOptions options;
  options.out = out;
  options.execute.jobs = 1;
  double cpu_ms = 0;
  if (mode == "bench") {
    study = {{{"a", {}}}, 1};
    for (long i = 0; i < k; ++i) study.axes[0].second.push_back(std::to_string(i));
    cpu_ms = argc > 4 ? std::atof(argv[4]) : 20.0;
    options.execute.jobs = argc > 5 ? static_cast<unsigned>(std::atoi(argv[5])) : 1u;
  }
  if (mode == "resume-refused") {
    jamsim::test::spit(out, "run\n");  // a results file without its manifest
    options.resume = true;
  }
  if (!session.all_ready(!(mode == "unready" && session.rank() == 1))) {
    std::fprintf(stderr, "rank %d: not every rank could read the study\n", session.rank());
    return jamsim::kExitBadInput;
  }
  long ran = 0;
  const auto fn = [&](const RunPoint& p) -> RunResult {
    ++ran;
    if (mode == "kill" && session.rank() == 1 && ran == k) std::raise(SIGKILL);
    if (mode == "bench")
      burn(cpu_ms);
    else
      std::this_thread::sleep_for(std::chrono::microseconds((p.seed % 7) * 300));
    return jamsim::test::fake_result(p);
  };
  // As jamsim sweep: SIGINT/SIGTERM stop handing out runs, and rank 0 says what a stop means.
  const jamsim::study::StopSignals stop;
  options.execute.stop_requested = [&] { return stop.requested(); };
  jamsim::study::MpiExecuteOptions mpi;
  mpi.root_runs = !(mode == "bench" && argc > 6 && std::string(argv[6]) == "noroot");
  mpi.on_stop = [&] {
    std::fprintf(stderr, "rank 0: stopped by signal %d: rows written stay in %s\n", stop.signal(),
                 out.c_str());
  };
  int status = 0;
  try {
    const auto outcome = jamsim::study::run_study_mpi(session, options, study.layout(),
                                                      study.identity(), study.source(), fn, mpi);
    if (outcome) status = jamsim::study::study_exit_status(outcome->counts.failed, stop.signal());
  } catch (const jamsim::Error& e) {
    std::fprintf(stderr, "rank %d: %s\n", session.rank(), e.what());
    status = jamsim::exit_status(e);
  }
  std::printf("rank %d ran %ld\n", session.rank(), ran);
  std::fflush(stdout);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpi_study_driver: %s\n", e.what());
    return 1;
  }
}
