// `jamsim analyze` (app/analyze/analyze.hpp): the graph facts, ratios, conditions (a)/(b) and the
// implications of the paper's results for the shipped paper cases; the verdicts on real runs and
// on hand-made traces that are consistent, not settled, inconsistent or corrupt; bad input.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/analyze/analyze.hpp"
#include "app/cli/commands.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/recorder.hpp"
#include "support/run.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;

const fs::path kRoot = JAMSIM_SOURCE_DIR;

std::string shipped(const std::string& name) {
  return (kRoot / "scenarios" / (name + ".yaml")).string();
}

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
  Json json() const { return Json::parse(out); }
};

Outcome analyze(const std::string& scenario, const std::string& trace = "", bool json = true) {
  AnalyzeCommand cmd;
  cmd.scenario = scenario;
  cmd.trace = trace;
  cmd.json = json;
  std::ostringstream out;
  std::ostringstream err;
  Outcome o;
  o.status = analyze_command(cmd, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

const Json& implication(const Json& doc, const std::string& id) {
  for (const Json& im : doc.at("implications"))
    if (im.at("id") == id) return im;
  throw std::runtime_error("no implication " + id);
}

class TempDir {
 public:
  TempDir() {
    path_ =
        fs::temp_directory_path() /
        ("jamsim-analysis-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path path() const { return path_; }

 private:
  fs::path path_;
};

std::string write_run(const TempDir& dir, const std::string& scenario, const std::string& name) {
  const Scenario s = load_scenario(scenario);
  const auto run = test::run_in_memory(s);
  std::string text;
  for (const std::string& line : run.lines) text += line + "\n";
  return dir.file(name, text);
}

// A hand-made trace of a scenario's graph: one (normal, strong, recover) triple per step, with
// every derived field computed as the recorder would, so that only what a test breaks on purpose
// is wrong.
struct StepPlan {
  Mask normal = 0;
  Mask strong = 0;
  Mask recover = 0;
};

std::string fake_trace(const Scenario& s, const std::vector<StepPlan>& plan, double overspend = 0) {
  const GameSpec& g = *s.game;
  std::string text;
  Json header = {{"type", "header"},          {"k", 0},
                 {"jamsim", "test"},          {"scenario", s.name},
                 {"scenario_path", s.path},   {"scenario_sha1", sha1_hex(s.text)},
                 {"command", "test"},         {"steps", plan.size()},
                 {"agents", g.graph.agents()}};
  header["edges"] = Json::array();
  for (const Edge& e : g.graph.edges()) header["edges"].push_back({e.u, e.v});
  header["mode"] = "edge";
  text += header.dump() + "\n";
  double spent_a = 0.0;
  double spent_d = 0.0;
  double wasted = 0.0;
  std::vector<Mask> actives;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const StepPlan& p = plan[k];
    Action a;
    a.normal = EdgeSet::from_mask(p.normal, g.graph.edge_count());
    a.strong = EdgeSet::from_mask(p.strong, g.graph.edge_count());
    Action d;
    d.recover = EdgeSet::from_mask(p.recover, g.graph.edge_count());
    spent_a += g.attacker_cost(a);
    spent_d += g.defender_cost(d);
    wasted += g.cost_recover * popcount(p.recover & ~p.normal);
    const Mask active =
        (g.graph.all_edges_mask() & ~(p.normal | p.strong)) | (p.recover & p.normal);
    actives.push_back(active);
    const auto step = static_cast<Step>(k);
    Json j = {{"type", "step"},
              {"k", k},
              {"normal", mask_to_list(p.normal)},
              {"strong", mask_to_list(p.strong)},
              {"recover", mask_to_list(p.recover)},
              {"active", mask_to_list(active)},
              {"x", Json::array()},
              {"z", 0.0},
              {"c", g.graph.group_index(active)},
              {"components", g.graph.component_count(active)},
              {"spent_A", spent_a + (k + 1 == plan.size() ? overspend : 0.0)},
              {"spent_D", spent_d},
              {"supply_A", g.player(Role::attacker).energy.supply(step)},
              {"supply_D", g.player(Role::defender).energy.supply(step)},
              {"wasted_D", wasted}};
    text += j.dump() + "\n";
  }
  const std::size_t window = static_cast<std::size_t>(summary_window(s));
  Mask recent = 0;
  for (std::size_t i = actives.size() > window ? actives.size() - window : 0; i < actives.size();
       ++i)
    recent |= actives[i];
  Json summary = {{"type", "summary"},
                  {"k", plan.size()},
                  {"steps", plan.size()},
                  {"complete", true},
                  {"window", window},
                  {"clusters", g.graph.component_count(recent)},
                  {"cluster_members", g.graph.components(recent)}};
  text += summary.dump() + "\n";
  return text;
}

TEST(Analysis, PaperCase1Facts) {
  const Outcome o = analyze(shipped("paper-case-1"));
  ASSERT_EQ(o.status, kExitOk) << o.err;
  EXPECT_THAT(o.err, IsEmpty());
  const Json doc = o.json();
  EXPECT_EQ(doc["scenario"], "paper-case-1");
  EXPECT_EQ(doc["agents"], 3);
  EXPECT_EQ(doc["edges"], 2);
  EXPECT_EQ(doc["edge_connectivity"], 1);
  EXPECT_EQ(doc["node_connectivity"], 1);
  EXPECT_EQ(doc["theta"], Json::parse("[2, 3]"));
  EXPECT_EQ(doc["theta_nodes"], Json::parse("[2, 1, 0]"));
  EXPECT_DOUBLE_EQ(doc["ratios"]["rho_over_beta"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(doc["ratios"]["rho_over_beta_strong"].get<double>(), 0.75);
  EXPECT_EQ(doc["ratios"]["floor_rho_over_beta"], 1);
  EXPECT_EQ(doc["ratios"]["floor_rho_over_beta_strong"], 0);
  // h^A = 3 > h^D = 2 and lcm(1, 2) = 2 != T^A = 1; T^D = 2.
  EXPECT_EQ(doc["conditions"]["a"]["horizon_ok"], false);
  EXPECT_EQ(doc["conditions"]["a"]["lcm"], 2);
  EXPECT_EQ(doc["conditions"]["a"]["lcm_is_attacker_period"], false);
  EXPECT_EQ(doc["conditions"]["a"]["holds"], false);
  EXPECT_EQ(doc["conditions"]["b"]["holds"], false);
  EXPECT_EQ(doc["conditions"]["a_or_b"], false);
  EXPECT_TRUE(doc["run"].is_null());

  std::vector<std::string> ids;
  for (const Json& im : doc["implications"]) ids.push_back(im["id"]);
  EXPECT_THAT(ids, ElementsAre("lem3.4", "lem3", "lem3.5", "lem6", "rem2.necessary",
                               "rem2.sufficient", "node.lem3.4", "node.lem3", "node.lem6"));

  const Json& l34 = implication(doc, "lem3.4");
  EXPECT_EQ(l34["label"], "lem3.4");
  EXPECT_EQ(l34["applies"], true);
  EXPECT_EQ(l34["condition_holds"], true);  // 1.5 >= 1
  EXPECT_EQ(l34["prediction"]["kind"], "none");
  const Json& l3 = implication(doc, "lem3");
  EXPECT_EQ(l3["applies"], false);
  EXPECT_THAT(l3["why_not"].get<std::string>(), HasSubstr("neither condition (a) nor (b)"));
  EXPECT_EQ(l3["condition_holds"], false);  // 0.75 < 1
  const Json& l35 = implication(doc, "lem3.5");
  EXPECT_EQ(l35["condition_holds"], false);  // 0.75 < |E| = 2
  EXPECT_EQ(l35["prediction"]["kind"], "none");
  // Neither (a) nor (b): Theta_min(|E|, floor(1.5)) = Theta_1 = 2.
  const Json& l6 = implication(doc, "lem6");
  EXPECT_EQ(l6["applies"], true);
  EXPECT_EQ(l6["prediction"]["kind"], "clusters_at_most");
  EXPECT_EQ(l6["prediction"]["clusters_at_most"], 2);
  EXPECT_EQ(implication(doc, "rem2.necessary")["applies"], false);
  EXPECT_EQ(implication(doc, "rem2.necessary")["label"], "rem2");
  EXPECT_EQ(implication(doc, "node.lem6")["applies"], false);
  EXPECT_TRUE(implication(doc, "node.lem6")["label"].is_null());
  EXPECT_THAT(doc["inconsistent"], IsEmpty());
}

TEST(Analysis, JsonIsStable) {
  const Outcome a = analyze(shipped("paper-case-1"));
  const Outcome b = analyze(shipped("paper-case-1"));
  EXPECT_EQ(a.out, b.out);
  // Keys keep the documented order (a parsed nlohmann::json would sort them: read the text).
  EXPECT_LT(a.out.find("\"scenario\""), a.out.find("\"edge_connectivity\""));
  EXPECT_LT(a.out.find("\"edge_connectivity\""), a.out.find("\"theta\""));
  EXPECT_LT(a.out.find("\"theta\""), a.out.find("\"implications\""));
  EXPECT_LT(a.out.find("\"implications\""), a.out.find("\"inconsistent\""));
}

TEST(Analysis, PaperCase2SatisfiesConditionA) {
  const Json doc = analyze(shipped("paper-case-2")).json();
  EXPECT_EQ(doc["conditions"]["a"]["holds"], true);  // b = 0, h^D = h^A = 2, lcm(2, 2) = 2
  EXPECT_EQ(doc["conditions"]["b"]["holds"], false);
  const Json& l3 = implication(doc, "lem3");
  EXPECT_EQ(l3["applies"], true);
  EXPECT_EQ(l3["condition_holds"], false);
  EXPECT_EQ(l3["prediction"]["kind"], "consensus");
  // Under (a): Theta_floor(0.75) = Theta_0 = 1.
  EXPECT_EQ(implication(doc, "lem6")["prediction"]["clusters_at_most"], 1);
}

TEST(Analysis, PaperCase1Run) {
  TempDir dir;
  const std::string trace = write_run(dir, shipped("paper-case-1"), "case1.jsonl");
  const Outcome o = analyze(shipped("paper-case-1"), trace);
  ASSERT_EQ(o.status, kExitOk) << o.err;
  EXPECT_THAT(o.err, IsEmpty());
  const Json doc = o.json();
  const Json& run = doc["run"];
  EXPECT_EQ(run["steps"], 150);
  EXPECT_EQ(run["complete"], true);
  EXPECT_EQ(run["scenario_matches"], true);
  EXPECT_EQ(run["clusters"], 2);
  EXPECT_EQ(run["cluster_members"], Json::parse("[[0, 1], [2]]"));
  EXPECT_EQ(run["consensus"], false);
  EXPECT_DOUBLE_EQ(run["wasted_D"].get<double>(), 0.0);
  for (const Json& c : run["checks"]) EXPECT_EQ(c["passed"], true) << c.dump();
  EXPECT_EQ(implication(doc, "lem6")["verdict"], "consistent");
  EXPECT_EQ(implication(doc, "lem3.4")["verdict"], "no prediction");
  EXPECT_EQ(implication(doc, "lem3")["verdict"], "not applicable");
  EXPECT_THAT(doc["inconsistent"], IsEmpty());
}

TEST(Analysis, PaperCase2Run) {
  TempDir dir;
  const std::string trace = write_run(dir, shipped("paper-case-2"), "case2.jsonl");
  const Json doc = analyze(shipped("paper-case-2"), trace).json();
  EXPECT_EQ(doc["run"]["clusters"], 1);
  EXPECT_EQ(doc["run"]["consensus"], true);
  EXPECT_EQ(implication(doc, "lem3")["verdict"], "consistent");
  EXPECT_EQ(implication(doc, "lem6")["verdict"], "consistent");
  EXPECT_THAT(doc["inconsistent"], IsEmpty());
}

TEST(Analysis, HumanReport) {
  TempDir dir;
  const std::string trace = write_run(dir, shipped("paper-case-1"), "case1.jsonl");
  const Outcome o = analyze(shipped("paper-case-1"), trace, false);
  ASSERT_EQ(o.status, kExitOk) << o.err;
  EXPECT_THAT(o.out, HasSubstr("edge connectivity lambda = 1, node connectivity = 1"));
  EXPECT_THAT(o.out, HasSubstr("Theta   (i = 1..m) = [2, 3]"));
  EXPECT_THAT(o.out, HasSubstr("Theta_V (i = 1..n) = [2, 1, 0]"));
  EXPECT_THAT(o.out, HasSubstr("rho^A/betabar^A = 1.5/2 = 0.75"));
  EXPECT_THAT(o.out, HasSubstr("lcm(1, 2) = 2"));
  EXPECT_THAT(o.out, HasSubstr("[lem6] Proposition lem6"));
  EXPECT_THAT(o.out, HasSubstr("clusters (union of the active graphs over the last 10 steps): 2"));
  EXPECT_THAT(o.out, HasSubstr("Summary"));
  EXPECT_THAT(o.out, Not(HasSubstr("INCONSISTENT")));
}

TEST(Analysis, NodeMode) {
  TempDir dir;
  const std::string trace = write_run(dir, shipped("node-attack-fig2"), "node.jsonl");
  const Outcome o = analyze(shipped("node-attack-fig2"), trace);
  ASSERT_EQ(o.status, kExitOk) << o.err;
  const Json doc = o.json();
  EXPECT_EQ(doc["mode"], "node");
  EXPECT_EQ(doc["theta"], Json::parse("[2, 2, 3, 4]"));  // the paper's Fig. 2 example
  EXPECT_EQ(doc["theta_nodes"], Json::parse("[2, 2, 1, 0]"));
  EXPECT_EQ(doc["ratios"]["per"], "node");
  EXPECT_EQ(implication(doc, "lem3.4")["applies"], false);
  EXPECT_EQ(implication(doc, "lem6")["applies"], false);
  const Json& n34 = implication(doc, "node.lem3.4");
  EXPECT_EQ(n34["applies"], true);
  EXPECT_EQ(n34["condition_holds"], true);  // rho / beta_V = 2 >= 1
  // (a): T^D = 2 does not divide... lcm(1, 2) = 2 != T^A = 1; (b): T^D = 2. Otherwise branch:
  // Theta_V,min(n, floor(2 / 1)) = Theta_V,2 = 2.
  const Json& n6 = implication(doc, "node.lem6");
  EXPECT_EQ(n6["applies"], true);
  EXPECT_EQ(n6["prediction"]["clusters_at_most"], 2);
  for (const Json& c : doc["run"]["checks"]) EXPECT_EQ(c["passed"], true) << c.dump();
  // Remarks are not proven: whatever their verdicts, they are never reported as contradictions.
  for (const Json& id : doc["inconsistent"])
    EXPECT_EQ(id.get<std::string>().rfind("node.", 0), std::string::npos);
}

// Case 2's timing satisfies (a), so Propositions lem3 and lem6 say the agents reach consensus.
// A made-up run in which the attacker keeps edge 1 normally jammed at every step for 1 per step
// (within rho^A = 1.5) and the defender never recovers is a steady state they rule out.
TEST(Analysis, SustainedClustersContradictProvenResults) {
  const Scenario s = load_scenario(shipped("paper-case-2"));
  TempDir dir;
  const std::string trace =
      dir.file("steady.jsonl", fake_trace(s, std::vector<StepPlan>(40, StepPlan{bit(1), 0, 0})));
  const Outcome o = analyze(shipped("paper-case-2"), trace);
  ASSERT_EQ(o.status, kExitOk) << o.err;
  const Json doc = o.json();
  EXPECT_EQ(doc["run"]["clusters"], 2);
  for (const Json& c : doc["run"]["checks"]) EXPECT_EQ(c["passed"], true) << c.dump();
  EXPECT_EQ(implication(doc, "lem3")["verdict"], "inconsistent");
  EXPECT_EQ(implication(doc, "lem6")["verdict"], "inconsistent");
  EXPECT_THAT(implication(doc, "lem6")["detail"].get<std::string>(), HasSubstr("keep up forever"));
  // lem3.4 says nothing here (1.5 >= lambda = 1).
  EXPECT_EQ(implication(doc, "lem3.4")["verdict"], "no prediction");
  EXPECT_THAT(doc["inconsistent"], ElementsAre("lem3", "lem6"));
  EXPECT_THAT(o.err, HasSubstr("INCONSISTENT: lem3"));
  const Outcome human = analyze(shipped("paper-case-2"), trace, false);
  EXPECT_THAT(human.out, HasSubstr("INCONSISTENT (proven result)"));
}

// Case 1 allows at most Theta_1 = 2 clusters. An attacker that saves for 20 steps and then jams
// both edges for 10 makes 3, but at 2 per step, above rho^A = 1.5: the run is too short to tell.
TEST(Analysis, ClustersOnTheReserveAreNotSettled) {
  const Scenario s = load_scenario(shipped("paper-case-1"));
  std::vector<StepPlan> plan(20);
  plan.resize(30, StepPlan{bit(0) | bit(1), 0, 0});
  TempDir dir;
  const std::string trace = dir.file("burst.jsonl", fake_trace(s, plan));
  const Json doc = analyze(shipped("paper-case-1"), trace).json();
  EXPECT_EQ(doc["run"]["clusters"], 3);
  const Json& l6 = implication(doc, "lem6");
  EXPECT_EQ(l6["verdict"], "not settled");
  // Keeping 3 clusters apart takes both edges down: at least 2 per step; the reserve after 30
  // steps is 1.5 + 1.5 * 30 - 20 = 26.5, which lasts at most floor(26.5 / 0.5) = 53 more steps.
  EXPECT_THAT(l6["detail"].get<std::string>(), HasSubstr("at most 53 more steps"));
  EXPECT_THAT(doc["inconsistent"], IsEmpty());
}

TEST(Analysis, CorruptTracesAreLoud) {
  const Scenario s = load_scenario(shipped("paper-case-1"));
  TempDir dir;
  // The last step claims more spending than the attacker's supply allows.
  const std::string trace = dir.file(
      "over.jsonl", fake_trace(s, std::vector<StepPlan>(5, StepPlan{bit(1), 0, 0}), 100.0));
  const Outcome o = analyze(shipped("paper-case-1"), trace);
  ASSERT_EQ(o.status, kExitOk);
  const Json doc = o.json();
  EXPECT_THAT(doc["inconsistent"], ElementsAre("trace.energy.attacker", "trace.costs"));
  EXPECT_THAT(o.err, HasSubstr("INCONSISTENT: trace.energy.attacker"));
}

TEST(Analysis, BadInput) {
  TempDir dir;
  Outcome o = analyze((dir.path() / "missing.yaml").string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.err, HasSubstr("missing.yaml"));

  o = analyze(shipped("paper-case-1"), (dir.path() / "missing.jsonl").string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.err, HasSubstr("cannot read file"));

  o = analyze(shipped("paper-case-1"), dir.file("junk.jsonl", "{\"type\": \"header\"\n"));
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.err, HasSubstr("junk.jsonl:1"));

  o = analyze(shipped("paper-case-1"), dir.file("none.jsonl", "{\"type\": \"step\", \"k\": 0}\n"));
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.err, HasSubstr("before the header"));

  // A trace of the Fig. 2 graph analysed against the three-agent path.
  const std::string other = write_run(dir, shipped("scripted-node-mode"), "other.jsonl");
  o = analyze(shipped("paper-case-1"), other);
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.err, HasSubstr("another graph"));
}

TEST(Analysis, ChangedScenarioIsAWarningNotAnError) {
  TempDir dir;
  const std::string trace = write_run(dir, shipped("paper-case-1"), "case1.jsonl");
  std::ifstream in(shipped("paper-case-1"));
  std::stringstream text;
  text << in.rdbuf() << "# an edit after the run\n";
  const std::string edited = dir.file("edited.yaml", text.str());
  const Outcome o = analyze(edited, trace);
  ASSERT_EQ(o.status, kExitOk) << o.err;
  EXPECT_EQ(o.json()["run"]["scenario_matches"], false);
  EXPECT_THAT(analyze(edited, trace, false).out, HasSubstr("has changed since this trace"));
}

TEST(Analysis, ThetaBeyondTheLimitIsNotComputed) {
  std::string edges;
  for (int i = 0; i + 1 < 21; ++i) edges += (i ? ", " : "") + fmt::format("[{}, {}]", i, i + 1);
  std::string x0;
  for (int i = 0; i < 21; ++i) x0 += (i ? ", " : "") + std::to_string(i);
  TempDir dir;
  const std::string path = dir.file("long.yaml",
                                    "name: long-path\nsteps: 5\nnetwork:\n  agents: 21\n"
                                    "  edges: [" +
                                        edges + "]\n  weights: 0.25\n  x0: [" + x0 +
                                        "]\nattacker: {strategy: none}\n"
                                        "defender: {strategy: none}\n");
  const Outcome o = analyze(path);
  ASSERT_EQ(o.status, kExitOk) << o.err;
  const Json doc = o.json();
  EXPECT_TRUE(doc["theta"].is_null());
  EXPECT_TRUE(doc["theta_nodes"].is_null());
  EXPECT_EQ(doc["edge_connectivity"], 1);
  EXPECT_EQ(implication(doc, "lem6")["applies"], false);
  EXPECT_THAT(implication(doc, "lem6")["why_not"].get<std::string>(), HasSubstr("not computed"));
  const Outcome human = analyze(path, "", false);
  EXPECT_THAT(human.out, HasSubstr("Theta   (i = 1..m) = not computed"));
  EXPECT_THAT(human.out, HasSubstr("computed for n <= 16 only"));
}

}  // namespace
}  // namespace jamsim
