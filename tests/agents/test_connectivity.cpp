// Edge and node connectivity, Theta and Theta_V (agents/connectivity.hpp) against values worked
// out by hand, against brute force over every edge subset, and at the documented size limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <random>
#include <vector>

#include "agents/connectivity.hpp"

namespace jamsim {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;

Graph make_graph(int n, const std::vector<Edge>& edges) {
  return Graph(n, edges, std::vector<double>(edges.size(), 0.1));
}

Graph path(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
  return make_graph(n, edges);
}

Graph cycle(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) edges.push_back({i, (i + 1) % n});
  return make_graph(n, edges);
}

Graph star(int leaves) {
  std::vector<Edge> edges;
  for (int i = 1; i <= leaves; ++i) edges.push_back({0, i});
  return make_graph(leaves + 1, edges);
}

Graph complete(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) edges.push_back({i, j});
  return make_graph(n, edges);
}

// The paper's Fig. 2 graph: agent 0 hangs on agent 1 of the triangle 1-2-3.
Graph fig2() {
  return make_graph(4, {{0, 1}, {1, 2}, {2, 3}, {1, 3}});
}

// Theta straight from its definition: every edge subset E', the components of (V, E \ E').
std::vector<int> brute_theta(const Graph& g) {
  const int m = g.edge_count();
  std::vector<int> theta(static_cast<std::size_t>(m), 0);
  for (Mask removed = 1; removed <= low_bits(m); ++removed) {
    const auto i = static_cast<std::size_t>(popcount(removed) - 1);
    theta[i] = std::max(theta[i], g.component_count(g.all_edges_mask() & ~removed));
  }
  return theta;
}

// Edge connectivity from its definition: the smallest removed set that disconnects.
int brute_lambda(const Graph& g) {
  int best = g.edge_count();
  for (Mask removed = 1; removed <= g.all_edges_mask(); ++removed)
    if (!g.connected(g.all_edges_mask() & ~removed)) best = std::min(best, popcount(removed));
  return best;
}

// Node connectivity from its definition: the smallest deleted set leaving >= 2 components.
int brute_kappa(const Graph& g) {
  const int n = g.agents();
  int best = n - 1;
  for (Mask deleted = 1; deleted < low_bits(n); ++deleted) {
    Mask kept = g.all_edges_mask();
    for_each_bit(deleted, [&](int v) { kept &= ~g.incident_mask(v); });
    // Deleted nodes are isolated in (V, kept); what is left is disconnected iff the number of
    // components exceeds the deleted count by two or more.
    if (g.component_count(kept) - popcount(deleted) >= 2) best = std::min(best, popcount(deleted));
  }
  return best;
}

Graph random_connected(std::mt19937& rng, int n, int extra) {
  std::vector<Edge> edges;
  for (int v = 1; v < n; ++v)
    edges.push_back({std::uniform_int_distribution<int>(0, v - 1)(rng), v});
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int tries = 0; tries < 50 && extra > 0; ++tries) {
    const int u = pick(rng);
    const int v = pick(rng);
    if (u == v) continue;
    const bool seen = std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
      return (e.u == u && e.v == v) || (e.u == v && e.v == u);
    });
    if (seen) continue;
    edges.push_back({u, v});
    --extra;
  }
  return make_graph(n, edges);
}

TEST(Connectivity, PaperFig2Graph) {
  const Graph g = fig2();
  EXPECT_EQ(edge_connectivity(g), 1);
  EXPECT_EQ(node_connectivity(g), 1);
  // The paper, after Proposition lem6: Theta = [2, 2, 3, 4].
  EXPECT_THAT(*edge_theta(g), ElementsAre(2, 2, 3, 4));
  // Deleting agent 1 leaves {0} and {2, 3}; two deletions leave two singletons at best.
  EXPECT_THAT(*node_theta(g), ElementsAre(2, 2, 1, 0));
}

TEST(Connectivity, PaperCasePath) {
  const Graph g = path(3);
  EXPECT_EQ(edge_connectivity(g), 1);
  EXPECT_EQ(node_connectivity(g), 1);
  EXPECT_THAT(*edge_theta(g), ElementsAre(2, 3));
  EXPECT_THAT(*node_theta(g), ElementsAre(2, 1, 0));
}

