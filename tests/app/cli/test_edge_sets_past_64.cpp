// Edge sets past 64 through every layer: a 100-edge ring with scripted players that jam and
// recover edges past index 64 runs, its trace reads back (`jamsim trace`, `analyze --trace`), plan
// replies and the swarm's step message carry such indices, node mode runs with more than 64
// agents, the exact planner is refused at load on such a graph, naming the methods that plan
// there, and those methods (restricted, greedy) plan there through a local view.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/cosim/external_swarm.hpp"
#include "app/scenario/scenario.hpp"
#include "players/strategies/external_strategy.hpp"
#include "support/commands.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::json;
using test::Ran;
using test::TempDir;
using ::testing::HasSubstr;

// A ring of n agents: n edges, edge i = (i, i + 1 mod n).
std::string ring(int n) {
  std::string edges;
  for (int i = 0; i < n; ++i)
    edges += (i ? ", [" : "[") + std::to_string(i) + ", " + std::to_string((i + 1) % n) + "]";
  std::string x0;
  for (int i = 0; i < n; ++i) x0 += (i ? ", " : "") + std::to_string(i % 7);
  return "network:\n  agents: " + std::to_string(n) + "\n  edges: [" + edges +
         "]\n  weights: 0.25\n  x0: [" + x0 + "]\n";
}

const char* const kScripted = R"(attacker:
  strategy: scripted
  energy: {kappa: 10, rho: 2}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [70, 99]}
    - {k: 1, strong: [80], normal: [3]}
defender:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {recover: 1}
  script:
    - {k: 0, recover: [70]}
    - {k: 1, recover: [3, 80]}
)";

std::string scenario(const std::string& body) {
  return "name: ring\nsteps: 3\n" + body;
}

std::vector<Json> steps_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<Json> out;
  std::string line;
  while (std::getline(in, line)) {
    const Json j = Json::parse(line);
    if (j["type"] == "step") out.push_back(j);
  }
  return out;
}

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

TEST(EdgeSetsPast64, ScriptedRunJamsAndRecoversEdgesPast64AndItsTraceReadsBack) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario = write(dir, "ring.yaml", scenario(ring(100) + kScripted));
  cmd.trace = dir.file("ring.trace.jsonl");
  const Ran r = test::run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;

  const std::vector<Json> steps = steps_of(cmd.trace);
  ASSERT_EQ(steps.size(), 3u);
  // Past 64 edges a step lists the edges down instead of the active ones (docs/trace.md).
  EXPECT_FALSE(steps[0].contains("active"));
  EXPECT_EQ(steps[0]["normal"], Json::parse("[70, 99]"));
  EXPECT_EQ(steps[0]["recover"], Json::parse("[70]"));
  EXPECT_EQ(steps[0]["down"], Json::parse("[99]")) << "edge 70 was recovered";
  EXPECT_EQ(steps[1]["strong"], Json::parse("[80]"));
  EXPECT_EQ(steps[1]["down"], Json::parse("[80]")) << "a boost does not restore a strong jam";
  EXPECT_EQ(steps[1]["components"], 1) << "one edge down leaves a ring connected";
  EXPECT_EQ(steps[2]["down"], Json::array());

  TraceCommand t;
  t.file = cmd.trace;
  t.summary = true;
  const Ran shown = test::trace(t);
  EXPECT_EQ(shown.status, kExitOk) << shown.err;

  AnalyzeCommand a;
  a.scenario = cmd.scenario;
  a.trace = cmd.trace;
  a.json = true;
  const Ran analysed = test::analyze(a);
  ASSERT_EQ(analysed.status, kExitOk) << analysed.err << analysed.out;
  const Json report = Json::parse(analysed.out);
  ASSERT_FALSE(report["run"]["checks"].empty());
  for (const Json& check : report["run"]["checks"])
    EXPECT_TRUE(check["passed"].get<bool>()) << check.dump();
}

TEST(EdgeSetsPast64, NodeModeRunsWithMoreThan64Agents) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario = write(dir, "nodes.yaml", scenario(ring(70) + R"(attacker:
  strategy: scripted
  mode: node
  energy: {kappa: 10, rho: 2}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [66]}
defender:
  strategy: none
)"));
  cmd.trace = dir.file("nodes.trace.jsonl");
  const Ran r = test::run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const std::vector<Json> steps = steps_of(cmd.trace);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps[0]["normal_nodes"], Json::parse("[66]"));
  EXPECT_EQ(steps[0]["normal"], Json::parse("[65, 66]")) << "the edges at agent 66";
  EXPECT_EQ(steps[0]["down"], Json::parse("[65, 66]"));
  EXPECT_EQ(steps[0]["components"], 2);
}

