// Single-stage games solved by hand, and the tie rules of MODEL.md section 8 seen through the
// planner. The path x0 = [1, 2, 4] with weights 0.25 gives, after one step:
//   no edge jammed       -> [1.25, 2.25, 3.5],  z = 7.625
//   e1 down (e0 active)  -> [1.25, 1.75, 4],    z = 12.875
//   e0 down (e1 active)  -> [1, 2.5, 3.5],      z = 9.5
//   both down            -> [1, 2, 4],          z = 14
#include <gtest/gtest.h>

#include <thread>

#include "players/game/jam_game.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/snapshots.hpp"

namespace jamsim {
namespace {

using test::GameSetup;
using test::make_game;
using test::make_snapshot;

const std::vector<double> kX0{1, 2, 4};

Plan decide(const Snapshot& s, int steps = 1) {
  return RollingHorizonPlanner().plan(s, steps);
}

TEST(PlannerSingleStage, AttackerAloneJamsTheEdgeThatSeparatesMost) {
  GameSetup g;
  g.attacker = {1, 1, 1, 1};
  g.defender.period = std::nullopt;  // never decides: does nothing, known to the attacker
  const Plan p = decide(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  ASSERT_EQ(p.actions.size(), 1u);
  EXPECT_EQ(p.actions[0], test::normal(0b10));
  EXPECT_DOUBLE_EQ(p.value, 12.875);
}

TEST(PlannerSingleStage, AttackerJamsStronglyWhenTheDefenderWouldRecover) {
  GameSetup g;
  g.attacker = {2, 1, 1, 1};
  g.defender = {1, 1, 1, 1};
  const Plan p = decide(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  EXPECT_EQ(p.actions[0], test::strong(0b10));
  EXPECT_EQ(p.expected_opponent[0], test::recover(0));
  EXPECT_DOUBLE_EQ(p.value, 12.875);
}

TEST(PlannerSingleStage, AttackerSpreadsNormalJamsWhenStrongIsTooDear) {
  GameSetup g;
  g.attacker = {2, 1, 1, 1};
  g.defender = {1, 1, 1, 1};
  g.cost_strong = 3;
  // Normal on both edges: the defender can recover one and picks e1 (z 9.5 < 12.875), which
  // still beats a single normal jam that would be recovered (z 7.625).
  const Plan p = decide(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  EXPECT_EQ(p.actions[0], test::normal(0b11));
  EXPECT_EQ(p.expected_opponent[0], test::recover(0b10));
  EXPECT_DOUBLE_EQ(p.value, 9.5);
}

TEST(PlannerSingleStage, DefenderRecoversTheEdgeThatJoinsMost) {
  GameSetup g;
  g.defender = {1, 1, 1, 1};
  const Plan p =
      decide(make_snapshot(make_game(g), Role::defender, 0, kX0, 0, 0, test::normal(0b11)));
  EXPECT_EQ(p.actions[0], test::recover(0b10));
  EXPECT_DOUBLE_EQ(p.value, -9.5);
}

TEST(PlannerSingleStage, DefenderNeverTriesAStronglyJammedEdge) {
  GameSetup g;
  g.defender = {2, 1, 1, 1};
  Action attack = test::normal(0b01);
  attack.strong = test::strong(0b10).strong;
  const Plan p = decide(make_snapshot(make_game(g), Role::defender, 0, kX0, 0, 0, attack));
  EXPECT_EQ(p.actions[0], test::recover(0b01));
}

TEST(PlannerTies, PoorAttackerPrefersFewerEdgesRichAttackerMore) {
  GameSetup g;
  g.a = 0;
  g.b = 0;  // every move is worth 0: only the tie rules decide
  g.defender.period = std::nullopt;
  g.attacker = {1, 1, 1, 1};  // rho 1 < beta * m = 2: not rich
  EXPECT_EQ(decide(make_snapshot(make_game(g), Role::attacker, 0, kX0)).actions[0], Action{});
  g.attacker = {5, 2, 1, 1};  // rho 2 >= 2 and enough in hand: rich
  // Two edges; of those, normal jamming costs least; so N = {e0, e1}, S = {}.
  EXPECT_EQ(decide(make_snapshot(make_game(g), Role::attacker, 0, kX0)).actions[0],
            test::normal(0b11));
}

TEST(PlannerTies, PoorDefenderPrefersFewerEdgesRichDefenderMore) {
  GameSetup g;
  g.a = 0;
  g.b = 0;
  g.defender = {2, 1, 1, 1};
  const Action attack = test::normal(0b11);
  EXPECT_EQ(decide(make_snapshot(make_game(g), Role::defender, 0, kX0, 0, 0, attack)).actions[0],
            test::recover(0));
  g.defender = {2, 2, 1, 1};
  EXPECT_EQ(decide(make_snapshot(make_game(g), Role::defender, 0, kX0, 0, 0, attack)).actions[0],
            test::recover(0b11));
}

TEST(PlannerTies, EqualValueCountAndCostGoToTheSmallerMask) {
  GameSetup g;
  g.a = 0;
  g.b = 1;  // cutting either edge of the path gives c = -4, so u^A = 4 either way
  g.defender.period = std::nullopt;
  const Plan p = decide(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  EXPECT_EQ(p.actions[0], test::normal(0b01));
  EXPECT_DOUBLE_EQ(p.value, 4.0);
}

TEST(PlannerTies, RichnessIsForeverNotForTheWindow) {
  GameSetup g;
  g.attacker = {10, 1.5, 3, 1};  // plenty in hand, but rho 1.5 < beta * m = 2
  const JamGame game(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  EXPECT_FALSE(game.rich(Role::attacker, 0, 0.0));
  g.attacker = {1, 2, 3, 1};  // rho covers every edge forever, but kappa 1 < 2 at step 0
  const JamGame game2(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  EXPECT_FALSE(game2.rich(Role::attacker, 0, 0.0));
  EXPECT_TRUE(game2.rich(Role::attacker, 1, 0.0));
  EXPECT_FALSE(game2.rich(Role::attacker, 1, 1.5));
}

TEST(PlannerReuse, APlannerReusedAcrossBudgetsAndScenariosPlansAsFreshOnes) {
  // One planner keeps the move tables of earlier decisions; interleave scenarios and budgets
  // that come back, and compare every plan with a fresh planner's. The two node-mode scenarios
  // have equal budget keys but jam different edges, so a table kept across scenarios shows.
  GameSetup g;
  g.attacker = {2, 1, 3, 1};
  g.defender = {1, 1, 2, 1};
  const auto edges = make_game(g, Graph(4, {{0, 1}, {1, 2}, {2, 3}, {0, 3}}, {0.2, 0.2, 0.2, 0.2}));
  g.mode = AttackMode::node;
  const auto nodes_a = make_game(g, Graph(4, {{0, 1}, {1, 2}, {2, 3}}, {0.3, 0.3, 0.3}));
  const auto nodes_b = make_game(g, Graph(4, {{0, 2}, {1, 2}, {1, 3}}, {0.3, 0.3, 0.3}));
  const RollingHorizonPlanner reused;
  int compared = 0;
  for (int round = 0; round < 2; ++round)
    for (const auto& spec : {edges, nodes_a, nodes_b, edges})
      for (const double spent : {3.0, 0.0, 1.5, 0.5}) {
        const Snapshot s = make_snapshot(spec, Role::attacker, 2, {1, 2, 4, 8}, spent, 1.0);
        const Plan got = reused.plan(s, 1);
        const Plan fresh = RollingHorizonPlanner().plan(s, 1);
        EXPECT_EQ(got.actions, fresh.actions) << "spent " << spent;
        EXPECT_EQ(got.expected_opponent, fresh.expected_opponent);
        EXPECT_EQ(got.value, fresh.value);
        EXPECT_EQ(got.nodes, fresh.nodes);
        ++compared;
      }
  EXPECT_EQ(compared, 32);
}

// A plan made on a thread of its own, whose kept scratch (frames, the c of active sets) is new.
Plan plan_on_fresh_thread(const Snapshot& s) {
  Plan p;
  std::thread([&] { p = RollingHorizonPlanner().plan(s, 1); }).join();
  return p;
}

TEST(PlannerReuse, ScratchKeptAcrossDecisionsNeverCarriesOneScenariosValuesToAnother) {
  // The planning thread keeps the c of every active set it met while the scenario stays the same.
  // A path and a triangle beside a lone agent give some active sets different c (with every edge
  // active the path is one group, the triangle and the lone agent two), and b = 0.5 puts c in the
  // payoff, so a cache kept across scenarios changes values; a fresh thread has nothing kept.
  GameSetup g;
  g.attacker = {2, 1, 3, 1};
  g.defender = {1, 1, 2, 1};
  g.b = 0.5;
  const auto path = make_game(g, Graph(4, {{0, 1}, {1, 2}, {2, 3}}, {0.3, 0.3, 0.3}));
  const auto triangle = make_game(g, Graph(4, {{0, 1}, {1, 2}, {0, 2}}, {0.3, 0.3, 0.3}));
  const RollingHorizonPlanner reused;
  int compared = 0;
  for (int round = 0; round < 2; ++round)
    for (const auto& spec : {path, triangle, path})
      for (const Role who : {Role::attacker, Role::defender}) {
        const Snapshot s = make_snapshot(spec, who, 2, {1, 2, 4, 8}, 0.5, 0.0, test::normal(0));
        const Plan got = reused.plan(s, 1);
        const Plan fresh = plan_on_fresh_thread(s);
        EXPECT_EQ(got.actions, fresh.actions);
        EXPECT_EQ(got.expected_opponent, fresh.expected_opponent);
        EXPECT_EQ(got.value, fresh.value);
        EXPECT_EQ(got.nodes, fresh.nodes);
        ++compared;
      }
  EXPECT_EQ(compared, 12);
}

TEST(PlannerReuse, EveryActiveSetOfSixtyFourEdgesHasItsGroupIndex) {
  // With 64 edges every mask is an active set, all-ones included: no mask can mark an empty slot
  // of the planner's c cache. The defender facing no attack keeps all 64 edges active; two paths
  // of 32 edges make c nonzero then, so a c read from an empty slot (0) would show.
  std::vector<Edge> edges;
  std::vector<double> x;
  for (int i = 0; i < 32; ++i) edges.push_back({i, i + 1});
  for (int i = 33; i < 65; ++i) edges.push_back({i, i + 1});
  for (int i = 0; i < 66; ++i) x.push_back(i % 3);
  GameSetup g;
  g.b = 0.5;
  g.attacker.period = std::nullopt;
  const auto spec = make_game(g, Graph(66, edges, std::vector<double>(64, 0.2)));
  const Snapshot s = make_snapshot(spec, Role::defender, 0, x, 0, 0, Action{});
  State next;
  const StageOutcome rules = JamGame(s).stage(s.x, MaskAction{}, 0, next);
  ASSERT_EQ(rules.active, ~Mask{0});
  ASSERT_NE(rules.c, 0.0);
  const Plan p = decide(s);
  EXPECT_EQ(p.value, -rules.attacker_payoff);
}

TEST(PlannerLimits, TheNodeLimitRefusesAnOversizedDecision) {
  GameSetup g;
  g.attacker = {4, 4, 3, 1};
  g.defender = {2, 2, 3, 1};
  const Snapshot s = make_snapshot(make_game(g), Role::attacker, 0, kX0);
  const Plan needed = RollingHorizonPlanner().plan(s, 1);
  ASSERT_GT(needed.nodes, 2u);
  // One node short of what the decision creates.
  PlannerOptions tiny;
  tiny.node_limit = needed.created - 1;
  const std::string limit = "node_limit = " + std::to_string(tiny.node_limit);
  try {
    (void)RollingHorizonPlanner(tiny).plan(s, 1);
    FAIL() << "expected PlannerLimitError";
  } catch (const PlannerLimitError& e) {
    EXPECT_NE(std::string(e.what()).find(limit), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("attacker decision at k=0"), std::string::npos)
        << e.what();
  }
  EXPECT_LE(static_cast<double>(needed.created), tree_size_bound(s));
  tiny.node_limit = needed.created;
  EXPECT_EQ(RollingHorizonPlanner(tiny).plan(s, 1).nodes, needed.nodes);
}

TEST(PlannerMasks, TheExactMethodPast64EdgesRefusesNamingTheMethodsThatPlanThere) {
  auto spec = std::make_shared<GameSpec>();
  std::vector<Edge> ring;
  for (int i = 0; i < 70; ++i) ring.push_back({i, (i + 1) % 70});
  spec->graph = Graph(70, ring, std::vector<double>(70, 0.25));
  spec->link = LinkModel::binary(70);
  for (auto& p : spec->players)
    p = PlayerSpec{EnergyParams{2.0, 1.0}, DecisionSchedule::periodic(1, 0), 2};
  Snapshot s;
  s.x = State::Zero(70, 1);
  s.spec = spec;
  try {
    (void)RollingHorizonPlanner().plan(s, 1);
    ADD_FAILURE() << "planned past its masks";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("this graph has 70 edges"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Methods restricted and greedy plan past 64 edges"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)JamGame(s), std::invalid_argument);
  PlannerOptions restricted;
  restricted.method = PlannerMethod::restricted;
  EXPECT_EQ(RollingHorizonPlanner(restricted).plan(s, 1).actions.size(), 1u);
}

}  // namespace
}  // namespace jamsim
