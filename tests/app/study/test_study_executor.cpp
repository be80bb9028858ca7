#include "app/study/executor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "app/study/exit_rule.hpp"
#include "app/study/fake_study.hpp"
#include "app/study/stop_signals.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

using test::FakeStudy;
using test::run_fake;
using test::slurp;

FakeStudy study() {
  return {{{"attacker.period", {"1", "2", "3", "4"}}, {"defender.period", {"1", "2", "3"}}}, 4};
}

// The fake run, taking a time that varies with the point, so completion order differs from id
// order under -j 2.
RunResult slow(const RunPoint& p) {
  std::this_thread::sleep_for(std::chrono::microseconds((p.seed % 7) * 300));
  return test::fake_result(p);
}

TEST(StudyExecutor, OneJobAndTwoJobsWriteTheSameFile) {
  const test::TempDir dir;
  const FakeStudy s = study();
  for (const unsigned jobs : {1u, 2u, 4u}) {
    StudyRunOptions o;
    o.execute.jobs = jobs;
    run_fake(s, dir.file("j" + std::to_string(jobs) + ".csv"), o, slow);
  }
  EXPECT_EQ(slurp(dir.file("j1.csv")), slurp(dir.file("j2.csv")));
  EXPECT_EQ(slurp(dir.file("j1.csv")), slurp(dir.file("j4.csv")));
  EXPECT_EQ(slurp(dir.file("j1.csv.json")), slurp(dir.file("j2.csv.json")));
}

TEST(StudyExecutor, AThrowingRunIsAFailedRowAndTheStudyGoesOnToExitThree) {
  const test::TempDir dir;
  const FakeStudy s = study();
  const std::string out = dir.file("f.csv");
  const StudyOutcome r = run_fake(s, out, {}, [](const RunPoint& p) {
    if (p.id == 5) throw std::runtime_error("planner: node limit 1000 reached at step 3");
    return test::fake_result(p);
  });
  EXPECT_EQ(r.counts.rows(), s.count());
  EXPECT_EQ(r.counts.failed, 1);
  EXPECT_NE(slurp(out).find("\n5,1,"), std::string::npos);
  EXPECT_NE(slurp(out).find(",failed,planner: node limit 1000 reached at step 3,,,\n"),
            std::string::npos);
  EXPECT_EQ(study_exit_status(r.counts.failed, 0), 3);
  EXPECT_EQ(study_exit_status(0, 0), 0);
}

TEST(StudyExecutor, InvalidRunsExitZero) {
  const test::TempDir dir;
  const StudyOutcome r = run_fake(study(), dir.file("i.csv"));
  EXPECT_GT(r.counts.invalid, 0) << "the fake study should hold invalid points";
  EXPECT_EQ(r.counts.failed, 0);
  EXPECT_EQ(study_exit_status(r.counts.failed, 0), 0);
}

TEST(StudyExecutor, NoMoreRunsThanJobsAreEverInFlight) {
  const test::TempDir dir;
  std::vector<std::string> values;
  for (int i = 0; i < 50; ++i) values.push_back(std::to_string(i));
  const FakeStudy s{{{"a", values}}, 40};  // 2000 runs
  ResultsLayout layout = s.layout();
  auto writer = ResultsWriter::create(dir.file("b.csv"), layout);
  std::atomic<int> active{0}, most{0};
  std::atomic<std::int64_t> handed{0}, written{0}, ahead{0};
  std::int64_t next = 0;
  const NextId next_id = [&]() -> std::optional<std::int64_t> {
    if (next == s.count()) return std::nullopt;
    // Ids are handed out only as workers free up: never more than `jobs` ahead of the rows.
    ahead = std::max<std::int64_t>(ahead.load(), ++handed - written.load());
    return next++;
  };
  ExecuteOptions options;
  options.jobs = 3;
  options.on_row = [&](const ExecuteCounts& c) { written = c.done(); };
  const auto counts = execute(
      next_id, s.source(),
      [&](const RunPoint& p) {
        const int now = ++active;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::microseconds(p.id % 3 * 50));
        --active;
        return test::fake_result(p);
      },
      layout, writer, options);
  EXPECT_EQ(counts.done(), s.count());
  EXPECT_LE(most.load(), 3);
  EXPECT_LE(ahead.load(), 3);
}

TEST(StudyExecutor, AStopRequestLetsTheRunsInFlightWriteTheirRows) {
  const test::TempDir dir;
  const FakeStudy s = study();
  const std::string out = dir.file("s.csv");
  std::atomic<bool> stop{false};
  std::atomic<int> started{0};
  StudyRunOptions o;
  o.execute.jobs = 2;
  o.execute.stop_requested = [&] { return stop.load(); };
  const StudyOutcome r = run_fake(s, out, o, [&](const RunPoint& p) {
    if (++started == 4) stop = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return test::fake_result(p);
  });
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.ran, started.load()) << "every run that started wrote its row";
  EXPECT_LT(r.ran, s.count());
  const std::string text = slurp(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), r.ran + 1);
  EXPECT_EQ(study_exit_status(0, SIGINT), 130);
  EXPECT_EQ(study_exit_status(2, SIGTERM), 143);
}

TEST(StudyExecutor, ARowThatCannotBeWrittenStopsTheStudyWithAnError) {
  const test::TempDir dir;
  const FakeStudy s = study();
  auto writer = ResultsWriter::create(dir.file("closed.csv"), s.layout());
  writer.close();
  std::int64_t next = 0;
  ExecuteOptions options;
  options.jobs = 2;
  const NextId next_id = [&]() -> std::optional<std::int64_t> {
    if (next == s.count()) return std::nullopt;
    return next++;
  };
  EXPECT_THROW(execute(next_id, s.source(), test::fake_result, s.layout(), writer, options),
               std::logic_error);
  EXPECT_LE(next, 2) << "no run is handed out after the first write failed";
}

TEST(ResultsWriter, AFullDiskIsAnErrorNamingTheFile) {
  try {
    ResultsWriter::create("/dev/full", study().layout());
    FAIL() << "a write to a full disk succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write /dev/full"), std::string::npos);
  }
}

TEST(StopSignals, SigtermIsRecordedInsteadOfKillingAndTheOldHandlerComesBack) {
  {
    const StopSignals stop;
    EXPECT_FALSE(stop.requested());
    std::raise(SIGTERM);
    EXPECT_TRUE(stop.requested());
    EXPECT_EQ(stop.signal(), SIGTERM);
  }
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

}  // namespace
}  // namespace jamsim::study
