// Whole small runs through run_simulation: scripted actions land exactly at their steps, the link
// layer sees only changes, energy and waste are accounted as MODEL.md sections 2, 3 and 9 say,
// the defender decides after seeing the attacker's action of the step, node attacks expand to
// edges (the trace's header and summary are tests/app/trace/test_recorder.cpp's).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agents/consensus.hpp"
#include "support/run.hpp"
#include "support/scenarios.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::json;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

using test::ints;
using test::run_text;
using test::TraceRun;

// ---------------------------------------------------------------------------------------------
// Scripted edge attacks and recoveries.

const std::string kScripted =
    test::line_of_three("scripted-a", 8) + test::scripted_players(R"(    - {k: 1, normal: [0]}
    - {k: 2, normal: [0]}
    - {k: 3, normal: [1], strong: [0]}
    - {k: 5, normal: [1]}
)",
                                                                  R"(    - {k: 3, recover: [0, 1]}
    - {k: 4, recover: [1]}
    - {k: 5, recover: [1]}
)");

struct StepWant {
  std::vector<int> normal, strong, recover, active;
  double spent_a, spent_d, wasted_d;
};

TEST(PlayerProcess, ScriptedActionsApplyExactlyAtTheirSteps) {
  const TraceRun run = run_text(kScripted);
  const std::vector<StepWant> want = {
      {{}, {}, {}, {0, 1}, 0, 0, 0},     // 0
      {{0}, {}, {}, {1}, 1, 0, 0},       // 1
      {{0}, {}, {}, {1}, 2, 0, 0},       // 2
      {{1}, {0}, {0, 1}, {1}, 5, 2, 1},  // 3: edge 0 strong (its recovery is wasted), 1 recovered
      {{}, {}, {1}, {0, 1}, 5, 3, 2},    // 4: edge 1 is not jammed: wasted
      {{1}, {}, {1}, {0, 1}, 6, 4, 2},   // 5: recovered, useful
      {{}, {}, {}, {0, 1}, 6, 4, 2},     // 6
      {{}, {}, {}, {0, 1}, 6, 4, 2},     // 7
  };
  ASSERT_EQ(run.of("step").size(), want.size());
  const Graph& g = run.scenario.game->graph;
  State x = run.scenario.x0;
  State next;
  for (std::size_t k = 0; k < want.size(); ++k) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const Json s = run.step(static_cast<Step>(k));
    const StepWant& w = want[k];
    EXPECT_EQ(ints(s["normal"]), w.normal);
    EXPECT_EQ(ints(s["strong"]), w.strong);
    EXPECT_EQ(ints(s["recover"]), w.recover);
    EXPECT_EQ(ints(s["active"]), w.active);
    EXPECT_DOUBLE_EQ(s["spent_A"].get<double>(), w.spent_a);
    EXPECT_DOUBLE_EQ(s["spent_D"].get<double>(), w.spent_d);
    EXPECT_DOUBLE_EQ(s["wasted_D"].get<double>(), w.wasted_d);
    // Supply available at step k: kappa + rho k.
    EXPECT_DOUBLE_EQ(s["supply_A"].get<double>(), 10.0 + static_cast<double>(k));
    EXPECT_DOUBLE_EQ(s["supply_D"].get<double>(), 5.0 + static_cast<double>(k));
    // The swarm moved over exactly that active set.
    const Mask active = list_to_mask(w.active);
    consensus_step(g, active, x, next);
    x = next;
    const std::vector<double> xs = s["x"].get<std::vector<double>>();
    ASSERT_EQ(xs.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(xs[static_cast<std::size_t>(i)], x(i, 0));
    EXPECT_DOUBLE_EQ(s["z"].get<double>(), disagreement(x));
    EXPECT_DOUBLE_EQ(s["c"].get<double>(), g.group_index(active));
    EXPECT_EQ(s["components"].get<int>(), g.component_count(active));
  }
  EXPECT_DOUBLE_EQ(run.summary.spent[0], 6.0);
  EXPECT_DOUBLE_EQ(run.summary.spent[1], 4.0);
  EXPECT_DOUBLE_EQ(run.summary.wasted_defender, 2.0);
}

struct JamWant {
  Step k;
  int edge;
  std::string level;
  double power;
};

