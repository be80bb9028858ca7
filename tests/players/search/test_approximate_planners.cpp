// planner.method greedy and restricted (docs/planner.md): greedy against games solved by hand and
// against the exact planner where they coincide (a one-stage window), restricted equal to exact
// when its budget covers the decision's move list, and within its list when it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "players/game/jam_game.hpp"
#include "players/search/greedy_planner.hpp"
#include "players/search/restricted_moves.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/random_game.hpp"
#include "support/snapshots.hpp"

namespace jamsim {
namespace {

using test::GameSetup;
using test::make_game;
using test::make_snapshot;

// The path x0 = [1, 2, 4] with weights 0.25, after one step
// (tests/players/search/test_planner.cpp): nothing jammed z = 7.625, e1 down 12.875, e0 down 9.5,
// both down 14.
const std::vector<double> kX0{1, 2, 4};
constexpr unsigned kSeed = 20261217;

PlannerOptions with_method(PlannerMethod method, std::uint64_t moves = 32) {
  PlannerOptions o;
  o.method = method;
  o.moves = moves;
  o.node_limit = 2'000'000;
  return o;
}

TEST(GreedyPlanner, JamsTheEdgeThatSeparatesMostAtEachCommittedStep) {
  GameSetup g;
  g.attacker = {1, 1, 3, 2, 0};  // horizon 3, period 2: greedy looks one stage ahead anyway
  g.defender.period = std::nullopt;
  const Plan p = greedy_plan(make_snapshot(make_game(g), Role::attacker, 0, kX0), 2);
  ASSERT_EQ(p.actions.size(), 2u);
  // From [1.25, 1.75, 4] at step 1: e1 again gives z 12.59375, e0 7.1796875.
  EXPECT_EQ(p.actions[0], test::normal(0b10));
  EXPECT_EQ(p.actions[1], test::normal(0b10));
  EXPECT_EQ(p.expected_opponent[0], Action{});
  EXPECT_DOUBLE_EQ(p.value, 12.875);
  EXPECT_EQ(p.nodes, 6u);  // three attacks, one known (empty) reply each, at two steps
}

TEST(GreedyPlanner, TiedMovesGoToTheFewestActionsUnlessRich) {
  GameSetup g;
  g.attacker = {1, 1, 3, 1, 0};
  g.defender.period = std::nullopt;
  const std::vector<double> agree{3, 3, 3};  // every move is worth 0
  EXPECT_EQ(greedy_plan(make_snapshot(make_game(g), Role::attacker, 0, agree), 1).actions[0],
            Action{});
  g.attacker = {2, 2, 3, 1, 0};  // rich: rho covers jamming both edges
  EXPECT_EQ(greedy_plan(make_snapshot(make_game(g), Role::attacker, 0, agree), 1).actions[0],
            test::normal(0b11));
}

TEST(GreedyPlanner, DefenderRecoversTheEdgeWhoseLossSeparatesMost) {
  GameSetup g;
  g.attacker = {1, 1, 3, 1, 0};
  g.defender = {1, 1, 2, 1, 0};
  const Plan p =
      greedy_plan(make_snapshot(make_game(g), Role::defender, 0, kX0, 0, 0, test::normal(0b10)), 1);
  EXPECT_EQ(p.actions[0], test::recover(0b10));
  EXPECT_EQ(p.expected_opponent[0], test::normal(0b10));
  EXPECT_DOUBLE_EQ(p.value, -7.625);
}

// The decision with the decider's horizon cut to one stage (and a decision every step).
test::Decision one_stage(test::Decision d) {
  auto spec = std::make_shared<GameSpec>(*d.snapshot.spec);
  PlayerSpec& me = spec->players[static_cast<std::size_t>(index(d.snapshot.who))];
  me.horizon = 1;
  me.schedule = DecisionSchedule::periodic(1, 0);
  d.snapshot.spec = spec;
  d.steps = 1;
  return d;
}

TEST(GreedyPlanner, EqualsTheExactPlannerOverAOneStageWindow) {
  std::mt19937 rng(kSeed);
  const RollingHorizonPlanner exact;
  for (int i = 0; i < 60; ++i) {
    const test::Decision d = one_stage(test::random_decision(rng, 2, 8));
    const Plan want = exact.plan(d.snapshot, d.steps);
    const Plan got = greedy_plan(d.snapshot, d.steps);
    EXPECT_EQ(got.actions, want.actions) << "decision " << i;
    EXPECT_EQ(got.expected_opponent, want.expected_opponent) << "decision " << i;
    EXPECT_EQ(got.value, want.value) << "decision " << i;
  }
}

TEST(GreedyPlanner, IsWhatMethodGreedyPlans) {
  std::mt19937 rng(kSeed + 1);
  const RollingHorizonPlanner greedy(with_method(PlannerMethod::greedy));
  for (int i = 0; i < 20; ++i) {
    const test::Decision d = test::random_decision(rng);
    const Plan want = greedy_plan(d.snapshot, d.steps);
    const Plan got = greedy.plan(d.snapshot, d.steps);
    EXPECT_EQ(got.actions, want.actions) << "decision " << i;
    EXPECT_EQ(got.nodes, want.nodes) << "decision " << i;
  }
}

// Greedy lists every affordable attack: on 64 edges with a budget of 8 jams that is some 5e9
// moves, which it must refuse at planner.node_limit before building them, as exact does.
TEST(GreedyPlanner, RefusesAMoveListPastTheNodeLimitBeforeBuildingIt) {
  std::vector<Edge> ring;
  for (int i = 0; i < 64; ++i) ring.push_back({i, (i + 1) % 64});
  GameSetup setup;
  setup.attacker = {8.0, 1.0, 1, 1};
  const auto spec = make_game(setup, Graph(64, ring, std::vector<double>(64, 0.25)));
  const Snapshot s = make_snapshot(spec, Role::attacker, 0, std::vector<double>(64, 1.0));
  ASSERT_GT(attacker_move_count(s), 1e9);
  EXPECT_THROW((void)RollingHorizonPlanner(with_method(PlannerMethod::greedy)).plan(s, 1),
               PlannerLimitError);
}

void expect_same_moves(const AttackerMoveList& got, const AttackerMoveList& want,
                       const std::string& where) {
  ASSERT_EQ(got.size(), want.size()) << where;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].action, want[i].action) << where << ", move " << i;
    EXPECT_EQ(got[i].count, want[i].count) << where << ", move " << i;
    EXPECT_EQ(got[i].cost, want[i].cost) << where << ", move " << i;
  }
}

