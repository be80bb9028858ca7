#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <random>

#include "app/errors/input_error.hpp"
#include "app/study/fake_study.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

using test::FakeStudy;
using test::run_fake;
using test::slurp;
using test::spit;

FakeStudy small() {
  return {{{"attacker.period", {"1", "2", "3"}}, {"defender.strategy", {"\"greedy\"", "\"rh\""}}},
          3};
}

// A study stopped after `rows` rows (in completion order, -j 3), as a kill leaves it.
void interrupted(const FakeStudy& s, const std::string& out, std::int64_t rows) {
  std::atomic<std::int64_t> written{0};
  StudyRunOptions o;
  o.execute.jobs = 3;
  o.execute.stop_requested = [&] { return written.load() >= rows; };
  o.execute.on_row = [&](const ExecuteCounts& c) { written = c.done(); };
  ASSERT_TRUE(run_fake(s, out, o).interrupted);
}

TEST(StudyResume, ResumeAfterTruncationAtAnyByteGivesTheUninterruptedFile) {
  const test::TempDir dir;
  const FakeStudy s = small();
  run_fake(s, dir.file("whole.csv"));
  const std::string whole = slurp(dir.file("whole.csv"));
  const std::string manifest = slurp(dir.file("whole.csv.json"));
  for (const unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    std::mt19937 rng(seed);
    const std::string out = dir.file("cut" + std::to_string(seed) + ".csv");
    interrupted(s, out, std::uniform_int_distribution<std::int64_t>(0, s.count() - 1)(rng));
    const std::string partial = slurp(out);
    const auto cut = std::uniform_int_distribution<std::size_t>(0, partial.size())(rng);
    std::filesystem::resize_file(out, cut);
    std::atomic<std::int64_t> calls{0};
    StudyRunOptions o;
    o.resume = true;
    const StudyOutcome r = run_fake(s, out, o, [&](const RunPoint& p) {
      ++calls;
      return test::fake_result(p);
    });
    EXPECT_EQ(slurp(out), whole) << "seed " << seed << ", cut at byte " << cut;
    EXPECT_EQ(slurp(out + ".json"), manifest);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(r.counts.rows(), s.count());
    EXPECT_LT(calls.load(), s.count() + 1);
    EXPECT_EQ(r.ran, calls.load());
  }
}

TEST(StudyResume, ResumeRunsOnlyTheMissingRunsAndDropsATornLastLine) {
  const test::TempDir dir;
  const FakeStudy s = small();
  const std::string out = dir.file("r.csv");
  run_fake(s, out);
  const std::string whole = slurp(out);
  // Cut in the middle of the fifth row: four rows stay whole.
  std::size_t at = 0;
  for (int i = 0; i < 5; ++i) at = whole.find('\n', at) + 1;
  spit(out, whole.substr(0, at + 5));
  std::vector<std::string> notes;
  StudyRunOptions o;
  o.resume = true;
  o.note = [&](const std::string& n) { notes.push_back(n); };
  const StudyOutcome r = run_fake(s, out, o);
  EXPECT_EQ(r.ran, s.count() - 4);
  EXPECT_EQ(slurp(out), whole);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("r.csv:6: a torn last line"), std::string::npos) << notes[0];
}

TEST(StudyResume, AGrownStudyReusesTheOldRowsUnderTheirNewIds) {
  const test::TempDir dir;
  const FakeStudy old_study{
      {{"attacker.period", {"1", "3"}}, {"defender.strategy", {"\"greedy\"", "\"rh\""}}}, 2};
  // A value in the middle of an axis and one more replication renumber every old run.
  const FakeStudy grown{
      {{"attacker.period", {"1", "2", "3"}}, {"defender.strategy", {"\"greedy\"", "\"rh\""}}}, 3};
  const std::string out = dir.file("grow.csv");
  run_fake(old_study, out);
  std::vector<std::int64_t> ran;
  std::mutex m;
  StudyRunOptions o;
  o.resume = true;
  run_fake(grown, out, o, [&](const RunPoint& p) {
    const std::lock_guard<std::mutex> lock(m);
    ran.push_back(p.id);
    return test::fake_result(p);
  });
  EXPECT_EQ(static_cast<std::int64_t>(ran.size()), grown.count() - old_study.count());
  for (const std::int64_t id : ran) {
    const RunPoint p = grown.at(id);
    EXPECT_TRUE(p.axes[0].value == "2" || p.replication == 2) << "run " << id << " was redone";
  }
  run_fake(grown, dir.file("fresh.csv"));
  EXPECT_EQ(slurp(out), slurp(dir.file("fresh.csv")));
  EXPECT_EQ(slurp(out + ".json"), slurp(dir.file("fresh.csv.json")));
}

