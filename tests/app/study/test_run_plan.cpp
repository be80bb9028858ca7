// Run ids, seeds and draws (docs/studies.md): ids in the documented order, computed from the id
// alone; seeds and draws functions of the point and the replication, never of the position, so a
// grown study keeps every old run's seed and draws; the draws within their ranges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "app/study/draws.hpp"
#include "app/study/list_lengths.hpp"
#include "app/study/run_list.hpp"
#include "app/study/run_plan.hpp"
#include "app/study/run_seed.hpp"
#include "app/study/study_file.hpp"

namespace jamsim::study {
namespace {

using ::testing::ElementsAre;

const std::string kHead = "name: t\nscenario: s.yaml\n";

RunPlan plan(const std::string& body, ListLengths lengths = {}) {
  return RunPlan(parse_study(kHead + body, "study.yaml"), std::move(lengths));
}

std::string point_text(const RunPoint& p) {
  std::string out;
  for (const KeyValue& kv : p.axes) out += kv.key + "=" + kv.value + " ";
  return out;
}

TEST(RunPlan, RunIdsGoThroughTheGridLastAxisFastestThenTheZipThenReplications) {
  const RunPlan p = plan(
      "grid:\n  a: [1, 2]\n  b: [x, y, z]\nzip:\n  c: [10, 20]\n  d: [0.5, 0.25]\n"
      "replications: 2\n");
  ASSERT_EQ(p.run_count(), 24);
  for (std::int64_t id = 0; id < p.run_count(); ++id) {
    const RunPoint r = p.run(id);
    const std::int64_t rep = id % 2, zip = id / 2 % 2, b = id / 4 % 3, a = id / 12;
    EXPECT_EQ(r.id, id);
    EXPECT_EQ(r.replication, rep);
    const std::vector<std::string> bs{"\"x\"", "\"y\"", "\"z\""};
    EXPECT_THAT(r.axes, ElementsAre(KeyValue{"a", std::to_string(a + 1)},
                                    KeyValue{"b", bs[static_cast<std::size_t>(b)]},
                                    KeyValue{"c", zip == 0 ? "10" : "20"},
                                    KeyValue{"d", zip == 0 ? "0.5" : "0.25"}))
        << "run " << id;
  }
  EXPECT_THROW(p.run(24), std::out_of_range);
  EXPECT_THROW(p.run(-1), std::out_of_range);
}

TEST(RunPlan, AStudyWithoutAxesHasOneRunPerReplication) {
  const RunPlan p = plan("replications: 3\n");
  ASSERT_EQ(p.run_count(), 3);
  EXPECT_TRUE(p.run(2).axes.empty());
  EXPECT_EQ(p.run(2).replication, 2);
  EXPECT_NE(p.run(0).seed, p.run(1).seed);
}

TEST(RunPlan, ABillionRunStudyComputesAnyRunFromItsIdAlone) {
  const RunPlan p = plan("grid:\n  a: {range: [1, 1000000]}\n  b: {range: [0, 999, 1]}\n");
  ASSERT_EQ(p.run_count(), kMaxRuns);
  const RunPoint last = p.run(kMaxRuns - 1);
  EXPECT_THAT(last.axes, ElementsAre(KeyValue{"a", "1000000"}, KeyValue{"b", "999"}));
}

TEST(RunPlan, EveryRunOfAHundredThousandHasItsOwnSeed) {
  const RunPlan p = plan(
      "grid:\n  a: {range: [1, 1000]}\nreplications: 100\n"
      "random:\n  r: {uniform: [0, 1]}\n");
  std::set<std::uint64_t> seeds;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t id = 0; id < p.run_count(); ++id) seeds.insert(p.run(id).seed);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(seeds.size(), 100000u);
  RecordProperty("seconds_for_100000_runs", std::to_string(s));
}

// The documented seed function, pinned: a change of it (or of the canonical text) fails here.
// The numbers were computed from docs/studies.md with Python's hashlib, not with this code.
TEST(RunSeed, SeedsArePinnedToTheDocumentedFunction) {
  EXPECT_EQ(
      seed_message(
          2026, {{"defender.period", "1"}, {"attacker.period", "1"}, {"defender.horizon", "2"}}, 0),
      "[2026,{\"attacker.period\":1,\"defender.horizon\":2,\"defender.period\":1},0]");
  EXPECT_EQ(run_seed(0, {}, 0), 10970295878985465353u);
  const RunPlan p = plan(
      "grid:\n  attacker.period: [1, 2, 3]\n  defender.period: [1, 2, 3, 4]\n"
      "  defender.horizon: {range: [2, 4]}\nreplications: 4\nseed: 2026\n"
      "random:\n  network.x0: {uniform: [0, 5]}\n  attacker.offset: {integers: [0, 2]}\n"
      "  defender.cost.recover: {choice: [0.5, 1, 2]}\n",
      {{"network.x0", 3}});
  const RunPoint first = p.run(0);
  EXPECT_EQ(first.seed, 15834345116127613602u);
  EXPECT_THAT(
      first.drawn,
      ElementsAre(
          KeyValue{"network.x0", "[1.1232983295112797,4.3960831544504675,4.060705124207866]"},
          KeyValue{"attacker.offset", "0"}, KeyValue{"defender.cost.recover", "1"}));
  EXPECT_EQ(p.run(p.run_count() - 1).seed, 9624125320609064226u);
}

TEST(RunSeed, SplitMix64MatchesItsReferenceOutputs) {
  SplitMix64 g(1234567);  // the test vector of Vigna's splitmix64.c
  EXPECT_EQ(g.next(), 6457827717110365317u);
  EXPECT_EQ(g.next(), 3203168211198807973u);
  EXPECT_EQ(g.next(), 9817491932198370423u);
}

// What identifies a run, and what it got: (point, replication) -> (seed, draws).
using Identity = std::pair<std::string, std::int64_t>;
std::map<Identity, std::pair<std::uint64_t, std::vector<KeyValue>>> runs_of(const RunPlan& p) {
  std::map<Identity, std::pair<std::uint64_t, std::vector<KeyValue>>> out;
  for (std::int64_t id = 0; id < p.run_count(); ++id) {
    const RunPoint r = p.run(id);
    out[{point_text(r), r.replication}] = {r.seed, r.drawn};
  }
  return out;
}

void expect_kept(const RunPlan& before, const RunPlan& after) {
  const auto old_runs = runs_of(before);
  const auto new_runs = runs_of(after);
  for (const auto& [identity, got] : old_runs) {
    const auto it = new_runs.find(identity);
    ASSERT_NE(it, new_runs.end()) << identity.first << " replication " << identity.second;
    EXPECT_EQ(it->second, got) << identity.first << " replication " << identity.second;
  }
}

const std::string kRandom =
    "random:\n  x: {uniform: [-1, 1]}\n  k: {integers: [0, 9]}\n  c: {choice: [a, b, c]}\n";

TEST(RunSeed, AGrownStudyKeepsEveryOldRunsSeedAndDraws) {
  const RunPlan before = plan(
      "grid:\n  a: [1, 2, 3]\n  b: {range: [1, 3]}\n"
      "zip:\n  z: [1, 2]\n  w: [u, v]\nreplications: 2\nseed: 7\n" +
      kRandom);
  // A value appended, one inserted in the middle, a wider range, a zip point and a replication.
  const RunPlan after = plan(
      "grid:\n  a: [1, 5, 2, 3, 4]\n  b: {range: [0, 4]}\n"
      "zip:\n  z: [0, 1, 2]\n  w: [t, u, v]\nreplications: 3\nseed: 7\n" +
      kRandom);
  EXPECT_EQ(after.run_count(), 5 * 5 * 3 * 3);
  expect_kept(before, after);
}

TEST(RunSeed, AddingARandomKeyKeepsTheOtherKeysDraws) {
  const RunPlan before = plan("grid:\n  a: [1, 2]\nreplications: 3\n" + kRandom);
  const RunPlan after =
      plan("grid:\n  a: [1, 2]\nreplications: 3\n" + kRandom + "  n: {uniform: [0, 9]}\n");
  for (std::int64_t id = 0; id < before.run_count(); ++id) {
    const RunPoint b = before.run(id), a = after.run(id);
    EXPECT_EQ(a.seed, b.seed);
    ASSERT_EQ(a.drawn.size(), 4u);
    EXPECT_EQ(std::vector<KeyValue>(a.drawn.begin(), a.drawn.begin() + 3), b.drawn);
  }
}

TEST(RunSeed, TheSeedDependsOnTheStudySeedThePointAndTheReplication) {
  const RunPoint base = plan("grid: {a: [1]}\n").run(0);
  EXPECT_NE(plan("grid: {a: [1]}\nseed: 1\n").run(0).seed, base.seed);
  EXPECT_NE(plan("grid: {a: [2]}\n").run(0).seed, base.seed);
  EXPECT_NE(plan("grid: {b: [1]}\n").run(0).seed, base.seed);
  EXPECT_NE(plan("grid: {a: [1]}\nreplications: 2\n").run(1).seed, base.seed);
  EXPECT_EQ(plan("grid: {a: [1.0]}\n").run(0).seed, base.seed);  // one canonical value
  EXPECT_EQ(plan("zip: {a: [1]}\n").run(0).seed, base.seed);     // the point, not its section
}

TEST(Draws, UniformIntegersAndChoiceStayWithinTheirRanges) {
  const RunPlan p = plan(
      "replications: 2000\nrandom:\n  u: {uniform: [-2.5, 0.5]}\n  i: {integers: [-3, 3]}\n"
      "  c: {choice: [x, [1, 2], 7]}\n  l: {integers: [0, 1]}\n",
      {{"l", 4}});
  std::set<std::string> ints, choices;
  for (std::int64_t id = 0; id < p.run_count(); ++id) {
    const RunPoint r = p.run(id);
    const double u = std::stod(r.drawn[0].value);
    EXPECT_GE(u, -2.5);
    EXPECT_LT(u, 0.5);
    ints.insert(r.drawn[1].value);
    choices.insert(r.drawn[2].value);
    EXPECT_EQ(r.drawn[3].value.size(), 9u) << r.drawn[3].value;  // [b,b,b,b] of 0s and 1s
  }
  EXPECT_THAT(ints, ElementsAre("-1", "-2", "-3", "0", "1", "2", "3"));
  EXPECT_THAT(choices, ElementsAre("\"x\"", "7", "[1,2]"));
}

TEST(Draws, IntegerDrawsAreUnbiasedAndCoverTheWhole64BitRange) {
  SplitMix64 g(42);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) ++counts[static_cast<std::size_t>(draw_integer(g, 0, 2))];
  for (const int c : counts) EXPECT_NEAR(c, 10000, 300);
  constexpr auto lo = std::numeric_limits<std::int64_t>::min();
  constexpr auto hi = std::numeric_limits<std::int64_t>::max();
  SplitMix64 h(42), raw(42);
  EXPECT_EQ(draw_integer(h, lo, hi), static_cast<std::int64_t>(raw.next()));
  SplitMix64 top(1);
  EXPECT_GE(draw_integer(top, hi - 1, hi), hi - 1);
}

