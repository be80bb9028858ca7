// Properties of whole rolling-horizon runs on seeded random small scenarios (MODEL.md sections
// 3, 5 and 7): energy within supply, no waste when the defender re-plans every step, agreement of
// the two players' plans when their timing is the same, open-loop commitments applied as made.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "support/random_scenario.hpp"
#include "support/run.hpp"

namespace jamsim {
namespace {

using nlohmann::json;
using test::run_in_memory;

using test::ints;

Scenario with_same_timing(Scenario s, std::mt19937& rng) {
  auto game = std::make_shared<GameSpec>(*s.game);
  const int h = test::pick(rng, 1, 3);
  const int period = test::pick(rng, 1, h);
  const int offset = test::pick(rng, 0, 1);
  for (auto& p : game->players) {
    p.horizon = h;
    p.schedule = DecisionSchedule::periodic(period, offset);
  }
  s.game = game;
  return s;
}

Scenario with_defender_period_one(Scenario s) {
  auto game = std::make_shared<GameSpec>(*s.game);
  game->players[1].schedule = DecisionSchedule::periodic(1, 0);
  s.game = game;
  return s;
}

constexpr int kScenarios = 40;
constexpr Step kSteps = 12;

TEST(PlannerProperties, EnergyNeverExceedsSupply) {
  std::mt19937 rng(1);
  for (int i = 0; i < kScenarios; ++i) {
    const auto run = run_in_memory(test::random_scenario(rng, kSteps));
    for (const json& step : run.of("step")) {
      ASSERT_LE(step["spent_A"].get<double>(), step["supply_A"].get<double>() + 1e-9)
          << "scenario " << i;
      ASSERT_LE(step["spent_D"].get<double>(), step["supply_D"].get<double>() + 1e-9)
          << "scenario " << i;
    }
  }
}

TEST(PlannerProperties, DefenderReplanningEveryStepNeverWastes) {
  std::mt19937 rng(2);
  for (int i = 0; i < kScenarios; ++i) {
    const auto run = run_in_memory(with_defender_period_one(test::random_scenario(rng, kSteps)));
    EXPECT_EQ(run.summary.wasted_defender, 0.0) << "scenario " << i;
  }
}

TEST(PlannerProperties, EqualTimingMakesBothPlansAgreeAndNothingIsWasted) {
  std::mt19937 rng(3);
  int compared = 0;
  for (int i = 0; i < kScenarios; ++i) {
    const auto run = run_in_memory(with_same_timing(test::random_scenario(rng, kSteps), rng));
    std::map<Step, json> attacker;
    std::map<Step, json> defender;
    for (const json& d : run.of("decision"))
      (d["player"] == "attacker" ? attacker : defender)[d["k"].get<Step>()] = d;
    ASSERT_EQ(attacker.size(), defender.size()) << "scenario " << i;
    for (const auto& [k, a] : attacker) {
      const json& d = defender.at(k);
      ASSERT_EQ(a["plan"].size(), d["expected"].size());
      for (std::size_t t = 0; t < a["plan"].size(); ++t) {
        EXPECT_EQ(a["plan"][t]["normal"], d["expected"][t]["normal"])
            << "scenario " << i << " k " << k;
        EXPECT_EQ(a["plan"][t]["strong"], d["expected"][t]["strong"])
            << "scenario " << i << " k " << k;
        EXPECT_EQ(d["plan"][t]["recover"], a["expected"][t]["recover"])
            << "scenario " << i << " k " << k;
        ++compared;
      }
    }
    EXPECT_EQ(run.summary.wasted_defender, 0.0) << "scenario " << i;
  }
  EXPECT_GT(compared, 100);
}

TEST(PlannerProperties, CommittedActionsAreAppliedAsCommitted) {
  std::mt19937 rng(4);
  for (int i = 0; i < kScenarios; ++i) {
    const auto run = run_in_memory(test::random_scenario(rng, kSteps));
    std::map<Step, json> steps;
    for (const json& s : run.of("step")) steps[s["k"].get<Step>()] = s;
    for (const json& d : run.of("decision")) {
      const Step first = d["commit"][0].get<Step>();
      const Step last = d["commit"][1].get<Step>();
      for (Step t = first; t <= last && t < kSteps; ++t) {
        const json& planned = d["plan"][static_cast<std::size_t>(t - first)];
        const json& step = steps.at(t);
        if (d["player"] == "attacker") {
          EXPECT_EQ(planned["normal"], step["normal"]) << "scenario " << i << " step " << t;
          EXPECT_EQ(planned["strong"], step["strong"]) << "scenario " << i << " step " << t;
        } else {
          EXPECT_EQ(planned["recover"], step["recover"]) << "scenario " << i << " step " << t;
        }
      }
    }
  }
}

TEST(PlannerProperties, DefenderRecoversOnlyNormallyJammedEdgesWhereItDecides) {
  std::mt19937 rng(5);
  int decisions = 0;
  for (int i = 0; i < kScenarios; ++i) {
    const auto run = run_in_memory(test::random_scenario(rng, kSteps));
    std::map<Step, json> steps;
    for (const json& s : run.of("step")) steps[s["k"].get<Step>()] = s;
    for (const json& d : run.of("decision")) {
      if (d["player"] != "defender") continue;
      const Step k = d["k"].get<Step>();
      const auto normal = ints(steps.at(k)["normal"]);
      const std::set<int> jammed(normal.begin(), normal.end());
      for (const int e : ints(d["plan"][0]["recover"]))
        EXPECT_TRUE(jammed.count(e)) << "scenario " << i << " k " << k;
      ++decisions;
    }
  }
  EXPECT_GT(decisions, 50);
}

}  // namespace
}  // namespace jamsim
