// The metrics of one run that a study's results row holds (docs/studies.md, "Metrics"): the
// run's outcome from its summary and the theory's side as `jamsim analyze --trace` gives it,
// all in memory (no trace is written or read), and each one's text in the results file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/study/metric_names.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim::study {

struct RunMetrics {
  Step steps = 0;
  int clusters = 0;
  int state_groups = 0;
  std::optional<Step> consensus_step;
  std::optional<double> z_final;
  double spent_attacker = 0.0;
  double spent_defender = 0.0;
  double wasted_defender = 0.0;
  double utility_attacker = 0.0;
  int decisions_attacker = 0;
  int decisions_defender = 0;
  std::uint64_t nodes_attacker = 0;
  std::uint64_t nodes_defender = 0;
  bool condition_a = false;
  bool condition_b = false;
  std::optional<int> predicted_clusters_max;
  std::string verdict;  // "consistent", "inconsistent" or "not settled"
};

// `steps` is the length the run was asked for (a summary of more steps is refused with
// std::invalid_argument).
RunMetrics metrics_of(const Scenario& scenario, Step steps, const RunSummary& summary);

// One metric as the results file writes it: integers as integers, numbers as the shortest text
// that reads back to the same double, booleans as true/false, and nothing when it has no value.
// An unknown name is refused (std::invalid_argument).
std::string metric_text(const RunMetrics& metrics, std::string_view name);

}  // namespace jamsim::study
