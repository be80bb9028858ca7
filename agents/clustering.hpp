// End-of-run cluster measures (MODEL.md section 9): components of the union of the recent active
// graphs (the finite-time reading of "never reaching consensus"), and groups of agents whose final
// states coincide within a tolerance (single linkage).
#pragma once

#include <vector>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"

namespace jamsim {

// Components of (V, union of `active_sets`), each a sorted member list, ordered by first member.
std::vector<std::vector<int>> union_clusters(const Graph& graph,
                                             const std::vector<EdgeSet>& active_sets);

// Agents joined when their states lie within `tol` (Euclidean), transitively.
std::vector<std::vector<int>> state_groups(const State& x, double tol);

// 1e-6 * (1 + the largest pairwise distance in x): the default cluster tolerance.
double default_cluster_tolerance(const State& x0);

}  // namespace jamsim
