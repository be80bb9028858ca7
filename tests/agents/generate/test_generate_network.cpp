// The generators of network.generate: the documented draws for a seed (values computed by hand
// from SplitMix64's definition in an independent script), the connect rules, hand-counted
// degrees and edges for the deterministic kinds, statistics of the random ones, and the bounds.
#include "agents/generate/generate_network.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "agents/generate/network_weights.hpp"

namespace jamsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

using Pairs = std::vector<std::pair<int, int>>;

Pairs pairs(const std::vector<Edge>& edges) {
  Pairs out;
  for (const Edge& e : edges) out.emplace_back(e.u, e.v);
  return out;
}

GenerateSpec geometric(int n, double radius, std::uint64_t seed,
                       ConnectRule connect = ConnectRule::resample) {
  GenerateSpec s;
  s.kind = NetworkKind::geometric;
  s.agents = n;
  s.radius = radius;
  s.seed = seed;
  s.connect = connect;
  return s;
}

GenerateSpec fixed(NetworkKind kind, int n) {
  GenerateSpec s;
  s.kind = kind;
  s.agents = n;
  return s;
}

std::string refusal(const GenerateSpec& s, std::string* key = nullptr) {
  try {
    generate_network(s);
  } catch (const GenerateError& e) {
    if (key != nullptr) *key = e.key();
    return e.what();
  }
  return "";
}

TEST(GenerateNetwork, GeometricDrawIsTheDocumentedOneForASeed) {
  const GeneratedNetwork g = draw_network(geometric(5, 0.5, 7), 7);
  // Agent by agent, x then y, each (u >> 11) * 2^-53 of SplitMix64(7).
  EXPECT_DOUBLE_EQ(g.positions(0, 0), 0.3898297483912715);
  EXPECT_DOUBLE_EQ(g.positions(0, 1), 0.01678829452815611);
  EXPECT_DOUBLE_EQ(g.positions(1, 0), 0.9007606806068834);
  EXPECT_DOUBLE_EQ(g.positions(1, 1), 0.5829302930280781);
  EXPECT_DOUBLE_EQ(g.positions(4, 1), 0.41314139741777933);
  EXPECT_EQ(pairs(g.edges), (Pairs{{0, 2}, {0, 3}, {0, 4}, {2, 3}, {2, 4}, {3, 4}}));
}

TEST(GenerateNetwork, GeometricInThreeDimensionsDrawsThreeCoordinatesPerAgent) {
  GenerateSpec s = geometric(3, 0.9, 1);
  s.dim = 3;
  const GeneratedNetwork g = generate_network(s);
  ASSERT_EQ(g.positions.cols(), 3);
  EXPECT_DOUBLE_EQ(g.positions(0, 2), 0.9710027535867962);
  EXPECT_DOUBLE_EQ(g.positions(2, 0), 0.877348686764173);
  EXPECT_EQ(pairs(g.edges), (Pairs{{0, 1}, {0, 2}, {1, 2}}));
}

TEST(GenerateNetwork, ErdosRenyiDrawsOneNumberPerPairInLexicographicOrder) {
  GenerateSpec s;
  s.kind = NetworkKind::erdos_renyi;
  s.agents = 6;
  s.p = 0.5;
  s.seed = 11;
  EXPECT_EQ(pairs(draw_network(s, 11).edges),
            (Pairs{{0, 1}, {0, 2}, {0, 5}, {1, 3}, {1, 5}, {2, 4}, {2, 5}}));
}

TEST(GenerateNetwork, SameSeedGivesTheSameGraph) {
  const GeneratedNetwork a = generate_network(geometric(40, 0.3, 99));
  const GeneratedNetwork b = generate_network(geometric(40, 0.3, 99));
  EXPECT_EQ(pairs(a.edges), pairs(b.edges));
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_NE(pairs(a.edges), pairs(generate_network(geometric(40, 0.3, 100)).edges));
}