TEST(StudyResume, AHeaderOfAnotherLayoutIsRefusedNamingTheFile) {
  const test::TempDir dir;
  const FakeStudy s = small();
  const std::string out = dir.file("h.csv");
  run_fake(s, out);
  ResultsLayout other = s.layout();
  other.metrics.push_back("spent_A");
  StudyRunOptions o;
  o.resume = true;
  o.out = out;
  try {
    run_study(o, other, s.identity(), s.source(), test::fake_result);
    FAIL() << "resumed a file of another layout";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), out);
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.message().find("column 13 is nothing where this study has `spent_A`"),
              std::string::npos)
        << e.what();
  }
}

TEST(StudyResume, AnotherScenarioOrSetOrNoManifestIsRefused) {
  const test::TempDir dir;
  const FakeStudy s = small();
  const std::string out = dir.file("m.csv");
  run_fake(s, out);
  const std::string rows = slurp(out);
  StudyRunOptions o;
  o.resume = true;
  o.out = out;
  StudyIdentity other_scenario = s.identity();
  other_scenario.scenario_sha1 = "ffff";
  EXPECT_THROW(run_study(o, s.layout(), other_scenario, s.source(), test::fake_result), InputError);
  StudyIdentity other_set = s.identity();
  other_set.set = {{"steps", "200"}};
  try {
    run_study(o, s.layout(), other_set, s.source(), test::fake_result);
    FAIL() << "resumed rows made with another set";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "set_sha1");
  }
  EXPECT_EQ(slurp(out), rows) << "a refused resume must write nothing";
  std::filesystem::remove(out + ".json");
  try {
    run_study(o, s.layout(), s.identity(), s.source(), test::fake_result);
    FAIL() << "resumed a file without a manifest";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), out);
    EXPECT_NE(e.message().find("has no manifest"), std::string::npos);
  }
}

TEST(StudyResume, RowsDrawnFromAnotherSeedAreRefused) {
  const test::TempDir dir;
  const FakeStudy s = small();
  const std::string out = dir.file("seed.csv");
  run_fake(s, out);
  RunSource reseeded = s.source();
  reseeded.at = [&](std::int64_t id) {
    RunPoint p = s.at(id);
    p.seed += 1;
    return p;
  };
  StudyRunOptions o;
  o.resume = true;
  o.out = out;
  try {
    run_study(o, s.layout(), s.identity(), reseeded, test::fake_result);
    FAIL() << "reused rows of another seed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "seed");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(StudyResume, TwoRowsOfOneRunAreRefusedWithBothLines) {
  const test::TempDir dir;
  const FakeStudy s = small();
  const std::string out = dir.file("dup.csv");
  run_fake(s, out);
  std::string text = slurp(out);
  const std::size_t second = text.find('\n') + 1;
  text += text.substr(second, text.find('\n', second) + 1 - second);
  spit(out, text);
  StudyRunOptions o;
  o.resume = true;
  try {
    run_fake(s, out, o);
    FAIL() << "resumed a file with a duplicate row";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), s.count() + 2);
    EXPECT_NE(e.message().find("dup.csv:2"), std::string::npos) << e.what();
  }
}

TEST(StudyResume, ResumingAFileThatDoesNotExistRunsTheWholeStudy) {
  const test::TempDir dir;
  const FakeStudy s = small();
  run_fake(s, dir.file("a.csv"));
  StudyRunOptions o;
  o.resume = true;
  EXPECT_EQ(run_fake(s, dir.file("b.csv"), o).ran, s.count());
  EXPECT_EQ(slurp(dir.file("a.csv")), slurp(dir.file("b.csv")));
}

}  // namespace
}  // namespace jamsim::study