TEST(RestrictedPlanner, ListAtFullBudgetIsTheExactList) {
  std::mt19937 rng(kSeed + 2);
  for (int i = 0; i < 40; ++i) {
    const test::Decision d = test::random_decision(rng, 2, 12);
    const Snapshot& s = d.snapshot;
    const auto exact =
        build_attacker_moves(*s.spec, attacker_move_key(*s.spec, JamGame::attacker_budget(s)));
    const auto restricted = restricted_attacker_moves(s, exact->size(), /*always=*/true);
    expect_same_moves(*restricted, *exact, "decision " + std::to_string(i));
    EXPECT_EQ(restricted_attacker_moves(s, exact->size()), nullptr) << "decision " << i;
  }
}

TEST(RestrictedPlanner, ListKeepsItsBudgetOfBestScoredMovesInTheExactOrder) {
  std::mt19937 rng(kSeed + 3);
  for (int i = 0; i < 40; ++i) {
    const test::Decision d = test::random_decision(rng, 4, 12);
    const Snapshot& s = d.snapshot;
    const auto exact =
        build_attacker_moves(*s.spec, attacker_move_key(*s.spec, JamGame::attacker_budget(s)));
    if (exact->size() <= 5) continue;
    const auto list = restricted_attacker_moves(s, 5);
    ASSERT_NE(list, nullptr);
    ASSERT_EQ(list->size(), 5u) << "decision " << i;
    EXPECT_EQ(list->front().action, MaskAction{}) << "decision " << i << ": the empty move";
    // A sublist of the exact list, in its order: the tie rules' order is the exact planner's.
    std::size_t at = 0;
    for (const AttackerMove& mv : *list) {
      while (at < exact->size() && !((*exact)[at].action == mv.action)) ++at;
      EXPECT_LT(at, exact->size()) << "decision " << i << ": a move out of order or unknown";
    }
  }
}

