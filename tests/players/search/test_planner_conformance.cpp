// Conformance of every planner to the same rules, in the manner of OpenSpiel's tests/basic_tests.h
// (one set of game-agnostic checks that every game runs): on seeded random decisions, a planner's
// plan has one action per committed step, every action is legal for the decider and affordable
// along the plan, the plan equals the plain baseline's bit for bit, and planning again gives the
// same plan. Beside them, the rules every planner plays by: JamGame's move lists.
//
// Adding a planner: write an adapter below (its `kName`, whether it searches on several threads
// `kParallel`, and `Plan plan(const Snapshot&, int) const`) and add it to `Planners`, the one
// list. Every check then runs on it; nothing else changes.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "players/game/jam_game.hpp"
#include "players/search/baseline_planner.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/random_game.hpp"

namespace jamsim {
namespace {

using test::Decision;
using test::pick;
using test::random_attack;
using test::random_decision;
using test::uniform;

// The baseline's tree grows as (pairs per stage)^h: decisions over this many of its nodes are
// left out of the cases (and counted), so the suite stays fast under ASan.
constexpr std::uint64_t kBaselineNodes = 2'000;
constexpr int kDecisions = 40;
constexpr unsigned kSeed = 20261217;

struct OneThread {
  static constexpr const char* kName = "RollingHorizonOneThread";
  static constexpr bool kParallel = false;
  RollingHorizonPlanner planner;
  Plan plan(const Snapshot& s, int steps) const { return planner.plan(s, steps); }
};

PlannerOptions every_round_parallel() {
  PlannerOptions o;
  o.threads = 2;
  // Thresholds 0: every eligible round goes through the parallel path, however small.
  o.parallel_min_work = 0;
  o.parallel_min_ns = 0.0;
  o.parallel_min_ns_subtrees = 0.0;
  return o;
}

struct TwoThreads {
  static constexpr const char* kName = "RollingHorizonTwoThreads";
  static constexpr bool kParallel = true;
  RollingHorizonPlanner planner{every_round_parallel()};
  Plan plan(const Snapshot& s, int steps) const { return planner.plan(s, steps); }
};

// planner.method restricted with a budget that covers every move: it must be the exact planner.
PlannerOptions restricted_full_budget() {
  PlannerOptions o;
  o.method = PlannerMethod::restricted;
  o.moves = UINT64_MAX;
  return o;
}

struct RestrictedFullBudget {
  static constexpr const char* kName = "RestrictedFullBudget";
  static constexpr bool kParallel = false;
  RollingHorizonPlanner planner{restricted_full_budget()};
  Plan plan(const Snapshot& s, int steps) const { return planner.plan(s, steps); }
};

struct Baseline {
  static constexpr const char* kName = "Baseline";
  static constexpr bool kParallel = false;
  BaselinePlanner planner;
  Plan plan(const Snapshot& s, int steps) const { return planner.plan(s, steps); }
};

// Every planner the suite checks. A new planner is one more adapter in this list.
using Planners = ::testing::Types<OneThread, TwoThreads, RestrictedFullBudget, Baseline>;

// A random decision and the baseline's plan of it: the reference every planner must equal.
struct Case {
  Decision decision;
  Plan reference;
  std::string where;
};

// Built once for every planner type: the same decisions for all.
const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::mt19937 rng(kSeed);
    const BaselinePlanner baseline(kBaselineNodes);
    std::vector<Case> out;
    for (int i = 0; i < kDecisions; ++i) {
      Decision d = random_decision(rng);
      try {
        Plan reference = baseline.plan(d.snapshot, d.steps);
        out.push_back({std::move(d), std::move(reference),
                       "seed " + std::to_string(kSeed) + ", decision " + std::to_string(i)});
      } catch (const PlannerLimitError&) {
      }
    }
    return out;
  }();
  return all;
}

