// EdgeSet: the model's set of edges (or nodes) of any size. Its order must be the integer order of
// a 64-bit Mask (the planner's ties and the traces depend on it), and its operations must hold
// past 64 elements.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "agents/edge_set.hpp"

namespace jamsim {
namespace {

TEST(EdgeSet, OrderEqualsTheIntegerOrderOfItsMaskUpTo64Bits) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const int size = 1 + static_cast<int>(rng() % 64);
    const Mask a = rng() & low_bits(size);
    const Mask b =
        (trial % 3 == 0 ? a ^ bit(static_cast<int>(rng() % static_cast<Mask>(size))) : rng()) &
        low_bits(size);
    const EdgeSet x = EdgeSet::from_mask(a, size);
    const EdgeSet y = EdgeSet::from_mask(b, size);
    EXPECT_EQ(x < y, a < b) << a << " " << b;
    EXPECT_EQ(x == y, a == b);
    EXPECT_EQ(x.to_mask(), a);
    EXPECT_EQ((x | y).to_mask(), a | b);
    EXPECT_EQ((x & y).to_mask(), a & b);
    EXPECT_EQ((x - y).to_mask(), a & ~b);
    EXPECT_EQ(x.count(), popcount(a));
    EXPECT_EQ(x.to_list(), mask_to_list(a));
  }
}

TEST(EdgeSet, OrderIsDecidedByTheHighestMemberPast64) {
  const EdgeSet low = EdgeSet::from_list({0, 1, 2, 63, 64}, 130);
  const EdgeSet high = EdgeSet::from_list({65}, 130);
  EXPECT_LT(low, high);
  EXPECT_LT(EdgeSet::from_list({129}, 130), EdgeSet::from_list({0, 129}, 130));
  EXPECT_GT(EdgeSet::from_list({100}, 130), EdgeSet::from_list({99, 98, 3}, 130));
}

TEST(EdgeSet, CapacityDoesNotChangeEqualityOrOrder) {
  EXPECT_EQ(EdgeSet(), EdgeSet(100));
  EXPECT_EQ(EdgeSet::from_list({3, 70}, 71), EdgeSet::from_list({3, 70}, 200));
  EXPECT_LT(EdgeSet::from_list({3}, 200), EdgeSet::from_list({70}, 71));
  EXPECT_LT(EdgeSet(), EdgeSet::from_list({0}, 1));
}

TEST(EdgeSet, OperationsHoldPast64Members) {
  const EdgeSet a = EdgeSet::from_list({1, 64, 65, 99}, 100);
  const EdgeSet b = EdgeSet::from_list({64, 98, 99}, 100);
  EXPECT_EQ((a | b).to_list(), (std::vector<int>{1, 64, 65, 98, 99}));
  EXPECT_EQ((a & b).to_list(), (std::vector<int>{64, 99}));
  EXPECT_EQ((a - b).to_list(), (std::vector<int>{1, 65}));
  EXPECT_EQ(a.count(), 4);
  EXPECT_TRUE(a.test(99));
  EXPECT_FALSE(a.test(98));
  EXPECT_FALSE(a.test(1000));  // beyond the capacity: not a member
  EXPECT_TRUE((a & b).is_subset_of(a));
  EXPECT_FALSE(a.is_subset_of(b));
  EXPECT_EQ(EdgeSet::all(100).count(), 100);
  EXPECT_TRUE((EdgeSet::all(100) - EdgeSet::all(100)).none());
  EXPECT_TRUE(a.any());
  EXPECT_THROW((void)a.to_mask(), std::logic_error);
  EXPECT_EQ(EdgeSet::from_list({1, 63}, 100).to_mask(), bit(1) | bit(63));
}

TEST(EdgeSet, MixesWithADefaultSetAsTheEmptySet) {
  EdgeSet none;
  none |= EdgeSet::from_list({70}, 80);
  EXPECT_EQ(none.to_list(), std::vector<int>{70});
  EXPECT_EQ((EdgeSet::from_list({5, 70}, 80) - EdgeSet()).count(), 2);
  EXPECT_TRUE((EdgeSet::from_list({5, 70}, 80) & EdgeSet()).none());
}

TEST(EdgeSet, IteratesInAscendingOrder) {
  std::vector<int> seen;
  EdgeSet::from_list({200, 3, 64, 127, 128}, 201).for_each([&](int i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<int>{3, 64, 127, 128, 200}));
}

// A set of capacity up to 64 is kept inline, a larger one on the heap: every operation between the
// two kinds, and across the 64 boundary as a set grows, must be that of their member lists.
TEST(EdgeSet, InlineAndHeapSetsAgreeWithTheirMemberLists) {
  std::mt19937_64 rng(18);
  auto draw = [&](int size) {
    std::vector<int> members;
    for (int i = 0; i < size; ++i)
      if (rng() % 3 == 0) members.push_back(i);
    return members;
  };
  // Integer order of the members' bits: the larger highest differing member wins.
  auto less = [](std::vector<int> a, std::vector<int> b) {
    return std::lexicographical_compare(a.rbegin(), a.rend(), b.rbegin(), b.rend());
  };
  for (int trial = 0; trial < 3000; ++trial) {
    const int na = static_cast<int>(rng() % 131);
    const int nb = trial % 2 == 0 ? na : static_cast<int>(rng() % 131);
    const std::vector<int> la = draw(na);
    const std::vector<int> lb = draw(nb);
    const EdgeSet a = EdgeSet::from_list(la, na);
    const EdgeSet b = EdgeSet::from_list(lb, nb);
    std::vector<int> u, i, d;
    std::set_union(la.begin(), la.end(), lb.begin(), lb.end(), std::back_inserter(u));
    std::set_intersection(la.begin(), la.end(), lb.begin(), lb.end(), std::back_inserter(i));
    std::set_difference(la.begin(), la.end(), lb.begin(), lb.end(), std::back_inserter(d));
    ASSERT_EQ((a | b).to_list(), u) << na << " " << nb;
    ASSERT_EQ((a & b).to_list(), i) << na << " " << nb;
    ASSERT_EQ((a - b).to_list(), d) << na << " " << nb;
    ASSERT_EQ(a == b, la == lb);
    ASSERT_EQ(a < b, less(la, lb));
    ASSERT_EQ(a.is_subset_of(b), d.empty());
    ASSERT_EQ(a.count(), static_cast<int>(la.size()));
    ASSERT_EQ(a.size(), na);
    // Growing one element at a time across 64 keeps the members.
    EdgeSet grown;
    for (const int e : la) grown.set(e);
    ASSERT_EQ(grown, a);
    ASSERT_EQ(grown.to_list(), la);
    if (la.empty() || la.back() < 64) {
      ASSERT_EQ(EdgeSet::from_mask(a.to_mask(), na), a);
    }
  }
}

}  // namespace
}  // namespace jamsim
