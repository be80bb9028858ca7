// Runs a scenario in memory and hands back its trace as parsed JSON events.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run/simulation.hpp"
#include "app/trace/line_writer.hpp"

namespace jamsim::testing {

struct MemoryRun {
  std::vector<std::string> lines;
  std::vector<nlohmann::json> events;
  RunSummary summary;

  std::vector<nlohmann::json> of_type(const std::string& type) const {
    std::vector<nlohmann::json> out;
    for (const auto& e : events)
      if (e["type"] == type) out.push_back(e);
    return out;
  }
};

inline MemoryRun run_in_memory(const Scenario& scenario, RunOptions options = {}) {
  MemoryLineWriter trace;
  MemoryRun run;
  if (options.command.empty()) options.command = "jamsim run " + scenario.path;
  run.summary = run_simulation(scenario, options, &trace, nullptr);
  run.lines = trace.lines;
  for (const std::string& line : trace.lines) run.events.push_back(nlohmann::json::parse(line));
  return run;
}

}  // namespace jamsim::testing