TEST(Connectivity, Paths) {
  // A tree: every removed edge adds a component.
  EXPECT_THAT(*edge_theta(path(6)), ElementsAre(2, 3, 4, 5, 6));
  // Deleting i interior nodes, no two adjacent, leaves min(i + 1, n - i) pieces.
  EXPECT_THAT(*node_theta(path(5)), ElementsAre(2, 3, 2, 1, 0));
  EXPECT_THAT(*node_theta(path(6)), ElementsAre(2, 3, 3, 2, 1, 0));
  EXPECT_EQ(edge_connectivity(path(2)), 1);
  EXPECT_EQ(node_connectivity(path(2)), 1);  // K_2: complete, n - 1
  EXPECT_EQ(node_connectivity(path(7)), 1);
}

TEST(Connectivity, Cycles) {
  // One cut leaves a path; after that each cut adds a component.
  EXPECT_THAT(*edge_theta(cycle(5)), ElementsAre(1, 2, 3, 4, 5));
  // i deleted nodes leave at most min(i, n - i) arcs.
  EXPECT_THAT(*node_theta(cycle(5)), ElementsAre(1, 2, 2, 1, 0));
  EXPECT_THAT(*node_theta(cycle(6)), ElementsAre(1, 2, 3, 2, 1, 0));
  EXPECT_EQ(edge_connectivity(cycle(5)), 2);
  EXPECT_EQ(node_connectivity(cycle(5)), 2);
  EXPECT_EQ(node_connectivity(cycle(3)), 2);  // K_3
}

TEST(Connectivity, Stars) {
  EXPECT_THAT(*edge_theta(star(4)), ElementsAre(2, 3, 4, 5));
  // The centre first: n - 1 leaves; every further deletion removes one of them.
  EXPECT_THAT(*node_theta(star(4)), ElementsAre(4, 3, 2, 1, 0));
  EXPECT_EQ(edge_connectivity(star(4)), 1);
  EXPECT_EQ(node_connectivity(star(4)), 1);
}

TEST(Connectivity, CompleteGraphs) {
  // K_4: p parts cost the fewest crossing edges as p - 1 singletons and one block:
  // 3 edges for 2 parts, 5 for 3, 6 for 4.
  EXPECT_THAT(*edge_theta(complete(4)), ElementsAre(1, 1, 2, 2, 3, 4));
  // K_5: 4 edges for 2 parts, 7 for 3, 9 for 4, 10 for 5.
  EXPECT_THAT(*edge_theta(complete(5)), ElementsAre(1, 1, 1, 2, 2, 2, 3, 3, 4, 5));
  EXPECT_THAT(*node_theta(complete(4)), ElementsAre(1, 1, 1, 0));
  EXPECT_EQ(edge_connectivity(complete(5)), 4);
  EXPECT_EQ(node_connectivity(complete(5)), 4);
  EXPECT_EQ(edge_connectivity(complete(11)), 10);
  EXPECT_EQ(node_connectivity(complete(11)), 10);
}

TEST(Connectivity, EdgeAndNodeConnectivityDiffer) {
  // Two triangles sharing agent 2 (a bow tie): lambda = 2, but deleting agent 2 disconnects.
  const Graph g = make_graph(5, {{0, 1}, {1, 2}, {0, 2}, {2, 3}, {3, 4}, {2, 4}});
  EXPECT_EQ(edge_connectivity(g), 2);
  EXPECT_EQ(node_connectivity(g), 1);
  EXPECT_THAT(*node_theta(g), ElementsAre(2, 2, 2, 1, 0));
}

TEST(Connectivity, OneAgentAndDisconnectedGraphs) {
  const Graph one(1, {}, {});
  EXPECT_EQ(edge_connectivity(one), 0);
  EXPECT_EQ(node_connectivity(one), 0);
  EXPECT_TRUE(edge_theta(one)->empty());
  EXPECT_THAT(*node_theta(one), ElementsAre(0));
  const Graph split = make_graph(4, {{0, 1}, {2, 3}});
  EXPECT_EQ(edge_connectivity(split), 0);
  EXPECT_EQ(node_connectivity(split), 0);
  EXPECT_THAT(*edge_theta(split), ElementsAre(3, 4));
}

TEST(Connectivity, AgreesWithBruteForceOnRandomGraphs) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 8)(rng);
    const Graph g = random_connected(rng, n, std::uniform_int_distribution<int>(0, 8)(rng));
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << ": n = " << n << ", m = " << g.edge_count());
    EXPECT_THAT(*edge_theta(g), ElementsAreArray(brute_theta(g)));
    EXPECT_EQ(edge_connectivity(g), brute_lambda(g));
    EXPECT_EQ(node_connectivity(g), brute_kappa(g));
  }
}