// Seeded random decisions of both players, edge and node mode, periods and offsets, m <= 12,
// which the exact planner solves within its node limit.
struct Solved {
  test::Decision decision;
  Plan exact;
};

std::vector<Solved> solved_cases(unsigned seed, int count) {
  std::mt19937 rng(seed);
  const RollingHorizonPlanner exact(with_method(PlannerMethod::exact));
  std::vector<Solved> out;
  for (int i = 0; i < count; ++i) {
    test::Decision d = test::random_decision(rng, 2, 12);
    try {
      Plan p = exact.plan(d.snapshot, d.steps);
      out.push_back({std::move(d), std::move(p)});
    } catch (const PlannerLimitError&) {
    }
  }
  return out;
}

TEST(RestrictedPlanner, EqualsExactWhenItsBudgetCoversTheMoveList) {
  const std::vector<Solved> cases = solved_cases(kSeed + 4, 60);
  ASSERT_GE(cases.size(), 45u);
  int node_mode = 0;
  int defender = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Snapshot& s = cases[i].decision.snapshot;
    node_mode += s.spec->mode == AttackMode::node ? 1 : 0;
    defender += s.who == Role::defender ? 1 : 0;
    const auto all = static_cast<std::uint64_t>(attacker_move_count(s));
    for (const std::uint64_t moves : {all, all + 1, UINT64_MAX}) {
      const Plan p = RollingHorizonPlanner(with_method(PlannerMethod::restricted, moves))
                         .plan(s, cases[i].decision.steps);
      EXPECT_EQ(p.actions, cases[i].exact.actions) << "case " << i << ", moves " << moves;
      EXPECT_EQ(p.expected_opponent, cases[i].exact.expected_opponent) << "case " << i;
      EXPECT_EQ(p.value, cases[i].exact.value) << "case " << i;
      EXPECT_EQ(p.nodes, cases[i].exact.nodes) << "case " << i;
    }
  }
  EXPECT_GT(node_mode, 0);
  EXPECT_GT(defender, 0);
}

TEST(RestrictedPlanner, SmallBudgetPlansOnlyListedAttacksAndAnyThreadCountAgrees) {
  const std::vector<Solved> cases = solved_cases(kSeed + 5, 30);
  PlannerOptions two = with_method(PlannerMethod::restricted, 6);
  two.threads = 2;
  const RollingHorizonPlanner one_thread(with_method(PlannerMethod::restricted, 6));
  const RollingHorizonPlanner two_threads(two);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Snapshot& s = cases[i].decision.snapshot;
    const Plan p = one_thread.plan(s, cases[i].decision.steps);
    const Plan q = two_threads.plan(s, cases[i].decision.steps);
    EXPECT_EQ(p.actions, q.actions) << "case " << i;
    EXPECT_EQ(p.value, q.value) << "case " << i;
    EXPECT_EQ(p.nodes, q.nodes) << "case " << i;
    if (s.who != Role::attacker) continue;
    const auto list = restricted_attacker_moves(s, 6);
    if (!list) continue;
    const bool listed = std::any_of(list->begin(), list->end(), [&](const AttackerMove& mv) {
      return mv.action == to_mask_action(p.actions[0]);
    });
    EXPECT_TRUE(listed) << "case " << i << ": the first attack is not in the restricted list";
  }
}

}  // namespace
}  // namespace jamsim