TEST(Draws, UniformNeverReturnsItsUpperBound) {
  SplitMix64 g(3);
  // A width so small that lo + width * unit rounds to hi for half the units.
  const double lo = 1.0, hi = std::nextafter(1.0, 2.0);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(draw_uniform(g, lo, hi), lo);
}

TEST(RunPlan, OverridesAreSetThenAxesThenDrawsWithTheirStudyLines) {
  const RunPlan p = plan(
      "set: {steps: 300}\ngrid:\n  a: [1, 2]\nzip:\n  b: {range: [5, 6]}\n"
      "random:\n  c: {choice: [x]}\n");
  const std::vector<Override> o = p.overrides(p.run(3));
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].key, "steps");
  EXPECT_EQ(o[0].value, "300");
  EXPECT_EQ(o[0].origin, "study.yaml:3:14");
  EXPECT_EQ(o[1].key, "a");
  EXPECT_EQ(o[1].value, "2");
  EXPECT_EQ(o[1].origin, "study.yaml:5:10");
  EXPECT_EQ(o[2].key, "b");
  EXPECT_EQ(o[2].value, "6");
  EXPECT_EQ(o[2].origin, "study.yaml:7:14");
  EXPECT_EQ(o[3].key, "c");
  EXPECT_EQ(o[3].value, "\"x\"");
  EXPECT_EQ(o[3].origin, "study.yaml:9:15");
}