// What the decider may do at one step: disjoint jams on existing edges (expanded from existing
// nodes in node mode) for the attacker; for the defender, recoveries of edges a boost brings up
// against the attack of that step, and nothing else.
void expect_legal(const GameSpec& g, Role who, const MaskAction& a, const MaskAction& attack,
                  const std::string& where) {
  const Mask edges = g.graph.all_edges_mask();
  if (who == Role::attacker) {
    EXPECT_EQ(a.recover, Mask{0}) << where;
    EXPECT_EQ(a.normal & a.strong, Mask{0}) << where;
    EXPECT_EQ((a.normal | a.strong) & ~edges, Mask{0}) << where;
    if (g.mode == AttackMode::node) {
      const Mask nodes = low_bits(g.graph.agents());
      EXPECT_EQ((a.normal_nodes | a.strong_nodes) & ~nodes, Mask{0}) << where;
      EXPECT_EQ(a, g.node_attack(a.normal_nodes, a.strong_nodes)) << where;
    } else {
      EXPECT_EQ(a.normal_nodes | a.strong_nodes, Mask{0}) << where;
    }
    return;
  }
  EXPECT_EQ(a.normal | a.strong | a.normal_nodes | a.strong_nodes, Mask{0}) << where;
  EXPECT_EQ(a.recover & ~g.link.recoverable_mask(attack.normal, attack.strong), Mask{0})
      << where << ": recovers an edge no boost brings up";
}

template <class P>
class PlannerConformance : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Not vacuous: most decisions are within the baseline's reach.
    ASSERT_GE(cases().size(), static_cast<std::size_t>(kDecisions * 3 / 4))
        << "only " << cases().size() << " of " << kDecisions << " decisions kept";
  }
  P planner;
};

struct PlannerName {
  template <class P>
  static std::string GetName(int) {
    return P::kName;
  }
};

TYPED_TEST_SUITE(PlannerConformance, Planners, PlannerName);

TYPED_TEST(PlannerConformance, PlansOneActionPerCommittedStep) {
  for (const Case& c : cases()) {
    const Plan p = this->planner.plan(c.decision.snapshot, c.decision.steps);
    EXPECT_TRUE(p.has_value) << c.where;
    EXPECT_EQ(p.actions.size(), static_cast<std::size_t>(c.decision.steps)) << c.where;
    EXPECT_EQ(p.expected_opponent.size(), p.actions.size()) << c.where;
  }
}

TYPED_TEST(PlannerConformance, EveryActionIsLegalForTheDecider) {
  for (const Case& c : cases()) {
    const Snapshot& s = c.decision.snapshot;
    const Plan p = this->planner.plan(s, c.decision.steps);
    ASSERT_EQ(p.expected_opponent.size(), p.actions.size()) << c.where;
    if (s.who == Role::defender && !p.expected_opponent.empty()) {
      EXPECT_EQ(p.expected_opponent[0], s.attacker_now) << c.where << ": the attack it saw";
    }
    for (std::size_t t = 0; t < p.actions.size(); ++t) {
      const Action& attack = s.who == Role::attacker ? p.actions[t] : p.expected_opponent[t];
      expect_legal(*s.spec, s.who, to_mask_action(p.actions[t]), to_mask_action(attack),
                   c.where + ", step " + std::to_string(t));
    }
  }
}

TYPED_TEST(PlannerConformance, EveryPlanIsAffordableAlongTheWay) {
  for (const Case& c : cases()) {
    const Snapshot& s = c.decision.snapshot;
    const Plan p = this->planner.plan(s, c.decision.steps);
    const EnergyParams& energy = s.spec->player(s.who).energy;
    double spent = s.spent[static_cast<std::size_t>(index(s.who))];
    for (std::size_t t = 0; t < p.actions.size(); ++t) {
      const double cost = s.spec->cost(s.who, p.actions[t]);
      EXPECT_TRUE(energy.affordable(spent, s.k + static_cast<Step>(t), cost))
          << c.where << ", step " << t << ": cost " << cost << " after " << spent;
      spent += cost;
    }
  }
}

TYPED_TEST(PlannerConformance, PlansEqualTheBaselinesBitForBit) {
  for (const Case& c : cases()) {
    const Plan p = this->planner.plan(c.decision.snapshot, c.decision.steps);
    EXPECT_EQ(p.actions, c.reference.actions) << c.where;
    EXPECT_EQ(p.expected_opponent, c.reference.expected_opponent) << c.where;
    // Every planner adds the same doubles in the same order: equal, not just close.
    EXPECT_EQ(p.value, c.reference.value) << c.where;
  }
}

TYPED_TEST(PlannerConformance, RepeatedPlansAreIdentical) {
  // The same planner object twice (its kept tables and scratch reused) and a fresh one.
  const TypeParam fresh;
  for (const Case& c : cases()) {
    const Plan first = this->planner.plan(c.decision.snapshot, c.decision.steps);
    for (const Plan& again : {this->planner.plan(c.decision.snapshot, c.decision.steps),
                              fresh.plan(c.decision.snapshot, c.decision.steps)}) {
      EXPECT_EQ(again.actions, first.actions) << c.where;
      EXPECT_EQ(again.expected_opponent, first.expected_opponent) << c.where;
      EXPECT_EQ(again.value, first.value) << c.where;
      EXPECT_EQ(again.nodes, first.nodes) << c.where;
    }
  }
}

