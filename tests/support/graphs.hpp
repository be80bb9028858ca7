// Small hand-built graphs and states for the model's tests (agents level: links jamsim_agents
// only).
#pragma once

#include <vector>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"

namespace jamsim::test {

// 0 - 1 - 2: edge 0 = (0,1), edge 1 = (1,2), weights 0.25 (the paper's path of three agents).
inline Graph path3() {
  return Graph(3, {{0, 1}, {1, 2}}, {0.25, 0.25});
}

// One agent's state per entry, as a column (dimension 1).
inline State column(const std::vector<double>& v) {
  State x(static_cast<Eigen::Index>(v.size()), 1);
  for (std::size_t i = 0; i < v.size(); ++i) x(static_cast<Eigen::Index>(i), 0) = v[i];
  return x;
}

}  // namespace jamsim::test