TEST(PlayerProcess, JamEventsOnlyForEdgesWhoseLevelChanged) {
  const TraceRun run = run_text(kScripted);
  const std::vector<JamWant> want = {
      {1, 0, "normal", 1.0}, {3, 0, "strong", 2.0}, {3, 1, "normal", 1.0}, {4, 0, "none", 0.0},
      {4, 1, "none", 0.0},   {5, 1, "normal", 1.0}, {6, 1, "none", 0.0},
  };
  const std::vector<Json> jams = run.of("jam");
  ASSERT_EQ(jams.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("jam event " + std::to_string(i));
    EXPECT_EQ(jams[i]["k"].get<Step>(), want[i].k);
    EXPECT_EQ(jams[i]["edge"].get<int>(), want[i].edge);
    EXPECT_EQ(jams[i]["level"].get<std::string>(), want[i].level);
    EXPECT_DOUBLE_EQ(jams[i]["power"].get<double>(), want[i].power);
  }
}

TEST(PlayerProcess, RecoverEventsOnlyOnBoostChanges) {
  const TraceRun run = run_text(kScripted);
  const std::vector<Json> recs = run.of("recover");
  ASSERT_EQ(recs.size(), 4u);
  // k 3: edges 0 and 1 boosted; k 4: edge 0 unboosted (1 stays); k 5: nothing changes; k 6: 1 off.
  EXPECT_EQ(recs[0]["k"], 3);
  EXPECT_EQ(recs[0]["edge"], 0);
  EXPECT_EQ(recs[0]["boost"], true);
  EXPECT_DOUBLE_EQ(recs[0]["power"].get<double>(), 2.0);
  EXPECT_EQ(recs[1]["k"], 3);
  EXPECT_EQ(recs[1]["edge"], 1);
  EXPECT_EQ(recs[1]["boost"], true);
  EXPECT_EQ(recs[2]["k"], 4);
  EXPECT_EQ(recs[2]["edge"], 0);
  EXPECT_EQ(recs[2]["boost"], false);
  EXPECT_DOUBLE_EQ(recs[2]["power"].get<double>(), 1.0);
  EXPECT_EQ(recs[3]["k"], 6);
  EXPECT_EQ(recs[3]["edge"], 1);
  EXPECT_EQ(recs[3]["boost"], false);
}

TEST(PlayerProcess, TraceRecordsEachStepsPhasesInOrder) {
  const TraceRun run = run_text(kScripted);
  // Step 3 in full: attacker decision, its jams, defender decision, its recoveries, the step.
  std::vector<std::string> types;
  for (const Json& e : run.events)
    if (e["k"] == 3 && e["type"] != "header") types.push_back(e["type"].get<std::string>());
  EXPECT_THAT(types,
              ElementsAre("decision", "jam", "jam", "decision", "recover", "recover", "step"));
  std::vector<std::string> players;
  for (const Json& e : run.events)
    if (e["k"] == 3 && e["type"] == "decision") players.push_back(e["player"].get<std::string>());
  EXPECT_THAT(players, ElementsAre("attacker", "defender"));
  // Steps are recorded in order, and k never goes back.
  Step last = 0;
  for (const Json& e : run.events) {
    EXPECT_GE(e["k"].get<Step>(), last) << e.dump();
    last = e["k"].get<Step>();
  }
}

TEST(PlayerProcess, ScriptedDecisionsCommitTheScriptedActions) {
  const TraceRun run = run_text(kScripted);
  // Period 1 (the scripted default): one decision per step each, committing that step only.
  const std::vector<Json> att = run.decisions("attacker");
  const std::vector<Json> def = run.decisions("defender");
  ASSERT_EQ(att.size(), 8u);
  ASSERT_EQ(def.size(), 8u);
  EXPECT_EQ(att[3]["strategy"], "scripted");
  EXPECT_THAT(att[3]["commit"].get<std::vector<Step>>(), ElementsAre(3, 3));
  ASSERT_EQ(att[3]["plan"].size(), 1u);
  EXPECT_THAT(ints(att[3]["plan"][0]["normal"]), ElementsAre(1));
  EXPECT_THAT(ints(att[3]["plan"][0]["strong"]), ElementsAre(0));
  EXPECT_THAT(ints(def[3]["plan"][0]["recover"]), ElementsAre(0, 1));
  EXPECT_THAT(run.summary.decisions, ElementsAre(8, 8));
}

