// The bit-set helpers every module counts and iterates with; popcount has its own bit-parallel
// form on x86 targets without the popcnt instruction, checked here against a plain loop.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "agents/mask.hpp"

namespace jamsim {
namespace {

int slow_count(Mask m) {
  int n = 0;
  for (int i = 0; i < 64; ++i) n += static_cast<int>((m >> i) & 1u);
  return n;
}

TEST(Mask, PopcountAgreesWithALoopOverTheBits) {
  EXPECT_EQ(popcount(0), 0);
  EXPECT_EQ(popcount(~Mask{0}), 64);
  EXPECT_EQ(popcount(Mask{1} << 63), 1);
  for (int i = 0; i <= 64; ++i) {
    EXPECT_EQ(popcount(low_bits(i)), i);
    EXPECT_EQ(popcount(~low_bits(i)), 64 - i);
  }
  std::mt19937_64 rng(7);
  for (int i = 0; i < 10000; ++i) {
    const Mask dense = rng() | rng();
    const Mask sparse = rng() & rng() & rng();
    ASSERT_EQ(popcount(dense), slow_count(dense)) << dense;
    ASSERT_EQ(popcount(sparse), slow_count(sparse)) << sparse;
  }
}

TEST(Mask, BitsIterateAscendingAndRoundTripThroughLists) {
  const Mask m = bit(0) | bit(5) | bit(63);
  EXPECT_EQ(mask_to_list(m), (std::vector<int>{0, 5, 63}));
  EXPECT_EQ(list_to_mask({63, 0, 5}), m);
  EXPECT_TRUE(mask_to_list(0).empty());
}

}  // namespace
}  // namespace jamsim
