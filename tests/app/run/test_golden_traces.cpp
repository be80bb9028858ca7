// Golden traces: every shipped scenario's trace, byte for byte, against tests/golden/traces/;
// and the paper's two cases step by step against MODEL.md's own sequences (tests/golden/model/).
// To regenerate the traces on purpose after a deliberate change of behaviour or format:
//   JAMSIM_REGENERATE_GOLDEN=1 build/tests/test_golden_traces   (then review the git diff)
// A trace of more than kMaxGoldenBytes (the kernel-scale scenario's is some 20 MB) is kept as its
// digest, NAME.trace.sha1 ("SHA1 BYTES LINES"): still byte for byte, but a change shows only as a
// new digest, so compare the traces themselves with `jamsim trace diff` before committing one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/trace/recorder.hpp"
#include "support/param_names.hpp"
#include "support/run.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRoot = JAMSIM_SOURCE_DIR;
const fs::path kGoldenTraces = kRoot / "tests" / "golden" / "traces";
constexpr std::size_t kMaxGoldenBytes = std::size_t{1} << 20;  // no committed file is larger

// The stems of the files in `dir` whose names end in `suffix`, sorted: the golden list is what
// is on disk, so a scenario added or a golden file left behind cannot go unnoticed.
std::vector<std::string> stems(const fs::path& dir, const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (file.size() > suffix.size() && file.ends_with(suffix))
      out.push_back(file.substr(0, file.size() - suffix.size()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> shipped_scenarios() {
  return stems(kRoot / "scenarios", ".yaml");
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A shipped scenario run as `jamsim run scenarios/NAME.yaml` from the repository root would be.
test::TraceRun run_shipped(const std::string& name) {
  Scenario s = load_scenario((kRoot / "scenarios" / (name + ".yaml")).string());
  s.path = "scenarios/" + name + ".yaml";
  RunOptions options;
  options.command = "jamsim run " + s.path;
  return test::run_in_memory(s, options);
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

// "SHA1 BYTES LINES" of a trace's bytes, as written to a file.
std::string digest_line(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return sha1_hex(text) + " " + std::to_string(text.size()) + " " + std::to_string(lines.size());
}

bool has_golden(const std::string& name) {
  return fs::exists(kGoldenTraces / (name + ".trace.jsonl")) ||
         fs::exists(kGoldenTraces / (name + ".trace.sha1"));
}

TEST_P(ShippedScenario, TraceMatchesGolden) {
  const std::string name = GetParam();
  const auto run = run_shipped(name);
  const fs::path golden = kGoldenTraces / (name + ".trace.jsonl");
  const fs::path digest = kGoldenTraces / (name + ".trace.sha1");
  if (std::getenv("JAMSIM_REGENERATE_GOLDEN") != nullptr) {
    std::size_t bytes = 0;
    for (const std::string& line : run.lines) bytes += line.size() + 1;
    fs::remove(bytes > kMaxGoldenBytes ? golden : digest);
    if (bytes > kMaxGoldenBytes) {
      std::ofstream(digest) << digest_line(run.lines) << "\n";
    } else {
      std::ofstream out(golden);
      for (const std::string& line : run.lines) out << line << "\n";
    }
    GTEST_SKIP() << "regenerated " << name;
  }
  if (fs::exists(digest)) {
    const auto expected = read_lines(digest);
    ASSERT_EQ(expected.size(), 1u) << digest;
    ASSERT_EQ(digest_line(run.lines), expected[0])
        << name << ": the trace is no longer the one " << digest << " names";
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; regenerate on purpose";
  const auto expected = read_lines(golden);
  ASSERT_EQ(run.lines.size(), expected.size()) << name;
  for (std::size_t i = 0; i < expected.size(); ++i)
    ASSERT_EQ(run.lines[i], expected[i]) << name << " line " << i + 1;
}

// Every scenarios/*.yaml, read when the test binary starts.
INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedScenario, ::testing::ValuesIn(shipped_scenarios()),
                         test::ParamName());

TEST(ShippedScenarios, EveryScenarioFileHasAGoldenTrace) {
  const auto scenarios = shipped_scenarios();
  ASSERT_FALSE(scenarios.empty()) << "no scenarios/*.yaml under " << kRoot;
  for (const std::string& name : scenarios)
    EXPECT_TRUE(has_golden(name)) << "scenarios/" << name << ".yaml has no golden trace";
}

TEST(ShippedScenarios, EveryGoldenTraceHasItsScenario) {
  // A golden file whose scenario was renamed or removed would otherwise never be compared.
  for (const std::string suffix : {".trace.jsonl", ".trace.sha1"})
    for (const std::string& name : stems(kGoldenTraces, suffix))
      EXPECT_TRUE(fs::exists(kRoot / "scenarios" / (name + ".yaml")))
          << "tests/golden/traces/" << name << suffix << " has no scenarios/" << name << ".yaml";
}

TEST(ShippedScenarios, NoScenarioHasBothAGoldenTraceAndADigest) {
  // Which one the comparison reads would otherwise depend on the order of the checks.
  for (const std::string& name : shipped_scenarios())
    EXPECT_FALSE(fs::exists(kGoldenTraces / (name + ".trace.jsonl")) &&
                 fs::exists(kGoldenTraces / (name + ".trace.sha1")))
        << name;
}

class ModelSequence : public ::testing::TestWithParam<std::string> {};

TEST_P(ModelSequence, PaperCaseFollowsModelStepByStep) {
  const std::string name = GetParam();
  const auto run = run_shipped(name);
  const auto steps = run.of("step");
  const auto expected = read_lines(kRoot / "tests" / "golden" / "model" / (name + ".steps.jsonl"));
  ASSERT_EQ(expected.size(), steps.size() + 1) << "one line per step and a summary";
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const json e = json::parse(expected[k]);
    const json& s = steps[k];
    for (const char* key : {"normal", "strong", "recover", "active"})
      ASSERT_EQ(s[key], e[key]) << key << " at k=" << k;
    for (std::size_t i = 0; i < e["x"].size(); ++i)
      ASSERT_NEAR(s["x"][i].get<double>(), e["x"][i].get<double>(), 1e-12) << "x at k=" << k;
    for (const char* key : {"spent_A", "spent_D", "wasted_D"})
      ASSERT_NEAR(s[key].get<double>(), e[key].get<double>(), 1e-12) << key << " at k=" << k;
  }
  const json summary = json::parse(expected.back());
  EXPECT_EQ(run.summary.clusters.size(), summary["clusters"].get<std::size_t>());
  EXPECT_EQ(run.summary.state_groups.size(), summary["state_groups"].get<std::size_t>());
  EXPECT_NEAR(run.summary.wasted_defender, summary["wasted_D"].get<double>(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(PaperCases, ModelSequence,
                         ::testing::Values("paper-case-1", "paper-case-2"), test::ParamName());

TEST(Determinism, SameScenarioSameBinarySameBytes) {
  for (const std::string name : {"paper-case-1", "node-attack-fig2", "scripted-waste"}) {
    const auto first = run_shipped(name);
    const auto second = run_shipped(name);
    EXPECT_EQ(first.lines, second.lines) << name;
  }
}

TEST(Determinism, SimulationsSideBySideDoNotInterfere) {
  // Two runs interleaved in one process: the kernel is an object, not a global.
  Scenario a = load_scenario((kRoot / "scenarios" / "paper-case-1.yaml").string());
  Scenario b = load_scenario((kRoot / "scenarios" / "paper-case-2.yaml").string());
  const auto a1 = test::run_in_memory(a);
  const auto b1 = test::run_in_memory(b);
  const auto a2 = test::run_in_memory(a);
  EXPECT_EQ(a1.lines, a2.lines);
  EXPECT_NE(a1.lines, b1.lines);
}

}  // namespace
}  // namespace jamsim