TEST(GenerateNetwork, ResampleTakesTheNextSeedsUntilConnected) {
  // Seeds 7..10 give disconnected graphs (hand-checked), seed 11 a connected one.
  const GeneratedNetwork g = generate_network(geometric(5, 0.5, 7));
  EXPECT_EQ(g.tries, 5);
  EXPECT_EQ(g.seed, 11U);
  EXPECT_EQ(pairs(g.edges), (Pairs{{0, 1}, {0, 2}, {1, 2}, {2, 3}, {2, 4}, {3, 4}}));
  EXPECT_DOUBLE_EQ(g.positions(0, 0), 0.3162443929209082);
}

TEST(GenerateNetwork, LargestKeepsTheGiantComponentRenumberedInOrder) {
  // Seed 7: agent 1 is alone; 0, 2, 3, 4 form a K4 and become 0, 1, 2, 3.
  const GeneratedNetwork g = generate_network(geometric(5, 0.5, 7, ConnectRule::largest));
  EXPECT_EQ(g.agents, 4);
  EXPECT_EQ(g.tries, 1);
  EXPECT_THAT(g.drawn_index, ElementsAre(0, 2, 3, 4));
  EXPECT_EQ(pairs(g.edges), (Pairs{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  ASSERT_EQ(g.positions.rows(), 4);
  EXPECT_DOUBLE_EQ(g.positions(1, 0), 0.45244189501146836);  // drawn agent 2
}

TEST(GenerateNetwork, ErrorRuleRefusesADisconnectedGraph) {
  std::string key;
  EXPECT_THAT(refusal(geometric(5, 0.5, 7, ConnectRule::error), &key),
              HasSubstr("disconnected (2 components)"));
  EXPECT_EQ(key, "connect");
}

TEST(GenerateNetwork, ResampleGivesUpAfterItsTries) {
  std::string key;
  EXPECT_THAT(refusal(geometric(20, 1e-6, 1), &key),
              HasSubstr("no connected graph in 1000 tries (seeds 1..1000)"));
  EXPECT_EQ(key, "connect");
}

TEST(GenerateNetwork, ResampleTriesShrinkSoThePairTestsStayBounded) {
  // 5000 agents: 12,497,500 pairs a try, so 80 tries within 10^9 pair tests.
  EXPECT_EQ(resample_tries(kMaxRandomAgents), 80);
  EXPECT_EQ(resample_tries(1415), 999);  // 1,000,405 pairs
  EXPECT_EQ(resample_tries(1414), 1000);
  EXPECT_EQ(resample_tries(2), 1000);
}

TEST(GenerateNetwork, GridHasTheHandCountedEdgesAndDegrees) {
  GenerateSpec s;
  s.kind = NetworkKind::grid;
  s.rows = 3;
  s.cols = 4;
  const GeneratedNetwork g = generate_network(s);
  EXPECT_EQ(g.agents, 12);
  EXPECT_EQ(g.edges.size(), 17U);  // 3 rows of 3 + 4 columns of 2
  EXPECT_EQ(pairs(g.edges).front(), std::pair(0, 1));
  EXPECT_EQ(pairs(g.edges)[1], std::pair(0, 4));
  EXPECT_THAT(degrees(g.agents, g.edges), ElementsAre(2, 3, 3, 2, 3, 4, 4, 3, 2, 3, 3, 2));
  EXPECT_EQ(g.positions.rows(), 0);
}

TEST(GenerateNetwork, RingPathStarAndCompleteHaveTheHandCountedEdges) {
  const GeneratedNetwork ring = generate_network(fixed(NetworkKind::ring, 5));
  EXPECT_EQ(pairs(ring.edges), (Pairs{{0, 1}, {0, 4}, {1, 2}, {2, 3}, {3, 4}}));
  EXPECT_THAT(degrees(5, ring.edges), ElementsAre(2, 2, 2, 2, 2));
  const GeneratedNetwork path = generate_network(fixed(NetworkKind::path, 5));
  EXPECT_EQ(pairs(path.edges), (Pairs{{0, 1}, {1, 2}, {2, 3}, {3, 4}}));
  const GeneratedNetwork star = generate_network(fixed(NetworkKind::star, 5));
  EXPECT_THAT(degrees(5, star.edges), ElementsAre(4, 1, 1, 1, 1));
  const GeneratedNetwork complete = generate_network(fixed(NetworkKind::complete, 6));
  EXPECT_EQ(complete.edges.size(), 15U);
  EXPECT_THAT(degrees(6, complete.edges), ElementsAre(5, 5, 5, 5, 5, 5));
}

TEST(GenerateNetwork, HasNoSixtyFourEdgeLimit) {
  EXPECT_EQ(generate_network(fixed(NetworkKind::ring, 200)).edges.size(), 200U);
  EXPECT_EQ(generate_network(fixed(NetworkKind::complete, 20)).edges.size(), 190U);
}

TEST(GenerateNetwork, RandomEdgesComeOutLexicographic) {
  const auto edges = generate_network(geometric(60, 0.25, 3)).edges;
  EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return std::pair(a.u, a.v) < std::pair(b.u, b.v);
  }));
  for (const Edge& e : edges) EXPECT_LT(e.u, e.v);
}