// ---------------------------------------------------------------------------------------------
// Waste under a link model where a boost also beats strong jamming.

TEST(PlayerProcess, WasteFollowsTheLinkModelsRecoverableSet) {
  const TraceRun run = run_text(R"(name: sinr-waste
steps: 4
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
  link: {model: sinr, boost_power: 5}
attacker:
  strategy: scripted
  energy: {kappa: 10, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 1, strong: [0]}
    - {k: 2, normal: [1]}
defender:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {recover: 1}
  script:
    - {k: 1, recover: [0]}
    - {k: 2, recover: [0, 1]}
)");
  // k 1: the strong jam is recoverable with boost 5 (SINR 5/5): useful, and the edge is up.
  EXPECT_THAT(ints(run.step(1)["active"]), ElementsAre(0, 1));
  EXPECT_DOUBLE_EQ(run.step(1)["wasted_D"].get<double>(), 0.0);
  // k 2: edge 0 is no longer jammed (wasted), edge 1 is normally jammed (useful).
  EXPECT_THAT(ints(run.step(2)["active"]), ElementsAre(0, 1));
  EXPECT_DOUBLE_EQ(run.step(2)["wasted_D"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run.step(2)["spent_D"].get<double>(), 3.0);
  // SINR powers in the events.
  const std::vector<Json> jams = run.of("jam");
  ASSERT_FALSE(jams.empty());
  EXPECT_EQ(jams[0]["level"], "strong");
  EXPECT_DOUBLE_EQ(jams[0]["power"].get<double>(), 4.0);
  const std::vector<Json> recs = run.of("recover");
  ASSERT_FALSE(recs.empty());
  EXPECT_DOUBLE_EQ(recs[0]["power"].get<double>(), 5.0);
}

// ---------------------------------------------------------------------------------------------
// The defender decides after the attacker has acted (MODEL.md section 5, phase 3).

TEST(PlayerProcess, DefenderSeesTheAttackersActionOfItsDecisionStep) {
  // The attacker changes its jamming every step; a defender that decided on a stale view would
  // recover yesterday's edges. With period 1 every recovery is decided at its own step, so none
  // may fall on an edge that is not normally jammed then.
  const TraceRun run = run_text(R"(name: snapshot-rule
steps: 12
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
utility: {a: 1, b: 0}
attacker:
  strategy: scripted
  energy: {kappa: 20, rho: 2}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [0]}
    - {k: 1, normal: [1]}
    - {k: 2, normal: [1], strong: [0]}
    - {k: 3, strong: [1]}
    - {k: 4, normal: [0, 1]}
    - {k: 6, normal: [0]}
    - {k: 7, strong: [0], normal: [1]}
    - {k: 8, normal: [1]}
    - {k: 9, normal: [0]}
    - {k: 10, strong: [0, 1]}
    - {k: 11, normal: [1]}
defender:
  strategy: rolling-horizon
  energy: {kappa: 4, rho: 2}
  cost: {recover: 1}
  horizon: 2
  period: 1
)");
  int recovered_steps = 0;
  for (const Json& s : run.of("step")) {
    SCOPED_TRACE("k = " + std::to_string(s["k"].get<Step>()));
    const Mask normal = list_to_mask(ints(s["normal"]));
    const Mask recover = list_to_mask(ints(s["recover"]));
    EXPECT_EQ(recover & ~normal, Mask{0}) << "recovered an edge that is not normally jammed";
    if (recover != 0) ++recovered_steps;
  }
  EXPECT_DOUBLE_EQ(run.summary.wasted_defender, 0.0);
  EXPECT_EQ(run.decisions("defender").size(), 12u);
  // Not vacuous: the defender did recover, at more than one step.
  EXPECT_GE(recovered_steps, 3);
  // Its decision's first planned action is what it did at that step.
  for (const Json& d : run.decisions("defender")) {
    const Step k = d["k"].get<Step>();
    EXPECT_EQ(d["plan"][0]["recover"], run.step(k)["recover"]) << "k = " << k;
  }
}

// ---------------------------------------------------------------------------------------------
// Node mode.

