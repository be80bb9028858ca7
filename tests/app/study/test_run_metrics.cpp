// A study row's metrics of one run (app/study/run_metrics.hpp), computed in memory from the run's
// summary, against what its trace says: `jamsim analyze --trace --json`, `jamsim trace --summary`
// and the step records themselves, for every shipped scenario and a few variants; the consensus
// step's edge cases; the text of each metric in the results file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "agents/clustering.hpp"
#include "app/analyze/analyze.hpp"
#include "app/analyze/read_trace.hpp"
#include "app/analyze/run_theory.hpp"
#include "app/analyze/trace_checks.hpp"
#include "app/cli/commands.hpp"
#include "app/study/run_metrics.hpp"
#include "support/run.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::json;
using study::metric_names;
using study::metric_text;
using study::metrics_of;
using study::RunMetrics;
using ::testing::ElementsAre;

const std::string kRoot = JAMSIM_SOURCE_DIR;

std::string shipped_path(const std::string& name) {
  return kRoot + "/scenarios/" + name + ".yaml";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

State state_of(const Json& x) {
  const auto n = static_cast<Eigen::Index>(x.size());
  const Eigen::Index d = n > 0 && x[0].is_array() ? static_cast<Eigen::Index>(x[0].size()) : 1;
  State s(n, d);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index c = 0; c < d; ++c)
      s(i, c) = x[static_cast<std::size_t>(i)].is_array()
                    ? x[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)].get<double>()
                    : x[static_cast<std::size_t>(i)].get<double>();
  return s;
}

// What the trace says of a run, through the commands a user would run on it.
struct TraceView {
  Json analysis;             // analyze --trace --json
  std::string summary_text;  // trace --summary
  std::vector<Json> steps;   // the step records
  Json summary;              // the summary record
};

TraceView view_of(const Scenario& s, const std::string& trace) {
  TraceView v;
  std::ostringstream out;
  std::ostringstream err;
  AnalyzeCommand analyze;
  analyze.scenario = s.path;
  analyze.trace = trace;
  analyze.json = true;
  EXPECT_EQ(analyze_command(analyze, out, err), kExitOk) << err.str();
  v.analysis = Json::parse(out.str());
  std::ostringstream text;
  TraceCommand summary;
  summary.file = trace;
  summary.summary = true;
  EXPECT_EQ(trace_command(summary, text, err), kExitOk) << err.str();
  v.summary_text = text.str();
  std::ifstream in(trace);
  for (std::string line; std::getline(in, line);) {
    Json j = Json::parse(line);
    if (j["type"] == "step") v.steps.push_back(j);
    if (j["type"] == "summary") v.summary = j;
  }
  return v;
}

// "attacker: 150 decisions, 1234 tree nodes, ..." of trace --summary.
std::pair<std::string, std::string> decisions_and_nodes(const std::string& text,
                                                        const std::string& who) {
  // Read with a stream, not <regex>: GCC 12's <regex> trips -Wmaybe-uninitialized under ASan.
  const std::size_t at = text.find(who + ": ");
  EXPECT_NE(at, std::string::npos) << text;
  if (at == std::string::npos) return {};
  std::istringstream in(text.substr(at + who.size() + 2));
  std::string decisions, word, nodes;
  in >> decisions >> word >> nodes;
  EXPECT_EQ(word, "decisions,") << text;
  return {decisions, nodes};
}

// The first step from which the step records' states are one group to the end.
std::optional<Step> consensus_step_of(const TraceView& v) {
  const double tol = v.summary["cluster_tol"].get<double>();
  std::optional<Step> from;
  for (const Json& step : v.steps) {
    if (state_groups(state_of(step["x"]), tol).size() != 1)
      from.reset();
    else if (!from)
      from = step["k"].get<Step>();
  }
  return from;
}

std::string optional_text(const std::optional<Step>& v) {
  return v ? std::to_string(*v) : "";
}

