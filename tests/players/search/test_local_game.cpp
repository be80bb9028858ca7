// The planner's local view of a graph past its 64-bit masks (players/search/local_game.hpp): its
// stages are the whole graph's stages over the masked edges with every other edge held up, the
// fast rules agree with it bit for bit, node mode attacks the whole graph's agents through it, the
// opponent's known moves are always masked, and the methods that plan past 64 edges and agents
// (restricted, greedy) give legal plans whatever the threads, in edge and node mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "agents/consensus.hpp"
#include "players/action_check.hpp"
#include "players/game/jam_game.hpp"
#include "players/search/fast_rules.hpp"
#include "players/search/local_game.hpp"
#include "players/search/move_tables.hpp"
#include "players/search/restricted_moves.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/snapshots.hpp"

namespace jamsim {
namespace {

int pick(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A connected graph of n agents and about m edges (a random tree, then random chords).
Graph random_graph(std::mt19937& rng, int n, int m) {
  std::vector<Edge> edges;
  for (int v = 1; v < n; ++v) edges.push_back({pick(rng, 0, v - 1), v});
  for (int tries = 0; tries < 20 * m && static_cast<int>(edges.size()) < m; ++tries) {
    const int u = pick(rng, 0, n - 1);
    const int v = pick(rng, 0, n - 1);
    const bool seen = std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
      return (e.u == u && e.v == v) || (e.u == v && e.v == u);
    });
    if (u != v && !seen) edges.push_back({u, v});
  }
  const int most = max_degree(n, edges);
  std::vector<double> weights;
  for (std::size_t e = 0; e < edges.size(); ++e) weights.push_back(uniform(rng, 0.05, 0.9 / most));
  return Graph(n, edges, weights);
}

Snapshot random_decision(std::mt19937& rng, int n, int m, Role who,
                         AttackMode mode = AttackMode::edge) {
  test::GameSetup setup;
  setup.attacker = {2.0, 1.5, 2, 1};
  setup.defender = {1.0, 1.0, 2, 2};
  setup.b = pick(rng, 0, 1) == 0 ? 0.0 : 0.5;
  setup.mode = mode;
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = uniform(rng, 0.0, 10.0);
  const auto spec = test::make_game(setup, random_graph(rng, n, m));
  Action now;
  if (who == Role::defender && mode == AttackMode::node) {
    EdgeSet target(n);
    target.set(pick(rng, 0, n - 1));
    now = spec->node_attack(target, EdgeSet(n));
  } else if (who == Role::defender) {
    now.normal = EdgeSet(spec->graph.edge_count());
    now.strong = EdgeSet(spec->graph.edge_count());
    now.normal.set(pick(rng, 0, spec->graph.edge_count() - 1));
  }
  return test::make_snapshot(spec, who, 0, x, 0.0, 0.0, now);
}

EdgeSet from_view(Mask m, const LocalView& view) {
  EdgeSet out(static_cast<int>(view.global.size()));
  for_each_bit(m, [&](int e) { out.set(view.global[static_cast<std::size_t>(e)]); });
  return out;
}

TEST(LocalView, ItsStagesAreTheWholeGraphsStagesOverTheMaskedEdges) {
  std::mt19937 rng(20261217);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = pick(rng, 4, 90);
    const Snapshot s = random_decision(rng, n, pick(rng, n - 1, 2 * n), Role::attacker);
    const Graph& whole = s.spec->graph;
    std::vector<int> units;
    for (int i = 0; i < 12; ++i) units.push_back(pick(rng, 0, whole.edge_count() - 1));
    const LocalView view = local_view(s, units);
    const Graph& local = view.snapshot.spec->graph;
    ASSERT_EQ(local.edge_count(), whole.edge_count());
    ASSERT_LE(local.mask_width(), 12);
    const JamGame game(view.snapshot);
    for (int move = 0; move < 10; ++move) {
      MaskAction attack;
      attack.strong = std::uniform_int_distribution<Mask>(0, local.all_edges_mask())(rng) &
                      std::uniform_int_distribution<Mask>(0, local.all_edges_mask())(rng);
      attack.normal =
          std::uniform_int_distribution<Mask>(0, local.all_edges_mask())(rng) & ~attack.strong;
      const Mask recover = std::uniform_int_distribution<Mask>(0, local.all_edges_mask())(rng);
      State next;
      const StageOutcome got = game.stage(s.x, attack, recover, next);
      // The whole graph's stage: every edge up but those jammed and not restored.
      const EdgeSet active = s.spec->link.active(
          from_view(attack.normal, view), from_view(attack.strong, view), from_view(recover, view));
      EdgeSet held = active;
      held -= from_view(local.all_edges_mask(), view);
      EXPECT_EQ(held.count(), whole.edge_count() - local.mask_width()) << "held edges are up";
      EXPECT_EQ(from_view(got.active, view) | held, active);
      State want;
      consensus_step(whole, active, s.x, want);
      for (Eigen::Index i = 0; i < want.size(); ++i)
        EXPECT_NEAR(next.data()[i], want.data()[i], 1e-12) << "trial " << trial;
      EXPECT_NEAR(got.z, disagreement(want), 1e-9 * (1.0 + got.z));
      EXPECT_EQ(got.c, whole.group_index(active)) << "trial " << trial;
    }
  }
}

