// Runs a scenario in memory and hands back its trace, as lines and as parsed JSON events, with
// helpers to pick events out of it. The run-level tests share this one helper (the co-simulation
// tests keep their own `Outcome` in tests/app/cosim/test_cosim.cpp, which another branch edits;
// it can fold into this one when that lands).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run/simulation.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/line_writer.hpp"

namespace jamsim::test {

struct TraceRun {
  Scenario scenario;
  std::vector<std::string> lines;
  std::vector<nlohmann::json> events;
  RunSummary summary;

  std::vector<nlohmann::json> of(const std::string& type) const {
    std::vector<nlohmann::json> out;
    for (const nlohmann::json& e : events)
      if (e["type"] == type) out.push_back(e);
    return out;
  }
  std::vector<nlohmann::json> decisions(const std::string& player) const {
    std::vector<nlohmann::json> out;
    for (const nlohmann::json& e : of("decision"))
      if (e["player"] == player) out.push_back(e);
    return out;
  }
  nlohmann::json step(Step k) const {
    for (const nlohmann::json& e : of("step"))
      if (e["k"] == k) return e;
    ADD_FAILURE() << "no step record for k = " << k;
    return nlohmann::json{};
  }
  nlohmann::json summary_event() const {
    const std::vector<nlohmann::json> s = of("summary");
    EXPECT_EQ(s.size(), 1u);
    return s.empty() ? nlohmann::json{} : s.back();
  }
};

// A trace's list of edges or nodes.
inline std::vector<int> ints(const nlohmann::json& j) {
  return j.get<std::vector<int>>();
}

// The scenario run as `options.command` (by default `jamsim run PATH`) would run it.
inline TraceRun run_in_memory(const Scenario& scenario, RunOptions options = {}) {
  TraceRun run;
  run.scenario = scenario;
  if (options.command.empty()) options.command = "jamsim run " + scenario.path;
  MemoryLineWriter trace;
  run.summary = run_simulation(run.scenario, options, &trace, nullptr);
  run.lines = trace.lines;
  for (const std::string& line : trace.lines) run.events.push_back(nlohmann::json::parse(line));
  return run;
}

// A scenario given as YAML text, run as `command` would run it.
inline TraceRun run_text(const std::string& text,
                         const std::string& command = "jamsim run test.yaml") {
  RunOptions options;
  options.command = command;
  return run_in_memory(parse_scenario(text, "test.yaml"), options);
}

}  // namespace jamsim::test