// The tightest bound of the applicable implications that predict, read off the JSON report.
std::string predicted_max_of(const Json& analysis) {
  std::optional<int> bound;
  for (const Json& im : analysis["implications"]) {
    const Json& p = im["prediction"];
    if (!im["applies"].get<bool>() || p["kind"] == "none") continue;
    const int b =
        p.contains("clusters") ? p["clusters"].get<int>() : p["clusters_at_most"].get<int>();
    bound = std::min(bound.value_or(b), b);
  }
  return bound ? std::to_string(*bound) : "";
}

// docs/analysis.md, "One run's verdict", read off the JSON report.
std::string verdict_of(const Json& analysis) {
  for (const Json& id : analysis["inconsistent"])
    if (id.get<std::string>().rfind("trace.", 0) != 0) return "inconsistent";
  bool any = false;
  bool all = true;
  for (const Json& im : analysis["implications"]) {
    const std::string v = im["verdict"];
    if (v == "not applicable" || v == "no prediction") continue;
    any = true;
    all = all && v == "consistent";
  }
  return any && all ? "consistent" : "not settled";
}

void expect_same_outcome(const analysis::Outcome& memory, const analysis::Outcome& trace) {
  EXPECT_EQ(memory.steps, trace.steps);
  EXPECT_EQ(memory.clusters, trace.clusters);
  EXPECT_EQ(memory.window_length, trace.window_length);
  EXPECT_EQ(memory.window_spend_a, trace.window_spend_a);
  EXPECT_EQ(memory.reserve_a, trace.reserve_a);
  EXPECT_EQ(memory.wasted_d, trace.wasted_d);
  ASSERT_EQ(memory.strong_gap.has_value(), trace.strong_gap.has_value());
  if (memory.strong_gap) {
    EXPECT_EQ(memory.strong_gap->k, trace.strong_gap->k);
    EXPECT_EQ(memory.strong_gap->strong, trace.strong_gap->strong);
  }
}

// The judge's view of the run, from its summary and from its trace read back as analyze reads it.
void expect_outcome_matches_trace(const Scenario& s, const RunSummary& summary,
                                  const std::string& trace) {
  std::ostringstream err;
  std::optional<analysis::Run> read = analysis::load_run(trace, s, err);
  ASSERT_TRUE(read.has_value()) << err.str();
  analysis::derive_outcome(*read, s);
  expect_same_outcome(analysis::outcome_of(s, summary), analysis::outcome_of(*read, *s.game));
}

