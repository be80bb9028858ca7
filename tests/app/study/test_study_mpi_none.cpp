// The MPI side of a build without MPI (app/study/mpi_none.cpp): started as one of several MPI
// ranks it refuses, naming why, instead of running the whole study in every rank; otherwise
// run_study_mpi is run_study on threads.
#include <gtest/gtest.h>

#include <cstdlib>

#include "app/study/fake_study.hpp"
#include "app/study/mpi_executor.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

struct Env {
  Env(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~Env() { unsetenv(name_); }
  const char* name_;
};

TEST(MpiNone, StartedAsOneOfSeveralRanksWithoutMpiIsRefused) {
  EXPECT_FALSE(mpi_built());
  const Env env("OMPI_COMM_WORLD_SIZE", "2");
  EXPECT_EQ(launcher_world_size(), 2);
  try {
    const MpiSession session;
    FAIL() << "a build without MPI started under mpirun -n 2";
  } catch (const MpiLaunchError& e) {
    EXPECT_NE(std::string(e.what()).find("one of 2 MPI ranks"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("built without MPI"), std::string::npos) << e.what();
  }
}

TEST(MpiNone, LauncherWorldSizeReadsOpenMpiAndPmiAndIgnoresGarbage) {
  EXPECT_EQ(launcher_world_size(), 1);
  {
    const Env env("PMI_SIZE", "4");
    EXPECT_EQ(launcher_world_size(), 4);
  }
  const Env env("OMPI_COMM_WORLD_SIZE", "2x");
  EXPECT_EQ(launcher_world_size(), 1);
}

TEST(MpiNone, OneRankRunsTheStudyOnThreadsLikeRunStudy) {
  const test::TempDir dir;
  const test::FakeStudy s{{{"a", {"1", "2", "3"}}}, 5};
  const MpiSession session;
  EXPECT_FALSE(session.parallel());
  StudyRunOptions o;
  o.out = dir.file("one.csv");
  o.execute.jobs = 2;
  const auto outcome =
      run_study_mpi(session, o, s.layout(), s.identity(), s.source(), test::fake_result);
  ASSERT_TRUE(outcome.has_value());
  EXPECT_EQ(outcome->ran, s.count());
  o.execute.jobs = 1;
  test::run_fake(s, dir.file("ref.csv"), o);
  EXPECT_EQ(test::slurp(dir.file("one.csv")), test::slurp(dir.file("ref.csv")));
}

}  // namespace
}  // namespace jamsim::study
