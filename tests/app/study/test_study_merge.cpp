#include "app/study/merge.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "app/errors/input_error.hpp"
#include "app/study/fake_study.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

using test::FakeStudy;
using test::run_fake;
using test::slurp;

FakeStudy study() {
  return {{{"attacker.period", {"1", "2", "3", "4"}}, {"utility.b", {"0.5", "1.5"}}}, 3};
}

// The study in `shards` shards, each into its own file; returns the files.
std::vector<std::string> sharded(const test::TempDir& dir, const FakeStudy& s, int shards) {
  std::vector<std::string> files;
  for (int i = 1; i <= shards; ++i) {
    StudyRunOptions o;
    o.selection = Selection::shard(std::to_string(i) + "/" + std::to_string(shards));
    files.push_back(dir.file("shard" + std::to_string(i) + ".csv"));
    run_fake(s, files.back(), o);
  }
  return files;
}

TEST(StudyMerge, ShardsMergedAreByteIdenticalToTheStudyRunWhole) {
  const test::TempDir dir;
  const FakeStudy s = study();
  run_fake(s, dir.file("whole.csv"));
  for (const int shards : {1, 3, 5}) {
    const auto files = sharded(dir, s, shards);
    const std::string out = dir.file("merged" + std::to_string(shards) + ".csv");
    const RowCounts counts = merge_results(files, s.layout(), s.identity(), s.source(), out);
    EXPECT_EQ(counts.rows(), s.count());
    EXPECT_EQ(slurp(out), slurp(dir.file("whole.csv"))) << shards << " shards";
    EXPECT_EQ(slurp(out + ".json"), slurp(dir.file("whole.csv.json"))) << shards << " shards";
  }
}

TEST(StudyMerge, AShardHoldsOnlyItsOwnRuns) {
  const test::TempDir dir;
  const FakeStudy s = study();
  const auto files = sharded(dir, s, 4);
  const std::string text = slurp(files[1]);
  std::size_t line = text.find('\n') + 1;
  int rows = 0;
  for (; line < text.size(); line = text.find('\n', line) + 1, ++rows)
    EXPECT_EQ(std::stoll(text.substr(line)) % 4, 1) << text.substr(line, 20);
  EXPECT_EQ(rows, s.count() / 4);
}

TEST(StudyMerge, AMissingShardIsAGapNamingTheMissingRuns) {
  const test::TempDir dir;
  const FakeStudy s = study();
  auto files = sharded(dir, s, 3);
  files.pop_back();
  const std::string out = dir.file("merged.csv");
  try {
    merge_results(files, s.layout(), s.identity(), s.source(), out);
    FAIL() << "merged with a gap";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("8 of the study's 24 runs have no row (2,5,8,11,14,17,20,23)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".json"));
}

TEST(StudyMerge, AShardGivenTwiceIsRefusedAsDuplicates) {
  const test::TempDir dir;
  const FakeStudy s = study();
  auto files = sharded(dir, s, 2);
  files.push_back(files.front());
  try {
    merge_results(files, s.layout(), s.identity(), s.source(), dir.file("m.csv"));
    FAIL() << "merged duplicates";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("a second row of run 0"), std::string::npos) << e.what();
  }
}

TEST(StudyMerge, AShardOfAnotherScenarioOrLayoutIsRefused) {
  const test::TempDir dir;
  const FakeStudy s = study();
  const auto files = sharded(dir, s, 2);
  StudyIdentity other = s.identity();
  other.scenario_sha1 = "another";
  try {
    merge_results(files, s.layout(), other, s.source(), dir.file("m.csv"));
    FAIL() << "merged shards of another scenario";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "scenario_sha1");
    EXPECT_EQ(e.file(), files[0] + ".json");
  }
  ResultsLayout timed = s.layout();
  timed.timings = true;
  EXPECT_THROW(merge_results(files, timed, s.identity(), s.source(), dir.file("m.csv")),
               InputError);
}

TEST(StudyMerge, AShardWithATornLastRowIsRefused) {
  const test::TempDir dir;
  const FakeStudy s = study();
  const auto files = sharded(dir, s, 2);
  std::filesystem::resize_file(files[1], std::filesystem::file_size(files[1]) - 3);
  try {
    merge_results(files, s.layout(), s.identity(), s.source(), dir.file("m.csv"));
    FAIL() << "merged a torn shard";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), files[1]);
    EXPECT_NE(e.message().find("torn"), std::string::npos);
  }
}

}  // namespace
}  // namespace jamsim::study