void expect_metrics_match_trace(const Scenario& s, const std::string& trace_dir_file) {
  SCOPED_TRACE(s.name);
  const test::TraceRun run = test::run_in_memory(s);
  {
    std::ofstream out(trace_dir_file);
    for (const std::string& line : run.lines) out << line << "\n";
  }
  const RunMetrics m = metrics_of(s, s.steps, run.summary);
  expect_outcome_matches_trace(s, run.summary, trace_dir_file);
  const TraceView v = view_of(s, trace_dir_file);
  const Json& r = v.analysis["run"];
  auto text = [&](std::string_view name) { return metric_text(m, name); };
  auto dump = [](const Json& j) { return j.dump(); };

  for (const Json& check : r["checks"]) EXPECT_TRUE(check["passed"].get<bool>()) << check;
  EXPECT_EQ(text("steps"), dump(v.summary["steps"]));
  EXPECT_EQ(text("steps"), std::to_string(v.steps.size()));
  EXPECT_EQ(text("clusters"), dump(r["clusters"]));
  EXPECT_EQ(text("clusters"), dump(v.summary["clusters"]));
  EXPECT_EQ(text("state_groups"), dump(v.summary["state_groups"]));
  EXPECT_EQ(text("consensus_step"), optional_text(consensus_step_of(v)));
  ASSERT_FALSE(v.steps.empty());
  EXPECT_EQ(m.z_final, v.steps.back()["z"].get<double>());
  EXPECT_EQ(m.spent_attacker, r["spent_A"].get<double>());
  EXPECT_EQ(m.spent_defender, r["spent_D"].get<double>());
  EXPECT_EQ(m.wasted_defender, r["wasted_D"].get<double>());
  EXPECT_EQ(m.spent_attacker, v.summary["spent_A"].get<double>());
  EXPECT_EQ(m.wasted_defender, v.summary["wasted_D"].get<double>());
  double utility = 0.0;
  for (const Json& step : v.steps)
    utility += s.game->a * step["z"].get<double>() - s.game->b * step["c"].get<double>();
  EXPECT_EQ(m.utility_attacker, utility);
  const auto [decisions_a, nodes_a] = decisions_and_nodes(v.summary_text, "attacker");
  const auto [decisions_d, nodes_d] = decisions_and_nodes(v.summary_text, "defender");
  EXPECT_EQ(text("decisions_A"), decisions_a);
  EXPECT_EQ(text("decisions_D"), decisions_d);
  EXPECT_EQ(text("nodes_A"), nodes_a);
  EXPECT_EQ(text("nodes_D"), nodes_d);
  EXPECT_EQ(text("decisions_A"), dump(v.summary["decisions"]["attacker"]));
  const Json& conditions = v.analysis["conditions"];
  EXPECT_EQ(text("condition_a"), dump(conditions["a"]["holds"]));
  EXPECT_EQ(text("condition_b"), dump(conditions["b"]["holds"]));
  EXPECT_EQ(text("predicted_clusters_max"), predicted_max_of(v.analysis));
  EXPECT_EQ(text("verdict"), verdict_of(v.analysis));

  // Every implication's verdict, word for word, as analyze gives it from the trace.
  const analysis::RunTheory theory = analysis::run_theory(s, s.steps, run.summary);
  const Json& implications = v.analysis["implications"];
  ASSERT_EQ(theory.verdicts.size(), implications.size());
  for (std::size_t i = 0; i < implications.size(); ++i) {
    EXPECT_EQ(theory.verdicts[i].verdict, implications[i]["verdict"]) << implications[i]["id"];
    EXPECT_EQ(theory.verdicts[i].detail, implications[i]["detail"]) << implications[i]["id"];
  }

  // Without a trace, the same metrics.
  RunOptions quiet;
  quiet.command = "jamsim run " + s.path;
  const RunSummary untraced = run_simulation(s, quiet, nullptr, nullptr);
  const RunMetrics alone = metrics_of(s, s.steps, untraced);
  for (const std::string_view name : metric_names())
    EXPECT_EQ(metric_text(alone, name), text(name)) << name;
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, EveryMetricEqualsWhatItsTraceSays) {
  const test::TempDir dir;
  expect_metrics_match_trace(load_scenario(shipped_path(GetParam())), dir.file("run.trace.jsonl"));
}

