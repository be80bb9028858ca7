// SINR gains from positions, against hand values: agents at (0, 0), (0.5, 0), (0, 0.25), the
// jammer at (1, 0), path loss 2.
#include "agents/generate/geometry_gains.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace jamsim {
namespace {

using ::testing::DoubleEq;
using ::testing::ElementsAre;

State three_agents() {
  State p(3, 2);
  p << 0.0, 0.0, 0.5, 0.0, 0.0, 0.25;
  return p;
}

TEST(GeometryGains, EdgeGainIsDistanceToTheMinusPathLoss) {
  const GeometryGains g = geometry_gains(three_agents(), {{0, 1}, {0, 2}}, 2.0, {1.0, 0.0});
  EXPECT_THAT(g.gains, ElementsAre(DoubleEq(4.0), DoubleEq(16.0)));  // 0.5^-2, 0.25^-2
}

TEST(GeometryGains, JamGainIsTheReceiverNearerTheJammer) {
  // Edge 0: agent 1 is 0.5 from the jammer, agent 0 is 1: the direction received at 1 is the
  // weaker one, gain 0.5^-2 = 4. Edge 1: agent 0 at 1 beats agent 2 at sqrt(1.0625): gain 1.
  const GeometryGains g = geometry_gains(three_agents(), {{0, 1}, {0, 2}}, 2.0, {1.0, 0.0});
  EXPECT_THAT(g.jam_gains, ElementsAre(DoubleEq(4.0), DoubleEq(1.0)));
  const GeometryGains cubic = geometry_gains(three_agents(), {{0, 1}}, 3.0, {1.0, 0.0});
  EXPECT_THAT(cubic.jam_gains, ElementsAre(DoubleEq(8.0)));
}

TEST(GeometryGains, JammerOnAnAgentIsRefused) {
  EXPECT_THROW(geometry_gains(three_agents(), {{0, 1}}, 2.0, {0.5, 0.0}), std::invalid_argument);
}

TEST(GeometryGains, AgentsAtOnePlaceAreRefused) {
  State p(2, 2);
  p << 0.3, 0.3, 0.3, 0.3;
  EXPECT_THROW(geometry_gains(p, {{0, 1}}, 2.0, {0.0, 0.0}), std::invalid_argument);
}

TEST(GeometryGains, JammerOfAnotherDimensionIsRefused) {
  EXPECT_THROW(geometry_gains(three_agents(), {{0, 1}}, 2.0, {0.5, 0.0, 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace jamsim
