// The documented draws: SplitMix64's reference outputs, the 53-bit double, uniform_in and the
// drawn states (hand values computed from the definitions in an independent script).
#include "agents/random.hpp"

#include <gtest/gtest.h>

#include "agents/generate/uniform_states.hpp"

namespace jamsim {
namespace {

TEST(Random, SplitMix64MatchesItsReferenceOutputs) {
  SplitMix64 g(1234567);  // the test vector of Vigna's splitmix64.c
  EXPECT_EQ(g.next(), 6457827717110365317ULL);
  EXPECT_EQ(g.next(), 3203168211198807973ULL);
}

TEST(Random, UnitDoubleIsTheHigh53BitsTimesTwoToTheMinus53) {
  EXPECT_EQ(unit_double(0), 0.0);
  EXPECT_EQ(unit_double(~std::uint64_t{0}), 1.0 - 0x1p-53);
  EXPECT_EQ(unit_double(std::uint64_t{1} << 63), 0.5);
  EXPECT_EQ(unit_double((std::uint64_t{1} << 11) - 1), 0.0);  // the low 11 bits are dropped
}

TEST(Random, UniformStatesAreDrawnAgentByAgent) {
  const State x = uniform_states(3, 1, 0.0, 10.0, 3);
  EXPECT_DOUBLE_EQ(x(0, 0), 1.1345034205715454);
  EXPECT_DOUBLE_EQ(x(1, 0), 7.0029351359290235);
  EXPECT_DOUBLE_EQ(x(2, 0), 6.129746825466244);
  const State y = uniform_states(1, 3, 0.0, 10.0, 3);  // the same stream, coordinate by coordinate
  EXPECT_DOUBLE_EQ(y(0, 2), 6.129746825466244);
}

}  // namespace
}  // namespace jamsim
