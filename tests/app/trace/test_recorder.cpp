// What the recorder writes around the steps (docs/trace.md): the header that names the run
// (version, scenario and its hash, command line, the network and both players) and the summary
// that closes it (clusters, state groups, energy, waste, decisions), and the hash itself.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/trace/recorder.hpp"
#include "app/version.hpp"
#include "support/run.hpp"
#include "support/scenarios.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::json;
using test::run_text;
using test::TraceRun;
using ::testing::ElementsAre;

const std::string kHeaderScenario =
    test::line_of_three("scripted-a", 8) +
    test::scripted_players("    - {k: 1, normal: [0]}\n", "    - {k: 3, recover: [0]}\n");

TEST(Recorder, Sha1OfKnownTexts) {
  EXPECT_EQ(sha1_hex(""), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  EXPECT_EQ(sha1_hex("abc"), "a9993e364706816aba3e25717850c26c9cd0d89d");
}

TEST(Recorder, HeaderEvent) {
  const TraceRun run = run_text(kHeaderScenario, "jamsim run test.yaml --steps 8");
  ASSERT_FALSE(run.events.empty());
  const Json& h = run.events.front();
  EXPECT_EQ(h["type"], "header");
  EXPECT_EQ(h["k"], 0);
  EXPECT_EQ(h["jamsim"].get<std::string>(), std::string(kVersion));
  EXPECT_EQ(h["scenario"], "scripted-a");
  EXPECT_EQ(h["scenario_path"], "test.yaml");
  EXPECT_EQ(h["scenario_sha1"].get<std::string>(), sha1_hex(kHeaderScenario));
  EXPECT_EQ(h["scenario_sha1"].get<std::string>().size(), 40u);
  EXPECT_EQ(h["command"], "jamsim run test.yaml --steps 8");
  EXPECT_EQ(h["steps"], 8);
  EXPECT_EQ(h["agents"], 3);
  EXPECT_EQ(h["edges"], Json::parse("[[0, 1], [1, 2]]"));
  EXPECT_EQ(h["dim"], 1);
  EXPECT_EQ(h["x0"], Json::parse("[1.0, 2.0, 4.0]"));
  EXPECT_EQ(h["mode"], "edge");
  EXPECT_EQ(h["link"], "binary");
  EXPECT_EQ(h["attacker"]["strategy"], "scripted");
  EXPECT_DOUBLE_EQ(h["attacker"]["kappa"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(h["defender"]["rho"].get<double>(), 1.0);
  EXPECT_EQ(h["defender"]["schedule"]["period"], 1);
  // One header, and only at the start.
  EXPECT_EQ(run.of("header").size(), 1u);
}

TEST(Recorder, HeaderHashChangesWithTheText) {
  const std::string other = std::string(kHeaderScenario) + "# a comment\n";
  const TraceRun run = run_text(other);
  EXPECT_EQ(run.events.front()["scenario_sha1"].get<std::string>(), sha1_hex(other));
  EXPECT_NE(sha1_hex(other), sha1_hex(kHeaderScenario));
}

std::string summary_scenario(const std::string& extra) {
  std::string script;
  for (int k = 2; k < 12; ++k) script += "    - {k: " + std::to_string(k) + ", strong: [1]}\n";
  return R"(name: summary-test
steps: 12
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: [0.5, 0.25]
  x0: [1, 2, 4]
attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 2}
  cost: {normal: 1, strong: 2}
  script:
)" + script +
         R"(defender:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {recover: 1.5}
  script:
    - {k: 3, recover: [1]}
    - {k: 5, recover: [0]}
)" + extra;
}

TEST(Recorder, SummaryEvent) {
  // Edge 1 is strongly jammed at steps 2..11: the last 10 steps (the default window) never see it,
  // and with weight 0.5 on edge 0 agents 0 and 1 meet exactly at step 2.
  const TraceRun run = run_text(summary_scenario(""));
  const Json s = run.summary_event();
  EXPECT_EQ(run.events.back()["type"], "summary");
  EXPECT_EQ(s["k"], 12);
  EXPECT_EQ(s["steps"], 12);
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["window"], 10);
  EXPECT_EQ(s["clusters"], 2);
  EXPECT_EQ(s["cluster_members"], Json::parse("[[0, 1], [2]]"));
  EXPECT_EQ(s["state_groups"], 2);
  EXPECT_EQ(s["state_group_members"], Json::parse("[[0, 1], [2]]"));
  EXPECT_DOUBLE_EQ(s["cluster_tol"].get<double>(), 4e-6);
  // x after k 0 (both edges): [1.5, 2, 3.5]; k 1: [1.75, 2.125, 3.125]; then 0 and 1 average.
  const std::vector<double> x = s["x_final"].get<std::vector<double>>();
  ASSERT_EQ(x.size(), 3u);
  EXPECT_NEAR(x[0], 1.9375, 1e-12);
  EXPECT_NEAR(x[1], 1.9375, 1e-12);
  EXPECT_DOUBLE_EQ(x[2], 3.125);
  EXPECT_EQ(s["x_final"], run.step(11)["x"]);
  EXPECT_DOUBLE_EQ(s["spent_A"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(s["spent_D"].get<double>(), 3.0);
  // Step 3: recovering a strongly jammed edge; step 5: an unjammed one. 1.5 each.
  EXPECT_DOUBLE_EQ(s["wasted_D"].get<double>(), 3.0);
  EXPECT_EQ(s["decisions"]["attacker"], 12);
  EXPECT_EQ(s["decisions"]["defender"], 12);

  // The returned RunSummary says the same.
  EXPECT_EQ(run.summary.steps, 12);
  EXPECT_TRUE(run.summary.error.empty());
  EXPECT_THAT(run.summary.clusters, ElementsAre(ElementsAre(0, 1), ElementsAre(2)));
  EXPECT_THAT(run.summary.state_groups, ElementsAre(ElementsAre(0, 1), ElementsAre(2)));
  EXPECT_DOUBLE_EQ(run.summary.x_final(2, 0), 3.125);
  EXPECT_DOUBLE_EQ(run.summary.wasted_defender, 3.0);
  EXPECT_DOUBLE_EQ(run.summary.spent[0], 20.0);
}

TEST(Recorder, SummaryWindowFromTheScenario) {
  // A window of all 12 steps includes steps 0 and 1, where edge 1 was up: one cluster, although
  // the final states still form two groups.
  const TraceRun run = run_text(summary_scenario("summary: {window: 12, cluster_tol: 2}\n"));
  const Json s = run.summary_event();
  EXPECT_EQ(s["window"], 12);
  EXPECT_EQ(s["clusters"], 1);
  EXPECT_EQ(s["cluster_members"], Json::parse("[[0, 1, 2]]"));
  // With tolerance 2, 3.125 - 1.9375 = 1.1875 joins them.
  EXPECT_DOUBLE_EQ(s["cluster_tol"].get<double>(), 2.0);
  EXPECT_EQ(s["state_groups"], 1);
}

}  // namespace
}  // namespace jamsim