// In node mode the view numbers the agents it may attack first and masks every edge at them: its
// node attacks are the whole graph's node attacks on those agents, stage for stage.
TEST(LocalView, InNodeModeItsStagesAreTheWholeGraphsStagesOnTheAgentsItMayAttack) {
  std::mt19937 rng(20261221);
  int narrowed = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = pick(rng, 4, 90);
    const Role who = trial % 2 == 0 ? Role::attacker : Role::defender;
    const Snapshot s = random_decision(rng, n, pick(rng, n - 1, 2 * n), who, AttackMode::node);
    std::vector<int> units;
    for (int i = 0; i < 12; ++i) units.push_back(pick(rng, 0, n - 1));
    const LocalView view = local_view(s, units);
    const Graph& local = view.snapshot.spec->graph;
    narrowed += local.node_mask_width() < n ? 1 : 0;
    ASSERT_LE(local.mask_width(), 64);
    ASSERT_LE(local.node_mask_width(), 13);
    const JamGame game(view.snapshot);
    for (int move = 0; move < 8; ++move) {
      const Mask agents = low_bits(local.node_mask_width());
      const Mask strong_nodes = std::uniform_int_distribution<Mask>(0, agents)(rng) &
                                std::uniform_int_distribution<Mask>(0, agents)(rng);
      const Mask normal_nodes = std::uniform_int_distribution<Mask>(0, agents)(rng) & ~strong_nodes;
      const MaskAction attack = view.snapshot.spec->node_attack(normal_nodes, strong_nodes);
      const Mask recover = std::uniform_int_distribution<Mask>(0, local.all_edges_mask())(rng);
      State next;
      const StageOutcome got = game.stage(view.snapshot.x, attack, recover, next);
      // The same attack on the whole graph, named by its own agents.
      EdgeSet normal_agents(n);
      EdgeSet strong_agents(n);
      for_each_bit(normal_nodes, [&](int v) {
        normal_agents.set(view.global_agent[static_cast<std::size_t>(v)]);
      });
      for_each_bit(strong_nodes, [&](int v) {
        strong_agents.set(view.global_agent[static_cast<std::size_t>(v)]);
      });
      const Action whole = s.spec->node_attack(normal_agents, strong_agents);
      ASSERT_EQ(from_view(attack.normal, view), whole.normal) << "trial " << trial;
      ASSERT_EQ(from_view(attack.strong, view), whole.strong) << "trial " << trial;
      const EdgeSet active =
          s.spec->link.active(whole.normal, whole.strong, from_view(recover, view));
      State want;
      consensus_step(s.spec->graph, active, s.x, want);
      for (int i = 0; i < n; ++i)
        EXPECT_NEAR(next(i, 0), want(view.global_agent[static_cast<std::size_t>(i)], 0), 1e-12)
            << "trial " << trial;
      EXPECT_NEAR(got.z, disagreement(want), 1e-9 * (1.0 + got.z));
      EXPECT_EQ(got.c, s.spec->graph.group_index(active)) << "trial " << trial;
    }
  }
  EXPECT_GT(narrowed, 10);
}

