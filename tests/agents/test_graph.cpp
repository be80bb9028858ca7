// The radio graph: components, labels, the agent-group index c(G'), incident masks, constructor
// checks, weight sums (the cluster measures are in test_clustering.cpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

#include "agents/graph.hpp"
#include "support/graphs.hpp"

namespace jamsim {
namespace {

using ::testing::DoubleEq;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

using test::path3;

TEST(Graph, Accessors) {
  const Graph g(4, {{0, 1}, {2, 1}, {3, 0}}, {0.1, 0.2, 0.3});
  EXPECT_EQ(g.agents(), 4);
  EXPECT_EQ(g.edge_count(), 3);
  EXPECT_EQ(g.edge(1).u, 2);
  EXPECT_EQ(g.edge(1).v, 1);
  EXPECT_EQ(g.weight(2), 0.3);
  EXPECT_THAT(g.weights(), ElementsAre(0.1, 0.2, 0.3));
  EXPECT_EQ(g.all_edges_mask(), Mask{0b111});
}

TEST(Graph, PathComponentsAndGroupIndexByHand) {
  const Graph g = path3();
  // Both edges: connected, c = 9 - 9 = 0.
  EXPECT_EQ(g.component_count(0b11), 1);
  EXPECT_TRUE(g.connected(0b11));
  EXPECT_EQ(g.group_index(0b11), 0.0);
  EXPECT_THAT(g.components(0b11), ElementsAre(ElementsAre(0, 1, 2)));
  // Edge 1 removed: {0,1}, {2}: c = 4 + 1 - 9 = -4.
  EXPECT_EQ(g.component_count(0b01), 2);
  EXPECT_FALSE(g.connected(0b01));
  EXPECT_EQ(g.group_index(0b01), -4.0);
  EXPECT_THAT(g.components(0b01), ElementsAre(ElementsAre(0, 1), ElementsAre(2)));
  EXPECT_THAT(g.component_labels(0b01), ElementsAre(0, 0, 2));
  // Edge 0 removed: {0}, {1,2}: c = 1 + 4 - 9 = -4.
  EXPECT_EQ(g.group_index(0b10), -4.0);
  EXPECT_THAT(g.components(0b10), ElementsAre(ElementsAre(0), ElementsAre(1, 2)));
  EXPECT_THAT(g.component_labels(0b10), ElementsAre(0, 1, 1));
  // No edge: three singletons, c = 3 - 9 = -6.
  EXPECT_EQ(g.component_count(0), 3);
  EXPECT_EQ(g.group_index(0), -6.0);
  EXPECT_THAT(g.component_labels(0), ElementsAre(0, 1, 2));
}

TEST(Graph, LabelsAreTheSmallestMemberWhateverTheEdgeOrder) {
  // Edges listed so that union order would otherwise pick larger roots.
  const Graph g(6, {{3, 4}, {4, 1}, {5, 2}, {2, 0}}, {0.1, 0.1, 0.1, 0.1});
  const Mask all = g.all_edges_mask();
  EXPECT_THAT(g.component_labels(all), ElementsAre(0, 1, 0, 1, 1, 0));
  EXPECT_THAT(g.components(all), ElementsAre(ElementsAre(0, 2, 5), ElementsAre(1, 3, 4)));
  EXPECT_EQ(g.component_count(all), 2);
  // 9 + 9 - 36 = -18.
  EXPECT_EQ(g.group_index(all), -18.0);
  // Only {3,4} and {5,2}: {0}, {1}, {2,5}, {3,4}: 1 + 1 + 4 + 4 - 36 = -26.
  const Mask some = 0b0101;
  EXPECT_THAT(g.component_labels(some), ElementsAre(0, 1, 2, 3, 3, 2));
  EXPECT_THAT(g.components(some),
              ElementsAre(ElementsAre(0), ElementsAre(1), ElementsAre(2, 5), ElementsAre(3, 4)));
  EXPECT_EQ(g.component_count(some), 4);
  EXPECT_EQ(g.group_index(some), -26.0);
}

TEST(Graph, GroupIndexOfACycleWithAChord) {
  // Fig. 2 of the paper: 0-1, 1-2, 2-3, 1-3.
  const Graph g(4, {{0, 1}, {1, 2}, {2, 3}, {1, 3}}, {0.2, 0.2, 0.2, 0.2});
  EXPECT_EQ(g.group_index(g.all_edges_mask()), 0.0);
  // Cut agent 0 off (edge 0 down): 9 + 1 - 16 = -6.
  EXPECT_EQ(g.group_index(0b1110), -6.0);
  // Only edge 2 (2-3): {0}, {1}, {2,3}: 1 + 1 + 4 - 16 = -10.
  EXPECT_EQ(g.group_index(0b0100), -10.0);
  // Dropping one triangle edge keeps it connected.
  EXPECT_EQ(g.component_count(0b1011), 1);
  EXPECT_EQ(g.all_edges_mask(), Mask{0b1111});
}

TEST(Graph, IncidentMasks) {
  const Graph p = path3();
  EXPECT_EQ(p.incident_mask(0), Mask{0b01});
  EXPECT_EQ(p.incident_mask(1), Mask{0b11});
  EXPECT_EQ(p.incident_mask(2), Mask{0b10});
  const Graph g(4, {{0, 1}, {1, 2}, {2, 3}, {1, 3}}, {0.2, 0.2, 0.2, 0.2});
  EXPECT_EQ(g.incident_mask(0), Mask{0b0001});
  EXPECT_EQ(g.incident_mask(1), Mask{0b1011});
  EXPECT_EQ(g.incident_mask(2), Mask{0b0110});
  EXPECT_EQ(g.incident_mask(3), Mask{0b1100});
}

TEST(Graph, WeightSums) {
  const Graph g(3, {{0, 1}, {1, 2}}, {0.1, 0.3});
  const std::vector<double> sums = g.weight_sums();
  ASSERT_EQ(sums.size(), 3u);
  EXPECT_DOUBLE_EQ(sums[0], 0.1);
  EXPECT_DOUBLE_EQ(sums[1], 0.4);
  EXPECT_DOUBLE_EQ(sums[2], 0.3);
  const Graph t(4, {{0, 1}, {1, 2}, {2, 3}, {1, 3}}, {0.1, 0.2, 0.3, 0.05});
  EXPECT_THAT(t.weight_sums(),
              ElementsAre(DoubleEq(0.1), DoubleEq(0.35), DoubleEq(0.5), DoubleEq(0.35)));
}

std::string error_of(int n, std::vector<Edge> edges, std::vector<double> weights) {
  try {
    const Graph g(n, std::move(edges), std::move(weights));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Graph, ConstructorRefusesSelfLoop) {
  EXPECT_THAT(error_of(3, {{0, 1}, {2, 2}}, {0.1, 0.1}), HasSubstr("self-loop"));
  EXPECT_THAT(error_of(3, {{0, 1}, {2, 2}}, {0.1, 0.1}), HasSubstr("edge 1"));
}

TEST(Graph, ConstructorRefusesDuplicates) {
  EXPECT_THAT(error_of(3, {{0, 1}, {1, 2}, {0, 1}}, {0.1, 0.1, 0.1}), HasSubstr("duplicate"));
  // Reversed counts as the same undirected edge.
  EXPECT_THAT(error_of(3, {{0, 1}, {1, 2}, {2, 1}}, {0.1, 0.1, 0.1}), HasSubstr("duplicate"));
  EXPECT_THAT(error_of(3, {{0, 1}, {1, 2}, {2, 1}}, {0.1, 0.1, 0.1}), HasSubstr("edge 2"));
}

TEST(Graph, ConstructorRefusesOutOfRange) {
  EXPECT_THAT(error_of(3, {{0, 3}}, {0.1}), HasSubstr("out of range"));
  EXPECT_THAT(error_of(3, {{-1, 1}}, {0.1}), HasSubstr("out of range"));
  EXPECT_THAT(error_of(3, {{0, 1}, {7, 1}}, {0.1, 0.1}), HasSubstr("edge 1"));
}

TEST(Graph, ConstructorRefusesNonPositiveWeights) {
  EXPECT_THAT(error_of(3, {{0, 1}, {1, 2}}, {0.1, 0.0}), HasSubstr("non-positive weight"));
  EXPECT_THAT(error_of(3, {{0, 1}, {1, 2}}, {-0.5, 0.1}), HasSubstr("non-positive weight"));
  EXPECT_THAT(error_of(3, {{0, 1}, {1, 2}}, {0.1, std::numeric_limits<double>::quiet_NaN()}),
              HasSubstr("non-positive weight"));
}

TEST(Graph, ConstructorRefusesOtherMalformedInput) {
  EXPECT_FALSE(error_of(3, {{0, 1}, {1, 2}}, {0.1}).empty());  // weight count
  EXPECT_FALSE(error_of(0, {}, {}).empty());                   // no agent
  EXPECT_TRUE(error_of(1, {}, {}).empty());                    // a single agent is a graph
}

// The first `count` edges of the complete graph on 12 agents (66 edges).
std::vector<Edge> complete12(int count) {
  std::vector<Edge> out;
  for (int u = 0; u < 12; ++u)
    for (int v = u + 1; v < 12; ++v)
      if (static_cast<int>(out.size()) < count) out.push_back({u, v});
  return out;
}

TEST(Graph, EdgeSetsPast64Edges) {
  // All 66 edges of the complete graph: edge 65 is (10, 11).
  const Graph big(12, complete12(66), std::vector<double>(66, 0.01));
  EXPECT_EQ(big.all_edges().count(), 66);
  EXPECT_TRUE(big.connected(big.all_edges()));
  EXPECT_EQ(big.incident(11).to_list(),
            (std::vector<int>{10, 20, 29, 37, 44, 50, 55, 59, 62, 64, 65}));
  EXPECT_EQ(big.component_count(EdgeSet::from_list({65}, 66)), 11);
  EXPECT_EQ(big.components(EdgeSet::from_list({64, 65}, 66)).back(), (std::vector<int>{9, 10, 11}));
  EXPECT_EQ(big.group_index(EdgeSet::from_list({65}, 66)), 4.0 + 10.0 - 144.0);
  // Without edge 65 and the other edges at agent 11, it is cut off.
  EXPECT_FALSE(big.connected(big.all_edges() - big.incident(11)));
}

TEST(Graph, MaskFormsAt64Edges) {
  const Graph g(12, complete12(64), std::vector<double>(64, 0.01));
  EXPECT_EQ(g.edge_count(), 64);
  EXPECT_EQ(g.all_edges_mask(), ~Mask{0});
  EXPECT_TRUE(g.connected(g.all_edges_mask()));
  // Edge 63, the top bit, is (9, 10).
  EXPECT_EQ(g.edge(63).u, 9);
  EXPECT_EQ(g.edge(63).v, 10);
  EXPECT_NE(g.incident_mask(9) & bit(63), Mask{0});
  EXPECT_NE(g.incident_mask(10) & bit(63), Mask{0});
  EXPECT_EQ(g.incident_mask(11) & bit(63), Mask{0});
  EXPECT_EQ(g.component_count(bit(63)), 11);
}

}  // namespace
}  // namespace jamsim
