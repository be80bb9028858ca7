// A study under `mpirun -n 2 --oversubscribe` (mpi_study_driver), compared with the same study run
// in this process by `execute` with -j 1: the same bytes, rows from both ranks, a killed rank a
// loud failure that --resume (without MPI) completes, an error on rank 0 no hang.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "app/study/fake_study.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

using test::FakeStudy;
using test::slurp;

// mpi_study_driver's `same` study.
FakeStudy study() {
  return {{{"attacker.period", {"1", "2", "3", "4"}}, {"defender.period", {"1", "2", "3"}}}, 4};
}

struct Job {
  int status = -1;  // the exit status of mpirun, or 128 + a signal
  std::string output;
};

// Runs the driver under mpirun with 2 ranks; `timeout` turns a hang into a failure. Only mpirun and
// the ranks get OpenMPI's permission to run as root (test containers run as root) and, under the
// sanitizers, LeakSanitizer's suppressions of libmpi's allocations kept until exit (lsan-mpi.supp
// says why the plugins stay loaded and malloc unwinds fully).
Job mpirun(const std::string& args, const std::string& program = JAMSIM_MPI_DRIVER) {
  const std::string command =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "OMPI_MCA_mca_base_component_disable_dlclose=1 "
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:-abort_on_error=1}:fast_unwind_on_malloc=0\" "
      "LSAN_OPTIONS=suppressions=" JAMSIM_LSAN_MPI " timeout -k 5 60 " JAMSIM_MPIEXEC
      " -n 2 --oversubscribe " +
      program + " " + args + " 2>&1";
  Job job;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return job;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
    job.output.append(buffer, n);
  const int raw = pclose(pipe);
  job.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return job;
}

std::string reference(const test::TempDir& dir) {
  StudyRunOptions o;
  o.execute.jobs = 1;
  const FakeStudy s = study();
  test::run_fake(s, dir.file("ref.csv"), o);
  return slurp(dir.file("ref.csv"));
}

TEST(MpiStudy, TwoRanksWriteTheFileOfOneJobAndOnlyRankZeroWrites) {
  const test::TempDir dir;
  const std::string want = reference(dir);
  const Job job = mpirun("same " + dir.file("mpi.csv"));
  ASSERT_EQ(job.status, 0) << job.output;
  EXPECT_EQ(slurp(dir.file("mpi.csv")), want);
  EXPECT_EQ(slurp(dir.file("mpi.csv.json")), slurp(dir.file("ref.csv.json")));
  EXPECT_EQ(dir.entries(),
            (std::vector<std::string>{"mpi.csv", "mpi.csv.json", "ref.csv", "ref.csv.json"}));
  // Dynamic balancing: both ranks ran some of the 48 runs (rank 0 on its own thread).
  EXPECT_NE(job.output.find("rank 0 ran "), std::string::npos) << job.output;
  EXPECT_EQ(job.output.find("rank 0 ran 0\n"), std::string::npos) << job.output;
  EXPECT_NE(job.output.find("rank 1 ran "), std::string::npos) << job.output;
  EXPECT_EQ(job.output.find("rank 1 ran 0\n"), std::string::npos) << job.output;
}

TEST(MpiStudy, AKilledRankFailsTheJobLoudlyAndResumeWithoutMpiCompletesTheFile) {
  const test::TempDir dir;
  const std::string want = reference(dir);
  const std::string out = dir.file("killed.csv");
  const Job job = mpirun("kill " + out + " 4");
  EXPECT_NE(job.status, 0) << job.output;
  EXPECT_NE(job.output.find("signal 9"), std::string::npos) << job.output;
  // mpirun sends the other ranks SIGTERM, and SIGKILL a second later: rank 0 says so between.
  EXPECT_NE(job.output.find("rank 0: stopped by signal 15: rows written stay"), std::string::npos)
      << job.output;
  const std::string partial = slurp(out);
  const auto rows = std::count(partial.begin(), partial.end(), '\n') - 1;
  EXPECT_GE(rows, 3) << "the rows written before the kill stay: " << partial;
  EXPECT_LT(rows, study().count());
  StudyRunOptions o;
  o.execute.jobs = 1;
  o.resume = true;
  const StudyOutcome r = test::run_fake(study(), out, o);
  EXPECT_EQ(r.ran, study().count() - rows);
  EXPECT_EQ(slurp(out), want);
}

TEST(MpiStudy, AnErrorOnRankZeroBeforeTheRunsReleasesTheOtherRanks) {
  const test::TempDir dir;
  const Job job = mpirun("resume-refused " + dir.file("r.csv"));
  EXPECT_EQ(job.status, 2) << job.output;
  EXPECT_NE(job.output.find("rank 0: "), std::string::npos) << job.output;
  EXPECT_NE(job.output.find("rank 1 ran 0"), std::string::npos) << job.output;
  EXPECT_EQ(job.output.find("MPI_ABORT"), std::string::npos) << job.output;
}

TEST(MpiStudy, ARankThatCannotPrepareTheStudyEndsEveryRankWithoutAHang) {
  const test::TempDir dir;
  const Job job = mpirun("unready " + dir.file("u.csv"));
  EXPECT_EQ(job.status, 2) << job.output;
  EXPECT_NE(job.output.find("rank 0: not every rank could read the study"), std::string::npos)
      << job.output;
  EXPECT_EQ(job.output.find("MPI_ABORT"), std::string::npos) << job.output;
  EXPECT_TRUE(dir.entries().empty()) << "nothing written";
}

// The jamsim command itself: `mpirun -n 2 jamsim sweep` writes the bytes of `jamsim sweep -j 1`.
TEST(MpiStudy, JamsimSweepOnTwoRanksWritesTheFileOfOneJob) {
  const test::TempDir dir;
  const std::string study = dir.file("grid.yaml");
  std::ofstream(study) << "name: grid\nscenario: " JAMSIM_SOURCE_DIR
                          "/scenarios/paper-case-1.yaml\nset: {steps: 30}\ngrid:\n"
                          "  defender.period: [1, 2, 3]\n  defender.horizon: [2, 3]\n"
                          "replications: 2\nrandom:\n  network.x0: {uniform: [0, 5]}\n";
  const std::string one = "sweep " + study + " -q -j 1 --out " + dir.file("one.csv");
  ASSERT_EQ(std::system((std::string(JAMSIM_COMMAND) + " " + one).c_str()), 0);
  const Job job = mpirun("sweep " + study + " -q --out " + dir.file("mpi.csv"), JAMSIM_COMMAND);
  ASSERT_EQ(job.status, 0) << job.output;
  EXPECT_EQ(slurp(dir.file("mpi.csv")), slurp(dir.file("one.csv")));
  EXPECT_EQ(slurp(dir.file("mpi.csv.json")), slurp(dir.file("one.csv.json")));
}

}  // namespace
}  // namespace jamsim::study
