#include "app/study/selection.hpp"

#include <gtest/gtest.h>

#include "app/errors/input_error.hpp"

namespace jamsim::study {
namespace {

std::vector<std::int64_t> ids(const Selection& s, std::int64_t count) {
  std::vector<std::int64_t> out;
  for (auto id = s.next(0, count); id; id = s.next(*id + 1, count)) out.push_back(*id);
  return out;
}

TEST(Selection, RunsListsIdsAndInclusiveRanges) {
  const Selection s = Selection::runs("3,5-9", 20);
  EXPECT_EQ(ids(s, 20), (std::vector<std::int64_t>{3, 5, 6, 7, 8, 9}));
  EXPECT_TRUE(s.contains(7));
  EXPECT_FALSE(s.contains(4));
  EXPECT_EQ(s.describe(), "runs 3,5-9");
  EXPECT_EQ(s.size(20), 6);
}

TEST(Selection, OverlappingItemsAreMergedInOrder) {
  EXPECT_EQ(Selection::runs("8,2-4,3-5,6", 10).describe(), "runs 2-6,8");
}

TEST(Selection, ShardTakesTheIdsCongruentToItsIndexMinusOne) {
  const Selection s = Selection::shard("2/3");
  EXPECT_EQ(ids(s, 10), (std::vector<std::int64_t>{1, 4, 7}));
  EXPECT_EQ(s.describe(), "shard 2/3");
  EXPECT_EQ(ids(Selection::shard("1/1"), 3), (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(Selection, ShardsPartitionTheStudy) {
  std::vector<int> seen(37, 0);
  for (int i = 1; i <= 5; ++i)
    for (const auto id : ids(Selection::shard(std::to_string(i) + "/5"), 37))
      ++seen[static_cast<std::size_t>(id)];
  EXPECT_EQ(seen, std::vector<int>(37, 1));
}

TEST(Selection, RunsAndShardTogetherAreTheirIntersection) {
  const Selection s = Selection::runs("3,5-9", 20) & Selection::shard("1/2");
  EXPECT_EQ(ids(s, 20), (std::vector<std::int64_t>{6, 8}));
  EXPECT_EQ(s.describe(), "runs 3,5-9, shard 1/2");
}

TEST(Selection, AllIsEveryRun) {
  EXPECT_EQ(ids(Selection{}, 3), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(Selection{}.describe(), "all");
}

TEST(Selection, BadRunsAreRefusedNamingTheOptionAndTheItem) {
  for (const char* bad : {"", "3,", "a", "5-3", "-1", "1-", "1-2-3", "20", "0-20"}) {
    try {
      Selection::runs(bad, 20);
      ADD_FAILURE() << "accepted --runs " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--runs");
    }
  }
  try {
    Selection::runs("4,25", 20);
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "`25`: run 25 is not in the study, which has 20 runs (0..19)");
  }
}

TEST(Selection, BadShardsAreRefused) {
  for (const char* bad : {"", "0/3", "4/3", "1/0", "1", "a/b", "1/2/3", "-1/2"})
    EXPECT_THROW(Selection::shard(bad), InputError) << bad;
}

}  // namespace
}  // namespace jamsim::study
