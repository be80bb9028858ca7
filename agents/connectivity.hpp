// The connectivity facts the paper's results are stated in (sections IV-V): edge connectivity
// lambda, node connectivity, and the vectors Theta (the most components after removing i edges,
// Proposition lem6) and Theta_V (the most components of what is left after deleting i nodes, the
// remark after it). Pure functions of a Graph: they look at its vertices and edges, never at
// weights, and give what the definitions give even for a disconnected graph.
//
// Connectivities are exact at every size (unit-capacity max-flow). The Theta vectors are exact
// by enumeration up to a size limit and are not computed (std::nullopt) beyond it:
//  - Theta: a dynamic programme over vertex subsets that enumerates partitions of V into
//    connected parts, O(3^n n) time and O(2^n n) bytes; n <= kMaxThetaAgents (16: about 0.3 s);
//  - Theta_V: every deleted node set, O(2^n n^2) time; n <= kMaxThetaNodesAgents (20).
#pragma once

#include <optional>
#include <vector>

#include "agents/graph.hpp"

namespace jamsim {

inline constexpr int kMaxThetaAgents = 16;
inline constexpr int kMaxThetaNodesAgents = 20;

// The fewest edges whose removal disconnects the graph; 0 when it is disconnected or has one agent.
int edge_connectivity(const Graph& graph);

// The fewest nodes whose deletion disconnects the graph; n - 1 for a complete graph (nothing
// disconnects it), 0 when it is disconnected or has one agent.
int node_connectivity(const Graph& graph);

// Theta_i = max over |E'| = i of the number of components of (V, E \ E'), for i = 1..m (element
// i - 1). Non-decreasing in i; Theta_m = n. Theta_0, not stored, is the component count of G.
std::optional<std::vector<int>> edge_theta(const Graph& graph, int max_agents = kMaxThetaAgents);

// Theta_V,i = max over |V'| = i of the number of components of (V \ V', E \ E_V'), E_V' the edges
// at V', for i = 1..n (element i - 1). Not monotone (a star's centre gives n - 1 at i = 1) and
// Theta_V,n = 0: the deleted nodes are not counted, as in the paper's definition.
std::optional<std::vector<int>> node_theta(const Graph& graph,
                                           int max_agents = kMaxThetaNodesAgents);

}  // namespace jamsim