TEST(PlayerProcess, NodeModeExpandsNodesToEdgesStrongWinning) {
  const TraceRun run = run_text(R"(name: node-mode
steps: 5
network:
  agents: 4
  edges: [[0, 1], [1, 2], [2, 3], [1, 3]]
  weights: 0.2
  x0: [0, 2, 5, 9]
attacker:
  mode: node
  strategy: scripted
  energy: {kappa: 10, rho: 1}
  cost: {normal: 1, strong: 2.5}
  script:
    - {k: 0, strong: [1]}
    - {k: 1, normal: [3]}
    - {k: 2, normal: [1], strong: [3]}
defender:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {recover: 1}
  script:
    - {k: 1, recover: [2]}
    - {k: 2, recover: [0, 3]}
)");
  // k 0: node 1 strong: its edges 0, 1, 3.
  Json s = run.step(0);
  EXPECT_THAT(ints(s["strong"]), ElementsAre(0, 1, 3));
  EXPECT_THAT(ints(s["normal"]), IsEmpty());
  EXPECT_THAT(ints(s["strong_nodes"]), ElementsAre(1));
  EXPECT_THAT(ints(s["normal_nodes"]), IsEmpty());
  EXPECT_THAT(ints(s["active"]), ElementsAre(2));
  EXPECT_DOUBLE_EQ(s["spent_A"].get<double>(), 2.5);  // per node
  // k 1: node 3 normal: edges 2 and 3; edge 2 recovered.
  s = run.step(1);
  EXPECT_THAT(ints(s["normal"]), ElementsAre(2, 3));
  EXPECT_THAT(ints(s["strong"]), IsEmpty());
  EXPECT_THAT(ints(s["normal_nodes"]), ElementsAre(3));
  EXPECT_THAT(ints(s["active"]), ElementsAre(0, 1, 2));
  EXPECT_DOUBLE_EQ(s["spent_A"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(s["wasted_D"].get<double>(), 0.0);
  // k 2: node 1 normal (edges 0, 1, 3), node 3 strong (edges 2, 3): the shared edge 3 is strong.
  s = run.step(2);
  EXPECT_THAT(ints(s["normal"]), ElementsAre(0, 1));
  EXPECT_THAT(ints(s["strong"]), ElementsAre(2, 3));
  EXPECT_THAT(ints(s["normal_nodes"]), ElementsAre(1));
  EXPECT_THAT(ints(s["strong_nodes"]), ElementsAre(3));
  // Edge 0 recovered (useful), edge 3 strong (wasted).
  EXPECT_THAT(ints(s["active"]), ElementsAre(0));
  EXPECT_DOUBLE_EQ(s["spent_A"].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(s["spent_D"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(s["wasted_D"].get<double>(), 1.0);
  // k 3: quiet.
  s = run.step(3);
  EXPECT_THAT(ints(s["normal_nodes"]), IsEmpty());
  EXPECT_THAT(ints(s["active"]), ElementsAre(0, 1, 2, 3));

  // Jam events per edge and step.
  std::vector<std::string> jams;
  for (const Json& j : run.of("jam"))
    jams.push_back(std::to_string(j["k"].get<Step>()) + ":" + std::to_string(j["edge"].get<int>()) +
                   ":" + j["level"].get<std::string>());
  EXPECT_THAT(jams,
              ElementsAre("0:0:strong", "0:1:strong", "0:3:strong", "1:0:none", "1:1:none",
                          "1:2:normal", "1:3:normal", "2:0:normal", "2:1:normal", "2:2:strong",
                          "2:3:strong", "3:0:none", "3:1:none", "3:2:none", "3:3:none"));
  // The decision's plan names the nodes too.
  const Json d = run.decisions("attacker")[2];
  EXPECT_THAT(ints(d["plan"][0]["strong_nodes"]), ElementsAre(3));
  EXPECT_THAT(ints(d["plan"][0]["normal_nodes"]), ElementsAre(1));
  EXPECT_THAT(ints(d["plan"][0]["strong"]), ElementsAre(2, 3));
  EXPECT_EQ(run.of("header")[0]["mode"], "node");
}

TEST(PlayerProcess, EdgeModeStepRecordsHaveNoNodeFields) {
  const TraceRun run = run_text(kScripted);
  EXPECT_FALSE(run.step(3).contains("normal_nodes"));
  EXPECT_FALSE(run.step(3).contains("strong_nodes"));
}

// ---------------------------------------------------------------------------------------------
// Explicit schedules: after the last decision, the player commits to the end of its window and
// then does nothing.

TEST(PlayerProcess, ExplicitScheduleScriptedRunsToTheEndOfTheLastWindow) {
  const TraceRun run = run_text(R"(name: explicit-scripted
steps: 8
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
attacker:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 3
  schedule: [0, 2]
  script:
    - {k: 1, normal: [0]}
    - {k: 4, normal: [1]}
defender:
  strategy: none
)");
  const std::vector<Json> d = run.decisions("attacker");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0]["k"], 0);
  EXPECT_THAT(d[0]["window"].get<std::vector<Step>>(), ElementsAre(0, 2));
  EXPECT_THAT(d[0]["commit"].get<std::vector<Step>>(), ElementsAre(0, 1));
  EXPECT_EQ(d[1]["k"], 2);
  EXPECT_THAT(d[1]["window"].get<std::vector<Step>>(), ElementsAre(2, 4));
  EXPECT_THAT(d[1]["commit"].get<std::vector<Step>>(), ElementsAre(2, 4));
  EXPECT_EQ(d[1]["plan"].size(), 3u);
  EXPECT_THAT(ints(run.step(1)["normal"]), ElementsAre(0));
  EXPECT_THAT(ints(run.step(4)["normal"]), ElementsAre(1));
  for (const Step k : {0, 2, 3, 5, 6, 7}) EXPECT_THAT(ints(run.step(k)["normal"]), IsEmpty()) << k;
  EXPECT_DOUBLE_EQ(run.step(7)["spent_A"].get<double>(), 2.0);
  EXPECT_TRUE(run.decisions("defender").empty());
  EXPECT_THAT(run.summary.decisions, ElementsAre(2, 0));
}

TEST(PlayerProcess, ExplicitScheduleRollingHorizonStopsAfterItsLastWindow) {
  // A rich attacker (rho covers jamming both edges every step) re-plans at 0, 1 and 3; its last
  // decision commits steps 3..5, and from step 6 on it does nothing.
  const TraceRun run = run_text(R"(name: explicit-rh
steps: 10
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
utility: {a: 1, b: 0}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 10, rho: 10}
  cost: {normal: 1, strong: 2}
  horizon: 3
  schedule: [0, 1, 3]
defender:
  strategy: none
)");
  const std::vector<Json> d = run.decisions("attacker");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_THAT(d[0]["commit"].get<std::vector<Step>>(), ElementsAre(0, 0));
  EXPECT_THAT(d[1]["commit"].get<std::vector<Step>>(), ElementsAre(1, 2));
  EXPECT_THAT(d[2]["commit"].get<std::vector<Step>>(), ElementsAre(3, 5));
  EXPECT_THAT(d[2]["window"].get<std::vector<Step>>(), ElementsAre(3, 5));
  ASSERT_EQ(d[2]["plan"].size(), 3u);
  bool jammed_in_last_window = false;
  for (Step k = 3; k <= 5; ++k) {
    const Json& p = d[2]["plan"][static_cast<std::size_t>(k - 3)];
    EXPECT_EQ(p["k"], k);
    EXPECT_EQ(p["normal"], run.step(k)["normal"]) << k;
    EXPECT_EQ(p["strong"], run.step(k)["strong"]) << k;
    jammed_in_last_window = jammed_in_last_window || !p["normal"].empty() || !p["strong"].empty();
  }
  EXPECT_TRUE(jammed_in_last_window) << "the test needs an attacker that jams";
  const double spent5 = run.step(5)["spent_A"].get<double>();
  for (Step k = 6; k < 10; ++k) {
    EXPECT_THAT(ints(run.step(k)["normal"]), IsEmpty()) << k;
    EXPECT_THAT(ints(run.step(k)["strong"]), IsEmpty()) << k;
    EXPECT_THAT(ints(run.step(k)["active"]), ElementsAre(0, 1)) << k;
    EXPECT_DOUBLE_EQ(run.step(k)["spent_A"].get<double>(), spent5) << k;
  }
}

}  // namespace
}  // namespace jamsim
