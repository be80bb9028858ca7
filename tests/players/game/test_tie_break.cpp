// The tie rules of MODEL.md section 8: relative ties, then rich/fewer, then cost, then mask order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "players/game/tie_break.hpp"

namespace jamsim {
namespace {

TEST(Ties, RelativeTolerance) {
  EXPECT_EQ(kTieTolerance, 1e-9);
  EXPECT_TRUE(ties(1.0, 1.0));
  EXPECT_TRUE(ties(1.0, 1.0 + 5e-10));
  EXPECT_TRUE(ties(1.0 + 5e-10, 1.0));  // symmetric
  EXPECT_FALSE(ties(1.0, 1.0 + 2e-9));
  EXPECT_FALSE(ties(1.0 + 2e-9, 1.0));
  EXPECT_TRUE(ties(-1.0, -1.0 - 5e-10));
  EXPECT_FALSE(ties(-1.0, -1.0 - 2e-9));
  EXPECT_FALSE(ties(1.0, -1.0));
}

TEST(Ties, ZerosTieOnlyWithZeros) {
  EXPECT_TRUE(ties(0.0, 0.0));
  EXPECT_TRUE(ties(0.0, -0.0));
  // Purely relative: nothing but zero ties with zero, however small.
  EXPECT_FALSE(ties(0.0, 1e-300));
  EXPECT_FALSE(ties(-1e-300, 0.0));
}

TEST(Ties, ScaleInvariant) {
  for (const double s : {1e-20, 1e-6, 1.0, 1e6, 1e20}) {
    EXPECT_TRUE(ties(s, s * (1.0 + 5e-10))) << s;
    EXPECT_FALSE(ties(s, s * (1.0 + 5e-9))) << s;
  }
  // An absolute tolerance would call these tied (or not); the relative one does not care.
  EXPECT_TRUE(ties(1e12, 1e12 + 100.0));
  EXPECT_FALSE(ties(1e-12, 2e-12));
}

std::vector<Candidate> values(std::vector<double> v) {
  std::vector<Candidate> out;
  for (const double x : v) out.push_back(Candidate{x, 1, 1.0});
  return out;
}

TEST(Choose, BestValueForMaximiseAndMinimise) {
  EXPECT_EQ(choose(values({1, 3, 2}), true, false), 1u);
  EXPECT_EQ(choose(values({1, 3, 2}), false, false), 0u);
  EXPECT_EQ(choose(values({4, 3, 2}), false, true), 2u);
  EXPECT_EQ(choose(values({-2, -1, -3}), true, false), 1u);
  EXPECT_EQ(choose(values({-2, -1, -3}), false, false), 2u);
  EXPECT_EQ(choose(values({7}), true, false), 0u);
}

TEST(Choose, ValueBeatsEveryOtherRule) {
  // The better value wins even when it acts on more edges, costs more and comes later.
  const std::vector<Candidate> c = {{1.0, 0, 0.0}, {2.0, 5, 9.0}};
  EXPECT_EQ(choose(c, true, false), 1u);
  EXPECT_EQ(choose(c, false, true), 0u);
}

TEST(Choose, NearTieWithinTheToleranceCountsAsTied) {
  // Index 1 is better by 5e-10 relative; tied, so the not-rich player prefers fewer edges.
  const std::vector<Candidate> near = {{1.0, 1, 1.0}, {1.0 + 5e-10, 2, 1.0}};
  EXPECT_EQ(choose(near, true, false), 0u);
  // Outside the tolerance the better value wins.
  const std::vector<Candidate> far = {{1.0, 1, 1.0}, {1.0 + 2e-9, 2, 1.0}};
  EXPECT_EQ(choose(far, true, false), 1u);
  // The same for a minimiser.
  const std::vector<Candidate> near_min = {{1.0 + 5e-10, 1, 1.0}, {1.0, 2, 1.0}};
  EXPECT_EQ(choose(near_min, false, false), 0u);
  const std::vector<Candidate> far_min = {{1.0 + 2e-9, 1, 1.0}, {1.0, 2, 1.0}};
  EXPECT_EQ(choose(far_min, false, false), 1u);
}

TEST(Choose, RichPrefersMoreNotRichPrefersFewer) {
  const std::vector<Candidate> c = {{5.0, 1, 1.0}, {5.0, 3, 1.0}, {5.0, 2, 1.0}};
  EXPECT_EQ(choose(c, true, true), 1u);
  EXPECT_EQ(choose(c, true, false), 0u);
  EXPECT_EQ(choose(c, false, true), 1u);
  EXPECT_EQ(choose(c, false, false), 0u);
}

TEST(Choose, CountComesBeforeCost) {
  // Rich: more edges although costlier.
  const std::vector<Candidate> c = {{0.0, 1, 1.0}, {0.0, 2, 5.0}};
  EXPECT_EQ(choose(c, true, true), 1u);
  EXPECT_EQ(choose(c, true, false), 0u);
  // Not rich: fewer edges, then the lower cost among those.
  const std::vector<Candidate> d = {{0.0, 2, 0.5}, {0.0, 1, 3.0}, {0.0, 1, 2.0}};
  EXPECT_EQ(choose(d, true, false), 2u);
}

TEST(Choose, ThenLowerCost) {
  // Same value and count (normal vs strong jamming of one edge, say).
  const std::vector<Candidate> c = {{3.0, 1, 2.0}, {3.0, 1, 1.0}, {3.0, 1, 1.5}};
  EXPECT_EQ(choose(c, true, false), 1u);
  EXPECT_EQ(choose(c, true, true), 1u);
  EXPECT_EQ(choose(c, false, false), 1u);
}

TEST(Choose, CostsTieWithTheSameTolerance) {
  // Costs 1 + 5e-10 and 1 tie, so the first in the list wins.
  const std::vector<Candidate> c = {{3.0, 1, 1.0 + 5e-10}, {3.0, 1, 1.0}};
  EXPECT_EQ(choose(c, true, false), 0u);
  const std::vector<Candidate> d = {{3.0, 1, 1.0 + 2e-9}, {3.0, 1, 1.0}};
  EXPECT_EQ(choose(d, true, false), 1u);
}

TEST(Choose, ThenFirstInTheList) {
  EXPECT_EQ(choose(values({2, 2, 2}), true, false), 0u);
  EXPECT_EQ(choose(values({1, 2, 2}), true, false), 1u);
  EXPECT_EQ(choose(values({2, 1, 1}), false, true), 1u);
  EXPECT_EQ(choose(values({0, 0}), true, false), 0u);  // exact zeros tie
}

TEST(Choose, TiedSetIsRelativeToTheBestValueOnly) {
  // a ties with b, b ties with c, but a does not tie with c (the best): the tolerance is not
  // transitive and a is not in the tied set, though the count rule would prefer it.
  const double a = 1.0, b = 1.0 + 0.8e-9, c = 1.0 + 1.6e-9;
  ASSERT_TRUE(ties(a, b));
  ASSERT_TRUE(ties(b, c));
  ASSERT_FALSE(ties(a, c));
  const std::vector<Candidate> cands = {{a, 0, 0.0}, {b, 2, 1.0}, {c, 1, 1.0}};
  // Not rich: fewest among {b, c} is c.
  EXPECT_EQ(choose(cands, true, false), 2u);
  // Rich: most among {b, c} is b.
  EXPECT_EQ(choose(cands, true, true), 1u);
  // Minimiser: the best is a, and only b ties with it.
  const std::vector<Candidate> mins = {{c, 0, 0.0}, {b, 2, 1.0}, {a, 1, 1.0}};
  EXPECT_EQ(choose(mins, false, false), 2u);
  EXPECT_EQ(choose(mins, false, true), 1u);
}

// choose_ranked() must pick what choose() picks from the same candidates sorted by rank, for
// candidates in any order. Values come from a few near-tied clusters (non-transitive ties
// included), with signed zeros and NaNs; counts and costs from small sets with near-tied costs.
TEST(ChooseRanked, PicksWhatChoosePicksFromTheRankedList) {
  std::mt19937 rng(20261216);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> pool = {0.0,          -0.0,        1.0, 1.0 + 0.8e-9,
                                    1.0 + 1.6e-9, 1.0 - 5e-10, 2.0, -1.0,
                                    -1.0 - 5e-10, 3.5,         nan, 1e-300};
  const std::vector<double> costs = {0.0, 1.0, 1.0 + 5e-10, 2.0, 3.0};
  int nan_fronts = 0;
  int picked_not_first = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::size_t n = 1 + rng() % 9;
    std::vector<Candidate> ranked;
    for (std::size_t i = 0; i < n; ++i) {
      // Mostly finite: a NaN in every candidate would leave nothing to choose among.
      const double v = pool[rng() % pool.size()];
      ranked.push_back({std::isnan(v) && rng() % 3 != 0 ? 1.0 : v, static_cast<int>(rng() % 4),
                        costs[rng() % costs.size()]});
    }
    std::vector<std::size_t> rank(n);  // candidate i of the shuffled list is ranked[rank[i]]
    std::iota(rank.begin(), rank.end(), std::size_t{0});
    std::shuffle(rank.begin(), rank.end(), rng);
    for (const bool maximise : {false, true})
      for (const bool rich : {false, true}) {
        const std::size_t expected = choose(ranked, maximise, rich);
        const std::size_t i = choose_ranked(
            n, maximise, rich, [&](std::size_t j) { return ranked[rank[j]].value; },
            [&](std::size_t j) { return ranked[rank[j]].count; },
            [&](std::size_t j) { return ranked[rank[j]].cost; },
            [&](std::size_t j) { return rank[j]; });
        ASSERT_LT(i, n);
        ASSERT_EQ(rank[i], expected) << "trial " << trial;
        if (std::isnan(ranked.front().value)) ++nan_fronts;
        if (expected != 0) ++picked_not_first;
      }
  }
  // The draw reaches the cases that matter.
  EXPECT_GT(nan_fronts, 100);
  EXPECT_GT(picked_not_first, 10000);
}

// choose_by_count() is choose() for candidates whose cost is a function of their count.
TEST(ChooseByCount, PicksWhatChoosePicksWhenCostFollowsCount) {
  std::mt19937 rng(7);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> pool = {0.0, -0.0, 1.0, 1.0 + 0.8e-9, 1.0 + 1.6e-9, 1.0 - 5e-10,
                                    2.0, -1.0, 3.5, nan,          1e-300};
  int picked_not_first = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::size_t n = 1 + rng() % 9;
    std::vector<Candidate> c;
    for (std::size_t i = 0; i < n; ++i) {
      const int k = static_cast<int>(rng() % 4);
      c.push_back({pool[rng() % pool.size()], k, 1.5 * k});
    }
    for (const bool maximise : {false, true})
      for (const bool rich : {false, true}) {
        const std::size_t expected = choose(c, maximise, rich);
        ASSERT_EQ(choose_by_count(
                      n, maximise, rich, [&](std::size_t i) { return c[i].value; },
                      [&](std::size_t i) { return c[i].count; }),
                  expected)
            << "trial " << trial;
        if (expected != 0) ++picked_not_first;
      }
  }
  EXPECT_GT(picked_not_first, 10000);
}

}  // namespace
}  // namespace jamsim
