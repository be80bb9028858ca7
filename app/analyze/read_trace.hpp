// A run, read back from its trace (docs/trace.md): its step records and summary, and what
// `jamsim analyze` derives from them (trace_checks.hpp fills the derived part).
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"

namespace jamsim::analysis {

using Json = nlohmann::ordered_json;

struct StepRow {
  Step k = 0;
  Action attack;
  EdgeSet recover;
  EdgeSet active;
  int components = 0;
  double spent_a = 0.0;
  double spent_d = 0.0;
  double supply_a = 0.0;
  double supply_d = 0.0;
  double wasted_d = 0.0;
};

struct TraceCheck {
  std::string id;
  std::string source;
  std::string fact;
  bool passed = true;
  std::string detail;
};

// The attacker's spending per step over a window of `length` steps (0 for none).
inline double spend_rate(double spend, Step length) {
  return length > 0 ? spend / static_cast<double>(length) : 0.0;
}

struct Run {
  std::string file;
  std::string scenario_sha1;
  bool sha1_matches = true;
  std::vector<StepRow> steps;
  bool has_summary = false;
  bool complete = false;
  Step window = 0;
  std::optional<int> summary_clusters;
  Json state_group_members;
  std::optional<int> state_groups;
  Json x_final;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;  // how an unfinished trace ends (the reader's)

  // Derived from the step records.
  std::vector<std::vector<int>> clusters;
  int disconnected_steps = 0;
  Step window_length = 0;  // the window actually covered (shorter runs: all steps)
  double window_spend_a = 0.0;
  double reserve_a = 0.0;  // what the attacker could still spend at the next step
  std::vector<TraceCheck> checks;

  int cluster_count() const { return static_cast<int>(clusters.size()); }
  bool consensus() const { return clusters.size() == 1; }
  double spend_rate_a() const { return spend_rate(window_spend_a, window_length); }
  const StepRow* last() const { return steps.empty() ? nullptr : &steps.back(); }
};

// Reads the trace at `path` and checks that it belongs to the scenario's graph. Bad trace input
// (unreadable, malformed, another graph) is reported on `err` and gives no run (exit status 2).
std::optional<Run> load_run(const std::string& path, const Scenario& s, std::ostream& err);

}  // namespace jamsim::analysis
