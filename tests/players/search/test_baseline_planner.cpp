// The real planner (merging, pruning, threads) against the plain baseline, which
// enumerates every move pair at every stage: on many seeded random small decisions both must
// choose the same actions, expect the same opponent moves and agree on the value. A failing
// case prints its seed and index, so it reproduces exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "bench/cases.hpp"
#include "players/game/tie_break.hpp"
#include "players/search/baseline_planner.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/random_game.hpp"

namespace jamsim {
namespace {

using test::pick;
using test::uniform;

using test::Decision;
using test::random_decision;

std::string describe(const Plan& p) {
  std::string out = "value " + std::to_string(p.value) + " actions";
  for (const Action& a : p.actions)
    out += " (" + std::to_string(a.normal.to_mask()) + "," + std::to_string(a.strong.to_mask()) +
           "," + std::to_string(a.recover.to_mask()) + "," +
           std::to_string(a.normal_nodes.to_mask()) + "," +
           std::to_string(a.strong_nodes.to_mask()) + ")";
  return out;
}

// A copy of d's scenario, which d now uses: to change before planning.
GameSpec& own_spec(Decision& d) {
  auto spec = std::make_shared<GameSpec>(*d.snapshot.spec);
  d.snapshot.spec = spec;
  return *spec;
}

// One decision planned by both, and where it came from.
struct BothPlans {
  Plan got;
  Plan expected;
  std::string where;
};

// Both plans of d, or nullopt when the baseline's tree is over its node cap.
std::optional<BothPlans> plan_both(const RollingHorizonPlanner& planner,
                                   const BaselinePlanner& baseline, const Decision& d,
                                   unsigned seed, int i) {
  BothPlans out;
  try {
    out.expected = baseline.plan(d.snapshot, d.steps);
  } catch (const PlannerLimitError&) {
    return std::nullopt;
  }
  out.got = planner.plan(d.snapshot, d.steps);
  out.where = "seed " + std::to_string(seed) + ", decision " + std::to_string(i);
  return out;
}

// The planner's moves equal the baseline's (use under ASSERT_NO_FATAL_FAILURE).
void same_moves(const BothPlans& p) {
  ASSERT_EQ(p.got.actions, p.expected.actions)
      << p.where << "\nplanner  " << describe(p.got) << "\nbaseline " << describe(p.expected);
  ASSERT_EQ(p.got.expected_opponent, p.expected.expected_opponent) << p.where;
}

// `decisions` random decisions made by make(rng, i), each planned by both and required to agree
// to the bit; check(both, decision) may require more. The skipped share (baseline trees over
// `baseline_nodes`) must stay small, or the test has stopped testing.
template <class Make, class Check>
void plan_alike(unsigned seed, int decisions, std::uint64_t baseline_nodes, Make&& make,
                Check&& check) {
  std::mt19937 rng(seed);
  const RollingHorizonPlanner planner;
  const BaselinePlanner baseline(baseline_nodes);
  int compared = 0;
  for (int i = 0; i < decisions; ++i) {
    const Decision d = make(rng, i);
    const std::optional<BothPlans> both = plan_both(planner, baseline, d, seed, i);
    if (!both) continue;
    ++compared;
    ASSERT_NO_FATAL_FAILURE(same_moves(*both));
    ASSERT_EQ(both->got.value, both->expected.value) << both->where;
    ASSERT_NO_FATAL_FAILURE(check(*both, d));
  }
  EXPECT_GE(compared, decisions * 3 / 4) << "only " << compared << " decisions compared";
}

TEST(BaselinePlanner, RealPlannerChoosesTheSamePlansOnRandomDecisions) {
  constexpr unsigned kSeed = 20240611;
  constexpr int kDecisions = 2500;
  // The baseline's tree grows as (pairs per stage)^h: larger cases are skipped, and counted.
  constexpr std::uint64_t kBaselineNodes = 5'000;
  std::mt19937 rng(kSeed);
  const RollingHorizonPlanner planner;
  PlannerOptions two;
  two.threads = 2;
  two.parallel_min_work = 0;  // every eligible round on both threads, however small
  const RollingHorizonPlanner threaded(two);
  const BaselinePlanner baseline(kBaselineNodes);
  int compared = 0;
  int bit_equal = 0;
  std::uint64_t parallel_rounds = 0;
  for (int i = 0; i < kDecisions; ++i) {
    const Decision d = random_decision(rng);
    const std::optional<BothPlans> both = plan_both(planner, baseline, d, kSeed, i);
    if (!both) continue;
    ++compared;
    ASSERT_NO_FATAL_FAILURE(same_moves(*both));
    const Plan& got = both->got;
    const std::string& where = both->where;
    ASSERT_TRUE(got.has_value);
    ASSERT_TRUE(ties(got.value, both->expected.value))
        << where << ": " << got.value << " vs " << both->expected.value;
    if (got.value == both->expected.value) ++bit_equal;
    if (i % 10 == 0) {
      // More threads change who computes what, never what is computed.
      const Plan par = threaded.plan(d.snapshot, d.steps);
      ASSERT_EQ(par.actions, got.actions) << where;
      ASSERT_EQ(par.value, got.value) << where;
      ASSERT_EQ(par.nodes, got.nodes) << where;
      ASSERT_EQ(got.parallel_rounds, 0u) << where;
      parallel_rounds += par.parallel_rounds;
    }
  }
  std::printf("compared %d of %d random decisions; %llu rounds ran on two threads\n", compared,
              kDecisions, static_cast<unsigned long long>(parallel_rounds));
  // The two-thread comparisons must have gone through the parallel path, or they test nothing.
  EXPECT_GT(parallel_rounds, 100u);
  // The skipped share must stay small, or the test has stopped testing.
  EXPECT_GE(compared, kDecisions * 3 / 4) << "only " << compared << " decisions compared";
  // Both searches add the same doubles in the same order: the values are equal, not just close.
  EXPECT_EQ(bit_equal, compared);
}

// Graphs of 11 to 16 edges, where the planner keeps last-stage leaf values in a hash table (a
// table by mask up to 10 edges), at horizon 1 so that the baseline stays small.
TEST(BaselinePlanner, RealPlannerChoosesTheSamePlansOnElevenToSixteenEdges) {
  plan_alike(
      20261216, 150, 20'000, [](std::mt19937& rng, int) { return random_decision(rng, 11, 16, 1); },
      [](const BothPlans&, const Decision&) {});
}

// A state whose agents agree exactly stays so, and when only z pays (b = 0) every move from it is
// worth exactly 0: the planner values such subtrees without searching them, the baseline by
// enumeration. Random decisions from an exact consensus, with b = 0 and b = 0.5, must plan alike,
// and with b = 0 the planner must search no node below the root of each committed step (the
// root, and the opponent's game from it).
TEST(BaselinePlanner, RealPlannerChoosesTheSamePlansFromAnExactConsensus) {
  int shortcut = 0;
  plan_alike(
      20261217, 250, 5'000,
      [](std::mt19937& rng, int i) {
        Decision d = random_decision(rng);
        own_spec(d).b = i % 2 == 0 ? 0.0 : 0.5;
        const double agreed = pick(rng, 0, 1) == 0 ? pick(rng, 0, 8) : uniform(rng, 0.0, 8.0);
        d.snapshot.x.setConstant(agreed);
        return d;
      },
      [&](const BothPlans& both, const Decision& d) {
        if (d.snapshot.spec->b != 0.0) return;
        ASSERT_EQ(both.got.value, 0.0) << both.where;
        EXPECT_LE(both.got.nodes, 2u * static_cast<unsigned>(d.steps)) << both.where;
        ++shortcut;
      });
  EXPECT_GE(shortcut, 250 / 4);
}

// The planner bounds a child's value before searching it, because z never grows from one stage
// to the next when every agent's weights sum below 1 (docs/performance.md, item 11). Where they
// do not (a graph the scenario loader refuses, but the planner may be given), z can grow, and
// nothing may be bounded so; where the agents nearly agree at a large magnitude, rounding alone
// moves z, and the bound must allow for it. Both must plan as the baseline does.
TEST(BaselinePlanner, RealPlannerChoosesTheSamePlansWhereZCanGrowOrRoundingMovesIt) {
  plan_alike(
      20261218, 300, 5'000,
      [](std::mt19937& rng, int i) {
        Decision d = random_decision(rng);
        GameSpec& spec = own_spec(d);
        const int n = spec.graph.agents();
        if (i % 2 == 0) {
          std::vector<double> heavy;
          for (int e = 0; e < spec.graph.edge_count(); ++e) heavy.push_back(uniform(rng, 0.5, 1.5));
          spec.graph = Graph(n, spec.graph.edges(), heavy);
        } else {
          // Differences of a few units in the last place at 2^20: each update rounds them.
          for (int a = 0; a < n; ++a) d.snapshot.x(a, 0) = 0x1p20 + pick(rng, 0, 8) * 0x1p-32;
        }
        return d;
      },
      [](const BothPlans&, const Decision&) {});
}

// The benchmark's complete graphs have weights 1/n: with every edge up the agents agree after one
// step, so most subtrees below the root start from an exact consensus (four agents with states
// in quarters agree exactly). With b = 0.5 the group index still pays there, and nothing may be
// skipped.
TEST(BaselinePlanner, RealPlannerChoosesTheSamePlansOnCompleteGraphsThatAgreeInOneStep) {
  const RollingHorizonPlanner planner;
  const BaselinePlanner baseline(50'000);
  int compared = 0;
  for (const int m : {3, 6})
    for (const Role who : {Role::attacker, Role::defender})
      for (const int budget : {1, 2})
        for (const double b : {0.0, 0.5}) {
          bench::DecisionCase c;
          c.family = bench::Family::complete;
          c.m = m;
          c.horizon = c.opponent_horizon = 3;
          c.budget = budget;
          c.who = who;
          Decision d{bench::make_snapshot(c), 1};
          own_spec(d).b = b;
          const std::optional<BothPlans> both = plan_both(planner, baseline, d, 0, compared);
          ASSERT_TRUE(both) << c.name();
          ++compared;
          ASSERT_NO_FATAL_FAILURE(same_moves(*both)) << c.name() << " b=" << b;
          ASSERT_EQ(both->got.value, both->expected.value) << c.name() << " b=" << b;
        }
}

// The benchmark's larger decisions, with the default count threshold: two threads search their
// rounds in parallel (largest children first) and must find exactly what one thread finds. The
// time threshold is 0, so that which rounds go parallel does not depend on the machine's speed
// (with the default, a slow first round can keep every later one on one thread).
TEST(BaselinePlanner, TwoThreadsPlanLargeDecisionsExactlyAsOne) {
  PlannerOptions two;
  two.threads = 2;
  two.parallel_min_ns = 0.0;
  two.parallel_min_ns_subtrees = 0.0;
  const RollingHorizonPlanner one_thread;
  const RollingHorizonPlanner two_threads(two);
  std::uint64_t rounds = 0;
  for (const Role who : {Role::attacker, Role::defender})
    for (const int m : {8, 10}) {
      bench::DecisionCase c;
      c.family = bench::Family::random;
      c.m = m;
      c.horizon = c.opponent_horizon = 3;
      c.budget = 2;
      c.who = who;
      const Snapshot snapshot = bench::make_snapshot(c);
      const Plan a = one_thread.plan(snapshot, 2);
      const Plan b = two_threads.plan(snapshot, 2);
      ASSERT_EQ(b.actions, a.actions) << c.name();
      ASSERT_EQ(b.expected_opponent, a.expected_opponent) << c.name();
      ASSERT_EQ(b.value, a.value) << c.name();
      ASSERT_EQ(b.nodes, a.nodes) << c.name();
      EXPECT_EQ(a.parallel_rounds, 0u);
      rounds += b.parallel_rounds;
    }
  EXPECT_GT(rounds, 0u) << "no round of these decisions was large enough to run in parallel";
}

// Which rounds go parallel: by their predicted time (the planner's running time per child, by
// the stages below the children), and, before a level is timed, rounds of children with stages
// below them always. The thread that searches a child never changes what is found.
TEST(BaselinePlanner, RoundsGoParallelByTheirPredictedTime) {
  // The last of `decisions` equal decisions by one planner, which times its rounds as it goes.
  auto plan_with = [](double min_ns, std::size_t min_work, int horizon, int decisions) {
    PlannerOptions o;
    o.threads = 2;
    o.parallel_min_ns = min_ns;
    o.parallel_min_ns_subtrees = min_ns;
    o.parallel_min_work = min_work;
    const RollingHorizonPlanner planner(o);
    bench::DecisionCase c;
    c.family = bench::Family::random;
    c.m = 10;
    c.horizon = c.opponent_horizon = horizon;
    c.budget = 2;
    c.who = Role::attacker;
    Plan last;
    for (int i = 0; i < decisions; ++i) last = planner.plan(bench::make_snapshot(c), 1);
    return last;
  };
  constexpr std::size_t kNever = ~std::size_t{0};
  for (const int h : {2, 3, 4}) {
    SCOPED_TRACE("h = " + std::to_string(h));
    const Plan one = RollingHorizonPlanner{}.plan(
        bench::make_snapshot({bench::Family::random, 10, h, h, 2, Role::attacker}), 1);
    // Once the first decision has timed every level of rounds, a threshold of 0 sends every
    // eligible round to both threads, an unreachable one none; parallel_min_work = 0 sends all.
    const Plan all = plan_with(0.0, 2048, h, 3);
    const Plan none = plan_with(1e300, 2048, h, 3);
    const Plan forced = plan_with(1e300, 0, h, 3);
    EXPECT_GT(all.parallel_rounds, 0u);
    EXPECT_EQ(none.parallel_rounds, 0u);
    EXPECT_EQ(forced.parallel_rounds, all.parallel_rounds);
    for (const Plan* p : {&all, &none, &forced}) {
      EXPECT_EQ(p->actions, one.actions);
      EXPECT_EQ(p->value, one.value);
      EXPECT_EQ(p->nodes, one.nodes);
    }
    // Before any timing, rounds of children with subtrees (h = 3: the root's; h = 4: depth 1's)
    // go to both threads whatever the thresholds; at h = 2 the root round holds last-stage
    // children, which go by their count of attacks.
    if (h == 2)
      EXPECT_EQ(plan_with(1e300, kNever, h, 1).parallel_rounds, 0u);
    else
      EXPECT_GT(plan_with(1e300, kNever, h, 1).parallel_rounds, 0u);
  }
}

}  // namespace
}  // namespace jamsim