TEST(RunList, ListsOneLinePerRunWithItsPointReplicationAndSeed) {
  const RunPlan p = plan("grid:\n  a: [1, x]\nreplications: 2\n");
  std::ostringstream out;
  write_run_list(out, p);
  std::istringstream lines(out.str());
  std::vector<std::string> got;
  for (std::string line; std::getline(lines, line);) got.push_back(line);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[3], "3 a=\"x\" replication=1 seed=" + std::to_string(p.run(3).seed));
  EXPECT_EQ(got[0], "0 a=1 replication=0 seed=" + std::to_string(p.run(0).seed));
}

TEST(RunList, AFailedWriteIsAnError) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  EXPECT_THROW(write_run_list(out, plan("")), std::ios_base::failure);
}

TEST(ListLengths, ABaseListIsFoundInTheScenarioOrInTheLastSetThatHoldsIt) {
  const Study s =
      parse_study(kHead +
                      "set: {p: {q: {r: [1]}}, p.q: {r: [1, 2]}}\n"
                      "random:\n  p.q.r: {uniform: [0, 1]}\n  network.x0: {uniform: [0, 1]}\n"
                      "  network.weights: {uniform: [0, 1]}\n  steps: {integers: [1, 9]}\n"
                      "  attacker.horizon: {integers: [1, 3]}\n  network.agents: {choice: [[1]]}\n",
                  "study.yaml");
  const std::string scenario =
      "steps: 5\nnetwork: {agents: [a, b, c], x0: [1, 2, 3], weights: 0.25}\n";
  EXPECT_EQ(list_lengths(s, scenario), (ListLengths{{"network.x0", 3}, {"p.q.r", 2}}));
  const Study plain = parse_study(kHead + "random:\n  network.x0: {uniform: [0, 1]}\n", "s.yaml");
  EXPECT_EQ(list_lengths(plain, scenario), (ListLengths{{"network.x0", 3}}));
  EXPECT_TRUE(list_lengths(plain, "network: [").empty());  // the runs report the file
}

}  // namespace
}  // namespace jamsim::study