TEST(EdgeSetsPast64, ExactPlanningPastItsMasksIsRefusedAtLoadNamingTheMethodsThatPlanThere) {
  const TempDir dir;
  const std::string path = write(dir, "rh.yaml", scenario(ring(100) + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 3, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
defender:
  strategy: none
)"));
  const Ran r = test::validate(path);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("rh.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("strategy"));
  EXPECT_THAT(r.err, HasSubstr("100 edges"));
  EXPECT_THAT(r.err, HasSubstr("Methods restricted and greedy plan past 64 edges"));
}

// A ring of 100 at rest but for agent 80: the edges at agent 80 (79 and 80) carry all the spread,
// so an attacker that plans well jams them, past the masks' 64.
std::string ring_with_one_outlier() {
  std::string text = ring(100);
  std::string x0;
  for (int i = 0; i < 100; ++i) x0 += (i ? ", " : "") + std::string(i == 80 ? "10" : "0");
  const auto at = text.find("  x0: [");
  return text.substr(0, at) + "  x0: [" + x0 + "]\n";
}

TEST(EdgeSetsPast64, RestrictedAndGreedyPlanPast64EdgesAndTheRunPlaysTheirPlans) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario =
      write(dir, "rh.yaml", "name: ring\nsteps: 6\n" + ring_with_one_outlier() + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  planner: {method: restricted, moves: 8}
defender:
  strategy: rolling-horizon
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  horizon: 1
  planner: {method: greedy}
)");
  cmd.trace = dir.file("rh.trace.jsonl");
  const Ran r = test::run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  std::ifstream in(cmd.trace);
  std::string line;
  std::vector<Json> attacks;
  int greedy = 0;
  while (std::getline(in, line)) {
    const Json j = Json::parse(line);
    if (j["type"] != "decision") continue;
    if (j["player"] == "defender") {
      greedy += j["method"] == "greedy" ? 1 : 0;
      continue;
    }
    EXPECT_EQ(j["method"], "restricted");
    attacks.push_back(j["plan"][0]);
  }
  EXPECT_EQ(greedy, 6);
  ASSERT_EQ(attacks.size(), 6u);
  const Json first = attacks[0]["normal"].size() ? attacks[0]["normal"] : attacks[0]["strong"];
  ASSERT_EQ(first.size(), 1u) << attacks[0];
  EXPECT_TRUE(first[0] == 79 || first[0] == 80) << "the edges that carry the spread: " << first;
  const std::vector<Json> steps = steps_of(cmd.trace);
  ASSERT_EQ(steps.size(), 6u);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(steps[k]["normal"], attacks[k]["normal"]) << "k=" << k;
    EXPECT_EQ(steps[k]["strong"], attacks[k]["strong"]) << "k=" << k;
  }
}

TEST(EdgeSetsPast64, ARestrictedNodeAttackerPlansPast64AgentsAndTargetsTheOutlier) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario =
      write(dir, "node.yaml", "name: ring\nsteps: 4\n" + ring_with_one_outlier() + R"(attacker:
  mode: node
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  planner: {method: restricted, moves: 8}
defender:
  strategy: rolling-horizon
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  horizon: 1
  planner: {method: restricted, moves: 8}
)");
  cmd.trace = dir.file("node.trace.jsonl");
  const Ran r = test::run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const std::vector<Json> steps = steps_of(cmd.trace);
  ASSERT_EQ(steps.size(), 4u);
  const Json& first = steps[0];
  const Json nodes = first["normal_nodes"].size() ? first["normal_nodes"] : first["strong_nodes"];
  ASSERT_EQ(nodes.size(), 1u) << first;
  EXPECT_TRUE(nodes[0] == 79 || nodes[0] == 80 || nodes[0] == 81)
      << "the agents at the spread: " << nodes;
}

TEST(EdgeSetsPast64, PlanRepliesAndSwarmMessagesCarryEdgeIndicesPast64) {
  const Scenario s = parse_scenario(scenario(ring(100) + kScripted), "ring.yaml");
  Snapshot snap;
  snap.who = Role::attacker;
  snap.k = 0;
  snap.x = s.x0;
  snap.spec = s.game;
  const auto plan = parse_plan_reply(
      R"({"type":"plan","k":0,"actions":[{"normal":[99, 64],"strong":[65]}]})", snap, 1, "p");
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->actions[0].normal.to_list(), (std::vector<int>{64, 99}));
  EXPECT_EQ(plan->actions[0].strong.to_list(), std::vector<int>{65});

  const std::string step = swarm_step_message(0, EdgeSet::from_list({1, 70, 99}, 100), s.x0);
  EXPECT_EQ(Json::parse(step)["active"], Json::parse("[1, 70, 99]"));
}

}  // namespace
}  // namespace jamsim
