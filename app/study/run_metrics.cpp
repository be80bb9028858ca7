#include "app/study/run_metrics.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "app/analyze/run_theory.hpp"

namespace jamsim::study {
namespace {

template <typename T>
std::string text(const std::optional<T>& v) {
  return v ? fmt::format("{}", *v) : std::string();
}

std::string text(bool v) {
  return v ? "true" : "false";
}

template <typename T>
std::string text(const T& v) {
  return fmt::format("{}", v);
}

using Format = std::string (*)(const RunMetrics&);

struct Metric {
  std::string_view name;
  Format format;
};

// The one list of metrics: their names, order and text.
const std::vector<Metric>& metrics() {
  static const std::vector<Metric> list = {
      {"steps", [](const RunMetrics& m) { return text(m.steps); }},
      {"clusters", [](const RunMetrics& m) { return text(m.clusters); }},
      {"state_groups", [](const RunMetrics& m) { return text(m.state_groups); }},
      {"consensus_step", [](const RunMetrics& m) { return text(m.consensus_step); }},
      {"z_final", [](const RunMetrics& m) { return text(m.z_final); }},
      {"spent_A", [](const RunMetrics& m) { return text(m.spent_attacker); }},
      {"spent_D", [](const RunMetrics& m) { return text(m.spent_defender); }},
      {"wasted_D", [](const RunMetrics& m) { return text(m.wasted_defender); }},
      {"utility_A", [](const RunMetrics& m) { return text(m.utility_attacker); }},
      {"decisions_A", [](const RunMetrics& m) { return text(m.decisions_attacker); }},
      {"decisions_D", [](const RunMetrics& m) { return text(m.decisions_defender); }},
      {"nodes_A", [](const RunMetrics& m) { return text(m.nodes_attacker); }},
      {"nodes_D", [](const RunMetrics& m) { return text(m.nodes_defender); }},
      {"condition_a", [](const RunMetrics& m) { return text(m.condition_a); }},
      {"condition_b", [](const RunMetrics& m) { return text(m.condition_b); }},
      {"predicted_clusters_max",
       [](const RunMetrics& m) { return text(m.predicted_clusters_max); }},
      {"verdict", [](const RunMetrics& m) { return m.verdict; }},
  };
  return list;
}

}  // namespace

RunMetrics metrics_of(const Scenario& scenario, Step steps, const RunSummary& summary) {
  const analysis::RunTheory theory = analysis::run_theory(scenario, steps, summary);
  RunMetrics m;
  m.steps = summary.steps;
  m.clusters = static_cast<int>(summary.clusters.size());
  m.state_groups = static_cast<int>(summary.state_groups.size());
  m.consensus_step = summary.consensus_step;
  m.z_final = summary.z_final;
  m.spent_attacker = summary.spent[0];
  m.spent_defender = summary.spent[1];
  m.wasted_defender = summary.wasted_defender;
  m.utility_attacker = summary.utility_attacker;
  m.decisions_attacker = summary.decisions[0];
  m.decisions_defender = summary.decisions[1];
  m.nodes_attacker = summary.nodes[0];
  m.nodes_defender = summary.nodes[1];
  m.condition_a = theory.condition_a;
  m.condition_b = theory.condition_b;
  m.predicted_clusters_max = theory.predicted_clusters_max;
  m.verdict = theory.verdict;
  return m;
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Metric& m : metrics()) out.emplace_back(m.name);
    return out;
  }();
  return names;
}

std::string metric_text(const RunMetrics& m, std::string_view name) {
  for (const Metric& metric : metrics())
    if (metric.name == name) return metric.format(m);
  throw std::invalid_argument(fmt::format("no metric named '{}'", name));
}

}  // namespace jamsim::study