INSTANTIATE_TEST_SUITE_P(RunMetrics, ShippedScenario,
                         ::testing::Values("explicit-schedule", "mirror-defender-longer",
                                           "node-attack-fig2", "offsets",
                                           "paper-case-1-costly-strong", "paper-case-1",
                                           "paper-case-2", "scripted-node-mode", "scripted-waste"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// A shipped scenario with some of its text replaced (each replacement must apply), written to
// `dir` so that `analyze` loads the same scenario.
Scenario variant(const test::TempDir& dir, const std::string& name,
                 const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_text(shipped_path(name));
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error(name + ": no '" + from + "'");
    text.replace(at, from.size(), to);
  }
  const std::string path = dir.file(name + ".yaml");
  std::ofstream(path) << text;
  return load_scenario(path);
}

TEST(RunMetricsVariants, EveryMetricEqualsWhatItsTraceSaysWithBAboveZero) {
  const test::TempDir dir;
  expect_metrics_match_trace(
      variant(dir, "paper-case-1",
              {{"steps: 150", "steps: 30"}, {"utility: {a: 1, b: 0}", "utility: {a: 1, b: 0.5}"}}),
      dir.file("b.trace.jsonl"));
}

TEST(RunMetricsVariants, EveryMetricEqualsWhatItsTraceSaysWhenTheAttackerCanAffordEveryEdge) {
  const test::TempDir dir;
  expect_metrics_match_trace(
      variant(dir, "paper-case-1",
              {{"steps: 150", "steps: 20"},
               {"energy: {kappa: 1.5, rho: 1.5}", "energy: {kappa: 30, rho: 5}"}}),
      dir.file("rich.trace.jsonl"));
}

TEST(RunMetricsVariants, EveryMetricEqualsWhatItsTraceSaysOverAShortWindow) {
  const test::TempDir dir;
  expect_metrics_match_trace(
      variant(dir, "scripted-waste", {{"steps: 12", "steps: 12\nsummary: {window: 4}"}}),
      dir.file("window.trace.jsonl"));
}

TEST(RunMetricsVariants, EveryMetricEqualsWhatItsTraceSaysAfterOneStep) {
  const test::TempDir dir;
  expect_metrics_match_trace(variant(dir, "paper-case-2", {{"steps: 150", "steps: 1"}}),
                             dir.file("one.trace.jsonl"));
}

// Three agents on a path 0-1-2 at 0, 1, 2 with cluster_tol 0.8: one step with both edges up
// brings them to 0.25, 1, 1.75 (one group); a step with edge 0 strongly jammed then splits
// agent 0 off (0.25, 1.1875, 1.5625).
std::string path_scenario(Step steps, const std::string& script) {
  const std::string attacker =
      script.empty() ? "{strategy: none}"
                     : "\n  strategy: scripted\n  energy: {kappa: 10, rho: 1}\n  cost: {normal: 1, "
                       "strong: 2}\n  script: " +
                           script;
  return "name: consensus-step\nsteps: " + std::to_string(steps) +
         "\nnetwork:\n  agents: 3\n  edges: [[0, 1], [1, 2]]\n  weights: 0.25\n  x0: [0, 1, 2]"
         "\nsummary: {cluster_tol: 0.8}\nattacker: " +
         attacker + "\ndefender: {strategy: none}\n";
}

TEST(ConsensusStep, IsZeroWhenTheFirstStepsStatesAreOneGroupAndStaySo) {
  const test::TraceRun run = test::run_text(path_scenario(4, ""));
  EXPECT_EQ(run.summary.state_groups.size(), 1u);
  EXPECT_EQ(run.summary.consensus_step, Step{0});
}

TEST(ConsensusStep, IsEmptyWhenTheStatesNeverFormOneGroup) {
  const test::TraceRun run =
      test::run_text(path_scenario(3,
                                   "[{k: 0, strong: [0, 1]}, {k: 1, strong: [0, 1]}, {k: 2, "
                                   "strong: [0, 1]}]"));
  EXPECT_EQ(run.summary.state_groups.size(), 3u);
  EXPECT_EQ(run.summary.consensus_step, std::nullopt);
  EXPECT_EQ(metric_text(metrics_of(run.scenario, 3, run.summary), "consensus_step"), "");
}

TEST(ConsensusStep, IsEmptyWhenOneGroupIsLostAgainAtTheLastStep) {
  const test::TraceRun run = test::run_text(path_scenario(2, "[{k: 1, strong: [0]}]"));
  EXPECT_EQ(state_groups(state_of(run.step(0)["x"]), 0.8).size(), 1u);
  EXPECT_EQ(run.summary.state_groups.size(), 2u);
  EXPECT_EQ(run.summary.consensus_step, std::nullopt);
}

TEST(ConsensusStep, IsTheStepAfterWhichTheGroupHoldsWhenItFormsLate) {
  // Step 0 jams edge 0 (X[1] = 0, 1.25, 1.75: two groups); afterwards both edges are up.
  const test::TraceRun run = test::run_text(path_scenario(6, "[{k: 0, strong: [0]}]"));
  EXPECT_EQ(state_groups(state_of(run.step(0)["x"]), 0.8).size(), 2u);
  EXPECT_EQ(state_groups(state_of(run.step(1)["x"]), 0.8).size(), 1u);
  EXPECT_EQ(run.summary.state_groups.size(), 1u);
  EXPECT_EQ(run.summary.consensus_step, Step{1});
}

// Both edges strongly jammed at steps 0-3, but for step 2 (edge 0 only).
const char* const kStrongGapScenario = R"(name: strong-gap
steps: 4
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [0, 1, 2]
attacker:
  strategy: scripted
  energy: {kappa: 20, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, strong: [0, 1]}
    - {k: 1, strong: [0, 1]}
    - {k: 2, strong: [0]}
    - {k: 3, strong: [0, 1]}
defender: {strategy: none}
)";