TEST(LocalView, FastRulesMatchItsJamGameBitForBit) {
  std::mt19937 rng(20261218);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = pick(rng, 4, 90);
    const Snapshot s = random_decision(rng, n, pick(rng, n - 1, 2 * n), Role::attacker);
    std::vector<int> units;
    for (int i = 0; i < 10; ++i) units.push_back(pick(rng, 0, s.spec->graph.edge_count() - 1));
    const LocalView view = local_view(s, units);
    const GameSpec& spec = *view.snapshot.spec;
    const JamGame game(view.snapshot);
    const MoveTable no_moves;
    const search::Tables rules(game, no_moves, s.x.cols());
    for (int move = 0; move < 10; ++move) {
      MaskAction attack;
      attack.normal = std::uniform_int_distribution<Mask>(0, spec.graph.all_edges_mask())(rng);
      const Mask recover = std::uniform_int_distribution<Mask>(0, spec.graph.all_edges_mask())(rng);
      State next;
      const StageOutcome want = game.stage(s.x, attack, recover, next);
      State fast(s.x.rows(), s.x.cols());
      const search::StagePayoff got =
          search::stage_payoff(rules, s.x.data(), want.active, fast.data(),
                               [&](Mask a) { return spec.graph.group_index(a); });
      for (Eigen::Index i = 0; i < next.size(); ++i)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(fast.data()[i]),
                  std::bit_cast<std::uint64_t>(next.data()[i]))
            << "trial " << trial;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got.payoff),
                std::bit_cast<std::uint64_t>(want.attacker_payoff));
    }
  }
}

TEST(LocalView, TheOpponentsKnownMovesAreAlwaysMaskedAndPlansComeBackInTheGraphsEdges) {
  std::mt19937 rng(20261219);
  const Snapshot s = random_decision(rng, 80, 150, Role::defender);
  const int jammed = s.attacker_now->normal.to_list().front();
  // Units that leave the jammed edge out and would fill the view alone: it is masked all the
  // same, in its place in the order, and the units fill the rest.
  std::vector<int> units;
  for (int e = 0; e < 100; ++e)
    if (e != jammed) units.push_back(e);
  const LocalView view = local_view(s, units);
  const Graph& local = view.snapshot.spec->graph;
  ASSERT_EQ(local.mask_width(), 64);
  const auto masked = std::vector<int>(view.global.begin(), view.global.begin() + 64);
  EXPECT_NE(std::find(masked.begin(), masked.end(), jammed), masked.end());
  EXPECT_TRUE(std::is_sorted(masked.begin(), masked.end()));
  PlannerOptions restricted;
  restricted.method = PlannerMethod::restricted;
  restricted.moves = 8;
  const Plan plan =
      to_decision_edges(RollingHorizonPlanner(restricted).plan(view.snapshot, 2), view);
  ASSERT_EQ(plan.expected_opponent.size(), 2u);
  EXPECT_EQ(plan.expected_opponent[0].normal, s.attacker_now->normal)
      << "the defender expects the attack it sees";
  for (const Action& a : plan.actions) EXPECT_EQ(a.recover.size(), s.spec->graph.edge_count());
}

TEST(LocalView, MethodsPast64EdgesPlanLegallyAndAgreeOnAnyThreadCount) {
  std::mt19937 rng(20261220);
  for (int trial = 0; trial < 8; ++trial) {
    const Role who = trial % 2 == 0 ? Role::attacker : Role::defender;
    const AttackMode mode = trial % 4 < 2 ? AttackMode::edge : AttackMode::node;
    const Snapshot s = random_decision(rng, 100, 300, who, mode);
    ASSERT_GT(s.spec->graph.edge_count(), 64);
    for (const PlannerMethod method : {PlannerMethod::restricted, PlannerMethod::greedy}) {
      PlannerOptions one;
      one.method = method;
      one.moves = 12;
      PlannerOptions two = one;
      two.threads = 2;
      const Plan p = RollingHorizonPlanner(one).plan(s, 2);
      const Plan q = RollingHorizonPlanner(two).plan(s, 2);
      ASSERT_EQ(p.actions.size(), 2u);
      EXPECT_EQ(p.actions, q.actions) << "trial " << trial;
      EXPECT_EQ(p.value, q.value) << "trial " << trial;
      double spent = s.spent[static_cast<std::size_t>(index(who))];
      for (std::size_t i = 0; i < p.actions.size(); ++i) {
        const Action& a = p.actions[i];
        const auto k = static_cast<Step>(i);
        EXPECT_EQ(check_action(*s.spec, who, a, spent, k), std::nullopt)
            << "trial " << trial << ", step " << i;
        spent += s.spec->cost(who, a);
      }
    }
  }
}

}  // namespace
}  // namespace jamsim