TYPED_TEST(PlannerConformance, ParallelAdaptersReallySearchInParallel) {
  // Otherwise the two-thread adapter would check the one-thread path twice.
  std::uint64_t rounds = 0;
  for (const Case& c : cases())
    rounds += this->planner.plan(c.decision.snapshot, c.decision.steps).parallel_rounds;
  EXPECT_EQ(rounds > 0, TypeParam::kParallel) << rounds << " parallel rounds";
}

// ---------------------------------------------------------------------------------------------
// The rules every planner plays by, on the same kind of random decisions.

// A random amount already spent by `who` before step t, up to all it had.
double random_spent(std::mt19937& rng, const GameSpec& g, Role who, Step t) {
  const double most = g.player(who).energy.supply(t);
  return pick(rng, 0, 2) == 0 ? most : uniform(rng, 0.0, most);
}

// In node mode the node masks decide a move (the edges follow from them).
std::tuple<Mask, Mask, Mask, Mask> order_key(const MaskAction& a) {
  return {a.strong_nodes, a.normal_nodes, a.strong, a.normal};
}

TEST(JamGameConformance, AttackerMovesAscendFromTheEmptyMoveAndAreExactlyTheAffordableOnes) {
  std::mt19937 rng(kSeed + 1);
  int lists = 0;
  for (int i = 0; i < kDecisions; ++i) {
    const Snapshot s = random_decision(rng).snapshot;
    const JamGame game(s);
    std::vector<AttackerMove> moves;
    for (Step t = s.k; t <= game.window_end(); ++t) {
      const double spent = random_spent(rng, *s.spec, Role::attacker, t);
      const std::string where = "decision " + std::to_string(i) + ", t " + std::to_string(t);
      game.attacker_moves(t, spent, moves);
      ASSERT_FALSE(moves.empty()) << where;
      EXPECT_EQ(moves.front().action, MaskAction{}) << where;
      for (std::size_t j = 1; j < moves.size(); ++j)
        EXPECT_LT(order_key(moves[j - 1].action), order_key(moves[j].action)) << where;
      std::vector<MaskAction> affordable;
      for (const AttackerMove& m : game.all_attacker_moves())
        if (game.affordable(Role::attacker, spent, t, m.cost)) affordable.push_back(m.action);
      std::vector<MaskAction> got;
      for (const AttackerMove& m : moves) {
        EXPECT_EQ(m.cost, game.attacker_cost(m.action)) << where;
        expect_legal(*s.spec, Role::attacker, m.action, m.action, where);
        got.push_back(m.action);
      }
      EXPECT_EQ(got, affordable) << where;
      ++lists;
    }
  }
  EXPECT_GE(lists, kDecisions);
}

TEST(JamGameConformance, DefenderMovesAscendFromNothingAndAreAffordableRecoveries) {
  std::mt19937 rng(kSeed + 2);
  int nonempty = 0;
  for (int i = 0; i < kDecisions; ++i) {
    const Snapshot s = random_decision(rng).snapshot;
    const JamGame game(s);
    std::vector<Mask> moves;
    for (Step t = s.k; t <= game.window_end(); ++t) {
      const double spent = random_spent(rng, *s.spec, Role::defender, t);
      const MaskAction attack = to_mask_action(random_attack(rng, *s.spec));
      const std::string where = "decision " + std::to_string(i) + ", t " + std::to_string(t);
      game.defender_moves(t, spent, attack, moves);
      ASSERT_FALSE(moves.empty()) << where;
      EXPECT_EQ(moves.front(), Mask{0}) << where;
      for (std::size_t j = 1; j < moves.size(); ++j) EXPECT_LT(moves[j - 1], moves[j]) << where;
      for (const Mask m : moves) {
        MaskAction a;
        a.recover = m;
        expect_legal(*s.spec, Role::defender, a, attack, where);
        EXPECT_TRUE(game.affordable(Role::defender, spent, t, game.defender_cost(m))) << where;
      }
      if (moves.size() > 1) ++nonempty;
    }
  }
  // Not vacuous: some lists offer a recovery.
  EXPECT_GE(nonempty, kDecisions / 4);
}

}  // namespace
}  // namespace jamsim
