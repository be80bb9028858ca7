#include "app/study/metric_names.hpp"

namespace jamsim::study {

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names{
      "steps",     "clusters",    "state_groups", "consensus_step",
      "z_final",   "spent_A",     "spent_D",      "wasted_D",
      "utility_A", "decisions_A", "decisions_D",  "nodes_A",
      "nodes_D",   "condition_a", "condition_b",  "predicted_clusters_max",
      "verdict"};
  return names;
}

}  // namespace jamsim::study
