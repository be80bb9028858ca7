// Weights from degrees: hand values on a 2 x 3 grid (degrees 2, 3, 2 / 2, 3, 2).
#include "agents/generate/network_weights.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace jamsim {
namespace {

using ::testing::DoubleEq;
using ::testing::Each;
using ::testing::ElementsAre;

// 0 - 1 - 2
// |   |   |
// 3 - 4 - 5
const std::vector<Edge> kGrid{{0, 1}, {0, 3}, {1, 2}, {1, 4}, {2, 5}, {3, 4}, {4, 5}};

TEST(NetworkWeights, MetropolisUsesTheLargerDegreeOfTheTwoEnds) {
  EXPECT_THAT(degrees(6, kGrid), ElementsAre(2, 3, 2, 2, 3, 2));
  EXPECT_THAT(metropolis_weights(6, kGrid),
              ElementsAre(DoubleEq(0.25), DoubleEq(1.0 / 3), DoubleEq(0.25), DoubleEq(0.25),
                          DoubleEq(1.0 / 3), DoubleEq(0.25), DoubleEq(0.25)));
}

TEST(NetworkWeights, MaxDegreeGivesEveryEdgeOneOverOnePlusTheLargestDegree) {
  EXPECT_THAT(max_degree_weights(6, kGrid), Each(DoubleEq(0.25)));
}

TEST(NetworkWeights, EveryAgentsWeightsSumBelowOne) {
  for (const auto& w : {metropolis_weights(6, kGrid), max_degree_weights(6, kGrid)}) {
    std::vector<double> sum(6, 0.0);
    for (std::size_t e = 0; e < kGrid.size(); ++e) {
      sum[static_cast<std::size_t>(kGrid[e].u)] += w[e];
      sum[static_cast<std::size_t>(kGrid[e].v)] += w[e];
    }
    for (const double s : sum) EXPECT_LT(s, 1.0);
  }
}

}  // namespace
}  // namespace jamsim
