// The planner's fast rules (players/search/fast_rules.hpp) against JamGame, their specification,
// on seeded random graphs, states and moves: the same active sets, the same X[t+1], z and stage
// payoff to the bit, and the same defender replies in the same order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "agents/consensus.hpp"
#include "players/game/jam_game.hpp"
#include "players/search/fast_rules.hpp"
#include "players/search/move_tables.hpp"
#include "support/snapshots.hpp"

namespace jamsim {
namespace {

std::uint64_t bits_of(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

int pick(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
Mask random_mask(std::mt19937& rng, int edges) {
  const Mask all = edges >= 64 ? ~Mask{0} : (Mask{1} << edges) - 1;
  return std::uniform_int_distribution<Mask>(0, all)(rng);
}

// A connected graph on n agents with up to max_edges edges and random positive weights.
Graph random_graph(std::mt19937& rng, int n, int max_edges) {
  std::vector<Edge> edges;
  for (int v = 1; v < n; ++v) edges.push_back({pick(rng, 0, v - 1), v});
  for (int u = 0; u < n && static_cast<int>(edges.size()) < max_edges; ++u)
    for (int v = u + 1; v < n && static_cast<int>(edges.size()) < max_edges; ++v) {
      const bool tree_edge = std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
        return (e.u == u && e.v == v) || (e.u == v && e.v == u);
      });
      if (!tree_edge && pick(rng, 0, 1) == 1) edges.push_back({u, v});
    }
  const int most = max_degree(n, edges);
  std::vector<double> weights;
  for (std::size_t e = 0; e < edges.size(); ++e) weights.push_back(uniform(rng, 0.01, 0.99 / most));
  return Graph(n, edges, weights);
}

struct RandomGame {
  std::shared_ptr<const GameSpec> spec;
  Snapshot snapshot;
};

// Attacker energy is kept small, so that JamGame's move list stays short on 20 edges.
RandomGame random_game(std::mt19937& rng, int n, int max_edges, Eigen::Index dims) {
  test::GameSetup setup;
  setup.attacker = {0.5, 0.5, 1, 1};
  setup.defender = {uniform(rng, 0.0, 4.0), uniform(rng, 0.0, 3.0), 2, 1};
  setup.a = uniform(rng, 0.1, 2.0);
  setup.b = pick(rng, 0, 1) == 0 ? 0.0 : uniform(rng, 0.1, 1.0);
  setup.cost_recover = uniform(rng, 0.3, 1.5);
  RandomGame g;
  g.spec = test::make_game(setup, random_graph(rng, n, max_edges));
  g.snapshot = test::make_snapshot(g.spec, Role::attacker, 0,
                                   std::vector<double>(static_cast<std::size_t>(n)));
  g.snapshot.x = State(n, dims);
  for (Eigen::Index i = 0; i < g.snapshot.x.size(); ++i)
    g.snapshot.x.data()[i] = uniform(rng, -10.0, 10.0);
  return g;
}

// A quarter of the attacks jam every edge normally, so that large jams (the fast enumeration's
// path for more than 16 edges down) are met.
MaskAction random_attack(std::mt19937& rng, const GameSpec& spec) {
  MaskAction a;
  if (pick(rng, 0, 3) == 0) {
    a.normal = (Mask{1} << spec.graph.edge_count()) - 1;  // at most 20 edges
    return a;
  }
  a.strong = random_mask(rng, spec.graph.edge_count()) & random_mask(rng, spec.graph.edge_count());
  a.normal = random_mask(rng, spec.graph.edge_count()) & ~a.strong;
  return a;
}

TEST(FastRules, FastRulesMatchJamGameBitForBit) {
  std::mt19937 rng(20261217);
  // Each of the enumeration's four paths is met (none affordable, one edge, few of many, all).
  std::array<int, 4> paths{};
  for (int trial = 0; trial < 300; ++trial) {
    const int n = pick(rng, 2, 8);
    const RandomGame g = random_game(rng, n, pick(rng, n - 1, 20), pick(rng, 1, 3));
    const JamGame game(g.snapshot);
    const MoveTable no_moves;
    const search::Tables rules(game, no_moves, g.snapshot.x.cols());
    const GameSpec& spec = *g.spec;
    for (int move = 0; move < 8; ++move) {
      const MaskAction attack = random_attack(rng, spec);
      const MoveLinks links = MoveLinks::of(spec.link, attack);
      const Step t = pick(rng, 0, 2);
      const double spent_d = uniform(rng, 0.0, 3.0);
      // The replies: JamGame's list in its ascending order, the fast one walked largest first.
      std::vector<Mask> expected;
      game.defender_moves(t, spent_d, attack, expected);
      const int fit = search::reply_edges_that_fit(
          spec.player(Role::defender).energy.supply(t) - spent_d, spec.cost_recover);
      ++paths[fit == 0                                          ? 0
              : fit == 1                                        ? 1
              : links.down_count > 16 && fit < links.down_count ? 2
                                                                : 3];
      std::vector<Mask> fast;
      search::for_each_reply_down(links, fit, [&](Mask r, int count) {
        EXPECT_EQ(count, popcount(r));
        fast.push_back(r);
        return true;
      });
      ASSERT_FALSE(fast.empty());
      EXPECT_EQ(search::largest_reply(links, fit), fast.front());
      std::reverse(fast.begin(), fast.end());
      ASSERT_EQ(fast, expected) << "trial " << trial;
      // The stage of each reply (of some 64 spread over long lists): active set, X[t+1], z and
      // the payoff, bit for bit.
      const std::size_t stride = std::max<std::size_t>(1, expected.size() / 64);
      for (std::size_t j = 0; j < expected.size(); j += stride) {
        const Mask r = expected[j];
        State next;
        const StageOutcome want = game.stage(g.snapshot.x, attack, r, next);
        const Mask active = links.active(r);
        ASSERT_EQ(active, want.active);
        State fast_next(g.snapshot.x.rows(), g.snapshot.x.cols());
        const search::StagePayoff got =
            search::stage_payoff(rules, g.snapshot.x.data(), active, fast_next.data(),
                                 [&](Mask a) { return spec.graph.group_index(a); });
        for (Eigen::Index i = 0; i < next.size(); ++i)
          ASSERT_EQ(bits_of(fast_next.data()[i]), bits_of(next.data()[i])) << "trial " << trial;
        EXPECT_EQ(bits_of(got.z), bits_of(want.z));
        EXPECT_EQ(bits_of(got.z), bits_of(disagreement(next)));
        EXPECT_EQ(bits_of(got.payoff), bits_of(want.attacker_payoff)) << "trial " << trial;
      }
    }
  }
  for (const int hits : paths) EXPECT_GT(hits, 0);
}

TEST(FastRules, ReplyEdgesThatFitIsJamGamesFitsClampedToAMask) {
  EXPECT_EQ(search::reply_edges_that_fit(-1.0, 1.0), 0);
  EXPECT_EQ(search::reply_edges_that_fit(0.0, 1.0), 0);
  EXPECT_EQ(search::reply_edges_that_fit(0.999, 1.0), 0);
  EXPECT_EQ(search::reply_edges_that_fit(3.0 - 1e-12, 1.0), 3);  // within the energy tolerance
  EXPECT_EQ(search::reply_edges_that_fit(2.5, 0.5), 5);
  EXPECT_EQ(search::reply_edges_that_fit(1e300, 1.0), 64);  // never overflows
}

}  // namespace
}  // namespace jamsim