TEST(GenerateNetwork, ErdosRenyiEdgeShareIsNearP) {
  GenerateSpec s;
  s.kind = NetworkKind::erdos_renyi;
  s.agents = 200;
  s.p = 0.1;
  s.seed = 5;
  const double m = static_cast<double>(generate_network(s).edges.size());
  const double pairs_n = 200.0 * 199 / 2;
  const double sd = std::sqrt(pairs_n * 0.1 * 0.9);
  EXPECT_NEAR(m, 0.1 * pairs_n, 5 * sd);
}

TEST(GenerateNetwork, GeometricEdgeShareIsNearTheDiscInTheSquare) {
  // P(|p - q| <= r) for two uniform points of the unit square: pi r^2 - 8 r^3 / 3 + r^4 / 2.
  const double r = 0.1;
  const double share = std::numbers::pi * r * r - 8 * r * r * r / 3 + r * r * r * r / 2;
  const GeneratedNetwork g = draw_network(geometric(400, r, 17), 17);
  const double pairs_n = 400.0 * 399 / 2;
  EXPECT_NEAR(static_cast<double>(g.edges.size()) / pairs_n, share, 0.1 * share);
  EXPECT_GE(g.positions.minCoeff(), 0.0);
  EXPECT_LT(g.positions.maxCoeff(), 1.0);
}

TEST(GenerateNetwork, CompleteGraphTooLargeIsRefusedBeforeAllocating) {
  std::string key;
  EXPECT_THAT(refusal(fixed(NetworkKind::complete, kMaxGeneratedAgents), &key),
              HasSubstr("has 4999950000 edges (at most 1000000)"));
  EXPECT_EQ(key, "agents");
}

TEST(GenerateNetwork, DenseRandomGraphStopsAtTheEdgeBound) {
  GenerateSpec s;
  s.kind = NetworkKind::erdos_renyi;
  s.agents = 2000;
  s.p = 1;
  s.seed = 1;
  std::string key;
  EXPECT_THAT(refusal(s, &key), HasSubstr("more than 1000000 edges"));
  EXPECT_EQ(key, "p");
}

TEST(GenerateNetwork, OutOfRangeParametersAreRefused) {
  EXPECT_THAT(refusal(fixed(NetworkKind::ring, 2)), HasSubstr("takes 3..100000 agents"));
  EXPECT_THAT(refusal(geometric(kMaxRandomAgents + 1, 0.1, 1)), HasSubstr("takes 2..5000 agents"));
  GenerateSpec s = geometric(5, 0.5, 1);
  s.dim = 4;
  EXPECT_THAT(refusal(s), HasSubstr("dim must be 2 or 3"));
}

}  // namespace
}  // namespace jamsim