TEST(Connectivity, ThetaIsMonotoneAndEndsAtN) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Graph g = random_connected(rng, 9, 12);
    const std::vector<int> theta = *edge_theta(g);
    EXPECT_TRUE(std::is_sorted(theta.begin(), theta.end()));
    EXPECT_EQ(theta.back(), g.agents());
    // Theta_lambda is the first entry above one.
    const int lambda = edge_connectivity(g);
    EXPECT_EQ(theta[static_cast<std::size_t>(lambda - 1)], 2);
    if (lambda > 1) {
      EXPECT_EQ(theta[static_cast<std::size_t>(lambda - 2)], 1);
    }
  }
}

TEST(Connectivity, SizeLimits) {
  EXPECT_FALSE(edge_theta(path(kMaxThetaAgents + 1)).has_value());
  EXPECT_FALSE(node_theta(path(kMaxThetaNodesAgents + 1)).has_value());
  EXPECT_FALSE(edge_theta(path(5), 4).has_value());  // a caller may ask for less
  EXPECT_FALSE(node_theta(path(5), 4).has_value());
  // Connectivities have no limit: a tree of 65 agents on 64 edges, and a 64-cycle.
  EXPECT_EQ(edge_connectivity(path(65)), 1);
  EXPECT_EQ(node_connectivity(path(65)), 1);
  EXPECT_EQ(edge_connectivity(cycle(64)), 2);
  EXPECT_EQ(node_connectivity(cycle(64)), 2);
}

TEST(Connectivity, LargestThetaIsQuick) {
  // At the documented limit the enumeration must stay interactive (well under a few seconds
  // even in a debug build on a loaded machine).
  std::vector<Edge> edges;
  for (int i = 0; i < kMaxThetaAgents; ++i) {
    edges.push_back({i, (i + 1) % kMaxThetaAgents});
    edges.push_back({i, (i + 5) % kMaxThetaAgents});
  }
  const Graph g = make_graph(kMaxThetaAgents, edges);
  const auto start = std::chrono::steady_clock::now();
  const auto theta = edge_theta(g);
  const auto nodes = node_theta(path(kMaxThetaNodesAgents));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(theta.has_value());
  ASSERT_TRUE(nodes.has_value());
  EXPECT_EQ(theta->back(), kMaxThetaAgents);
  EXPECT_EQ((*nodes)[1], 3);
  EXPECT_LT(seconds, 20.0);
}

// Node connectivity by its definition on small random graphs: the fewest agents whose deletion
// leaves at least two agents disconnected (n - 1 when none does), by every subset of agents. It
// guards the planner-free shortcut of node_connectivity (sources past the best cut are skipped).
TEST(Connectivity, NodeConnectivityIsTheSmallestSeparatingSetOfAgents) {
  std::mt19937 rng(20261218);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 9)(rng);
    const double p = std::uniform_real_distribution<double>(0.2, 1.0)(rng);
    std::vector<Edge> edges;
    for (int u = 0; u < n; ++u)
      for (int v = u + 1; v < n; ++v)
        if (v == u + 1 || std::bernoulli_distribution(p)(rng)) edges.push_back({u, v});
    const Graph g(n, edges, std::vector<double>(edges.size(), 0.5 / n));
    int want = n - 1;
    for (unsigned removed = 0; removed < (1u << n); ++removed) {
      const int size = std::popcount(removed);
      if (size >= want || n - size < 2) continue;
      std::vector<int> label(static_cast<std::size_t>(n));
      for (int v = 0; v < n; ++v) label[static_cast<std::size_t>(v)] = v;
      for (bool changed = true; changed;) {
        changed = false;
        for (const Edge& e : edges) {
          if (((removed >> e.u) & 1u) != 0 || ((removed >> e.v) & 1u) != 0) continue;
          int& a = label[static_cast<std::size_t>(e.u)];
          int& b = label[static_cast<std::size_t>(e.v)];
          if (a != b) {
            a = b = std::min(a, b);
            changed = true;
          }
        }
      }
      int first = -1;
      bool split = false;
      for (int v = 0; v < n; ++v) {
        if (((removed >> v) & 1u) != 0) continue;
        if (first < 0) first = label[static_cast<std::size_t>(v)];
        split = split || label[static_cast<std::size_t>(v)] != first;
      }
      if (split) want = size;
    }
    EXPECT_EQ(node_connectivity(g), want) << "trial " << trial << ", n " << n;
  }
}

}  // namespace
}  // namespace jamsim
