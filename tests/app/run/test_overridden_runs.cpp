// Runs of overridden scenarios: the trace header records the overrides (and only when there are
// some), and the resolved text of a scenario with its overrides runs to the same trace.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario.hpp"
#include "support/run.hpp"

namespace jamsim {
namespace {

using test::run_in_memory;

const std::string kScenarios = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/";

std::vector<Override> sets(const std::vector<std::string>& args) {
  std::vector<Override> out;
  for (const std::string& a : args) out.push_back(parse_set_argument(a));
  return out;
}

TEST(OverriddenRuns, TraceHeaderRecordsTheOverrides) {
  const std::string path = kScenarios + "paper-case-1.yaml";
  const Scenario plain = load_scenario(path);
  const test::TraceRun run =
      run_in_memory(load_scenario(path, sets({"steps=20", "attacker.period=3"})));
  const nlohmann::json header = run.events.at(0);
  EXPECT_EQ(header["overrides"], nlohmann::json::parse(R"([{"key":"steps","value":"20"},
                                                            {"key":"attacker.period","value":"3"}])"));
  // The hash stays the file's.
  EXPECT_EQ(header["scenario_sha1"], run_in_memory(plain).events.at(0)["scenario_sha1"]);
}

TEST(OverriddenRuns, TraceHeaderWithoutOverridesHasNoOverridesField) {
  const test::TraceRun run = run_in_memory(load_scenario(kScenarios + "scripted-waste.yaml"));
  EXPECT_FALSE(run.events.at(0).contains("overrides"));
  EXPECT_EQ(run.lines.at(0).find("\"overrides\":"), std::string::npos);
}

TEST(OverriddenRuns, ResolvedTextRunsToTheSameTraceAsTheOverriddenScenario) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"paper-case-1.yaml", {"steps=25", "attacker.period=2", "network.x0=[0, 2.5, 4]"}},
      {"explicit-schedule.yaml", {"attacker.period=1", "defender.cost.recover=0.5"}},
      {"offsets.yaml", {"steps=30", "defender.schedule=[1, 3, 4, 6]", "utility.b=0.5"}},
      {"scripted-waste.yaml", {"summary.window=7", "defender.energy={kappa: 3, rho: 1}"}},
      {"node-attack-fig2.yaml", {"steps=20", "attacker.energy.kappa=3", "planner.threads=2"}},
  };
  for (const auto& [file, args] : cases) {
    const std::string path = kScenarios + file;
    const std::vector<Override> o = sets(args);
    const Scenario overridden = load_scenario(path, o);
    const std::string resolved = resolved_scenario_text(overridden.text, path, o);
    const test::TraceRun a = run_in_memory(overridden);
    const test::TraceRun b = run_in_memory(parse_scenario(resolved, path));
    ASSERT_EQ(a.lines.size(), b.lines.size()) << file;
    for (std::size_t i = 1; i < a.lines.size(); ++i) ASSERT_EQ(a.lines[i], b.lines[i]) << file;
  }
}

}  // namespace
}  // namespace jamsim