TEST(RunSummary, StrongGapIsTheWindowsFirstStepWithoutEveryEdgeStronglyJammed) {
  const test::TempDir dir;
  const std::string path = dir.file("strong-gap.yaml");
  std::ofstream(path) << kStrongGapScenario;
  const Scenario s = load_scenario(path);
  const test::TraceRun run = test::run_in_memory(s);
  ASSERT_TRUE(run.summary.strong_gap.has_value());
  EXPECT_EQ(run.summary.strong_gap->k, 2);
  EXPECT_EQ(run.summary.strong_gap->strong.to_mask(), Mask{1});
  EXPECT_EQ(run.summary.window_length, 4);
  EXPECT_EQ(run.summary.window_spent_attacker, 14.0);
  const std::string trace = dir.file("strong-gap.trace.jsonl");
  std::ofstream(trace) << [&] {
    std::string text;
    for (const std::string& line : run.lines) text += line + "\n";
    return text;
  }();
  expect_outcome_matches_trace(s, run.summary, trace);
}

TEST(RunSummary, HasNoStrongGapWhenEveryStepOfTheWindowJamsEveryEdgeStrongly) {
  std::string text = kStrongGapScenario;
  text.replace(text.find("{k: 2, strong: [0]}"), 19, "{k: 2, strong: [0, 1]}");
  // A window of 2 steps: 2 and 3.
  text.replace(text.find("steps: 4"), 8, "steps: 4\nsummary: {window: 2}");
  const test::TraceRun run = test::run_text(text);
  EXPECT_EQ(run.summary.strong_gap, std::nullopt);
  EXPECT_EQ(run.summary.window_length, 2);
  EXPECT_EQ(run.summary.window_spent_attacker, 8.0);
}

TEST(MetricNames, AreTheResultsColumnsInTheIssuesOrder) {
  EXPECT_THAT(
      metric_names(),
      ElementsAre("steps", "clusters", "state_groups", "consensus_step", "z_final", "spent_A",
                  "spent_D", "wasted_D", "utility_A", "decisions_A", "decisions_D", "nodes_A",
                  "nodes_D", "condition_a", "condition_b", "predicted_clusters_max", "verdict"));
}

TEST(MetricText, WritesIntegersBooleansShortestDoublesAndNothingForNoValue) {
  RunMetrics m;
  m.steps = 150;
  m.nodes_attacker = std::numeric_limits<std::uint64_t>::max();
  m.z_final = 0.1 + 0.2;
  m.spent_attacker = 3.0;
  m.utility_attacker = 1e-20;
  m.condition_a = true;
  m.verdict = "not settled";
  EXPECT_EQ(metric_text(m, "steps"), "150");
  EXPECT_EQ(metric_text(m, "nodes_A"), "18446744073709551615");
  EXPECT_EQ(metric_text(m, "z_final"), "0.30000000000000004");
  EXPECT_EQ(std::stod(metric_text(m, "z_final")), 0.1 + 0.2);
  EXPECT_EQ(metric_text(m, "spent_A"), "3");
  EXPECT_EQ(metric_text(m, "utility_A"), "1e-20");
  EXPECT_EQ(metric_text(m, "condition_a"), "true");
  EXPECT_EQ(metric_text(m, "condition_b"), "false");
  EXPECT_EQ(metric_text(m, "consensus_step"), "");
  EXPECT_EQ(metric_text(m, "predicted_clusters_max"), "");
  EXPECT_EQ(metric_text(m, "verdict"), "not settled");
  m.consensus_step = 0;
  m.predicted_clusters_max = 1;
  EXPECT_EQ(metric_text(m, "consensus_step"), "0");
  EXPECT_EQ(metric_text(m, "predicted_clusters_max"), "1");
}

TEST(MetricText, RefusesAnUnknownName) {
  EXPECT_THROW((void)metric_text(RunMetrics{}, "cluster"), std::invalid_argument);
}

TEST(RunTheory, RefusesASummaryLongerThanTheRun) {
  const test::TraceRun run = test::run_text(path_scenario(4, ""));
  EXPECT_THROW((void)metrics_of(run.scenario, 3, run.summary), std::invalid_argument);
}

}  // namespace
}  // namespace jamsim
