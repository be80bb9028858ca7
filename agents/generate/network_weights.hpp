// Consensus weights computed from a graph's degrees (network.weights: metropolis | max-degree).
// Both keep every agent's weights summing to less than 1, which the update needs (MODEL.md
// section 3): an agent of degree d gets at most d terms of at most 1/(1 + d).
#pragma once

#include <vector>

#include "agents/graph.hpp"

namespace jamsim {

// Each agent's degree (edges at it) in `n` agents.
std::vector<int> degrees(int n, const std::vector<Edge>& edges);
// w_uv = 1 / (1 + max(d_u, d_v)), per edge in edge order.
std::vector<double> metropolis_weights(int n, const std::vector<Edge>& edges);
// w = 1 / (1 + the largest degree), the same for every edge.
std::vector<double> max_degree_weights(int n, const std::vector<Edge>& edges);

}  // namespace jamsim
